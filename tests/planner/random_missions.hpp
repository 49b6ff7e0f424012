// Seeded random missions for the two-level planner: small grids with station lists, power
// stations, no-fly cells, boxes and an optional zone. Shared by the verify study
// (planner_random_test.cpp) and the plan-digest tool (write_random_missions.cpp), so that the
// digests cover exactly the missions the study checks.
#pragma once

#include <cstdint>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace uavplan::fixtures {

// 6 × 6 macro cells of 300 m, fine 6 × 6 × {30, 60, 90}; 10 m/s × 150 s = 5 macro moves a battery.
inline std::string random_mission_json(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto uni = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  auto cell = [&] { return std::uniform_int_distribution<int>(0, 5)(rng); };
  std::ostringstream j;
  const int sr = cell(), sc = cell();
  int dr = cell(), dc = cell();
  while (dr == sr && dc == sc) dr = cell();
  j << R"({"name": "random-)" << seed << R"(", "seed": )" << seed
    << R"(, "grid": {"rows": 6, "cols": 6, "cell_m": 300, "fine": {"rows": 6, "cols": 6,
       "altitudes_m": [30, 60, 90]}},
       "uav": {"speed_mps": 10, "endurance_s": 150, "min_battery": 0.02, "recharge_s": 3},
       "start": [)"
    << sr << ", " << sc << R"(], "destination": [)" << dr << ", " << dc << "],";
  j << R"("power_stations": [)";
  std::vector<std::pair<int, int>> used{{sr, sc}, {dr, dc}};
  auto fresh = [&](int& r, int& c) {
    for (int tries = 0; tries < 100; ++tries) {
      r = cell();
      c = cell();
      bool dup = false;
      for (auto& u : used) dup |= u.first == r && u.second == c;
      if (!dup) {
        used.emplace_back(r, c);
        return true;
      }
    }
    return false;
  };
  const int n_ps = std::uniform_int_distribution<int>(3, 8)(rng);
  for (int i = 0, r, c; i < n_ps; ++i) {
    if (fresh(r, c)) j << (i ? ", " : "") << "[" << r << ", " << c << "]";
  }
  j << R"(], "no_fly_cells": [)";
  const int n_nf = std::uniform_int_distribution<int>(0, 3)(rng);
  bool first = true;
  for (int i = 0, r, c; i < n_nf; ++i) {
    if (fresh(r, c)) {
      j << (first ? "" : ", ") << "[" << r << ", " << c << "]";
      first = false;
    }
  }
  j << R"(], "obstacles": [)";
  const int n_box = std::uniform_int_distribution<int>(0, 6)(rng);
  for (int i = 0; i < n_box; ++i) {
    const double x = uni(0, 1750), y = uni(0, 1750), w = uni(10, 60), h = uni(20, 100);
    j << (i ? ", " : "") << R"({"min_m": [)" << x << ", " << y << R"(, 0], "max_m": [)" << x + w
      << ", " << y + w << ", " << h << "]}";
  }
  j << R"(], "no_fly_zones": [)";
  if (uni(0, 1) < 0.5) {
    j << R"({"center_m": [)" << uni(0, 1800) << ", " << uni(0, 1800) << R"(], "radius_m": )"
      << uni(20, 120) << R"(, "top_m": )" << uni(40, 200) << "}";
  }
  j << R"(], "radio": {"min_snr_db": 10)" << (uni(0, 1) < 0.3 ? R"(, "min_sinr_db": -3)" : "")
    << R"(}, "base_stations": [)";
  const int n_bs = std::uniform_int_distribution<int>(2, 5)(rng);
  for (int i = 0; i < n_bs; ++i) {
    const bool aerial = uni(0, 1) < 0.25;
    j << (i ? ", " : "") << R"({"id": "b)" << i << R"(", "type": ")"
      << (aerial ? "aerial" : "ground") << R"(", "position_m": [)" << uni(0, 1800) << ", "
      << uni(0, 1800) << ", " << (aerial ? 200 : 25) << R"(], "tx_power_dbm": )" << uni(10, 18)
      << "}";
  }
  j << "]}";
  return j.str();
}

}  // namespace uavplan::fixtures
