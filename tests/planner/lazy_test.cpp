// The lazy fine level (planner/lazy_world.hpp) and the lazy exact search (coarse/lazy_exact.hpp)
// against the eager planner: the bounds are never above the fine level's true costs (and equal
// them by hand on an open grid), the lazy search finds a route of the eager optimum's time and
// writes exactly the eager values into every move it evaluates, and whole plans come out byte
// for byte the same wherever the two searches pick the same route (every fixture here does).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <span>
#include <string>

#include "coarse/exact.hpp"
#include "coarse/lazy_exact.hpp"
#include "coarse/mdp.hpp"
#include "fine/free_space.hpp"
#include "mission/uav_model.hpp"
#include "plan/plan_io.hpp"
#include "plan/verify.hpp"
#include "planner/coarse_adapter.hpp"
#include "planner/lazy_world.hpp"
#include "planner/macro_costs.hpp"
#include "planner/planner.hpp"
#include "planner_fixtures.hpp"
#include "random_missions.hpp"

namespace uavplan::planner {
namespace {

using geometry::MacroCell;

// 3 × 3 cells of 400 m, 4 × 4 fine cells of 100 m at 30 m, no stations: hubs are the 2 × 2
// pads, 300 m apart between neighbours (macro_costs_test's open grid).
mission::Mission open_grid() {
  mission::Mission m;
  m.name = "open-grid";
  m.grid.rows = m.grid.cols = 3;
  m.grid.cell_m = 400.0;
  m.grid.fine_rows = m.grid.fine_cols = 4;
  m.grid.altitudes_m = {30.0};
  m.uav.speed_mps = 10.0;
  m.uav.endurance_s = 1000.0;
  m.start = {0, 0};
  m.destination = {2, 2};
  return m;
}

struct Eager {
  FineWorld fw;
  coarse::MacroMap map;
};

Eager eager_of(const mission::Mission& m, const fine::FreeSpace& space) {
  FineWorld fw;
  fw.grid = m.grid;
  fw.maps = fine::build_all_voxel_maps(space, 2);
  compute_hub_fields(fw, m, 2);
  coarse::MacroMap map = derive_macro_map(fw, m);
  return {std::move(fw), std::move(map)};
}

std::vector<mission::Mission> missions() {
  std::vector<mission::Mission> out{fixtures::parse(fixtures::small_mission_json())};
  for (std::uint64_t seed = 1; seed <= 40; ++seed)
    out.push_back(fixtures::parse(fixtures::random_mission_json(seed)));
  return out;
}

TEST(LazyBounds, OpenGridBoundsAreTheTrueCosts) {
  const mission::Mission m = open_grid();
  const fine::FreeSpace space(m, fine::make_world(m), fine::make_coverage(m));
  const Eager e = eager_of(m, space);
  LazyFineWorld world(m, space, false, 100);
  LazyMacroCosts costs(world, m);
  const coarse::MacroMap b = costs.bounds_map(1);
  EXPECT_EQ(world.stats().cells_built, 0);  // bounds need no voxel map
  EXPECT_EQ(world.stats().cells_probed, 9);
  // 300 m level between pads; + take-off (30 m climbed) out of the start, + landing into the
  // destination: by hand, and equal to the eager planner's values.
  const double e300 = mission::flight_energy(m.uav, 300.0, 0.0);
  EXPECT_NEAR(b.energy({1, 0}, coarse::Move::R), e300, 1e-15);
  EXPECT_NEAR(b.time_s({1, 0}, coarse::Move::R), 30.0, 1e-12);
  EXPECT_NEAR(b.energy({0, 0}, coarse::Move::R), e300 + mission::takeoff_energy(m.uav, 30.0),
              1e-15);
  EXPECT_NEAR(b.time_s({2, 1}, coarse::Move::R), 33.0, 1e-12);  // 30 s + 3 s landing
  for (int i = 0; i < b.num_cells(); ++i) {
    for (coarse::Move mv : coarse::kAllMoves) {
      if (!e.map.open(b.cell(i), mv)) continue;
      EXPECT_NEAR(b.energy(b.cell(i), mv), e.map.energy(b.cell(i), mv), 1e-15);
      EXPECT_NEAR(b.time_s(b.cell(i), mv), e.map.time_s(b.cell(i), mv), 1e-12);
    }
  }
}

TEST(LazyBounds, NeverAboveTheFineLevelsCosts) {
  int moves = 0, tight = 0;
  for (const mission::Mission& m : missions()) {
    SCOPED_TRACE(m.name);
    const fine::FreeSpace space(m, fine::make_world(m), fine::make_coverage(m));
    const Eager e = eager_of(m, space);
    LazyFineWorld world(m, space, false, 1000);
    LazyMacroCosts costs(world, m);
    const coarse::MacroMap b = costs.bounds_map(2);
    for (int i = 0; i < b.num_cells(); ++i) {
      const coarse::Cell c = b.cell(i);
      // Kinds only lose options on the fine level.
      if (e.map.is_power_station(c)) {
        EXPECT_TRUE(b.is_power_station(c)) << coarse::to_string(c);
      }
      if (!e.map.is_no_fly(c)) {
        EXPECT_FALSE(b.is_no_fly(c)) << coarse::to_string(c);
      }
      for (coarse::Move mv : coarse::kAllMoves) {
        if (!e.map.open(c, mv)) continue;
        EXPECT_TRUE(b.open(c, mv));
        EXPECT_LE(b.energy(c, mv), e.map.energy(c, mv) + 1e-15) << coarse::to_string(c);
        EXPECT_LE(b.time_s(c, mv), e.map.time_s(c, mv) + 1e-12) << coarse::to_string(c);
        ++moves;
        tight += b.time_s(c, mv) >= e.map.time_s(c, mv) - 1e-9 ? 1 : 0;
      }
    }
  }
  EXPECT_GT(moves, 1000);
  std::printf("bounds: %d of %d open moves tight in time\n", tight, moves);
}

TEST(LazyExact, SameOptimumAndValuesAsTheEagerSolver) {
  int feasible = 0, same_route = 0, total = 0;
  for (const mission::Mission& m : missions()) {
    SCOPED_TRACE(m.name);
    const fine::FreeSpace space(m, fine::make_world(m), fine::make_coverage(m));
    const Eager e = eager_of(m, space);
    if (pad_failure(e.fw, m)) continue;
    const coarse::Route re = coarse::solve_exact(e.map);
    for (int which = 0; which < 2; ++which) {
      SCOPED_TRACE(which == 0 ? "battery-free h" : "battery-aware h (the planner's)");
      LazyFineWorld world(m, space, false, 1000);
      LazyMacroCosts costs(world, m);
      coarse::MacroMap b = costs.bounds_map(2);
      const std::vector<double> h =
          which == 0 ? coarse::time_to_destination_s(b) : coarse::battery_time_to_destination_s(b);
      costs.resolve(b, m.start);
      costs.resolve(b, m.destination);
      coarse::LazyExactStats st;
      const coarse::Route rl =
          coarse::solve_exact_lazy(b, costs, h, {to_coarse(m.start), 1.0}, &st);
      ++total;
      ASSERT_EQ(rl.feasible, re.feasible) << rl.reason << " / " << re.reason;
      EXPECT_EQ(rl.reason, re.reason);
      // Every move the lazy search evaluated holds exactly the eager value.
      for (int i = 0; i < b.num_cells(); ++i) {
        for (coarse::Move mv : coarse::kAllMoves) {
          if (!costs.evaluated(b.cell(i), mv)) continue;
          ASSERT_EQ(b.open(b.cell(i), mv), e.map.open(b.cell(i), mv));
          if (!b.open(b.cell(i), mv)) continue;
          EXPECT_EQ(b.energy(b.cell(i), mv), e.map.energy(b.cell(i), mv));
          EXPECT_EQ(b.time_s(b.cell(i), mv), e.map.time_s(b.cell(i), mv));
        }
        if (costs.resolved(to_geometry(b.cell(i)))) {
          EXPECT_EQ(b.kind(b.cell(i)), e.map.kind(b.cell(i))) << coarse::to_string(b.cell(i));
        }
      }
      if (!re.feasible) continue;
      ++feasible;
      EXPECT_NEAR(rl.time_s, re.time_s, coarse::kLazyKeyResolutionS * (rl.moves() + 1));
      // The heuristic never exceeds the eager optimum from the start.
      EXPECT_LE(h[static_cast<std::size_t>(b.index(to_coarse(m.start)))], re.time_s + 1e-9);
      // The lazy route is a route of the eager map with that time.
      std::vector<coarse::Cell> cells;
      std::vector<bool> recharge;
      for (const coarse::RouteStep& s : rl.steps) {
        cells.push_back(s.cell);
        recharge.push_back(s.recharge);
      }
      const coarse::Route sim = coarse::simulate_route(e.map, cells, recharge);
      EXPECT_TRUE(sim.feasible) << sim.reason;
      EXPECT_NEAR(sim.time_s, re.time_s, 1e-6);
      same_route += rl.steps == re.steps ? 1 : 0;
      EXPECT_LE(st.moves_evaluated, static_cast<std::int64_t>(b.num_cells()) * 4);
    }
  }
  EXPECT_GT(feasible, 40);
  std::printf(
      "lazy exact (both heuristics): %d solves, %d feasible, %d with the eager route step for "
      "step\n",
      total, feasible, same_route);
}

// The planner's heuristic (battery aware, on the bounds map, no voxel map built) is never above
// the eager planner's optimum from any cell with any battery: what makes the lazy search exact.
TEST(LazyExact, BatteryHeuristicNeverAboveTheEagerOptimum) {
  int compared = 0, above_free = 0;
  for (const mission::Mission& m : missions()) {
    SCOPED_TRACE(m.name);
    const fine::FreeSpace space(m, fine::make_world(m), fine::make_coverage(m));
    const Eager e = eager_of(m, space);
    LazyFineWorld world(m, space, false, 1000);
    LazyMacroCosts costs(world, m);
    const coarse::MacroMap b = costs.bounds_map(2);
    const std::vector<double> h = coarse::battery_time_to_destination_s(b);
    const std::vector<double> hf = coarse::time_to_destination_s(b);
    EXPECT_EQ(world.stats().cells_built, 0);
    for (int i = 0; i < e.map.num_cells(); ++i) {
      const coarse::Cell c = e.map.cell(i);
      if (e.map.is_no_fly(c)) continue;
      for (double battery : {1.0, 0.6, 0.3}) {
        const coarse::Route r = coarse::solve_exact_from(e.map, {c, battery});
        if (!r.feasible) continue;
        ++compared;
        ASSERT_LE(h[static_cast<std::size_t>(i)], r.time_s + 1e-9)
            << coarse::to_string(c) << " battery " << battery;
        if (battery == 1.0 &&
            h[static_cast<std::size_t>(i)] > hf[static_cast<std::size_t>(i)] + 1e-9)
          ++above_free;
      }
    }
  }
  EXPECT_GT(compared, 1000);
  std::printf(
      "battery heuristic: %d (cell, battery) eager optima compared, %d cells above the "
      "battery-free bound\n",
      compared, above_free);
}

// Whole plans, lazy (route policy) against eager (--eager, same policy): the same bytes where
// the coarse routes agree, the same coarse time where a tie is broken the other way (3 of these
// 41 missions; seeded, so the count is a golden number: rerun and update on purpose only).
TEST(LazyPlan, SamePlanBytesAsTheEagerPlanner) {
  int compared = 0, identical = 0;
  for (const mission::Mission& m : missions()) {
    SCOPED_TRACE(m.name);
    for (mission::CoarseMethod method : {mission::CoarseMethod::exact}) {
      PlannerOptions o = options_from_mission(m);
      o.coarse_method = method;
      o.threads = 2;
      o.policy = PolicyScope::route;
      ASSERT_TRUE(plans_lazily(o, m.grid));
      const PlannerResult lazy = plan_mission(m, o);
      o.eager = true;
      ASSERT_FALSE(plans_lazily(o, m.grid));
      const PlannerResult eager = plan_mission(m, o);
      EXPECT_TRUE(lazy.stats.lazy.used);
      EXPECT_FALSE(eager.stats.lazy.used);
      EXPECT_EQ(lazy.plan.feasible, eager.plan.feasible) << lazy.plan.reason;
      EXPECT_EQ(lazy.plan.reason, eager.plan.reason);
      EXPECT_TRUE(lazy.plan.policy.empty());
      ++compared;
      if (lazy.coarse.route.steps == eager.coarse.route.steps) {
        EXPECT_EQ(plan::plan_to_json(lazy.plan), plan::plan_to_json(eager.plan));
        ++identical;
      } else {
        EXPECT_NEAR(lazy.coarse.route.time_s, eager.coarse.route.time_s, 1e-6);
        EXPECT_EQ(lazy.coarse.route.moves(), eager.coarse.route.moves());
      }
    }
  }
  EXPECT_EQ(compared, 41);
  EXPECT_EQ(identical, 38);
  std::printf("lazy plans: %d of %d byte-identical to the eager planner's\n", identical, compared);
}

// The energy learner in route mode learns on the lazy exact search's corridor: it finds a route
// exactly when the eager energy learner does and of the exact optimum's coarse time where no
// feedback re-plan intervened (as the eager learner, README "Quality"), and the plan passes the
// independent verifier.
TEST(LazyPlan, EnergyLearnerOnTheCorridorFindsTheOptimum) {
  int feasible = 0, optimal = 0;
  const std::vector<mission::Mission> all = missions();
  for (const mission::Mission& m : std::span(all).first(21)) {  // three plans each: keep it short
    SCOPED_TRACE(m.name);
    PlannerOptions o = options_from_mission(m);
    o.coarse_method = mission::CoarseMethod::energy;
    o.policy = PolicyScope::route;
    o.threads = 2;
    o.coarse_only = false;
    const PlannerResult lazy = plan_mission(m, o);
    o.eager = true;
    const PlannerResult eager = plan_mission(m, o);
    o.coarse_method = mission::CoarseMethod::exact;
    const PlannerResult exact = plan_mission(m, o);
    EXPECT_TRUE(lazy.stats.lazy.used);
    // After feedback re-plans the two learners price different refined legs, and the energy
    // model's rounding up (coarse/mdp.hpp) can then refuse a tight leg in one of them only.
    if (lazy.stats.replans == 0 && eager.stats.replans == 0) {
      EXPECT_EQ(lazy.plan.feasible, eager.plan.feasible) << lazy.plan.reason;
    }
    EXPECT_TRUE(lazy.plan.policy.empty());
    if (!lazy.plan.feasible || !exact.plan.feasible) continue;
    ++feasible;
    EXPECT_TRUE(plan::verify_plan(m, lazy.plan).ok());
    if (lazy.stats.replans == 0 && exact.stats.replans == 0) {
      EXPECT_NEAR(lazy.coarse.route.time_s, exact.coarse.route.time_s, 1e-6);
      ++optimal;
    }
  }
  EXPECT_GT(feasible, 12);
  std::printf("energy on the corridor: %d feasible, %d compared without re-plans\n", feasible,
              optimal);
}

// A cache of two cells evicts and rebuilds along the search: the plan does not change.
TEST(LazyPlan, TinyCacheRebuildsTheSamePlan) {
  const mission::Mission m = fixtures::parse(fixtures::small_mission_json());
  PlannerOptions o = options_from_mission(m);
  o.coarse_method = mission::CoarseMethod::exact;
  o.policy = PolicyScope::route;
  o.threads = 1;
  const PlannerResult big = plan_mission(m, o);
  o.lazy_cache_cells = 2;
  const PlannerResult tiny = plan_mission(m, o);
  ASSERT_TRUE(big.plan.feasible) << big.plan.reason;
  EXPECT_EQ(plan::plan_to_json(tiny.plan), plan::plan_to_json(big.plan));
  EXPECT_EQ(tiny.stats.lazy.cache_peak_cells, 2U);
  EXPECT_GT(tiny.stats.lazy.cells_rebuilt, 0);
  EXPECT_EQ(big.stats.lazy.cells_rebuilt, 0);
  EXPECT_LE(big.stats.lazy.cells_built, 25);
  EXPECT_GT(big.stats.lazy.cache_peak_bytes, 0U);
}

TEST(LazyPlan, PolicyScopeDefaults) {
  PlannerOptions o;
  geometry::GridSpec g;
  g.rows = g.cols = 50;
  EXPECT_EQ(resolved_policy(o, g), PolicyScope::full);  // 2500 cells: eager, byte-identical
  EXPECT_FALSE(plans_lazily(o, g));
  g.rows = 51;
  EXPECT_EQ(resolved_policy(o, g), PolicyScope::route);
  EXPECT_TRUE(plans_lazily(o, g));
  o.coarse_method = mission::CoarseMethod::paper;  // Algorithm 1 needs every cell
  EXPECT_FALSE(plans_lazily(o, g));
  o.coarse_method = mission::CoarseMethod::exact;
  o.eager = true;
  EXPECT_FALSE(plans_lazily(o, g));
  o.eager = false;
  o.coarse_only = true;
  EXPECT_FALSE(plans_lazily(o, g));
}

}  // namespace
}  // namespace uavplan::planner
