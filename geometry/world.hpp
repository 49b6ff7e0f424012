// geometry/world — the physical world the UAV must keep clear of: axis-aligned obstacle boxes,
// vertical no-fly cylinders and an optional OctoMap file of occupied voxels (SPEC mission
// `obstacles`, `no_fly_zones`, `octomap`), and the clearance query of SPEC "Models": a point is
// too close when a sphere of the safety radius around it touches a box or an occupied voxel.
//
// Layout (why not "boxes rasterised into OctoMap"): boxes are kept as exact FCL boxes, binned
// per macro cell; OctoMap is used only for the file's own voxels. Rasterising a box into
// voxels moves its faces by up to one resolution step, which breaks the SPEC rule "closer than
// safety_radius_m" (2 m by default) unless the resolution is ≪ 2 m, and a 16 km area at 0.1 m
// resolution exceeds OctoMap's 2^16 keys per axis. The file's tree is used in the frame it was
// written in, which must be the world frame (corner of the area at the origin).
// Clearance of a point is FCL collide() of a sphere (FCL 0.7's octree distance() is wrong,
// fcl#639/#640). Clearance of a straight segment is exact as well, not sampled: the analytic
// segment–box distance (geometry/shapes.hpp) for boxes and FCL collide() of a capsule (the
// segment as its axis, the radius as its radius) for OctoMap voxels.
// OctoMap and FCL are private to this module: nothing here includes them.
// Units: metres, world frame p_W.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "geometry/grid.hpp"
#include "geometry/shapes.hpp"

namespace uavplan::geometry {

/// Immutable world; copies share the same data (cheap) and queries are thread-safe.
class World {
 public:
  /// An empty world over the grid's area (no obstacles, zones or OctoMap).
  explicit World(GridSpec grid);
  /// Throws std::invalid_argument when a box has min > max or non-finite corners or a zone has a
  /// negative radius; OctomapFileError when the OctoMap file cannot be read (.bt binary or .ot
  /// full tree).
  World(GridSpec grid, std::vector<Box> boxes, std::vector<NoFlyZone> zones,
        const std::optional<std::filesystem::path>& octomap_path = std::nullopt);

  const GridSpec& grid() const;
  const std::vector<Box>& boxes() const;
  const std::vector<NoFlyZone>& zones() const;

  bool has_octomap() const;
  /// Resolution (edge of the finest voxel) of the OctoMap file; 0 without one.
  double octomap_resolution_m() const;
  /// Number of occupied leaves of the OctoMap file; 0 without one.
  std::size_t octomap_occupied_leaves() const;
  /// The occupied leaves of the OctoMap as boxes (for rendering and tests), sorted by min corner.
  std::vector<Box> octomap_occupied_boxes() const;

  /// True when a sphere of radius_m centred at p_W touches a box or an occupied OctoMap voxel
  /// (FCL collide()). radius_m must be ≥ 0 (std::invalid_argument otherwise).
  bool sphere_collides(const Eigen::Vector3d& p_W, double radius_m) const;
  /// SPEC clearance: not closer than radius_m to any obstacle, i.e. !sphere_collides().
  bool clear(const Eigen::Vector3d& p_W, double radius_m) const {
    return !sphere_collides(p_W, radius_m);
  }
  /// True when some point of the straight segment [a_W, b_W] is within radius_m of a box or an
  /// occupied OctoMap voxel: exact (no sampling gap), ends included with the point rule of
  /// sphere_collides(), so a segment whose end collides always collides. A degenerate segment
  /// is its point. radius_m must be ≥ 0 (std::invalid_argument otherwise).
  bool segment_collides(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W,
                        double radius_m) const;
  /// Conservative broad phase: false guarantees that no point of the axis-aligned box
  /// [lo_W, hi_W] is within radius_m of an obstacle (true means: look closer).
  bool may_collide_aabb(const Eigen::Vector3d& lo_W, const Eigen::Vector3d& hi_W,
                        double radius_m) const;

  /// True when p_W is inside a no-fly zone cylinder (boundary included).
  bool in_zone(const Eigen::Vector3d& p_W) const;

 private:
  struct Impl;
  std::shared_ptr<const Impl> impl_;
};

/// An OctoMap file that World cannot use: what() is "<file>: <reason>"; reason() alone ("no such
/// file", "not a readable OctoMap binary (.bt) file") for a caller that names the file its own way
/// (the mission reader: the mission file and /octomap).
class OctomapFileError : public std::runtime_error {
 public:
  OctomapFileError(const std::filesystem::path& file, std::string reason)
      : std::runtime_error(file.string() + ": " + reason), reason_(std::move(reason)) {}
  const std::string& reason() const { return reason_; }

 private:
  std::string reason_;
};

/// Reads an OctoMap file (.bt or .ot) exactly as World does, so that a mission reader can refuse a
/// corrupt file before planning starts; returns its occupied leaves. Throws OctomapFileError.
std::size_t count_octomap_occupied_leaves(const std::filesystem::path& file);

/// Rasterise boxes into an OctoMap (world frame, given resolution) and write it as .bt.
/// Every voxel whose centre lies inside a box is marked occupied. For example worlds and tests;
/// OctoMap's I/O prints to stderr. Throws std::invalid_argument for a bad resolution or an
/// unwritable path.
void write_boxes_octomap(const std::filesystem::path& path_bt, std::span<const Box> boxes,
                         double resolution_m);

}  // namespace uavplan::geometry
