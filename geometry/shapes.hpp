// geometry/shapes — the world's obstacles and no-fly zones as small value types (SPEC mission
// `obstacles` and `no_fly_zones`), world frame, metres.
#pragma once

#include <Eigen/Core>

namespace uavplan::geometry {

/// An axis-aligned box obstacle (building, tree, mast): min_m ≤ p ≤ max_m componentwise.
struct Box {
  Eigen::Vector3d min_m{0.0, 0.0, 0.0};
  Eigen::Vector3d max_m{0.0, 0.0, 0.0};
};

/// A no-fly zone: vertical cylinder from the ground to top_m around center_m (x, y).
struct NoFlyZone {
  Eigen::Vector2d center_m{0.0, 0.0};
  double radius_m{0.0};
  double top_m{0.0};
};

/// Euclidean distance from p to the box (0 inside or on it): the analytic oracle of clearance.
inline double distance_to_box_m(const Box& b, const Eigen::Vector3d& p) {
  const Eigen::Vector3d d = (b.min_m - p).cwiseMax(p - b.max_m).cwiseMax(0.0);
  return d.norm();
}

/// Euclidean distance between the straight segment [p0, p1] and the box (0 when they meet): the
/// exact minimum over the whole segment, not a sampled one. A degenerate segment (p0 == p1) is
/// the point's distance_to_box_m.
double segment_box_distance_m(const Box& b, const Eigen::Vector3d& p0, const Eigen::Vector3d& p1);

/// True when p lies inside the zone's cylinder (boundary included).
inline bool inside_zone(const NoFlyZone& z, const Eigen::Vector3d& p) {
  return p.z() <= z.top_m && (p.head<2>() - z.center_m).squaredNorm() <= z.radius_m * z.radius_m;
}

}  // namespace uavplan::geometry
