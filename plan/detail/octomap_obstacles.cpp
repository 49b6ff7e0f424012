#include "plan/detail/octomap_obstacles.hpp"

#include <octomap/AbstractOcTree.h>
#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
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

template <class Visit>
void OctomapObstacles::for_each_occupied(const Vec3& lo, const Vec3& hi, Visit&& visit) const {
  if (empty()) return;
  // A millimetre more on every side: the query corners become floats (≈ 2 mm apart at 16 km),
  // and a leaf rounded out of the box must not be lost. Extra leaves cost time, not verdicts.
  Vec3 q_lo = lo.array() - 1e-3;
  Vec3 q_hi = hi.array() + 1e-3;
  if ((q_hi.array() < lo_.array()).any() || (q_lo.array() > hi_.array()).any()) return;
  // Clamp to the tree's extent: its keys are valid there (coordToKeyChecked would refuse far
  // coordinates and turn the query into an empty one).
  q_lo = q_lo.cwiseMax(lo_);
  q_hi = q_hi.cwiseMin(hi_);
  const octomap::OcTree& t = *tree_;
  const octomap::point3d a(static_cast<float>(q_lo.x()), static_cast<float>(q_lo.y()),
                           static_cast<float>(q_lo.z()));
  const octomap::point3d b(static_cast<float>(q_hi.x()), static_cast<float>(q_hi.y()),
                           static_cast<float>(q_hi.z()));
  for (auto it = t.begin_leafs_bbx(a, b), end = t.end_leafs_bbx(); it != end; ++it) {
    if (!t.isNodeOccupied(*it)) continue;
    const double half = it.getSize() / 2.0;
    const octomap::point3d c = it.getCoordinate();
    const Vec3 centre(c.x(), c.y(), c.z());
    visit(Vec3(centre.array() - half), Vec3(centre.array() + half));
  }
}

double OctomapObstacles::nearest_within(const Vec3& p, double radius_m) const {
  double best = std::numeric_limits<double>::infinity();
  for_each_occupied(
      p.array() - radius_m, p.array() + radius_m,
      [&](const Vec3& lo, const Vec3& hi) { best = std::min(best, box_distance_m(lo, hi, p)); });
  return best;
}

Approach OctomapObstacles::segment_within(const Vec3& a, const Vec3& b, double radius_m,
                                          double piece_m) const {
  Approach best{std::numeric_limits<double>::infinity(), 0.0};
  const auto pieces = std::max(1L, static_cast<long>(std::ceil((b - a).norm() / piece_m)));
  for (long k = 0; k < pieces; ++k) {
    const Vec3 p0 = a + (static_cast<double>(k) / static_cast<double>(pieces)) * (b - a);
    const Vec3 p1 = a + (static_cast<double>(k + 1) / static_cast<double>(pieces)) * (b - a);
    for_each_occupied(p0.cwiseMin(p1).array() - radius_m, p0.cwiseMax(p1).array() + radius_m,
                      [&](const Vec3& lo, const Vec3& hi) {
                        const Approach x = segment_box_approach(lo, hi, a, b);
                        if (x.distance_m < best.distance_m) best = x;
                      });
  }
  return best;
}

}  // namespace uavplan::plan::detail
