// mission/update — a change of the map while the UAV flies (docs/replan.md; the paper stresses maps
// that change: aerial base stations move, zones appear): the update file, validated with the
// mission reader's own rules, and the mission after the change. Used by `uavplan replan` and by
// `uavplan verify --update` (which must not depend on the planner).
//
// The update file (JSON, every key optional; docs/replan.md):
//   { "move_base_stations":   [ { "id": "a1", "position_m": [x, y, z] } ],
//     "remove_base_stations": [ "g3" ],
//     "add_base_stations":    [ { "id": ..., "type": ..., "position_m": ..., "tx_power_dbm": ... }
//     ], "add_no_fly_zones":     [ { "center_m": [x, y], "radius_m": r, "top_m": h } ],
//     "add_no_fly_cells":     [ [r, c] ],
//     "add_obstacles":        [ { "min_m": [x, y, z], "max_m": [x, y, z] } ] }
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "mission/mission.hpp"

namespace uavplan::mission {

/// A change of the map at time T (the update file's content).
struct MapUpdate {
  struct StationMove {
    std::string id;
    Eigen::Vector3d position_m{0.0, 0.0, 0.0};
  };
  std::vector<StationMove> move_base_stations;
  std::vector<std::string> remove_base_stations;
  std::vector<channel::BaseStation> add_base_stations;
  std::vector<geometry::NoFlyZone> add_no_fly_zones;
  std::vector<geometry::MacroCell> add_no_fly_cells;
  std::vector<geometry::Box> add_obstacles;
};

/// Parses and validates update JSON against the mission it changes (ids must exist, added ids must
/// be new, cells inside the grid and not the start, destination or a power station; every value
/// with the mission reader's ranges). Throws InputError(source_name, pointer,
/// expectation).
MapUpdate parse_update(std::string_view json_text, const std::filesystem::path& source_name,
                       const Mission& m);
/// parse_update on a file (InputError for a missing or unreadable file too).
MapUpdate read_update(const std::filesystem::path& file, const Mission& m);

/// The mission after the change: stations removed, then moved, then added; zones, cells and boxes
/// appended. Name, grid, UAV, stations of power and everything else unchanged. Throws
/// std::invalid_argument for an update that does not fit the mission (parse_update rules).
Mission apply_update(const Mission& m, const MapUpdate& u);

}  // namespace uavplan::mission
