// mission/geo — the mission's geo-reference (SPEC "Geo-referencing"): the WGS84 position of the
// area's corner and the conversions between WGS84 and the planner's metric world frame, all
// geodesy done by GeographicLib (LocalCartesian for the local tangent plane, Geodesic for
// distances on the WGS84 ellipsoid).
//
// Two frames, both with x east, y north, z up, metres, origin at the area's corner:
// - ENU: the local tangent plane of GeographicLib::LocalCartesian at the origin, exactly
//   (wgs84_to_enu / enu_to_wgs84). 22 km from the corner of a 16 km area, that plane lies 40 m
//   above the ellipsoid (d²/2R), so its z is not a height above the ground there.
// - The planner's world (to_world / to_wgs84): x, y are the ENU x, y of the point on the
//   tangent plane straight above or below the position (the same latitude and longitude), and z
//   is the height above the ground, the ground being level at the origin's ellipsoidal height
//   (no terrain model): z = h − origin.alt_m. So a vertical climb in the plan stays at one
//   latitude/longitude and a waypoint planned at 40 m is flown 40 m above the (level) ground,
//   anywhere in the area. Horizontally the two frames agree to the ENU plane's scale (the
//   distance on the plane and the geodesic differ by < 1e-5 relative within 25 km of the origin).
//
// External documentation: GeographicLib's LocalCartesian and Geodesic classes (C. F. F. Karney,
// "Algorithms for geodesics", J. Geodesy 87, 2013). Heights are WGS84 ellipsoidal heights.
#pragma once

#include <Eigen/Core>
#include <memory>

namespace GeographicLib {
class LocalCartesian;
}

namespace uavplan::mission {

/// SPEC `origin`: WGS84 position of the area's corner (0, 0, 0); alt_m is the ellipsoidal height.
struct GeoOrigin {
  double lat_deg{0.0};
  double lon_deg{0.0};
  double alt_m{0.0};
  friend bool operator==(const GeoOrigin&, const GeoOrigin&) = default;
};

/// A WGS84 position: latitude, longitude (degrees) and ellipsoidal height (metres).
struct GeoPoint {
  double lat_deg{0.0};
  double lon_deg{0.0};
  double alt_m{0.0};
};

/// The mission's geo-reference: one GeographicLib::LocalCartesian at the origin (immutable and
/// shared between copies; its conversions are const and thread-safe).
class GeoFrame {
 public:
  /// Throws std::invalid_argument unless lat ∈ [-90, 90], lon ∈ [-180, 180] and alt_m is finite.
  explicit GeoFrame(const GeoOrigin& origin);

  const GeoOrigin& origin() const { return origin_; }

  /// WGS84 → the local tangent plane (LocalCartesian::Forward), metres.
  Eigen::Vector3d wgs84_to_enu(const GeoPoint& g) const;
  /// The local tangent plane → WGS84 (LocalCartesian::Reverse).
  GeoPoint enu_to_wgs84(const Eigen::Vector3d& p_enu) const;

  /// WGS84 → the planner's world frame (see the file comment): x, y of the tangent-plane point
  /// at the same latitude/longitude, z = g.alt_m − origin.alt_m.
  Eigen::Vector3d to_world(const GeoPoint& g) const;
  /// The planner's world frame → WGS84: latitude/longitude of the tangent-plane point
  /// (x, y, 0), height origin.alt_m + z. The exact inverse of to_world (to ~1e-9 m).
  GeoPoint to_wgs84(const Eigen::Vector3d& p_W) const;
  /// World-frame x, y of a latitude/longitude (to_world without the height).
  Eigen::Vector2d horizontal_m(double lat_deg, double lon_deg) const;

 private:
  GeoOrigin origin_;
  std::shared_ptr<const GeographicLib::LocalCartesian> enu_;
};

/// Length in metres of the geodesic between two positions on the WGS84 ellipsoid (heights are
/// ignored): GeographicLib::Geodesic::WGS84().Inverse.
double geodesic_distance_m(const GeoPoint& a, const GeoPoint& b);

}  // namespace uavplan::mission
