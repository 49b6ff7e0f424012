// bench/planner/scale_mission — deterministic-by-seed scale missions for the planning-cost bench
// (README "Cost model"): N × N macro cells of 800 m (the default mission's fine grid, UAV and
// radio), a square lattice of ground stations (20 dBm, 25 m) every `lattice_m`, random power
// stations and random no-fly cells, start [1, 1], destination [N − 2, N − 2]. Only the standard
// library: the same text comes out of the in-process bench and of the `make_scale_mission` tool.
//
// With the defaults N = 1000 is 800 km × 800 km, 267² = 71 289 stations (a 3 km lattice: the
// eq. 1 radius at 40 m is 1.88 km, so the centres of the lattice squares are coverage holes).
#pragma once

#include <cstdint>
#include <cstdlib>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace uavplan::bench {

/// What a scale mission holds. Defaults: the issue's "N × N cells of 800 m, a station lattice,
/// random power stations and no-fly cells".
struct ScaleSpec {
  int n{20};                           ///< macro rows = cols
  std::uint64_t seed{1};               ///< the mission's seed and the generator's
  double cell_m{800.0};                ///< macro cell side
  double lattice_m{3000.0};            ///< ground-station spacing (first one at lattice_m / 2)
  double power_station_p{0.06};        ///< probability that a cell is a power station
  double no_fly_p{0.04};               ///< probability that a cell is a no-fly cell
  std::string coarse_method{"exact"};  ///< the mission's coarse.method
  double tx_power_dbm{20.0};           ///< every station's (20 dBm: the paper's)
};

/// Cells chosen by the seeded generator (row-major order).
struct ScaleCells {
  std::vector<std::pair<int, int>> power_stations;  ///< start and destination included
  std::vector<std::pair<int, int>> no_fly;
};

/// Start and destination of a scale mission.
inline std::pair<int, int> scale_start(const ScaleSpec&) { return {1, 1}; }
inline std::pair<int, int> scale_destination(const ScaleSpec& s) { return {s.n - 2, s.n - 2}; }

/// The random cells: one uniform draw per cell in row-major order from std::mt19937_64(seed):
/// < power_station_p → power station, < power_station_p + no_fly_p → no-fly (never the start,
/// the destination or their four neighbours, so that take-off and landing stay possible).
inline ScaleCells scale_cells(const ScaleSpec& s) {
  ScaleCells out;
  std::mt19937_64 rng(s.seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto [sr, sc] = scale_start(s);
  const auto [dr, dc] = scale_destination(s);
  auto near = [](int r, int c, int r0, int c0) { return std::abs(r - r0) + std::abs(c - c0) <= 1; };
  for (int r = 0; r < s.n; ++r) {
    for (int c = 0; c < s.n; ++c) {
      const double x = u(rng);
      const bool endpoint = (r == sr && c == sc) || (r == dr && c == dc);
      if (endpoint || x < s.power_station_p) {
        out.power_stations.emplace_back(r, c);
      } else if (x < s.power_station_p + s.no_fly_p && !near(r, c, sr, sc) && !near(r, c, dr, dc)) {
        out.no_fly.emplace_back(r, c);
      }
    }
  }
  return out;
}

/// Number of lattice stations: ceil-free count of positions lattice_m/2 + k·lattice_m < side.
inline int scale_lattice_count(const ScaleSpec& s) {
  const double side_m = s.n * s.cell_m;
  int k = 0;
  while (s.lattice_m / 2 + k * s.lattice_m < side_m) ++k;
  return k;
}

/// The mission file (SPEC "Mission file").
inline std::string scale_mission_json(const ScaleSpec& s) {
  const ScaleCells cells = scale_cells(s);
  const auto [sr, sc] = scale_start(s);
  const auto [dr, dc] = scale_destination(s);
  std::ostringstream j;
  j.precision(17);
  j << "{\n  \"name\": \"scale-" << s.n << "-seed" << s.seed << "\",\n  \"seed\": " << s.seed
    << ",\n  \"grid\": { \"rows\": " << s.n << ", \"cols\": " << s.n << ", \"cell_m\": " << s.cell_m
    << ",\n            \"fine\": { \"rows\": 20, \"cols\": 20, \"altitudes_m\": [40, 60, 80, 100, "
       "120] } },\n"
    << "  \"uav\": { \"speed_mps\": 13.333333333333334, \"endurance_s\": 600, \"min_battery\": "
       "0.0,\n           \"climb_s_per_m\": 0.05, \"safety_radius_m\": 2.0, \"recharge_s\": 0 },\n"
    << "  \"start\": [" << sr << ", " << sc << "],\n  \"destination\": [" << dr << ", " << dc
    << "],\n  \"power_stations\": [";
  for (std::size_t i = 0; i < cells.power_stations.size(); ++i) {
    j << (i ? ", " : "") << '[' << cells.power_stations[i].first << ", "
      << cells.power_stations[i].second << ']';
  }
  j << "],\n  \"no_fly_cells\": [";
  for (std::size_t i = 0; i < cells.no_fly.size(); ++i) {
    j << (i ? ", " : "") << '[' << cells.no_fly[i].first << ", " << cells.no_fly[i].second << ']';
  }
  j << "],\n  \"radio\": { \"carrier_hz\": 2.0e9, \"bandwidth_hz\": 2.0e7, \"noise_dbm\": -94.0, "
       "\"min_snr_db\": 10.0 },\n  \"base_stations\": [";
  const int k = scale_lattice_count(s);
  for (int r = 0; r < k; ++r) {
    for (int c = 0; c < k; ++c) {
      j << ((r || c) ? ",\n    " : "\n    ") << "{ \"id\": \"g" << r << '-' << c
        << "\", \"type\": \"ground\", \"position_m\": [" << s.lattice_m / 2 + c * s.lattice_m
        << ", " << s.lattice_m / 2 + r * s.lattice_m
        << ", 25], \"tx_power_dbm\": " << s.tx_power_dbm << " }";
    }
  }
  j << "\n  ],\n  \"coarse\": { \"method\": \"" << s.coarse_method
    << "\" },\n  \"fine\": { \"method\": \"q\" }\n}\n";
  return j.str();
}

}  // namespace uavplan::bench
