// libFuzzer target over the map-update reader of `uavplan replan` and `verify --update`
// (mission/update): any bytes must give a MapUpdate or a mission::InputError — never a crash, a
// hang, a sanitizer report or another exception type (which escapes here and aborts, so the
// fuzzer reports it). An update that reads must also apply: apply_update promises to throw only
// for an update that parse_update would have refused, and the mission it gives keeps the
// invariants the planner relies on (unique station ids, no-fly cells inside the grid and off the
// start, the destination and the power stations).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <set>
#include <string>
#include <string_view>

#include "fuzz/input_error_check.hpp"
#include "mission/mission_io.hpp"
#include "mission/update.hpp"

namespace {

// The updated mission: data/default.json's grid, end cells and station ids (g1..g3 ground, a1 a2
// aerial), so that data/default-update.json and the corpus's updates name real stations.
constexpr std::string_view kMission = R"({
  "name": "fuzz-update",
  "grid": { "rows": 20, "cols": 20, "cell_m": 800,
            "fine": { "rows": 20, "cols": 20, "altitudes_m": [40, 60, 80, 100, 120] } },
  "uav": { "speed_mps": 13.333333333333334, "endurance_s": 600 },
  "start": [1, 1],
  "destination": [14, 14],
  "power_stations": [[1, 1], [2, 2], [4, 6], [8, 7], [11, 9], [14, 10], [14, 14]],
  "no_fly_cells": [[12, 11], [12, 12], [13, 15]],
  "no_fly_zones": [ { "center_m": [7000, 2000], "radius_m": 500, "top_m": 300 } ],
  "obstacles": [ { "min_m": [1500, 900, 0], "max_m": [1560, 960, 70] } ],
  "base_stations": [
    { "id": "g1", "type": "ground", "position_m": [1600, 1600, 25], "tx_power_dbm": 20 },
    { "id": "g2", "type": "ground", "position_m": [4000, 2800, 25], "tx_power_dbm": 20 },
    { "id": "g3", "type": "ground", "position_m": [5600, 5200, 25], "tx_power_dbm": 20 },
    { "id": "a1", "type": "aerial", "position_m": [10500, 5500, 300], "tx_power_dbm": 20 },
    { "id": "a2", "type": "aerial", "position_m": [4500, 10000, 300], "tx_power_dbm": 20 }
  ]
})";

void check_applied(const uavplan::mission::Mission& m, const uavplan::mission::MapUpdate& u) {
  const uavplan::mission::Mission n = uavplan::mission::apply_update(m, u);  // must not throw
  std::set<std::string> ids;
  for (const auto& s : n.base_stations) {
    if (!ids.insert(s.id).second) __builtin_trap();
  }
  if (n.base_stations.size() !=
      m.base_stations.size() - u.remove_base_stations.size() + u.add_base_stations.size()) {
    __builtin_trap();
  }
  for (const auto& mv : u.move_base_stations) {
    const auto it = std::find_if(n.base_stations.begin(), n.base_stations.end(),
                                 [&](const auto& s) { return s.id == mv.id; });
    if (it == n.base_stations.end() || it->position_m != mv.position_m) __builtin_trap();
  }
  for (const auto& c : n.no_fly_cells) {
    if (!uavplan::geometry::contains(n.grid, c) || c == n.start || c == n.destination ||
        n.is_power_station(c)) {
      __builtin_trap();
    }
  }
  if (n.no_fly_zones.size() != m.no_fly_zones.size() + u.add_no_fly_zones.size() ||
      n.obstacles.size() != m.obstacles.size() + u.add_obstacles.size()) {
    __builtin_trap();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const uavplan::mission::Mission mission =
      uavplan::mission::parse_mission(kMission, "fuzz/mission.json");
  const std::string_view text(reinterpret_cast<const char*>(data), size);  // NOLINT: bytes as text
  uavplan::mission::MapUpdate update;
  try {
    update = uavplan::mission::parse_update(text, "fuzz/update.json", mission);
  } catch (const uavplan::mission::InputError& e) {
    // The expected outcome for bad input, if its message keeps the contract.
    if (!uavplan::fuzz::well_formed(e)) __builtin_trap();
    return 0;
  }
  check_applied(mission, update);
  return 0;
}
