// plan/detail/octomap_obstacles — the verifier's own reading of the mission's OctoMap file (.bt
// or .ot, with OctoMap itself, not through geometry::World): the occupied leaves near a point,
// found with bbox queries. Units: metres, world frame.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <filesystem>
#include <memory>

#include "plan/detail/models.hpp"

namespace octomap {
class OcTree;
}

namespace uavplan::plan::detail {

class OctomapObstacles {
 public:
  /// Reads the file; throws mission::InputError naming it when it cannot be used.
  explicit OctomapObstacles(const std::filesystem::path& file);
  ~OctomapObstacles();

  bool empty() const { return occupied_ == 0; }

  /// Smallest distance from p to an occupied leaf within `radius_m` of p, or +inf.
  double nearest_within(const Eigen::Vector3d& p, double radius_m) const;

  /// Closest approach of the segment [a, b] to the occupied leaves within `radius_m` of it
  /// (distance +inf when there is none): exact, not sampled. The leaves are found with bbox
  /// queries around pieces of the segment at most `piece_m` long, each piece's box grown by
  /// radius_m, so every leaf within radius_m of the segment is met; each is measured against the
  /// whole segment with segment_box_approach.
  Approach segment_within(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius_m,
                          double piece_m) const;

 private:
  /// Calls visit(lo, hi) for every occupied leaf overlapping the box [lo, hi] (a bbox query).
  template <class Visit>
  void for_each_occupied(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, Visit&& visit) const;

  std::unique_ptr<octomap::OcTree> tree_;
  Eigen::Vector3d lo_{0, 0, 0}, hi_{0, 0, 0};
  std::size_t occupied_{0};
};

}  // namespace uavplan::plan::detail
