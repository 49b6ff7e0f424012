// The planner's smaller stages on hand-made values: the mission ↔ coarse conversions
// (planner/coarse_adapter.hpp) and stitching, summary and battery feedback
// (planner/trajectory.hpp).
#include <gtest/gtest.h>

#include "mission/uav_model.hpp"
#include "planner/coarse_adapter.hpp"
#include "planner/trajectory.hpp"

namespace uavplan::planner {
namespace {

using geometry::MacroCell;

TEST(CoarseAdapter, CellsAndMovesRoundTrip) {
  for (geometry::Move m :
       {geometry::Move::U, geometry::Move::D, geometry::Move::L, geometry::Move::R}) {
    EXPECT_EQ(to_geometry(to_coarse(m)), m);
    const MacroCell a{3, 4};
    EXPECT_EQ(move_between(a, geometry::neighbour(a, m)), m);
    EXPECT_EQ(to_geometry(coarse::neighbour(to_coarse(a), to_coarse(m))),
              geometry::neighbour(a, m));
  }
  EXPECT_EQ(to_geometry(to_coarse(MacroCell{7, 2})), (MacroCell{7, 2}));
  EXPECT_EQ(to_coarse(mission::CoarseMethod::paper), coarse::Method::paper);
  EXPECT_EQ(to_coarse(mission::CoarseMethod::energy), coarse::Method::energy);
  EXPECT_EQ(to_coarse(mission::CoarseMethod::exact), coarse::Method::exact);
}

TEST(CoarseAdapter, UniformCostsAreTheUavModelsMacroMove) {
  // The coarse leaf computes its uniform costs itself; they must be the UAV model's, bit for bit
  // (the coarse-only summary charges macro_move_energy per move of a route planned on them).
  for (double speed : {800.0 / 60.0, 13.333, 10.0}) {
    for (double cell : {800.0, 400.0, 123.4}) {
      mission::Mission m;
      m.uav.speed_mps = speed;
      m.grid.cell_m = cell;
      const coarse::MacroMap map = mission_kinds_map(m);
      EXPECT_EQ(map.energy({0, 0}, coarse::Move::R), mission::macro_move_energy(m.uav, cell));
      EXPECT_EQ(map.time_s({0, 0}, coarse::Move::R), mission::macro_move_time_s(m.uav, cell));
    }
  }
}

TEST(CoarseAdapter, NoRechargeIsPlannedAtTheDestination) {
  coarse::CoarseResult cr;
  cr.route.steps = {{{0, 0}, 1.0, false}, {{0, 1}, 0.5, true}, {{1, 1}, 0.3, true}};
  cr.policy = {"R*"};
  const RouteCells rc = route_cells(cr.route);
  EXPECT_EQ(rc.cells, (std::vector<MacroCell>{{0, 0}, {0, 1}, {1, 1}}));
  EXPECT_EQ(rc.recharge, (std::vector<bool>{false, true, false}));
  plan::Plan p;
  fill_route(p, cr);
  ASSERT_EQ(p.route.size(), 3U);
  EXPECT_TRUE(p.route[1].recharge);
  EXPECT_FALSE(p.route[2].recharge);
  EXPECT_EQ(p.route[1].battery, 0.5);
  EXPECT_EQ(p.policy, cr.policy);
}

mission::UavParams small_uav() {
  mission::UavParams u;
  u.speed_mps = 10.0;
  u.endurance_s = 100.0;
  u.climb_s_per_m = 0.0;
  u.min_battery = 0.2;
  u.recharge_s = 5.0;
  return u;
}

TEST(Trajectory, StitchKeepsSharedPointsOnceAndRecharges) {
  const mission::UavParams u = small_uav();
  // 100 m to a pad (recharge), 200 m on: 0.1 and 0.2 of a battery, 10 s and 20 s (+ 5 s).
  const std::vector<Piece> pieces{
      {{0, 0}, 0, {{0, 0, 0}, {100, 0, 0}}, true},
      {{0, 0}, 0, {{100, 0, 0}, {300, 0, 0}}, false},
  };
  const Stitched st = stitch(pieces, u);
  ASSERT_EQ(st.waypoints.size(), 3U);
  EXPECT_EQ(st.waypoints[0].event, plan::WaypointEvent::takeoff);
  EXPECT_EQ(st.waypoints[1].event, plan::WaypointEvent::recharge);
  EXPECT_EQ(st.waypoints[2].event, plan::WaypointEvent::land);
  EXPECT_NEAR(st.waypoints[1].battery, 0.9, 1e-15);
  EXPECT_NEAR(st.waypoints[2].battery, 0.8, 1e-15);  // full again after the recharge
  EXPECT_NEAR(st.waypoints[2].t_s, 35.0, 1e-12);
  EXPECT_NEAR(st.energy, 0.3, 1e-15);
  EXPECT_EQ(st.first_violation_route_index, -1);
  plan::Plan p;
  p.trajectory = st.waypoints;
  p.route = {{{0, 0}, 1.0, false}, {{0, 1}, 0.9, false}};
  const plan::PlanSummary s = summarize(p, u);
  EXPECT_NEAR(s.time_s, 35.0, 1e-12);
  EXPECT_NEAR(s.distance_m, 300.0, 1e-12);
  EXPECT_NEAR(s.energy, 0.3, 1e-15);
  EXPECT_NEAR(s.min_battery, 0.8, 1e-15);
  EXPECT_EQ(s.recharges, 1);
  EXPECT_EQ(s.coarse_steps, 1);
}

TEST(Trajectory, MidAirStitchStartsFromTheState) {
  const mission::UavParams u = small_uav();
  const AirborneStart air{Eigen::Vector3d(0, 0, 50), 0.5, 100.0};
  const Stitched st = stitch({{{0, 0}, 0, {{0, 0, 50}, {400, 0, 50}}, false}}, u, air);
  ASSERT_EQ(st.waypoints.size(), 2U);
  EXPECT_EQ(st.waypoints[0].event, plan::WaypointEvent::none);
  EXPECT_NEAR(st.waypoints[1].battery, 0.1, 1e-15);
  EXPECT_NEAR(st.waypoints[1].t_s, 140.0, 1e-12);
  EXPECT_EQ(st.first_violation_route_index, 0);  // 0.1 < min_battery 0.2
}

TEST(Trajectory, ViolationsAllowTheBatteryTolerance) {
  // 1 m is 0.001 of a battery: 800.0000005 m leave min_battery − 5e-10 (within the tolerance the
  // coarse level plans with), 800.000002 m leave min_battery − 2e-9 (a violation).
  const mission::UavParams u = small_uav();
  const auto last_battery_violates = [&](double length_m) {
    return stitch({{{0, 0}, 0, {{0, 0, 0}, {length_m, 0, 0}}, false}}, u)
               .first_violation_route_index == 0;
  };
  EXPECT_FALSE(last_battery_violates(800.0));
  EXPECT_FALSE(last_battery_violates(800.0000005));
  EXPECT_TRUE(last_battery_violates(800.000002));
}

TEST(Trajectory, OverrunRaisesTheLegSinceTheLastRecharge) {
  const mission::UavParams u = small_uav();
  // Route [0,0] → [0,1] (recharge) → [0,2] → [0,3]; the coarse map charges 0.1 a move, the
  // trajectory after the recharge needs 0.5 + 0.4 = 0.9 on the leg [0,1] → [0,3].
  RouteCells route{{{0, 0}, {0, 1}, {0, 2}, {0, 3}}, {false, true, false, false}};
  coarse::MacroMap map(1, 4, coarse::UniformCosts{100.0, 10.0, 100.0});
  map.set_min_battery(0.2);
  const std::vector<Piece> pieces{
      {{0, 0}, 0, {{0, 0, 0}, {100, 0, 0}}, false},
      {{0, 1}, 1, {{100, 0, 0}, {150, 0, 0}}, true},
      {{0, 2}, 2, {{150, 0, 0}, {650, 0, 0}}, false},
      {{0, 3}, 3, {{650, 0, 0}, {1050, 0, 0}}, false},
  };
  const Stitched st = stitch(pieces, u);
  ASSERT_EQ(st.first_violation_route_index, 3);
  const LegOverrun o = measure_overrun(st, route, map, u);
  EXPECT_EQ(o.first, 1);
  EXPECT_EQ(o.last, 3);
  EXPECT_NEAR(o.estimate, 0.2, 1e-15);  // two macro moves of 0.1
  EXPECT_NEAR(o.real, 0.9, 1e-15);      // the pieces after the recharge stop
  EXPECT_NEAR(o.ratio, kCostRaiseMargin * 0.9 / 0.2, 1e-12);
  raise_leg_costs(map, route, o);
  EXPECT_NEAR(map.energy({0, 1}, coarse::Move::R), 0.1 * o.ratio, 1e-15);
  EXPECT_NEAR(map.energy({0, 2}, coarse::Move::R), 0.1 * o.ratio, 1e-15);
  EXPECT_NEAR(map.energy({0, 0}, coarse::Move::R), 0.1, 1e-15);  // before the recharge: as was
}

TEST(Trajectory, SmallOverrunsStillRaiseByTheMinimum) {
  const mission::UavParams u = small_uav();
  RouteCells route{{{0, 0}, {0, 1}}, {false, false}};
  coarse::MacroMap map(1, 2, coarse::UniformCosts{1000.0, 10.0, 100.0});  // 1.0 a move
  const Stitched st = stitch(
      {{{0, 0}, 0, {{0, 0, 0}, {10, 0, 0}}, false}, {{0, 1}, 1, {{10, 0, 0}, {900, 0, 0}}, false}},
      u);
  ASSERT_EQ(st.first_violation_route_index, 1);
  const LegOverrun o = measure_overrun(st, route, map, u);
  EXPECT_LT(kCostRaiseMargin * o.real / o.estimate, kMinCostRaise);
  EXPECT_EQ(o.ratio, kMinCostRaise);
}

}  // namespace
}  // namespace uavplan::planner
