// Re-planning on a changed map (planner/replan.hpp, docs/replan.md): the coarse additions it needs
// (mid-flight start, warm start) against the exact solver, then the whole re-plan on the small
// in-code mission: a zone or a no-fly cell appears across the planned route at T, a station
// moves. Each case checks that the change mattered (the old plan fails verify after T against
// the updated mission), that the new plan keeps the flown prefix and passes verify after T
// against the updated mission and before T against the original one.
#include "planner/replan.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "coarse/coarse.hpp"
#include "plan/plan_io.hpp"
#include "plan/verify.hpp"
#include "planner_fixtures.hpp"

using namespace uavplan;
using ::testing::HasSubstr;

namespace {

// --- coarse: mid-flight start and warm start ---------------------------------------------------

// 11 × 3, uniform 0.1 of a battery per move: the row-0 wall at column 5 forces the detour through
// the power station at [1, 5] (tests/coarse/fixtures/forced_recharge.txt).
coarse::MacroMap forced_recharge_map() {
  return coarse::parse_ascii_map("S....X....D\n.....P.....\n...........\n");
}

TEST(ReplanCoarse, EnergyFromAMidFlightStateMatchesTheExactSolver) {
  const coarse::MacroMap map = forced_recharge_map();
  // (cell, battery) → the exact solver's minimum time from there; the energy learner must agree
  // (uniform costs: its quantum is the move energy, so the model is exact).
  const std::vector<std::pair<coarse::Cell, double>> cases = {{{1, 2}, 0.45}, {{0, 3}, 0.25},
                                                              {{2, 7}, 0.35}, {{1, 0}, 0.25},
                                                              {{1, 5}, 0.05}, {{2, 9}, 0.05}};
  for (const auto& [cell, battery] : cases) {
    const coarse::Route ex = coarse::solve_exact_from(map, {cell, battery});
    coarse::CoarseParams p;
    p.method = coarse::Method::energy;
    p.start = coarse::StartState{cell, battery};
    const coarse::CoarseResult en = coarse::plan_coarse(map, p);
    SCOPED_TRACE(coarse::to_string(cell) + " battery " + std::to_string(battery));
    ASSERT_EQ(en.route.feasible, ex.feasible) << en.route.reason << " / " << ex.reason;
    if (!ex.feasible) continue;
    EXPECT_NEAR(en.route.time_s, ex.time_s, 1e-9);
    EXPECT_EQ(en.route.steps.front().cell, cell);
    EXPECT_DOUBLE_EQ(en.route.steps.front().battery, battery);
    EXPECT_GE(en.route.min_battery, map.min_battery() - 1e-12);
  }
  // [1, 0] with 0.25 reaches the start's pad (a power station) in one move: feasible; [2, 9]
  // with 0.05 cannot pay for a single move (0.1) toward the destination 3 moves away.
  EXPECT_TRUE(coarse::solve_exact_from(map, {{1, 0}, 0.25}).feasible);
  EXPECT_FALSE(coarse::solve_exact_from(map, {{2, 9}, 0.05}).feasible);
}

TEST(ReplanCoarse, WarmStartFromItsOwnTableNeedsOneEpisodeAndKeepsTheRoute) {
  // tests/coarse/fixtures/detour.txt: the direct route (12 moves) exceeds a charge, the detour
  // through P costs 16; the cold learner needs 28 episodes (measured) to prove it.
  coarse::MacroMap map = coarse::parse_ascii_map("S...........D\n.............\n......P......\n");
  coarse::CoarseParams p;
  p.method = coarse::Method::energy;
  const coarse::CoarseResult cold = coarse::plan_coarse(map, p);
  ASSERT_TRUE(cold.route.feasible);
  ASSERT_GT(cold.episodes_run, 1);
  // The converged table is its own fixed point: the first episode changes nothing and stops.
  p.energy.warm_q = cold.q;
  p.energy.model.quantum = cold.energy_quantum;
  const coarse::CoarseResult again = coarse::plan_coarse(map, p);
  EXPECT_EQ(again.episodes_run, 1);
  EXPECT_EQ(again.route.steps, cold.route.steps);
  // A changed map: close the move the route takes out of the power station; the warm start
  // still finds the exact optimum (the map only got worse: the table stays an upper bound).
  const coarse::Cell ps{2, 6};
  std::size_t k = 0;
  while (k + 1 < cold.route.steps.size() && cold.route.steps[k].cell != ps) ++k;
  ASSERT_LT(k + 1, cold.route.steps.size());
  std::optional<coarse::Move> out;
  for (coarse::Move mv : coarse::kAllMoves) {
    if (coarse::neighbour(ps, mv) == cold.route.steps[k + 1].cell) out = mv;
  }
  ASSERT_TRUE(out.has_value());
  map.set_open(ps, *out, false);
  const coarse::Route exact = coarse::solve_exact(map);
  ASSERT_TRUE(exact.feasible);
  const coarse::CoarseResult warm = coarse::plan_coarse(map, p);
  p.energy.warm_q.clear();
  const coarse::CoarseResult fresh = coarse::plan_coarse(map, p);
  ASSERT_TRUE(warm.route.feasible) << warm.route.reason;
  EXPECT_NEAR(warm.route.time_s, exact.time_s, 1e-9);
  EXPECT_NEAR(fresh.route.time_s, exact.time_s, 1e-9);
  EXPECT_LE(warm.episodes_run, fresh.episodes_run);
  // Misuse: a table of the wrong size.
  p.energy.warm_q.assign(3, 0.0);
  EXPECT_THROW(coarse::plan_coarse(map, p), std::invalid_argument);
}

TEST(ReplanCoarse, PaperLearnerRefusesAMidFlightStart) {
  coarse::CoarseParams p;
  p.method = coarse::Method::paper;
  p.start = coarse::StartState{{1, 2}, 1.0};
  EXPECT_THROW(coarse::plan_coarse(forced_recharge_map(), p), std::invalid_argument);
}

// --- the small mission -------------------------------------------------------------------------

planner::PlannerOptions options(const mission::Mission& m) {
  planner::PlannerOptions o = planner::options_from_mission(m);
  o.coarse_method = mission::CoarseMethod::energy;
  o.fine_method = mission::FineMethod::exact;
  o.threads = 2;
  return o;
}

struct Case {
  mission::Mission original, updated;
  plan::Plan old_plan;
  planner::WarmStart warm;
};

Case make_case(const std::string& update_json) {
  Case c;
  c.original = fixtures::parse(fixtures::small_mission_json());
  c.warm = planner::previous_coarse(c.original, options(c.original));
  c.old_plan = c.warm.reproduced;
  c.updated = mission::apply_update(c.original,
                                    mission::parse_update(update_json, "update.json", c.original));
  return c;
}

plan::VerifyReport verify_window(const mission::Mission& m, const plan::Plan& p,
                                 std::optional<double> from, std::optional<double> until) {
  plan::VerifyOptions o;
  o.from_time_s = from;
  o.until_time_s = until;
  return plan::verify_plan(m, p, o);
}

// The checks every successful re-plan must pass.
void expect_good_replan(const Case& c, const planner::ReplanResult& r, double T) {
  ASSERT_TRUE(r.plan.feasible) << r.plan.reason;
  EXPECT_EQ(r.plan.mission, c.original.name);
  // 1. The prefix is the old plan's waypoints up to T (then the state's point when interpolated).
  const auto& ow = c.old_plan.trajectory;
  const auto& nw = r.plan.trajectory;
  ASSERT_GT(nw.size(), r.state.last_waypoint + 1);
  for (std::size_t i = 0; i <= r.state.last_waypoint; ++i)
    EXPECT_EQ(nw[i], ow[i]) << "waypoint " << i;
  EXPECT_LE(ow[r.state.last_waypoint].t_s, T);
  if (r.state.interpolated) {
    EXPECT_EQ(nw[r.state.last_waypoint + 1].position_m, r.state.position_m);
    EXPECT_NEAR(nw[r.state.last_waypoint + 1].t_s, T, 1e-9 * (1 + T));
  }
  // 2. The whole plan keeps the energy model; after T it honours the updated mission, before T
  //    the original one.
  const auto after = verify_window(c.updated, r.plan, r.state.t_s, std::nullopt);
  EXPECT_TRUE(after.ok()) << plan::format_report(after);
  const auto before = verify_window(c.original, r.plan, std::nullopt, T);
  EXPECT_TRUE(before.ok()) << plan::format_report(before);
  // 3. The old plan fails after T on the updated map: the change mattered.
  const auto old_after = verify_window(c.updated, c.old_plan, T, std::nullopt);
  EXPECT_FALSE(old_after.ok());
  EXPECT_EQ(r.plan.trajectory.back().event, plan::WaypointEvent::land);
  EXPECT_EQ(r.plan.route.front().cell, c.original.start);
  EXPECT_EQ(r.plan.route.back().cell, c.original.destination);
}

// The old route flies east along y = 1625 m through [4, 3] (x 1225 → 1575 m at 30 m): a zone
// at (1400, 1625) blocks it.
const std::string kZoneUpdate =
    R"({ "add_no_fly_zones": [ { "center_m": [1400, 1625], "radius_m": 60, "top_m": 100 } ] })";

TEST(Replan, ZoneAcrossTheRouteMidSegment) {
  const Case c = make_case(kZoneUpdate);
  const double T = 190.0;  // inside the segment (975, 1225) → (975, 1575) m of cell [3, 2]
  const auto r =
      planner::replan_mission(c.original, c.old_plan, c.updated, T, options(c.original), c.warm);
  EXPECT_TRUE(r.state.interpolated);
  EXPECT_FALSE(r.state.after_recharge);
  EXPECT_TRUE(r.warm_started);
  expect_good_replan(c, r, T);
  // The old plan still honours the original mission, and the updated one before T.
  EXPECT_TRUE(verify_window(c.updated, c.old_plan, std::nullopt, T).ok());
  // State at T by hand: the segment leaves (975, 1225, 30) at 176.51 s with battery 0.875 and
  // flies north at 10 m/s: 13.49 s → 134.9 m, battery −134.9/(10·200).
  const auto& w = c.old_plan.trajectory[r.state.last_waypoint];
  EXPECT_NEAR(r.state.position_m.y(), w.position_m.y() + (T - w.t_s) * 10.0, 1e-6);
  EXPECT_NEAR(r.state.battery, w.battery - (T - w.t_s) * 10.0 / 2000.0, 1e-12);
  // Deterministic: the same inputs give the same bytes.
  const auto r2 =
      planner::replan_mission(c.original, c.old_plan, c.updated, T, options(c.original), c.warm);
  EXPECT_EQ(plan::plan_to_json(r.plan), plan::plan_to_json(r2.plan));
}

TEST(Replan, NoFlyCellOnTheRouteDuringARecharge) {
  const Case c = make_case(R"({ "add_no_fly_cells": [[4, 3]] })");
  // Find the recharge at [2, 2] and pick T inside it (recharge_s = 5 s).
  double t_recharge = -1.0;
  for (const auto& w : c.old_plan.trajectory) {
    if (w.event == plan::WaypointEvent::recharge) t_recharge = w.t_s;
  }
  ASSERT_GT(t_recharge, 0.0);
  const double T = t_recharge + 2.0;
  const auto r =
      planner::replan_mission(c.original, c.old_plan, c.updated, T, options(c.original), c.warm);
  EXPECT_TRUE(r.state.after_recharge);
  EXPECT_DOUBLE_EQ(r.state.battery, 1.0);
  EXPECT_DOUBLE_EQ(r.state.t_s, t_recharge + c.original.uav.recharge_s);
  expect_good_replan(c, r, T);
  for (const auto& s : r.plan.route) EXPECT_NE(s.cell, (geometry::MacroCell{4, 3}));
}

TEST(Replan, StationMovedAwayMakesTheLandingImpossible) {
  // a1 covers the destination pad; 1.5 km west the pad is a hole: the re-plan says so.
  const Case c =
      make_case(R"({ "move_base_stations": [ { "id": "a1", "position_m": [200, 1700, 150] } ] })");
  const auto r = planner::replan_mission(c.original, c.old_plan, c.updated, 100.0,
                                         options(c.original), c.warm);
  EXPECT_FALSE(r.plan.feasible);
  EXPECT_THAT(r.plan.reason, HasSubstr("re-planning at t = 100 s"));
  EXPECT_THAT(r.plan.reason, HasSubstr("[4, 4]"));
  EXPECT_TRUE(r.plan.trajectory.empty());
}

TEST(Replan, AtTimeZeroIsAFreshPlanOfTheUpdatedMission) {
  const Case c = make_case(kZoneUpdate);
  const auto r =
      planner::replan_mission(c.original, c.old_plan, c.updated, 0.0, options(c.original), c.warm);
  const auto fresh = planner::plan_mission(c.updated, options(c.original));
  ASSERT_TRUE(r.plan.feasible) << r.plan.reason;
  EXPECT_EQ(plan::plan_to_json(r.plan), plan::plan_to_json(fresh.plan));
  EXPECT_TRUE(plan::verify_plan(c.updated, r.plan).ok());
}

TEST(Replan, AtTheEndNothingIsLeftToFly) {
  const Case c = make_case(kZoneUpdate);
  const double end = c.old_plan.trajectory.back().t_s;
  const auto r =
      planner::replan_mission(c.original, c.old_plan, c.updated, end, options(c.original), c.warm);
  EXPECT_TRUE(r.state.landed);
  EXPECT_EQ(r.plan, c.old_plan);
  EXPECT_THROW(planner::flight_state_at(c.old_plan, c.original.uav, end + 1.0),
               std::invalid_argument);
  EXPECT_THROW(planner::flight_state_at(c.old_plan, c.original.uav, -1.0), std::invalid_argument);
}

TEST(Replan, WarmStartSavesEpisodesAndFindsTheSameRouteTime) {
  const Case c = make_case(kZoneUpdate);
  const double T = 10.0;  // climbing out of the start pad: the whole route is still ahead
  const auto warm =
      planner::replan_mission(c.original, c.old_plan, c.updated, T, options(c.original), c.warm);
  // Cold: the same quantum (so the same model), no table.
  planner::WarmStart none;
  planner::PlannerOptions o = options(c.original);
  o.coarse_energy_quantum = c.warm.energy_quantum;
  const auto cold = planner::replan_mission(c.original, c.old_plan, c.updated, T, o, none);
  ASSERT_TRUE(warm.plan.feasible && cold.plan.feasible);
  expect_good_replan(c, warm, T);  // a start on the vertical take-off segment
  expect_good_replan(c, cold, T);
  EXPECT_FALSE(cold.warm_started);
  // Seeded case (regenerate by printing both): the warm start needs fewer episodes.
  EXPECT_LT(warm.planner.stats.coarse_episodes, cold.planner.stats.coarse_episodes)
      << "warm " << warm.planner.stats.coarse_episodes << " cold "
      << cold.planner.stats.coarse_episodes;
  EXPECT_NEAR(warm.planner.coarse.route.time_s, cold.planner.coarse.route.time_s, 1e-9);
}

// --- the update file ---------------------------------------------------------------------------

std::string update_error(const std::string& json) {
  const mission::Mission m = fixtures::parse(fixtures::small_mission_json());
  try {
    mission::parse_update(json, "u.json", m);
  } catch (const mission::InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ReplanUpdate, BadUpdatesNameTheFieldAndTheExpectation) {
  EXPECT_THAT(update_error("[1]"), HasSubstr("u.json: expected an object"));
  EXPECT_THAT(update_error("{ \"add_zones\": [] }"),
              HasSubstr("u.json: /add_zones: unknown field"));
  EXPECT_THAT(
      update_error("{ \"remove_base_stations\": [\"g9\"] }"),
      HasSubstr("/remove_base_stations/0: expected the id of one of the mission's base stations"));
  EXPECT_THAT(update_error(R"({ "move_base_stations": [ { "id": "a1", "position_m": [1, 2] } ] })"),
              HasSubstr("/move_base_stations/0/position_m: expected a point [x, y, z]"));
  EXPECT_THAT(update_error(R"({ "move_base_stations": [ { "id": "a1", "pos": [1, 2, 3] } ] })"),
              HasSubstr("/move_base_stations/0/pos: unknown field"));
  EXPECT_THAT(
      update_error(
          R"({ "add_no_fly_zones": [ { "center_m": [1, 2], "radius_m": -3, "top_m": 9 } ] })"),
      HasSubstr("u.json: /add_no_fly_zones/0/radius_m: expected"));
  EXPECT_THAT(update_error(R"({ "add_no_fly_cells": [[9, 9]] })"),
              HasSubstr("/add_no_fly_cells/0"));
  EXPECT_THAT(update_error(R"({ "add_no_fly_cells": [[2, 2]] })"),
              HasSubstr("/add_no_fly_cells/0: expected a cell that is not a power station"));
  EXPECT_THAT(update_error(R"({ "add_no_fly_cells": [[4, 4]] })"),
              HasSubstr("/add_no_fly_cells/0: expected a cell other than the destination"));
  EXPECT_THAT(
      update_error(R"({ "add_base_stations": [ { "id": "g1", "position_m": [1, 2, 3] } ] })"),
      HasSubstr("/add_base_stations/0/id: expected an id not used"));
  EXPECT_THAT(
      update_error(R"({ "add_obstacles": [ { "min_m": [5, 5, 5], "max_m": [1, 9, 9] } ] })"),
      HasSubstr("/add_obstacles/0/max_m/0: expected a value"));
  EXPECT_THAT(update_error("{ \"add_obstacles\": 3 }"),
              HasSubstr("/add_obstacles: expected an array"));
  EXPECT_THAT(update_error("{"), HasSubstr("u.json: not valid JSON: "));
}

TEST(ReplanUpdate, ApplyChangesOnlyWhatItSays) {
  const mission::Mission m = fixtures::parse(fixtures::small_mission_json());
  const auto u = mission::parse_update(
      R"({ "remove_base_stations": ["g2"],
           "move_base_stations": [ { "id": "a1", "position_m": [1600, 1600, 120] } ],
           "add_base_stations": [ { "id": "a2", "type": "aerial", "position_m": [100, 100, 90] } ],
           "add_no_fly_cells": [[0, 4]], "add_obstacles": [ { "min_m": [0, 0, 0], "max_m": [1, 1, 1] } ] })",
      "u.json", m);
  const mission::Mission n = mission::apply_update(m, u);
  ASSERT_EQ(n.base_stations.size(), 3U);
  EXPECT_EQ(n.base_stations[0].id, "g1");
  EXPECT_EQ(n.base_stations[1].id, "a1");
  EXPECT_EQ(n.base_stations[1].position_m, Eigen::Vector3d(1600, 1600, 120));
  EXPECT_EQ(n.base_stations[2].id, "a2");
  EXPECT_EQ(n.base_stations[2].type, channel::StationType::aerial);
  EXPECT_TRUE(n.is_no_fly_cell({0, 4}));
  EXPECT_EQ(n.obstacles.size(), m.obstacles.size() + 1);
  EXPECT_EQ(n.no_fly_zones.size(), m.no_fly_zones.size());
  EXPECT_EQ(n.name, m.name);
}

// --- verify's time window ----------------------------------------------------------------------

TEST(ReplanVerify, TheWindowRestrictsOnlyTheSpaceChecks) {
  const Case c = make_case(kZoneUpdate);
  // The zone hits the old route after ~240 s: a window that ends before it passes, one that
  // contains it fails, and a battery edit fails whatever the window.
  EXPECT_TRUE(verify_window(c.updated, c.old_plan, std::nullopt, 230.0).ok());
  EXPECT_FALSE(verify_window(c.updated, c.old_plan, 230.0, std::nullopt).ok());
  EXPECT_FALSE(plan::verify_plan(c.updated, c.old_plan).ok());
  plan::Plan edited = c.old_plan;
  edited.trajectory[3].battery += 0.01;
  EXPECT_GE(verify_window(c.original, edited, 280.0, std::nullopt)
                .count(plan::ViolationKind::battery_mismatch),
            1U);
  EXPECT_THROW(verify_window(c.original, c.old_plan, 5.0, 1.0), std::invalid_argument);
}

}  // namespace
