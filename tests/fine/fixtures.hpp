// Small hand-made missions for the fine layer's unit tests.
#pragma once

#include "fine/free_space.hpp"
#include "mission/mission.hpp"

namespace uavplan::fine::testing {

/// 3×3 macro cells of 800 m, 20×20 fine cells of 40 m, altitudes 40…120 m, paper UAV
/// (13.333 m/s, 600 s, 0.05 s/m climb, 2 m safety radius), no stations (coverage no constraint),
/// no obstacles.
inline mission::Mission open_mission() {
  mission::Mission m;
  m.name = "open";
  m.grid.rows = 3;
  m.grid.cols = 3;
  m.start = {1, 1};
  m.destination = {1, 1};
  return m;
}

inline FreeSpace space_of(const mission::Mission& m) {
  return FreeSpace(m, make_world(m), make_coverage(m));
}

}  // namespace uavplan::fine::testing
