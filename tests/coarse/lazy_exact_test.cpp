// The lazy exact search and its battery-aware heuristic on pure coarse maps: the heuristic by
// hand on the detour fixture, never above solve_exact_from from any cell and battery on random
// maps (with non-proportional energies and times, recharge times, a battery floor), and the lazy
// search — fed a bounds map that undercuts a random true map — returning the true optimum with
// either heuristic (battery free and consistent, battery aware and not consistent), from the
// start and from mid-flight states.
#include "coarse/lazy_exact.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include "coarse/exact.hpp"
#include "coarse/mdp.hpp"
#include "tests/coarse/fixtures.hpp"

namespace uavplan::coarse {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double h_at(const MacroMap& map, const std::vector<double>& h, Cell c) {
  return h[static_cast<std::size_t>(map.index(c))];
}

// detour.txt: S (0, 0), D (0, 12), P (2, 6); 0.1 battery and 60 s a move. Direct is 12 moves
// (> 10 a charge), so from S the UAV must fly 8 moves to P and 8 on.
TEST(BatteryHeuristic, DetourByHand) {
  MacroMap map = testing::fixture("detour.txt");
  std::vector<double> h = battery_time_to_destination_s(map);
  EXPECT_NEAR(h_at(map, h, {0, 0}), 960.0, 1e-9);                           // 8 + 8 moves
  EXPECT_NEAR(h_at(map, time_to_destination_s(map), {0, 0}), 720.0, 1e-9);  // battery free
  EXPECT_NEAR(h_at(map, h, {2, 6}), 480.0, 1e-9);                           // P: 8 moves
  EXPECT_NEAR(h_at(map, h, {0, 2}), 600.0, 1e-9);  // 10 moves: exactly one charge
  EXPECT_NEAR(h_at(map, h, {0, 1}), 900.0, 1e-9);  // 7 to P + 8
  EXPECT_NEAR(h_at(map, h, {2, 0}), 840.0, 1e-9);  // 6 to P + 8
  EXPECT_EQ(h_at(map, h, {0, 12}), 0.0);
  // A recharge stop costs recharge_s (not at P itself: a label there has paid it or flies on).
  map.set_recharge_s(100.0);
  h = battery_time_to_destination_s(map);
  EXPECT_NEAR(h_at(map, h, {0, 0}), 1060.0, 1e-9);
  EXPECT_NEAR(h_at(map, h, {2, 6}), 480.0, 1e-9);
  EXPECT_NEAR(h_at(map, h, {0, 2}), 600.0, 1e-9);
  EXPECT_NEAR(solve_exact(map).time_s, 1060.0, 1e-9);
  // A floor of 0.2 leaves 8 moves a charge: S → P → D still works, (0, 2) must go via P.
  map.set_recharge_s(0.0);
  map.set_min_battery(0.2);
  h = battery_time_to_destination_s(map);
  EXPECT_NEAR(h_at(map, h, {0, 0}), 960.0, 1e-9);
  EXPECT_NEAR(h_at(map, h, {0, 2}), 840.0, 1e-9);  // 6 to P + 8
  // 0.3: 7 moves a charge, P is out of S's reach: no route, and h says so.
  map.set_min_battery(0.3);
  h = battery_time_to_destination_s(map);
  EXPECT_EQ(h_at(map, h, {0, 0}), kInf);
  EXPECT_FALSE(solve_exact(map).feasible);
  EXPECT_EQ(h_at(map, h, {2, 6}), kInf);  // P → D is 8 moves too
}

// Deterministic uniform doubles from raw 64-bit draws (the standard distributions are not
// portable across libraries).
struct Rng {
  std::mt19937_64 g;
  explicit Rng(std::uint64_t seed) : g(seed) {}
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(g() >> 11) * 0x1.0p-53;
  }
  bool chance(double p) { return uniform(0.0, 1.0) < p; }
  int below(int n) { return static_cast<int>(g() % static_cast<std::uint64_t>(n)); }
};

// A random true map: non-uniform energies and times (not proportional), stations, no-fly cells,
// a few closed moves, a floor and a recharge time.
MacroMap random_map(std::uint64_t seed) {
  Rng r(seed);
  const int rows = 3 + r.below(6), cols = 3 + r.below(7);
  MacroMap map(rows, cols);
  const Cell s{r.below(rows), r.below(cols)};
  Cell d{r.below(rows), r.below(cols)};
  if (d == s) d = {(s.row + 1) % rows, s.col};
  map.set_endpoints(s, d);
  for (int i = 0; i < map.num_cells(); ++i) {
    const Cell c = map.cell(i);
    if (c == s || c == d) continue;
    if (r.chance(0.18)) {
      map.set_kind(c, CellKind::power_station);
    } else if (r.chance(0.1)) {
      map.set_kind(c, CellKind::no_fly);
    }
    for (Move m : kAllMoves) {
      if (!map.contains(neighbour(c, m))) continue;
      map.set_energy(c, m, r.uniform(0.05, 0.3));
      map.set_time_s(c, m, r.uniform(30.0, 90.0));
      if (r.chance(0.04)) map.set_open(c, m, false);
    }
  }
  for (Move m : kAllMoves) {  // the endpoints' moves too
    for (Cell c : {s, d}) {
      if (!map.contains(neighbour(c, m))) continue;
      map.set_energy(c, m, r.uniform(0.05, 0.3));
      map.set_time_s(c, m, r.uniform(30.0, 90.0));
    }
  }
  map.set_min_battery(r.chance(0.5) ? 0.0 : 0.1);
  map.set_recharge_s(r.chance(0.5) ? 0.0 : 40.0);
  return map;
}

// What the search starts from: every move open at ≤ its cost, kinds at least as good.
MacroMap bounds_of(const MacroMap& truth, std::uint64_t seed) {
  Rng r(seed * 7919 + 1);
  MacroMap b = truth;
  for (int i = 0; i < b.num_cells(); ++i) {
    const Cell c = b.cell(i);
    if (c != b.start() && c != b.destination()) {
      if (truth.kind(c) == CellKind::regular && r.chance(0.1)) {
        b.set_kind(c, CellKind::power_station);
      } else if (truth.kind(c) == CellKind::no_fly && r.chance(0.3)) {
        b.set_kind(c, r.chance(0.5) ? CellKind::regular : CellKind::power_station);
      }
    }
    for (Move m : kAllMoves) {
      if (!b.contains(neighbour(c, m))) continue;
      if (!truth.open(c, m) && r.chance(0.3)) b.set_open(c, m, true);
      b.set_energy(c, m, truth.energy(c, m) * r.uniform(0.6, 1.0));
      b.set_time_s(c, m, truth.time_s(c, m) * r.uniform(0.6, 1.0));
    }
  }
  return b;
}

// The true values behind a bounds map, written on evaluation (LazyMoves' contract).
class TrueMoves final : public LazyMoves {
 public:
  explicit TrueMoves(const MacroMap& truth)
      : truth_(truth), done_(static_cast<std::size_t>(truth.num_cells()) * kNumMoves, 0) {}
  bool evaluated(Cell from, Move m) const override { return done_[slot(from, m)] != 0; }
  void evaluate(MacroMap& map, Cell from, Move m) override {
    done_[slot(from, m)] = 1;
    map.set_open(from, m, truth_.open(from, m));
    map.set_energy(from, m, truth_.energy(from, m));
    map.set_time_s(from, m, truth_.time_s(from, m));
    const Cell to = neighbour(from, m);
    if (to != map.destination() && to != map.start()) map.set_kind(to, truth_.kind(to));
  }

 private:
  std::size_t slot(Cell c, Move m) const {
    return static_cast<std::size_t>(truth_.index(c)) * kNumMoves + static_cast<std::size_t>(m);
  }
  const MacroMap& truth_;
  std::vector<std::uint8_t> done_;
};

TEST(BatteryHeuristic, NeverAboveTheOptimumFromAnyCellAndBattery) {
  int compared = 0, tight = 0, above_free = 0, infinite = 0;
  for (std::uint64_t seed = 1; seed <= 150; ++seed) {
    const MacroMap truth = random_map(seed);
    const MacroMap bounds = bounds_of(truth, seed);
    const std::vector<double> h = battery_time_to_destination_s(truth);
    const std::vector<double> hb = battery_time_to_destination_s(bounds);
    const std::vector<double> hf = time_to_destination_s(truth);
    for (int i = 0; i < truth.num_cells(); ++i) {
      const Cell c = truth.cell(i);
      if (truth.is_no_fly(c)) {
        EXPECT_EQ(h[static_cast<std::size_t>(i)], kInf);
        continue;
      }
      for (double battery : {1.0, 0.7, 0.35}) {
        const Route r = solve_exact_from(truth, {c, battery});
        if (!r.feasible) {
          continue;
        }
        ++compared;
        const double hi = h[static_cast<std::size_t>(i)];
        ASSERT_LE(hi, r.time_s + 1e-9)
            << "seed " << seed << " " << to_string(c) << " b " << battery;
        ASSERT_LE(hb[static_cast<std::size_t>(i)], r.time_s + 1e-9) << "seed " << seed;
        EXPECT_GE(hi, hf[static_cast<std::size_t>(i)] - 1e-9);  // never weaker than battery free
        if (battery == 1.0) {
          tight += hi >= r.time_s - 1e-9 ? 1 : 0;
          above_free += hi > hf[static_cast<std::size_t>(i)] + 1e-9 ? 1 : 0;
        }
      }
      if (h[static_cast<std::size_t>(i)] == kInf) {
        ++infinite;
        EXPECT_FALSE(solve_exact_from(truth, {c, 1.0}).feasible) << "seed " << seed;
      }
    }
  }
  EXPECT_GT(compared, 3000);
  EXPECT_GT(above_free, 100);  // the battery matters on these maps
  std::printf(
      "battery heuristic: %d (cell, battery) optima compared; at full battery %d tight, "
      "%d above the battery-free bound; %d cells with h = inf\n",
      compared, tight, above_free, infinite);
}

TEST(LazyExact, TrueOptimumWithEitherHeuristicFromAnyState) {
  int feasible = 0, total = 0;
  std::int64_t evaluated_free = 0, evaluated_battery = 0;
  for (std::uint64_t seed = 1; seed <= 150; ++seed) {
    const MacroMap truth = random_map(seed);
    Rng r(seed * 31 + 5);
    for (int trial = 0; trial < 4; ++trial) {
      // The map's start full, then random mid-flight states.
      StartState from{truth.start(), 1.0};
      if (trial > 0) {
        from = {truth.cell(r.below(truth.num_cells())), r.uniform(0.2, 1.0)};
        if (truth.is_no_fly(from.cell) || from.cell == truth.destination()) continue;
      }
      const Route re = solve_exact_from(truth, from);
      for (int which = 0; which < 2; ++which) {
        SCOPED_TRACE("seed " + std::to_string(seed) + " trial " + std::to_string(trial) +
                     (which == 0 ? " battery-free h" : " battery-aware h"));
        MacroMap b = bounds_of(truth, seed);
        // The contract: the origin's own kind is the true one.
        if (from.cell != b.start() && from.cell != b.destination())
          b.set_kind(from.cell, truth.kind(from.cell));
        const std::vector<double> h =
            which == 0 ? time_to_destination_s(b) : battery_time_to_destination_s(b);
        TrueMoves moves(truth);
        LazyExactStats st;
        const Route rl = solve_exact_lazy(b, moves, h, from, &st);
        ++total;
        ASSERT_EQ(rl.feasible, re.feasible) << rl.reason << " / " << re.reason;
        (which == 0 ? evaluated_free : evaluated_battery) += st.moves_evaluated;
        if (!re.feasible) {
          EXPECT_EQ(rl.reason, re.reason);
          continue;
        }
        ++feasible;
        EXPECT_NEAR(rl.time_s, re.time_s, kLazyKeyResolutionS * (rl.moves() + 1));
        std::vector<Cell> cells;
        std::vector<bool> recharge;
        for (const RouteStep& s : rl.steps) {
          cells.push_back(s.cell);
          recharge.push_back(s.recharge);
        }
        const Route sim = simulate_route_from(truth, cells, from.battery, recharge, trial == 0);
        EXPECT_TRUE(sim.feasible) << sim.reason;
        EXPECT_NEAR(sim.time_s, re.time_s, 1e-6);
      }
    }
  }
  EXPECT_GT(feasible, 300);
  std::printf(
      "lazy exact: %d solves, %d feasible; moves evaluated: %lld battery free, %lld "
      "battery aware\n",
      total, feasible, static_cast<long long>(evaluated_free),
      static_cast<long long>(evaluated_battery));
}

}  // namespace
}  // namespace uavplan::coarse
