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
// Latitudes and longitudes carry 10 decimals (0.01 mm), heights 4.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "mission/geo.hpp"
#include "mission/mission.hpp"
#include "plan/plan.hpp"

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

}  // namespace uavplan::exporter
