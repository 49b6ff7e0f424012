#include "mission/geo.hpp"

#include <GeographicLib/Geodesic.hpp>
#include <GeographicLib/LocalCartesian.hpp>
#include <cmath>
#include <stdexcept>
#include <string>

namespace uavplan::mission {

GeoFrame::GeoFrame(const GeoOrigin& origin) : origin_(origin) {
  if (!(origin.lat_deg >= -90.0 && origin.lat_deg <= 90.0))
    throw std::invalid_argument("origin latitude must be in [-90, 90] degrees, got " +
                                std::to_string(origin.lat_deg));
  if (!(origin.lon_deg >= -180.0 && origin.lon_deg <= 180.0))
    throw std::invalid_argument("origin longitude must be in [-180, 180] degrees, got " +
                                std::to_string(origin.lon_deg));
  if (!std::isfinite(origin.alt_m))
    throw std::invalid_argument("origin height must be a finite number of metres");
  enu_ = std::make_shared<const GeographicLib::LocalCartesian>(origin.lat_deg, origin.lon_deg,
                                                               origin.alt_m);
}

Eigen::Vector3d GeoFrame::wgs84_to_enu(const GeoPoint& g) const {
  Eigen::Vector3d p;
  enu_->Forward(g.lat_deg, g.lon_deg, g.alt_m, p.x(), p.y(), p.z());
  return p;
}

GeoPoint GeoFrame::enu_to_wgs84(const Eigen::Vector3d& p_enu) const {
  GeoPoint g;
  enu_->Reverse(p_enu.x(), p_enu.y(), p_enu.z(), g.lat_deg, g.lon_deg, g.alt_m);
  return g;
}

Eigen::Vector2d GeoFrame::horizontal_m(double lat_deg, double lon_deg) const {
  // The tangent-plane point at this latitude/longitude is the one whose ellipsoidal height h
  // makes its ENU z vanish. z(h) has slope cos(angle between the two verticals) ≥ 0.99999 within
  // 25 km of the origin, so the step h −= z converges by a factor 1e-5 per step: three steps
  // reach 1e-12 m. Only LocalCartesian does geodesy here.
  double h = origin_.alt_m;
  Eigen::Vector3d p;
  for (int i = 0; i < 8; ++i) {
    enu_->Forward(lat_deg, lon_deg, h, p.x(), p.y(), p.z());
    if (std::abs(p.z()) < 1e-9) break;
    h -= p.z();
  }
  return p.head<2>();
}

Eigen::Vector3d GeoFrame::to_world(const GeoPoint& g) const {
  const Eigen::Vector2d xy = horizontal_m(g.lat_deg, g.lon_deg);
  return {xy.x(), xy.y(), g.alt_m - origin_.alt_m};
}

GeoPoint GeoFrame::to_wgs84(const Eigen::Vector3d& p_W) const {
  GeoPoint g = enu_to_wgs84({p_W.x(), p_W.y(), 0.0});
  g.alt_m = origin_.alt_m + p_W.z();
  return g;
}

double geodesic_distance_m(const GeoPoint& a, const GeoPoint& b) {
  double s12 = 0.0;
  GeographicLib::Geodesic::WGS84().Inverse(a.lat_deg, a.lon_deg, b.lat_deg, b.lon_deg, s12);
  return s12;
}

}  // namespace uavplan::mission
