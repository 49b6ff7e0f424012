#include "plan/detail/octomap_obstacles.hpp"

#include <octomap/AbstractOcTree.h>
#include <octomap/OcTree.h>

#include <algorithm>
#include <limits>
#include <string>

#include "mission/mission.hpp"
#include "plan/detail/models.hpp"

namespace uavplan::plan::detail {

using Vec3 = Eigen::Vector3d;

OctomapObstacles::OctomapObstacles(const std::filesystem::path& file) {
  const std::string name = file.string();
  const auto fail = [&](const std::string& why) {
    throw mission::InputError(name, "", "cannot use the mission's OctoMap: " + why);
  };
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) fail("no such file");
  if (file.extension() == ".ot") {
    std::unique_ptr<octomap::AbstractOcTree> any(octomap::AbstractOcTree::read(name));
    if (!any) fail("not a readable .ot tree");
    auto* tree = dynamic_cast<octomap::OcTree*>(any.get());
    if (tree == nullptr)
      fail("the .ot file holds a " + any->getTreeType() + ", expected an OcTree");
    any.release();
    tree_.reset(tree);
  } else {
    tree_ = std::make_unique<octomap::OcTree>(0.1);
    if (!tree_->readBinary(name)) fail("not a readable .bt binary tree");
  }
  if (tree_->size() > 0) {
    const octomap::OcTree& t = *tree_;
    t.getMetricMin(lo_.x(), lo_.y(), lo_.z());
    t.getMetricMax(hi_.x(), hi_.y(), hi_.z());
    for (auto it = t.begin_leafs(), end = t.end_leafs(); it != end; ++it) {
      if (t.isNodeOccupied(*it)) ++occupied_;
    }
  }
}

OctomapObstacles::~OctomapObstacles() = default;

double OctomapObstacles::nearest_within(const Vec3& p, double radius_m) const {
  const double inf = std::numeric_limits<double>::infinity();
  if (empty()) return inf;
  Vec3 q_lo = p.array() - radius_m;
  Vec3 q_hi = p.array() + radius_m;
  if ((q_hi.array() < lo_.array()).any() || (q_lo.array() > hi_.array()).any()) return inf;
  // Clamp to the tree's extent: its keys are valid there (coordToKeyChecked would refuse far
  // coordinates and turn the query into an empty one).
  q_lo = q_lo.cwiseMax(lo_);
  q_hi = q_hi.cwiseMin(hi_);
  const octomap::OcTree& t = *tree_;
  double best = inf;
  const octomap::point3d a(static_cast<float>(q_lo.x()), static_cast<float>(q_lo.y()),
                           static_cast<float>(q_lo.z()));
  const octomap::point3d b(static_cast<float>(q_hi.x()), static_cast<float>(q_hi.y()),
                           static_cast<float>(q_hi.z()));
  for (auto it = t.begin_leafs_bbx(a, b), end = t.end_leafs_bbx(); it != end; ++it) {
    if (!t.isNodeOccupied(*it)) continue;
    const double half = it.getSize() / 2.0;
    const octomap::point3d c = it.getCoordinate();
    const Vec3 centre(c.x(), c.y(), c.z());
    best = std::min(best, box_distance_m(centre.array() - half, centre.array() + half, p));
  }
  return best;
}

}  // namespace uavplan::plan::detail
