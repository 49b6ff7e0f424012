// Seeded random macro cells for the fine layer's quality study (tests/fine, bench/fine): a 3×3
// grid of 800 m cells whose centre cell [1, 1] gets random boxes, coverage holes from a random
// station layout, sometimes a no-fly zone, and a random entry/exit (face voxel, take-off, pad
// column for a recharge, landing). Header-only; everything derives from the seed.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "fine/fine_mdp.hpp"
#include "fine/free_space.hpp"
#include "fine/voxel_map.hpp"
#include "mission/mission.hpp"

namespace uavplan::fine::testing {

struct RandomCell {
  std::uint64_t seed{0};
  mission::Mission mission;
  geometry::MacroCell cell{1, 1};
  FineVoxelMap map;
  FineQuery query;
  std::string description;  ///< entry/exit in words, for failure messages
};

/// The mission of one random cell (no query yet).
inline mission::Mission random_mission(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  mission::Mission m;
  m.name = "random-cell";
  m.grid.rows = 3;
  m.grid.cols = 3;
  m.grid.cell_m = 800.0;
  m.start = {1, 1};
  m.destination = {1, 1};
  const double x0 = 800.0, y0 = 800.0;
  // Boxes: buildings and masts inside the centre cell.
  const int boxes = std::uniform_int_distribution<int>(0, 30)(rng);
  for (int i = 0; i < boxes; ++i) {
    const double w = 10.0 + 150.0 * u(rng) * u(rng);
    const double d = 10.0 + 150.0 * u(rng) * u(rng);
    const double h = 20.0 + 120.0 * u(rng);
    const double x = x0 + (800.0 - w) * u(rng);
    const double y = y0 + (800.0 - d) * u(rng);
    m.obstacles.push_back({Eigen::Vector3d(x, y, 0.0), Eigen::Vector3d(x + w, y + d, h)});
  }
  // Coverage: 1–3 ground stations anywhere in the 3×3 area with powers that give radii of a few
  // hundred metres to a few kilometres (the default radio gives ~1.9 km at 20 dBm).
  const int stations = std::uniform_int_distribution<int>(1, 3)(rng);
  for (int i = 0; i < stations; ++i) {
    channel::BaseStation bs;
    bs.id = "g";
    bs.id += std::to_string(i);
    bs.position_m = {2400.0 * u(rng), 2400.0 * u(rng), 25.0};
    bs.tx_power_dbm = 5.0 + 15.0 * u(rng);
    m.base_stations.push_back(bs);
  }
  if (u(rng) < 0.3) {
    m.no_fly_zones.push_back({Eigen::Vector2d(x0 + 800.0 * u(rng), y0 + 800.0 * u(rng)),
                              30.0 + 150.0 * u(rng), 40.0 + 100.0 * u(rng)});
  }
  return m;
}

/// One random cell with its map and a random query.
inline RandomCell random_cell(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  RandomCell rc;
  rc.seed = seed;
  rc.mission = random_mission(rng);
  const FreeSpace space(rc.mission, make_world(rc.mission), make_coverage(rc.mission));
  rc.map = build_voxel_map(space, rc.cell);
  const geometry::GridSpec& g = rc.mission.grid;
  const geometry::Move faces[4] = {geometry::Move::U, geometry::Move::D, geometry::Move::L,
                                   geometry::Move::R};
  const auto pick_face = [&] { return faces[std::uniform_int_distribution<int>(0, 3)(rng)]; };
  // Entry: take-off (15 %) or a random voxel of a random face (free or not: the previous cell
  // only offers free ones, but a blocked start must give "no crossing" too).
  if (u(rng) < 0.15) {
    rc.query.takeoff = true;
    rc.description = "takeoff";
  } else {
    const geometry::Move in = pick_face();
    const std::vector<geometry::Voxel> vs = face_voxels(g, in);
    std::vector<geometry::Voxel> free_vs;
    for (const auto& v : vs) {
      if (rc.map.free(v)) free_vs.push_back(v);
    }
    const auto& from = free_vs.empty() || u(rng) < 0.05 ? vs : free_vs;
    const geometry::Voxel v =
        from[std::uniform_int_distribution<std::size_t>(0, from.size() - 1)(rng)];
    rc.query.start = {v};
    rc.description = std::string("entry face ") + geometry::to_letter(in) + " voxel [" +
                     std::to_string(v.row) + ", " + std::to_string(v.col) + ", " +
                     std::to_string(v.level) + "]";
  }
  // Exit: the entrances of a random face (70 %), the pad column (15 %) or landing (15 %).
  const double r = u(rng);
  if (r < 0.7) {
    const geometry::Move out = pick_face();
    const geometry::MacroCell nb = geometry::neighbour(rc.cell, out);
    const FineVoxelMap nb_map = build_voxel_map(space, nb);
    for (const Entrance& e : entrances(rc.map, nb_map, out)) rc.query.goal.push_back(e.from);
    if (rc.query.goal.empty()) rc.query.goal = face_voxels(g, out);  // all blocked: no crossing
    rc.description += std::string(" -> exit face ") + geometry::to_letter(out);
  } else if (r < 0.85) {
    rc.query.goal = pad_column(g);
    rc.description += " -> pad column (recharge)";
  } else {
    rc.query.land = true;
    rc.description += " -> land";
  }
  return rc;
}

}  // namespace uavplan::fine::testing
