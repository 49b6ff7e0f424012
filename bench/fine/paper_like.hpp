// A paper-like mission built in code for the fine layer's benchmarks: 20×20 macro cells of
// 800 m (16 km), 20×20×5 voxels each, ground stations every ~3.2 km at 20 dBm (coverage radius
// ~1.9 km at low altitude: holes between them), a few no-fly cells and zones, and seeded random
// buildings. Independent of data/default.json so that the figures do not move when it changes.
#pragma once

#include <random>
#include <string>

#include "mission/mission.hpp"

namespace uavplan::fine::bench {

inline mission::Mission paper_like_mission(std::uint64_t seed = 1, int buildings = 800) {
  mission::Mission m;
  m.name = "paper-like-in-code";
  m.seed = seed;
  m.start = {1, 1};
  m.destination = {14, 14};
  m.power_stations = {{1, 1}, {2, 2}, {6, 5}, {10, 9}, {14, 14}};
  m.no_fly_cells = {{13, 15}, {12, 12}, {12, 13}, {8, 3}};
  m.no_fly_zones = {geometry::NoFlyZone{Eigen::Vector2d(5200, 9100), 600, 500},
                    geometry::NoFlyZone{Eigen::Vector2d(11000, 3000), 300, 150}};
  int id = 0;
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 5; ++j) {
      channel::BaseStation bs;
      bs.id = "g";
      bs.id += std::to_string(id++);
      bs.position_m = {1600.0 + 3200.0 * j, 1600.0 + 3200.0 * i, 25.0};
      bs.tx_power_dbm = (i + j) % 3 == 0 ? 17.0 : 20.0;  // some weaker ones: larger holes
      m.base_stations.push_back(bs);
    }
  }
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < buildings; ++i) {
    const double w = 10 + 60 * u(rng), d = 10 + 60 * u(rng), h = 15 + 110 * u(rng) * u(rng);
    const double x = 16000 * u(rng), y = 16000 * u(rng);
    m.obstacles.push_back({Eigen::Vector3d(x, y, 0), Eigen::Vector3d(x + w, y + d, h)});
  }
  return m;
}

}  // namespace uavplan::fine::bench
