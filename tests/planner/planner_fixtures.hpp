// Small missions for the two-level planner tests, written as SPEC mission JSON so that they go
// through the same reader as users' files.
#pragma once

#include <string>

#include "mission/mission.hpp"
#include "mission/mission_io.hpp"

namespace uavplan::fixtures {

// 5 × 5 macro cells of 400 m, fine 8 × 8 × {30, 60} m. 10 m/s for 200 s = 2000 m = 5 macro moves
// a battery, so start [0,0] → destination [4,4] (8 moves) needs the power station at [2,2].
// Eq. 1 reach (10 dB SNR): 14 dBm → 947 m around the centre, 10 dBm → 597 m around [300, 300]
// and the aerial station over [1700, 1700]; the corners [0, 4] and [4, 0] are coverage holes.
// Plus a no-fly zone and a box.
inline std::string small_mission_json(const std::string& extra = "") {
  return R"({
  "name": "small",
  "seed": 3,
  "grid": { "rows": 5, "cols": 5, "cell_m": 400,
            "fine": { "rows": 8, "cols": 8, "altitudes_m": [30, 60] } },
  "uav": { "speed_mps": 10, "endurance_s": 200, "min_battery": 0.05, "climb_s_per_m": 0.05,
           "safety_radius_m": 2, "recharge_s": 5 },
  "start": [0, 0], "destination": [4, 4],
  "power_stations": [[2, 2]],
  "no_fly_zones": [ { "center_m": [1000, 600], "radius_m": 80, "top_m": 100 } ],
  "obstacles": [ { "min_m": [560, 560, 0], "max_m": [640, 640, 45] } ],
  "radio": { "carrier_hz": 2.0e9, "noise_dbm": -94, "min_snr_db": 10 },
  "base_stations": [ { "id": "g1", "type": "ground", "position_m": [1000, 1000, 25],
                       "tx_power_dbm": 14 },
                     { "id": "g2", "type": "ground", "position_m": [300, 300, 25],
                       "tx_power_dbm": 10 },
                     { "id": "a1", "type": "aerial", "position_m": [1700, 1700, 150],
                       "tx_power_dbm": 10 } ]
  )" + extra +
         "}";
}

inline mission::Mission parse(const std::string& json) {
  return mission::parse_mission(json, "test.json");
}

}  // namespace uavplan::fixtures
