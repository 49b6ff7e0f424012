// SPEC uav.land_to_recharge: every recharge on the ground at the pad, reached by a descent from
// the first altitude and left by a climb back to it, with the battery and time of both by hand;
// a pad without a free ground segment cannot recharge (a note, and here no plan); verify checks
// z = 0 at recharge waypoints.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "geometry/grid.hpp"
#include "plan/verify.hpp"
#include "planner/planner.hpp"
#include "tests/planner/planner_fixtures.hpp"

namespace uavplan {
namespace {

std::string with_landing(std::string json) {
  const std::string key = "\"recharge_s\": 5 }";
  json.replace(json.find(key), key.size(), "\"recharge_s\": 5, \"land_to_recharge\": true }");
  return json;
}

/// Exact solvers and no smoothing: every segment runs between voxel centres (and the pads'
/// ground points), so the numbers below follow from the grid alone.
planner::PlannerResult plan_exact(const mission::Mission& m) {
  planner::PlannerOptions po = planner::options_from_mission(m);
  po.coarse_method = mission::CoarseMethod::exact;
  po.fine_method = mission::FineMethod::exact;
  po.smooth = false;
  po.threads = 1;
  return planner::plan_mission(m, po);
}

std::vector<std::size_t> recharges(const plan::Plan& p) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < p.trajectory.size(); ++i)
    if (p.trajectory[i].event == plan::WaypointEvent::recharge) out.push_back(i);
  return out;
}

TEST(LandToRecharge, TheReaderTakesTheFlag) {
  EXPECT_FALSE(fixtures::parse(fixtures::small_mission_json()).uav.land_to_recharge);
  EXPECT_TRUE(fixtures::parse(with_landing(fixtures::small_mission_json())).uav.land_to_recharge);
}

TEST(LandToRecharge, RechargeOnTheGroundPaysTheDescentAndTheClimbOut) {
  // small mission: 10 m/s, endurance 200 s, climb 0.05 s/m, first altitude 30 m, recharge 5 s;
  // 8 moves from [0, 0] to [4, 4] at 5 a battery: one recharge at [2, 2].
  const mission::Mission m = fixtures::parse(with_landing(fixtures::small_mission_json()));
  const planner::PlannerResult r = plan_exact(m);
  ASSERT_TRUE(r.plan.feasible) << r.plan.reason;
  const auto& w = r.plan.trajectory;
  const std::vector<std::size_t> rc = recharges(r.plan);
  ASSERT_EQ(rc.size(), 1u);
  const std::size_t i = rc[0];
  ASSERT_GT(i, 0u);
  ASSERT_LT(i + 1, w.size());
  // On the ground over the pad of [2, 2] (its centre (1000, 1000); 50 m fine cells, the pad is
  // one of the four meeting there: centre at 975 or 1025).
  const Eigen::Vector3d g = w[i].position_m;
  EXPECT_EQ(g.z(), 0.0);
  EXPECT_EQ(geometry::macro_cell_of(m.grid, g.head<2>()), (geometry::MacroCell{2, 2}));
  EXPECT_EQ(std::abs(g.x() - 1000.0), 25.0);
  EXPECT_EQ(std::abs(g.y() - 1000.0), 25.0);
  // Straight down from the pad voxel at 30 m: 30 m at 10 m/s = 3 s and 3 / 200 = 0.015 of a
  // battery (descending costs only its length).
  EXPECT_EQ(w[i - 1].position_m, Eigen::Vector3d(g.x(), g.y(), 30.0));
  EXPECT_NEAR(w[i].t_s - w[i - 1].t_s, 3.0, 1e-9);
  EXPECT_NEAR(w[i - 1].battery - w[i].battery, 0.015, 1e-12);
  // Recharged to 1, left 5 s later, climbed back to the same voxel: (3 s + 30 m · 0.05 s/m) /
  // 200 s = 0.0225 of a battery, 3 s.
  EXPECT_EQ(w[i + 1].position_m, Eigen::Vector3d(g.x(), g.y(), 30.0));
  EXPECT_NEAR(w[i + 1].t_s - w[i].t_s, 5.0 + 3.0, 1e-9);
  EXPECT_NEAR(w[i + 1].battery, 1.0 - 0.0225, 1e-12);
  // Take-off and landing as always; the plan passes verify (z = 0 at the recharge included).
  EXPECT_EQ(w.front().position_m.z(), 0.0);
  EXPECT_EQ(w.back().position_m.z(), 0.0);
  const plan::VerifyReport rep = plan::verify_plan(m, r.plan);
  EXPECT_TRUE(rep.ok()) << plan::format_report(rep);

  // The same mission recharging in the air: the recharge waypoint is the pad voxel itself, and
  // the landing plan is dearer by exactly the descent and the climb.
  const mission::Mission air = fixtures::parse(fixtures::small_mission_json());
  const planner::PlannerResult ra = plan_exact(air);
  ASSERT_TRUE(ra.plan.feasible);
  const std::vector<std::size_t> rca = recharges(ra.plan);
  ASSERT_EQ(rca.size(), 1u);
  EXPECT_EQ(ra.plan.trajectory[rca[0]].position_m.z(), 30.0);
  EXPECT_NEAR(r.plan.summary.energy - ra.plan.summary.energy, 0.015 + 0.0225, 1e-9);
  EXPECT_NEAR(r.plan.summary.distance_m - ra.plan.summary.distance_m, 60.0, 1e-9);
  // ... and verify refuses it for the landing mission.
  const plan::VerifyReport bad = plan::verify_plan(m, ra.plan);
  ASSERT_EQ(bad.count(plan::ViolationKind::recharge_in_air), 1u) << plan::format_report(bad);
  EXPECT_TRUE(plan::verify_plan(air, ra.plan).ok());
}

TEST(LandToRecharge, APadWithoutAFreeGroundSegmentCannotRecharge) {
  // A 20 m box over the ground of [2, 2]'s pad: its 30 m voxels stay free (10 m above the box,
  // safety radius 2 m), the ground segments do not.
  const std::string box = R"("obstacles": [ { "min_m": [560, 560, 0], "max_m": [640, 640, 45] },
                                            { "min_m": [940, 940, 0], "max_m": [1060, 1060, 20] } ],)";
  std::string json = fixtures::small_mission_json();
  const std::string key =
      R"("obstacles": [ { "min_m": [560, 560, 0], "max_m": [640, 640, 45] } ],)";
  json.replace(json.find(key), key.size(), box);
  const planner::PlannerResult air = plan_exact(fixtures::parse(json));
  EXPECT_TRUE(air.plan.feasible) << air.plan.reason;  // hovering over the pad recharges

  const planner::PlannerResult land = plan_exact(fixtures::parse(with_landing(json)));
  EXPECT_FALSE(land.plan.feasible);
  const auto& notes = land.stats.notes;
  EXPECT_NE(std::find(notes.begin(), notes.end(),
                      "power station [2, 2] is unusable: no landing to recharge is possible on its "
                      "pad (blocked or uncovered from the first altitude to the ground)"),
            notes.end());
}

}  // namespace
}  // namespace uavplan
