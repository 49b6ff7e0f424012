#include "geometry/world.hpp"

#include <fcl/geometry/octree/octree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <octomap/OcTree.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

namespace uavplan::geometry {

namespace {

bool finite3(const Eigen::Vector3d& v) { return v.allFinite(); }

/// Load a .bt (binary, occupancy only) or .ot (full tree) file; throws OctomapFileError with the
/// reason (the caller knows which field named the file).
std::shared_ptr<octomap::OcTree> load_octree(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw OctomapFileError(path, "no such file");
  const std::string ext = path.extension().string();
  if (ext == ".bt") {
    auto tree = std::make_shared<octomap::OcTree>(0.1);
    if (!tree->readBinary(name))
      throw OctomapFileError(path, "not a readable OctoMap binary (.bt) file");
    return tree;
  }
  if (ext == ".ot") {
    std::unique_ptr<octomap::AbstractOcTree> any(octomap::AbstractOcTree::read(name));
    auto* as_tree = dynamic_cast<octomap::OcTree*>(any.get());
    if (as_tree == nullptr)
      throw OctomapFileError(path, "not a readable OctoMap OcTree (.ot) file");
    any.release();
    return std::shared_ptr<octomap::OcTree>(as_tree);
  }
  throw OctomapFileError(path, "a file name ending in neither .bt nor .ot");
}

}  // namespace

struct World::Impl {
  GridSpec grid;
  std::vector<Box> boxes;
  std::vector<NoFlyZone> zones;
  // Boxes as FCL geometry: half-size boxes centred at the origin plus their translation.
  std::vector<std::shared_ptr<fcl::Boxd>> fcl_boxes;
  std::vector<fcl::Transform3d> box_tf;
  // Broad phase: box indices per macro cell (row-major), every box in each cell its xy AABB
  // overlaps, clamped to the grid so that boxes outside the area land in the edge cells.
  std::vector<std::vector<std::size_t>> bins;
  // The OctoMap file, if any.
  std::shared_ptr<const octomap::OcTree> octree;
  std::shared_ptr<fcl::OcTreed> fcl_octree;
  Eigen::Vector3d occ_lo{0, 0, 0}, occ_hi{-1, -1, -1};  // AABB of occupied leaves (empty: lo>hi)
  std::size_t occupied_leaves{0};

  // Clamped cell range of an xy interval.
  void cell_range(double x0, double x1, double y0, double y1, int& c0, int& c1, int& r0,
                  int& r1) const {
    const auto clampi = [](double v, int n) {
      if (!(v > 0.0)) return 0;  // also NaN
      if (v >= n - 1) return n - 1;
      return static_cast<int>(v);
    };
    c0 = clampi(std::floor(x0 / grid.cell_m), grid.cols);
    c1 = clampi(std::floor(x1 / grid.cell_m), grid.cols);
    r0 = clampi(std::floor(y0 / grid.cell_m), grid.rows);
    r1 = clampi(std::floor(y1 / grid.cell_m), grid.rows);
  }
};

World::World(GridSpec grid) : World(std::move(grid), {}, {}, std::nullopt) {}

World::World(GridSpec grid, std::vector<Box> boxes, std::vector<NoFlyZone> zones,
             const std::optional<std::filesystem::path>& octomap_path) {
  if (grid.rows <= 0 || grid.cols <= 0 || !(grid.cell_m > 0.0)) {
    throw std::invalid_argument("World: grid needs rows, cols > 0 and cell_m > 0");
  }
  auto impl = std::make_shared<Impl>();
  impl->grid = std::move(grid);
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const Box& b = boxes[i];
    if (!finite3(b.min_m) || !finite3(b.max_m) || (b.min_m.array() > b.max_m.array()).any()) {
      throw std::invalid_argument("World: obstacle box " + std::to_string(i) +
                                  " needs finite corners with min_m <= max_m");
    }
  }
  for (std::size_t i = 0; i < zones.size(); ++i) {
    const NoFlyZone& z = zones[i];
    if (!z.center_m.allFinite() || !std::isfinite(z.radius_m) || z.radius_m < 0.0 ||
        !std::isfinite(z.top_m)) {
      throw std::invalid_argument("World: no-fly zone " + std::to_string(i) +
                                  " needs a finite centre, radius_m >= 0 and finite top_m");
    }
  }
  impl->boxes = std::move(boxes);
  impl->zones = std::move(zones);
  impl->bins.resize(impl->grid.macro_count());
  for (std::size_t i = 0; i < impl->boxes.size(); ++i) {
    const Box& b = impl->boxes[i];
    const Eigen::Vector3d side = b.max_m - b.min_m;
    impl->fcl_boxes.push_back(std::make_shared<fcl::Boxd>(side));
    fcl::Transform3d tf = fcl::Transform3d::Identity();
    tf.translation() = 0.5 * (b.min_m + b.max_m);
    impl->box_tf.push_back(tf);
    int c0 = 0, c1 = 0, r0 = 0, r1 = 0;
    impl->cell_range(b.min_m.x(), b.max_m.x(), b.min_m.y(), b.max_m.y(), c0, c1, r0, r1);
    for (int r = r0; r <= r1; ++r) {
      for (int c = c0; c <= c1; ++c) {
        impl->bins[macro_index(impl->grid, {r, c})].push_back(i);
      }
    }
  }
  if (octomap_path) {
    std::shared_ptr<octomap::OcTree> tree = load_octree(*octomap_path);
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d hi = -lo;
    for (auto it = tree->begin_leafs(); it != tree->end_leafs(); ++it) {
      if (!tree->isNodeOccupied(*it)) continue;
      ++impl->occupied_leaves;
      const double h = 0.5 * it.getSize();
      const Eigen::Vector3d c(it.getX(), it.getY(), it.getZ());
      lo = lo.cwiseMin(c - Eigen::Vector3d::Constant(h));
      hi = hi.cwiseMax(c + Eigen::Vector3d::Constant(h));
    }
    if (impl->occupied_leaves > 0) {
      impl->occ_lo = lo;
      impl->occ_hi = hi;
    }
    impl->octree = tree;
    impl->fcl_octree = std::make_shared<fcl::OcTreed>(impl->octree);
    impl->fcl_octree->computeLocalAABB();
  }
  impl_ = std::move(impl);
}

std::size_t count_octomap_occupied_leaves(const std::filesystem::path& file) {
  const std::shared_ptr<octomap::OcTree> tree = load_octree(file);
  std::size_t occupied = 0;
  for (auto it = tree->begin_leafs(); it != tree->end_leafs(); ++it) {
    if (tree->isNodeOccupied(*it)) ++occupied;
  }
  return occupied;
}

const GridSpec& World::grid() const { return impl_->grid; }
const std::vector<Box>& World::boxes() const { return impl_->boxes; }
const std::vector<NoFlyZone>& World::zones() const { return impl_->zones; }
bool World::has_octomap() const { return impl_->octree != nullptr; }
double World::octomap_resolution_m() const {
  return impl_->octree ? impl_->octree->getResolution() : 0.0;
}
std::size_t World::octomap_occupied_leaves() const { return impl_->occupied_leaves; }

std::vector<Box> World::octomap_occupied_boxes() const {
  std::vector<Box> out;
  if (!impl_->octree) return out;
  const octomap::OcTree& tree = *impl_->octree;
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const double h = 0.5 * it.getSize();
    const Eigen::Vector3d c(it.getX(), it.getY(), it.getZ());
    out.push_back({c - Eigen::Vector3d::Constant(h), c + Eigen::Vector3d::Constant(h)});
  }
  std::sort(out.begin(), out.end(), [](const Box& a, const Box& b) {
    return std::lexicographical_compare(a.min_m.data(), a.min_m.data() + 3, b.min_m.data(),
                                        b.min_m.data() + 3);
  });
  return out;
}

bool World::sphere_collides(const Eigen::Vector3d& p_W, double radius_m) const {
  if (!(radius_m >= 0.0) || !std::isfinite(radius_m)) {
    throw std::invalid_argument("World::sphere_collides: radius_m must be finite and >= 0");
  }
  const Impl& w = *impl_;
  // FCL needs a positive radius; a zero-radius sphere is the point itself.
  const double r = std::max(radius_m, 1e-9);
  const fcl::Sphered sphere(r);
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.translation() = p_W;
  const fcl::CollisionRequestd request;  // yes/no, one contact
  const auto hits = [&](const fcl::CollisionGeometryd* g, const fcl::Transform3d& g_tf) {
    fcl::CollisionResultd result;
    return fcl::collide(&sphere, tf, g, g_tf, request, result) > 0;
  };
  if (!w.boxes.empty()) {
    int c0 = 0, c1 = 0, r0 = 0, r1 = 0;
    w.cell_range(p_W.x() - r, p_W.x() + r, p_W.y() - r, p_W.y() + r, c0, c1, r0, r1);
    for (int row = r0; row <= r1; ++row) {
      for (int col = c0; col <= c1; ++col) {
        for (std::size_t i : w.bins[macro_index(w.grid, {row, col})]) {
          const Box& b = w.boxes[i];
          // Inflated-AABB reject before the narrow phase.
          if ((p_W.array() < b.min_m.array() - r).any() ||
              (p_W.array() > b.max_m.array() + r).any()) {
            continue;
          }
          if (hits(w.fcl_boxes[i].get(), w.box_tf[i])) return true;
        }
      }
    }
  }
  if (w.fcl_octree && w.occupied_leaves > 0) {
    if ((p_W.array() < w.occ_lo.array() - r).any() || (p_W.array() > w.occ_hi.array() + r).any()) {
      return false;
    }
    if (hits(w.fcl_octree.get(), fcl::Transform3d::Identity())) return true;
  }
  return false;
}

bool World::segment_collides(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W,
                             double radius_m) const {
  if (!(radius_m >= 0.0) || !std::isfinite(radius_m)) {
    throw std::invalid_argument("World::segment_collides: radius_m must be finite and >= 0");
  }
  // The ends by the point rule first, so that the two queries can never disagree about them.
  if (sphere_collides(a_W, radius_m) || sphere_collides(b_W, radius_m)) return true;
  const Impl& w = *impl_;
  const double r = std::max(radius_m, 1e-9);  // as sphere_collides: r = 0 is the point itself
  const Eigen::Vector3d lo = a_W.cwiseMin(b_W), hi = a_W.cwiseMax(b_W);
  if (!w.boxes.empty()) {
    int c0 = 0, c1 = 0, r0 = 0, r1 = 0;
    w.cell_range(lo.x() - r, hi.x() + r, lo.y() - r, hi.y() + r, c0, c1, r0, r1);
    for (int row = r0; row <= r1; ++row) {
      for (int col = c0; col <= c1; ++col) {
        for (std::size_t i : w.bins[macro_index(w.grid, {row, col})]) {
          const Box& b = w.boxes[i];
          if ((hi.array() < b.min_m.array() - r).any() ||
              (lo.array() > b.max_m.array() + r).any()) {
            continue;
          }
          // Touching counts, as in FCL's sphere–box test (squared distance ≤ r²).
          if (segment_box_distance_m(b, a_W, b_W) <= r) return true;
        }
      }
    }
  }
  if (w.fcl_octree && w.occupied_leaves > 0) {
    if ((hi.array() < w.occ_lo.array() - r).any() || (lo.array() > w.occ_hi.array() + r).any()) {
      return false;
    }
    const Eigen::Vector3d axis = b_W - a_W;
    const double length_m = axis.norm();
    if (!(length_m > 0.0)) return false;  // a point: its sphere was tested above
    // FCL's capsule: radius r around the z axis from −lz/2 to lz/2 (plus the caps).
    const fcl::Capsuled capsule(r, length_m);
    fcl::Transform3d tf = fcl::Transform3d::Identity();
    tf.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis / length_m)
                      .toRotationMatrix();
    tf.translation() = 0.5 * (a_W + b_W);
    fcl::CollisionResultd result;
    if (fcl::collide(&capsule, tf, w.fcl_octree.get(), fcl::Transform3d::Identity(),
                     fcl::CollisionRequestd(), result) > 0) {
      return true;
    }
  }
  return false;
}

bool World::may_collide_aabb(const Eigen::Vector3d& lo_W, const Eigen::Vector3d& hi_W,
                             double radius_m) const {
  const Impl& w = *impl_;
  const Eigen::Vector3d lo = lo_W.array() - radius_m;
  const Eigen::Vector3d hi = hi_W.array() + radius_m;
  if (!w.boxes.empty()) {
    int c0 = 0, c1 = 0, r0 = 0, r1 = 0;
    w.cell_range(lo.x(), hi.x(), lo.y(), hi.y(), c0, c1, r0, r1);
    for (int row = r0; row <= r1; ++row) {
      for (int col = c0; col <= c1; ++col) {
        for (std::size_t i : w.bins[macro_index(w.grid, {row, col})]) {
          const Box& b = w.boxes[i];
          if ((hi.array() >= b.min_m.array()).all() && (lo.array() <= b.max_m.array()).all()) {
            return true;
          }
        }
      }
    }
  }
  if (w.fcl_octree && w.occupied_leaves > 0) {
    if ((hi.array() < w.occ_lo.array()).any() || (lo.array() > w.occ_hi.array()).any()) {
      return false;
    }
    // One FCL query of the inflated box against the tree (a box touching no occupied leaf
    // cannot hold a point near one).
    const Eigen::Vector3d side = (hi - lo).cwiseMax(1e-9);
    const fcl::Boxd query(side);
    fcl::Transform3d tf = fcl::Transform3d::Identity();
    tf.translation() = 0.5 * (lo + hi);
    fcl::CollisionResultd result;
    return fcl::collide(&query, tf, w.fcl_octree.get(), fcl::Transform3d::Identity(),
                        fcl::CollisionRequestd(), result) > 0;
  }
  return false;
}

bool World::in_zone(const Eigen::Vector3d& p_W) const {
  return std::any_of(impl_->zones.begin(), impl_->zones.end(),
                     [&](const NoFlyZone& z) { return inside_zone(z, p_W); });
}

void write_boxes_octomap(const std::filesystem::path& path_bt, std::span<const Box> boxes,
                         double resolution_m) {
  if (!(resolution_m > 0.0) || !std::isfinite(resolution_m)) {
    throw std::invalid_argument("write_boxes_octomap: resolution_m must be > 0");
  }
  octomap::OcTree tree(resolution_m);
  for (const Box& b : boxes) {
    // Voxel centres on the lattice (i + ½)·res that lie inside the box.
    const Eigen::Vector3d lo = (b.min_m / resolution_m).array() - 0.5;
    const Eigen::Vector3d hi = (b.max_m / resolution_m).array() - 0.5;
    const auto i0 = static_cast<long>(std::ceil(lo.x())),
               i1 = static_cast<long>(std::floor(hi.x()));
    const auto j0 = static_cast<long>(std::ceil(lo.y())),
               j1 = static_cast<long>(std::floor(hi.y()));
    const auto k0 = static_cast<long>(std::ceil(lo.z())),
               k1 = static_cast<long>(std::floor(hi.z()));
    for (long i = i0; i <= i1; ++i) {
      for (long j = j0; j <= j1; ++j) {
        for (long k = k0; k <= k1; ++k) {
          const octomap::point3d p(
              static_cast<float>((static_cast<double>(i) + 0.5) * resolution_m),
              static_cast<float>((static_cast<double>(j) + 0.5) * resolution_m),
              static_cast<float>((static_cast<double>(k) + 0.5) * resolution_m));
          tree.updateNode(p, true);
        }
      }
    }
  }
  tree.updateInnerOccupancy();
  tree.prune();
  if (!tree.writeBinary(path_bt.string())) {
    throw std::invalid_argument(path_bt.string() + ": cannot write the OctoMap file");
  }
}

}  // namespace uavplan::geometry
