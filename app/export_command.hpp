// app/export_command — `uavplan export MISSION PLAN --format qgc|geojson|octomap -o DIR` (SPEC
// "Export", docs/export.md). Like commands.hpp, free of CLI11: cli.cpp fills the option struct.
#pragma once

#include <filesystem>
#include <ostream>
#include <string>

namespace uavplan::app {

struct ExportCliOptions {
  std::filesystem::path mission;
  std::filesystem::path plan;
  std::string format;  ///< qgc | geojson | octomap
  std::filesystem::path output_dir;
};

/// Writes the plan for an autopilot (`qgc`: DIR/leg-NN.plan, one per battery leg, stale legs of
/// an earlier export removed) or a map (`geojson`: DIR/plan.geojson), or the route cells' fine
/// voxel maps
/// (`octomap`: DIR/route.bt, no origin needed). 0 written; 1 the plan fails
/// verify (nothing written); 2 bad input: no /origin, a qgc export of a mission without
/// /uav/land_to_recharge, a plan of another mission or one that cannot be flown.
int cmd_export(const ExportCliOptions& o, std::ostream& out, std::ostream& err);

}  // namespace uavplan::app
