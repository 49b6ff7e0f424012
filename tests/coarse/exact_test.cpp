// Exact solver: ASCII fixtures with hand-known optima, unreachable reasons, an independent BFS
// oracle over (cell, moves left) on random maps, reachability from every cell.
#include "coarse/exact.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <deque>

#include "coarse/sweep.hpp"
#include "tests/coarse/fixtures.hpp"

namespace uavplan::coarse {
namespace {

using ::testing::HasSubstr;

TEST(Exact, CorridorWithOneStation) {
  const Route r = solve_exact(testing::fixture("corridor.txt"));
  ASSERT_TRUE(r.feasible) << r.reason;
  EXPECT_EQ(r.moves(), 11);
  EXPECT_NEAR(r.time_s, 660.0, 1e-9);
  EXPECT_NEAR(r.min_battery, 0.4, 1e-12);
  EXPECT_EQ(r.recharges, 1);
  EXPECT_TRUE(r.steps[5].recharge);
  EXPECT_NEAR(r.steps[5].battery, 0.5, 1e-12);
  EXPECT_EQ(r.steps.front().cell, (Cell{0, 0}));
  EXPECT_EQ(r.steps.back().cell, (Cell{0, 11}));
}

TEST(Exact, DetourThroughTheStation) {
  // Direct: 12 moves > 10 a charge. Via P (2, 6): 8 + 8 moves, arriving with 0.2 at P and at D.
  const Route r = solve_exact(testing::fixture("detour.txt"));
  ASSERT_TRUE(r.feasible) << r.reason;
  EXPECT_EQ(r.moves(), 16);
  EXPECT_NEAR(r.time_s, 960.0, 1e-9);
  EXPECT_NEAR(r.min_battery, 0.2, 1e-12);
  bool via_p = false;
  for (const auto& s : r.steps) via_p = via_p || (s.cell == Cell{2, 6} && s.recharge);
  EXPECT_TRUE(via_p);
}

TEST(Exact, RechargeTimeMakesStoppingAChoice) {
  MacroMap map = testing::fixture("optional_recharge.txt");
  // Free recharge: marked at P (battery 0.7 → 1), min battery 0.6 at D.
  Route r = solve_exact(map);
  ASSERT_TRUE(r.feasible);
  EXPECT_EQ(r.recharges, 1);
  EXPECT_NEAR(r.min_battery, 0.6, 1e-12);
  // 120 s to recharge: flying on is faster and still feasible (0.3 at D).
  map.set_recharge_s(120.0);
  r = solve_exact(map);
  ASSERT_TRUE(r.feasible);
  EXPECT_EQ(r.recharges, 0);
  EXPECT_NEAR(r.time_s, 420.0, 1e-9);
  EXPECT_NEAR(r.min_battery, 0.3, 1e-12);
  // With min_battery 0.35 flying on is infeasible: it must stop (420 + 120 s).
  map.set_min_battery(0.35);
  r = solve_exact(map);
  ASSERT_TRUE(r.feasible) << r.reason;
  EXPECT_EQ(r.recharges, 1);
  EXPECT_NEAR(r.time_s, 540.0, 1e-9);
}

TEST(Exact, UnreachableReasons) {
  const Route walled = solve_exact(testing::fixture("walled.txt"));
  EXPECT_FALSE(walled.feasible);
  EXPECT_THAT(walled.reason, HasSubstr("walled off"));
  const Route gap = solve_exact(testing::fixture("gap.txt"));
  EXPECT_FALSE(gap.feasible);
  EXPECT_THAT(gap.reason, HasSubstr("gap between power stations"));
  // Closed moves count as walls too.
  MacroMap map = parse_ascii_map("S.D\n");
  map.set_open({0, 1}, Move::R, false);
  EXPECT_THAT(solve_exact(map).reason, HasSubstr("walled off"));
  EXPECT_THROW((void)solve_exact_from(map, {{5, 5}, 1.0}), std::invalid_argument);
  EXPECT_THROW((void)solve_exact_from(map, {{0, 0}, 1.5}), std::invalid_argument);
}

TEST(Exact, RealValuedEnergies) {
  // Two ways round a block: the top one is shorter in time but its refined energies are higher.
  MacroMap map = parse_ascii_map("S...\n.XX.\n...D\n");
  // Top: R R R D D (5 moves); bottom: D D R R R (5 moves). Make the top cost 0.25 a move (1.25 >
  // 1: infeasible) and slow the bottom slightly: the exact solver must take the bottom.
  for (int c = 0; c < 3; ++c) map.set_energy({0, c}, Move::R, 0.25);
  map.set_energy({0, 3}, Move::D, 0.25);
  map.set_energy({1, 3}, Move::D, 0.25);
  map.set_time_s({0, 0}, Move::D, 61.0);
  const Route r = solve_exact(map);
  ASSERT_TRUE(r.feasible);
  EXPECT_EQ(r.steps[1].cell, (Cell{1, 0}));
  EXPECT_NEAR(r.time_s, 301.0, 1e-9);
  EXPECT_NEAR(r.min_battery, 0.5, 1e-12);
}

/// Oracle: BFS over (cell, moves left) for uniform costs, recharge_s = 0 (minimum moves).
int bfs_moves(const MacroMap& map, int per_charge) {
  const int L = per_charge + 1;
  std::vector<int> dist(static_cast<std::size_t>(map.num_cells() * L), -1);
  std::deque<int> q;
  const int s0 = map.index(map.start()) * L + per_charge;
  dist[static_cast<std::size_t>(s0)] = 0;
  q.push_back(s0);
  while (!q.empty()) {
    const int s = q.front();
    q.pop_front();
    const Cell c = map.cell(s / L);
    const int left = s % L;
    if (c == map.destination()) return dist[static_cast<std::size_t>(s)];
    if (left == 0) continue;
    for (Move m : kAllMoves) {
      const Cell n = neighbour(c, m);
      if (!map.contains(n) || map.is_no_fly(n)) continue;
      const int l1 = map.is_power_station(n) ? per_charge : left - 1;
      const int s1 = map.index(n) * L + l1;
      if (dist[static_cast<std::size_t>(s1)] >= 0) continue;
      dist[static_cast<std::size_t>(s1)] = dist[static_cast<std::size_t>(s)] + 1;
      q.push_back(s1);
    }
  }
  return -1;
}

TEST(Exact, AgreesWithBfsOracleOnRandomMaps) {
  int feasible = 0;
  for (std::uint64_t seed = 1; seed <= 150; ++seed) {
    RandomMissionParams p;
    p.rows = 12;
    p.cols = 12;
    p.power_stations = static_cast<int>(seed % 12);
    p.no_fly_fraction = 0.1;
    const MacroMap map = random_mission(p, seed);
    const Route r = solve_exact(map);
    const int moves = bfs_moves(map, 10);
    ASSERT_EQ(r.feasible, moves >= 0) << "seed " << seed << " " << r.reason;
    if (r.feasible) {
      ++feasible;
      EXPECT_EQ(r.moves(), moves) << "seed " << seed;
      EXPECT_NEAR(r.time_s, 60.0 * moves, 1e-6) << "seed " << seed;
      const Route again = simulate_route(map, [&] {
        std::vector<Cell> cells;
        for (const auto& s : r.steps) cells.push_back(s.cell);
        return cells;
      }());
      EXPECT_TRUE(again.feasible) << "seed " << seed << " " << again.reason;
      EXPECT_NEAR(again.min_battery, r.min_battery, 1e-12);
    }
  }
  EXPECT_GT(feasible, 20);  // the sample exercises both outcomes
  EXPECT_LT(feasible, 150);
}

TEST(Exact, ReachableFromFullAgreesWithPerCellSolves) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    RandomMissionParams p;
    p.rows = 9;
    p.cols = 9;
    p.power_stations = 4 + static_cast<int>(seed % 5);
    p.no_fly_fraction = 0.12;
    MacroMap map = random_mission(p, seed);
    if (seed % 2 == 0) map.set_min_battery(0.15);
    const auto reach = reachable_from_full(map);
    for (int i = 0; i < map.num_cells(); ++i) {
      const Cell c = map.cell(i);
      if (map.is_no_fly(c)) {
        EXPECT_EQ(reach[static_cast<std::size_t>(i)], 0);
        continue;
      }
      EXPECT_EQ(reach[static_cast<std::size_t>(i)] != 0, solve_exact_from(map, {c, 1.0}).feasible)
          << "seed " << seed << " cell " << to_string(c);
    }
  }
  const MacroMap walled = testing::fixture("walled.txt");
  EXPECT_LT(reachable_fraction(walled, reachable_from_full(walled)), 0.5);
}

TEST(Exact, PolicyLetters) {
  const auto pol = exact_policy(testing::fixture("corridor.txt"));
  ASSERT_EQ(pol.size(), 1u);
  // From every cell at full battery: right (cells 1–4 reach P then D; 6–10 reach D directly).
  EXPECT_EQ(pol[0], "RRRRRRRRRRR*");
  const auto walled = exact_policy(testing::fixture("walled.txt"));
  EXPECT_EQ(walled[0][0], '-');
  EXPECT_EQ(walled[0][5], 'X');
  EXPECT_EQ(walled[3][7], '*');
}

}  // namespace
}  // namespace uavplan::coarse
