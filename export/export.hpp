// export — what an autopilot and a map read (SPEC "Export"): a plan as QGroundControl `.plan`
// files, one per battery leg, and as one GeoJSON FeatureCollection (RFC 7946).
//
// Functions from (mission, plan, options) to JSON text, plus atomic writers. World-frame points
// become WGS84 through mission::GeoFrame (docs/stations.md, "Frames"): latitude/longitude of
// the tangent-plane point, height = origin height + z. Formats, field by field: docs/export.md.
// - QGroundControl (read by its MissionController / MissionItem / GeoFenceController /
//   RallyPointController loaders): a leg takes off at a pad and lands at the next recharge pad
//   or at the destination; items NAV_TAKEOFF (22), DO_CHANGE_SPEED (178), NAV_WAYPOINT (16) for
//   every waypoint between the two pads, NAV_LAND (21), all in frame 3 (MAV_FRAME_GLOBAL_
//   RELATIVE_ALT: altitude relative to the leg's home pad, which is the world z since pads are
//   on the ground); exclusion fences for no-fly cells (polygons) and zones (circles); rally
//   points at the power-station pads.
// - GeoJSON: the trajectory as a LineString of [lon, lat, height], its events as Points, no-fly
//   cells and zones as closed counter-clockwise Polygons, base and power stations as Points.
// - OctoMap (`route.bt`, no origin needed): the fine no-fly voxels of the route's macro cells as
//   occupied leaves, their free voxels as free leaves, everything else unknown; a voxel is the
//   box of its fine cell horizontally and of its altitude slab vertically (halfway to the next
//   level), on a lattice that represents every box exactly when one exists (export_octomap).
// Latitudes and longitudes carry 10 decimals (0.01 mm), heights 4.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "geometry/grid.hpp"
#include "geometry/shapes.hpp"
#include "mission/geo.hpp"
#include "mission/mission.hpp"
#include "plan/plan.hpp"

namespace octomap {
class OcTree;
}

namespace uavplan::exporter {

/// What the export needs beyond the Mission value and the Plan.
struct ExportOptions {
  std::optional<mission::GeoOrigin> origin;  ///< the mission's /origin; required
  bool land_to_recharge{false};     ///< the mission's /uav/land_to_recharge (required for qgc)
  std::filesystem::path plan_file;  ///< names the plan in messages
  int firmware_type{12};            ///< MAV_AUTOPILOT: 12 PX4, 3 ArduPilot
  int vehicle_type{2};              ///< MAV_TYPE: 2 quadrotor
  std::string ground_station{"uavplan"};
};

/// One battery leg: trajectory[first] is its take-off pad, trajectory[last] its landing pad.
struct LegSpan {
  std::size_t first{0};
  std::size_t last{0};
  friend bool operator==(const LegSpan&, const LegSpan&) = default;
};

/// The plan's legs, split at its recharge waypoints: recharges + 1 spans. Empty for a plan
/// without trajectory.
std::vector<LegSpan> battery_legs(const plan::Plan& plan);

/// One QGroundControl plan file.
struct QgcLeg {
  std::string file_name;  ///< "leg-01.plan", "leg-02.plan", …
  std::string text;       ///< the JSON, ending with a newline
  LegSpan span;
};

/// All legs, and notes for the operator (a fence left out because the leg flies over it).
struct QgcExport {
  std::vector<QgcLeg> legs;
  std::vector<std::string> notes;
};

/// The plan as QGroundControl legs. Throws mission::InputError naming
/// - `/origin` (mission file) when options.origin is absent,
/// - `/uav/land_to_recharge` (mission file) when options.land_to_recharge is false: every leg
///   takes off and lands (PX4 disarms on landing), so recharges must be on the ground,
/// - `/trajectory…` (plan file) for a plan that is infeasible, coarse-only, does not start with
///   a take-off and end with a landing on the ground, or recharges above the ground (z ≠ 0),
/// - `/summary/recharges` (plan file) when that count disagrees with the trajectory.
/// A no-fly zone or cell whose area a leg crosses horizontally (a zone it flies over, above its
/// top) is left out of that leg's fence, with a note: QGroundControl fences have no height.
QgcExport export_qgc(const mission::Mission& mission, const plan::Plan& plan,
                     const ExportOptions& options);

/// The plan as one GeoJSON FeatureCollection (RFC 7946). Throws mission::InputError naming
/// `/origin` when options.origin is absent.
std::string export_geojson(const mission::Mission& mission, const plan::Plan& plan,
                           const ExportOptions& options);

/// Writes every leg to dir/file_name atomically (temp file, fsync, rename); the folder must
/// exist. Then removes every other regular file in dir named like a leg (`leg-` two or more
/// digits `.plan`): the legs of an earlier, longer export, which an operator would otherwise
/// load as a continuation. Throws std::system_error (or std::filesystem::filesystem_error)
/// naming the path.
void write_qgc(const QgcExport& legs, const std::filesystem::path& dir);

/// Writes the GeoJSON text to dir/plan.geojson atomically.
void write_geojson(const std::string& text, const std::filesystem::path& dir);

/// The vertical bounds of the altitude slabs, bottom to top (altitudes + 1 values): halfway
/// between consecutive levels, the outer slabs extended by their inner half-gap (one fine cell
/// for a single level), clamped at the ground. Slab k holds level k.
std::vector<double> altitude_slab_bounds_m(const geometry::GridSpec& grid);
/// The box a voxel stands for in the OctoMap export (world frame).
geometry::Box export_voxel_box_W(const geometry::GridSpec& grid, const geometry::MacroCell& cell,
                                 const geometry::Voxel& v);

/// The route's fine voxel maps as an OctoMap.
struct OctomapExport {
  std::string bytes;                       ///< the .bt file (OcTree::writeBinary)
  std::vector<geometry::MacroCell> cells;  ///< the route's macro cells, in route order
  double resolution_m{0.0};                ///< leaf size
  bool exact{false};                       ///< every voxel box lies on the leaf lattice
  double max_boundary_error_m{0.0};        ///< how far boxes moved to the lattice (0 if exact)
  std::size_t occupied_voxels{0}, free_voxels{0}, leaves{0};
};

/// The fine voxel maps of the plan's route cells (built from the mission as the planner builds
/// them: fine/voxel_map.hpp) as one OcTree: no-fly voxels occupied, free voxels free. The leaf
/// size is the largest on whose planes every box boundary lies (the gcd, in whole millimetres,
/// of the fine cell sizes and the slab bounds) when a voxel then needs at most 4096 leaves;
/// otherwise a quarter of the thinnest voxel dimension with boundaries snapped to it (exact =
/// false, max_boundary_error_m says by how much). Throws mission::InputError naming `/route`
/// (plan file) for a plan without route, `--format` when the area exceeds OctoMap's key range.
OctomapExport export_octomap(const mission::Mission& mission, const plan::Plan& plan,
                             const ExportOptions& options);

/// The bytes octomap::OcTree::writeBinary writes for `tree` (which it first turns max-likelihood
/// and prunes, as writeBinary does), without the library's progress output.
std::string octomap_binary_bytes(octomap::OcTree& tree);

/// Writes the tree to dir/route.bt atomically.
void write_octomap(const OctomapExport& octomap, const std::filesystem::path& dir);

}  // namespace uavplan::exporter
