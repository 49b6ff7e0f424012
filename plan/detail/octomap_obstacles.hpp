// plan/detail/octomap_obstacles — the verifier's own reading of the mission's OctoMap file (.bt
// or .ot, with OctoMap itself, not through geometry::World): the occupied leaves near a point,
// found with bbox queries. Units: metres, world frame.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <filesystem>
#include <memory>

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

 private:
  std::unique_ptr<octomap::OcTree> tree_;
  Eigen::Vector3d lo_{0, 0, 0}, hi_{0, 0, 0};
  std::size_t occupied_{0};
};

}  // namespace uavplan::plan::detail
