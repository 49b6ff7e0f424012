// data/default.json is the paper-like mission README's command (1) runs: these tests pin the
// properties it was designed for (docs/mission.md "The default mission"): the paper's grid and
// battery, 20–30 power stations, dense no-fly cells near the destination (paper Fig. 2), coverage
// holes at every flight altitude, and feasibility checked by breadth-first search over
// (macro cell, moves left) — the exact oracle of the coarse problem.
#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <functional>
#include <optional>
#include <vector>

#include "channel/channel.hpp"
#include "geometry/grid.hpp"
#include "geometry/shapes.hpp"
#include "mission/mission_io.hpp"

namespace {

using uavplan::geometry::MacroCell;
using uavplan::mission::Mission;
namespace channel = uavplan::channel;
namespace geometry = uavplan::geometry;

const Mission& default_mission() {
  static const Mission m =
      uavplan::mission::read_mission(std::string(UAVPLAN_SOURCE_DIR) + "/data/default.json");
  return m;
}

/// BFS over (cell, macro moves left): a move costs one, a power station (the start included)
/// refills to `range`, no-fly cells are never entered. `move_ok` can veto a move. Returns the
/// number of moves of a shortest feasible route, or nullopt.
std::optional<int> shortest_feasible_moves(
    const Mission& m, int range, const std::function<bool(MacroCell, MacroCell)>& move_ok) {
  const auto& g = m.grid;
  const auto idx = [&](MacroCell c, int e) {
    return geometry::macro_index(g, c) * static_cast<std::size_t>(range + 1) +
           static_cast<std::size_t>(e);
  };
  std::vector<int> dist(g.macro_count() * static_cast<std::size_t>(range + 1), -1);
  std::deque<std::pair<MacroCell, int>> queue{{m.start, range}};
  dist[idx(m.start, range)] = 0;
  while (!queue.empty()) {
    const auto [c, e] = queue.front();
    queue.pop_front();
    if (c == m.destination) return dist[idx(c, e)];
    if (e == 0) continue;
    for (const auto mv :
         {geometry::Move::U, geometry::Move::D, geometry::Move::L, geometry::Move::R}) {
      const MacroCell n = geometry::neighbour(c, mv);
      if (!geometry::contains(g, n) || m.is_no_fly_cell(n) || !move_ok(c, n)) continue;
      const int ne = m.is_power_station(n) ? range : e - 1;
      if (dist[idx(n, ne)] < 0) {
        dist[idx(n, ne)] = dist[idx(c, e)] + 1;
        queue.emplace_back(n, ne);
      }
    }
  }
  return std::nullopt;
}

/// A macro move flown centre to centre (the paper's move) at one constant altitude, every
/// sample point (a fine-cell length apart) covered, outside the no-fly zones and clear of the
/// obstacles by the safety radius. True when some altitude of the fine grid works.
bool covered_straight_move(const Mission& m, const channel::CoverageField& field, MacroCell a,
                           MacroCell b) {
  const Eigen::Vector2d p0 = geometry::macro_center_W(m.grid, a);
  const Eigen::Vector2d p1 = geometry::macro_center_W(m.grid, b);
  const int steps = std::max(m.grid.fine_rows, m.grid.fine_cols);
  for (const double h : m.grid.altitudes_m) {
    bool ok = true;
    for (int s = 0; s <= steps && ok; ++s) {
      const Eigen::Vector2d q = p0 + (p1 - p0) * (static_cast<double>(s) / steps);
      const Eigen::Vector3d p(q.x(), q.y(), h);
      ok = field.covered(p);
      for (const auto& z : m.no_fly_zones) ok = ok && !geometry::inside_zone(z, p);
      for (const auto& box : m.obstacles) {
        ok = ok && geometry::distance_to_box_m(box, p) >= m.uav.safety_radius_m;
      }
    }
    if (ok) return true;
  }
  return false;
}

TEST(DefaultMission, PaperGridBatteryAndCounts) {
  const Mission& m = default_mission();
  EXPECT_EQ(m.grid.rows, 20);
  EXPECT_EQ(m.grid.cols, 20);
  EXPECT_EQ(m.grid.cell_m, 800.0);
  EXPECT_EQ(m.start, (MacroCell{1, 1}));
  EXPECT_EQ(m.destination, (MacroCell{14, 14}));
  EXPECT_EQ(m.uav.speed_mps, 800.0 / 60.0);
  EXPECT_EQ(m.uav.endurance_s, 600.0);
  EXPECT_EQ(uavplan::mission::battery_range_moves(m.uav, m.grid.cell_m), 10);
  EXPECT_GE(m.power_stations.size(), 20u);
  EXPECT_LE(m.power_stations.size(), 30u);
  EXPECT_GE(m.no_fly_zones.size(), 2u);
  EXPECT_GE(m.obstacles.size(), 2u);
  int aerial = 0;
  for (const auto& s : m.base_stations) {
    if (s.type == channel::StationType::aerial) {
      ++aerial;
      EXPECT_NEAR(s.position_m.z(), 300.0, 50.0) << s.id;
    } else {
      EXPECT_NEAR(s.position_m.z(), 25.0, 10.0) << s.id;
    }
  }
  EXPECT_GE(aerial, 2);
  EXPECT_GE(m.base_stations.size() - static_cast<std::size_t>(aerial), 6u);
  EXPECT_EQ(m.seed, 1u);
}

TEST(DefaultMission, DenseNoFlyCellsNearTheDestination) {
  // Paper Fig. 2: a high density of red cells near (14, 14). Count those within 3 cells
  // (Chebyshev) of the destination: ≥ 15 of the 48 around it.
  const Mission& m = default_mission();
  int near = 0;
  for (const auto& c : m.no_fly_cells) {
    near += std::max(std::abs(c.row - m.destination.row), std::abs(c.col - m.destination.col)) <= 3;
  }
  EXPECT_GE(near, 15);
}

TEST(DefaultMission, FeasibleWithTheBatteryRangeOfTenMoves) {
  const Mission& m = default_mission();
  const auto any = [](MacroCell, MacroCell) { return true; };
  const auto moves = shortest_feasible_moves(m, 10, any);
  ASSERT_TRUE(moves.has_value());
  EXPECT_GE(*moves, 26);  // Manhattan distance |14−1| + |14−1|
  // Without any power station but the start it is not: 26 moves > 10.
  Mission bare = m;
  bare.power_stations.clear();
  EXPECT_FALSE(shortest_feasible_moves(bare, 10, any).has_value());
}

TEST(DefaultMission, FeasibleAlongCoveredStraightMovesWithMargin) {
  // The coarse route must also refine: every macro move flown centre to centre at one altitude
  // inside coverage, with two moves of battery to spare (range 8 of 10) for climbs and detours.
  const Mission& m = default_mission();
  const channel::CoverageField field(m.base_stations, m.radio);
  const auto covered = [&](MacroCell a, MacroCell b) {
    return covered_straight_move(m, field, a, b);
  };
  EXPECT_TRUE(shortest_feasible_moves(m, 8, covered).has_value());
  // Coverage matters: without it, shorter routes exist or the same; with it, at least as long.
  const auto free_moves = shortest_feasible_moves(m, 8, [](MacroCell, MacroCell) { return true; });
  const auto covered_moves = shortest_feasible_moves(m, 8, covered);
  ASSERT_TRUE(free_moves && covered_moves);
  EXPECT_GE(*covered_moves, *free_moves);
}

TEST(DefaultMission, CoverageHolesAtEveryFlightAltitude) {
  // Radio design (docs/mission.md): 20 dBm, S_min 10 dB → eq. 1 reach 1890 m, 12 stations
  // cover well under the 256 km² area. Covered fraction sampled at fine-cell centres.
  const Mission& m = default_mission();
  const channel::CoverageField field(m.base_stations, m.radio);
  const double d = m.grid.cell_m / m.grid.fine_cols;
  const int n = m.grid.cols * m.grid.fine_cols;
  for (const double h : m.grid.altitudes_m) {
    int covered = 0;
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) covered += field.covered({(j + 0.5) * d, (i + 0.5) * d, h});
    }
    const double fraction = static_cast<double>(covered) / (static_cast<double>(n) * n);
    EXPECT_GT(fraction, 0.2) << h;
    EXPECT_LT(fraction, 0.8) << h;
    for (const auto& s : m.base_stations) {
      const auto r = channel::coverage_radius_m(s, h, m.radio);
      ASSERT_TRUE(r.has_value()) << s.id << " at " << h;
      EXPECT_GT(*r, 1000.0);
      EXPECT_LT(*r, 2000.0);
    }
  }
  // The start and destination pads are covered at every altitude (take-off and landing).
  for (const double h : m.grid.altitudes_m) {
    for (const auto& c : {m.start, m.destination}) {
      const Eigen::Vector2d p = geometry::macro_center_W(m.grid, c);
      EXPECT_TRUE(field.covered({p.x(), p.y(), h})) << c.row << "," << c.col << " at " << h;
    }
  }
}

}  // namespace
