// verify_plan on fleet plans (SPEC "Several UAVs sharing power stations", docs/fleet.md): a
// hand-computed two-UAV plan passes, and each rule broken on its own gives its violation.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "plan/plan_io.hpp"
#include "plan/verify.hpp"
#include "test_plans.hpp"

namespace uavplan::plan {
namespace {

using testing::small_mission;
using testing::small_plan;
using testing::wp;

std::string kinds(const VerifyReport& r) {
  std::string s;
  for (const auto& v : r.violations) s += std::string(to_string(v.kind)) + " ";
  return s;
}

/// small_mission with two UAVs: "a" [0, 0] → [2, 2] at 0 s, "b" [0, 0] → [2, 0] at 2 s;
/// separation 15 m.
mission::Mission fleet_mission() {
  mission::Mission m = small_mission();
  m.name = "small-fleet";
  m.fleet = {{"a", {0, 0}, {2, 2}, 0.0}, {"b", {0, 0}, {2, 0}, 2.0}};
  m.uav.separation_m = 15.0;
  return m;
}

/// "a" flies small_plan (hand-computed there): 49 s, battery 0.765 on landing, recharge at [0, 2]
/// 21 → 26 s. "b" (10 m/s, endurance 100 s, climb 0.05 s/m):
///  0 take-off (50, 50, 0) at 2 s, waits 3 s on the pad (free)         → leaves 5 s, b 1
///  1 climb 20 m: (20/10 + 20·0.05)/100 = 0.03, 2 s                    → 7 s,  b 0.97
///  2 100 m north: 0.1, 10 s; a `wait`: hovers 10 s, 10/100 = 0.1       → 17 s, b 0.87, leaves 27 s
///  3 100 m north: 0.1, 10 s                                            → 37 s, b 0.67 (0.77 − 0.1)
///  4 descend 20 m: 2/100 = 0.02, 2 s, land at [2, 0]                   → 39 s, b 0.65
/// b: 240 m, energy 0.35 (hover included), min 0.65. Fleet: makespan 49, sum 88, waits 13 s.
/// Holds: [0, 0] a 0–0, b 2–5; [0, 2] a 21–26; [2, 0] b 39–49; [2, 2] a 49–49 (to the makespan).
/// The two are ≥ 40 m apart whenever both are airborne (b climbs at 5–7 s at x = 50 while a
/// is at x = 90–110).
Plan fleet_plan() {
  const Plan one = small_plan();
  Plan p;
  p.mission = "small-fleet";
  p.feasible = true;
  p.coarse_method = one.coarse_method;
  p.fine_method = one.fine_method;
  p.seed = 7;
  FleetMember a{"a", true, "", one.route, one.trajectory, one.summary};
  FleetMember b;
  b.id = "b";
  b.feasible = true;
  b.route = {{{0, 0}, 1.0, false}, {{1, 0}, 0.9, false}, {{2, 0}, 0.8, false}};
  b.trajectory = {wp(2.0, 50, 50, 0, 1.0, WaypointEvent::takeoff), wp(7.0, 50, 50, 20, 0.97),
                  wp(17.0, 50, 150, 20, 0.87, WaypointEvent::wait), wp(37.0, 50, 250, 20, 0.67),
                  wp(39.0, 50, 250, 0, 0.65, WaypointEvent::land)};
  b.trajectory[0].wait_s = 3.0;
  b.trajectory[2].wait_s = 10.0;
  b.summary = {39.0, 240.0, 0.35, 0.65, 0, 2};
  p.fleet = {a, b};
  p.fleet_summary = {49.0, 88.0, 13.0, 85.0, 3.0};
  p.pads = {{{0, 0}, 0, "a", 0.0, 0.0},
            {{0, 0}, 0, "b", 2.0, 5.0},
            {{0, 2}, 0, "a", 21.0, 26.0},
            {{2, 0}, 0, "b", 39.0, 49.0},
            {{2, 2}, 0, "a", 49.0, 49.0}};
  return p;
}

/// fleet_plan with a waiting 3 s on the start pad (it holds it 0–3 s; every later time +3 s)
/// while b's hold starts at 2 s: the pad of [0, 0] holds both from 2 s to 3 s. a then passes
/// 14.1 m from b's take-off at 5 s (more than the fixture mission's 10 m separation).
Plan overbooked_plan() {
  Plan p = fleet_plan();
  auto& a = p.fleet[0];
  a.trajectory[0].wait_s = 3.0;
  for (std::size_t i = 1; i < a.trajectory.size(); ++i) a.trajectory[i].t_s += 3.0;
  a.summary.time_s = 52.0;
  p.fleet_summary = {52.0, 91.0, 16.0, 85.0, 6.0};
  p.pads = {{{0, 0}, 0, "a", 0.0, 3.0},
            {{0, 0}, 0, "b", 2.0, 5.0},
            {{0, 2}, 0, "a", 24.0, 29.0},
            {{2, 0}, 0, "b", 39.0, 52.0},
            {{2, 2}, 0, "a", 52.0, 52.0}};
  return p;
}

/// fleet_plan with b hovering 90 s instead of 10 s: 0.9 of a battery from 0.87.
Plan hover_drain_plan() {
  Plan p = fleet_plan();
  p.fleet[1].trajectory[2].wait_s = 90.0;
  return p;
}

/// fleet_plan without b's landing in the pads list.
Plan pads_missing_plan() {
  Plan p = fleet_plan();
  p.pads.erase(p.pads.begin() + 3);
  return p;
}

const Violation* first_of(const VerifyReport& r, ViolationKind k) {
  for (const auto& v : r.violations) {
    if (v.kind == k) return &v;
  }
  return nullptr;
}

TEST(FleetVerify, TheHandComputedPlanPasses) {
  const VerifyReport r = verify_plan(fleet_mission(), fleet_plan());
  EXPECT_TRUE(r.ok()) << format_report(r);
  EXPECT_EQ(r.uavs, 2u);
  EXPECT_EQ(r.waypoints, 13u);
  const std::string text = format_report(r);
  EXPECT_EQ(text.rfind("verify: OK (fleet of 2 UAVs, 13 waypoints, ", 0), 0u) << text;
  // Through the plan file too.
  const Plan back = parse_plan(plan_to_json(fleet_plan()), "fleet.json");
  EXPECT_TRUE(verify_plan(fleet_mission(), back).ok());
}

TEST(FleetVerify, AHoverThatDrainsTheBatteryBelowZero) {
  const VerifyReport r = verify_plan(fleet_mission(), hover_drain_plan());
  const Violation* v = first_of(r, ViolationKind::battery_below_min);
  ASSERT_NE(v, nullptr) << kinds(r);
  EXPECT_EQ(v->uav, "b");
  EXPECT_EQ(v->waypoint_index, 2);
  EXPECT_NE(v->message.find("battery -0.03 after hovering 90 s is below min_battery 0"),
            std::string::npos)
      << v->message;
}

TEST(FleetVerify, WaitingOnThePadIsFreeButHoveringIsNot) {
  // b's 3 s on its start pad cost nothing: the plan above passes. Make it a hover instead (a
  // `wait` in the air at the climb's top): 0.03 more from waypoint 1 on.
  Plan p = fleet_plan();
  p.fleet[1].trajectory[1].event = WaypointEvent::wait;
  p.fleet[1].trajectory[1].wait_s = 3.0;
  p.fleet[1].trajectory[0].wait_s = 0.0;  // it leaves the pad at 2 s, is up at 4 s, hovers
  p.fleet[1].trajectory[1].t_s = 4.0;     // to 7 s: the times from waypoint 2 on are unchanged
  p.pads[1].to_s = 2.0;
  const VerifyReport r = verify_plan(fleet_mission(), p);
  const Violation* v = first_of(r, ViolationKind::battery_mismatch);
  ASSERT_NE(v, nullptr) << kinds(r);
  EXPECT_EQ(v->uav, "b");
  EXPECT_EQ(v->waypoint_index, 2);
  EXPECT_NE(v->message.find("battery 0.87 on arrival, the energy model gives 0.84"),
            std::string::npos)
      << v->message;
}

TEST(FleetVerify, APadDoubleBookedByOneSecond) {
  mission::Mission m = fleet_mission();
  m.uav.separation_m = 10.0;  // a passes 14.1 m from b's take-off at 5 s (hand-computed)
  Plan p = overbooked_plan();
  const VerifyReport r = verify_plan(m, p);
  ASSERT_EQ(r.violations.size(), 2u) << format_report(r);
  const Violation& v = r.violations[0];
  EXPECT_EQ(v.kind, ViolationKind::pad_overbooked);
  EXPECT_EQ(v.uav, "a, b");
  EXPECT_NE(v.message.find("station [0, 0] holds 2 UAVs (a, b) on 1 pad from 2 s to 3 s"),
            std::string::npos)
      << v.message;
  EXPECT_EQ(r.violations[1].kind, ViolationKind::pad_schedule);  // both on pad 0
  // With two pads at the start and b on pad 1, the same schedule is valid.
  m.power_stations.push_back({0, 0});
  m.power_station_pads = {1, 2};
  p.pads[1].pad = 1;
  const VerifyReport two = verify_plan(m, p);
  EXPECT_TRUE(two.ok()) << format_report(two);
}

TEST(FleetVerify, SeparationAtTheClosestApproach) {
  // b leaves its pad at 5 s climbing at (50, 50); a is at (10t + 40, 50, 10):
  // |Δ|² = (10t − 10)² + (60 − 10t)², least at t = 3.5, i.e. at t = 5 on b's climb: √1700 m.
  mission::Mission m = fleet_mission();
  m.uav.separation_m = 45.0;
  const VerifyReport r = verify_plan(m, fleet_plan());
  ASSERT_EQ(r.violations.size(), 1u) << format_report(r);
  const Violation& v = r.violations[0];
  EXPECT_EQ(v.kind, ViolationKind::separation);
  EXPECT_EQ(v.uav, "a, b");
  ASSERT_TRUE(v.t_s);
  EXPECT_NEAR(*v.t_s, 5.0, 1e-6);  // airborne from z > 1e-6 m: 1e-7 s after the pad
  EXPECT_NE(v.message.find("are 41.23106 m apart, separation 45 m"), std::string::npos)
      << v.message;
}

TEST(FleetVerify, ThePadsListMustListEveryHold) {
  const VerifyReport r = verify_plan(fleet_mission(), pads_missing_plan());
  ASSERT_EQ(r.violations.size(), 1u) << format_report(r);
  EXPECT_EQ(r.violations[0].kind, ViolationKind::pad_schedule);
  EXPECT_EQ(r.violations[0].uav, "b");
  EXPECT_NE(format_report(r).find("pad_schedule uav b t=39 s cell [2, 0]: the trajectory holds"),
            std::string::npos)
      << format_report(r);
}

TEST(FleetVerify, DepartureTimeAndSummaries) {
  mission::Mission m = fleet_mission();
  m.fleet[1].depart_s = 1.0;  // b's take-off at 2 s no longer matches
  VerifyReport r = verify_plan(m, fleet_plan());
  const Violation* v = first_of(r, ViolationKind::time_mismatch);
  ASSERT_NE(v, nullptr) << kinds(r);
  EXPECT_EQ(v->uav, "b");
  EXPECT_EQ(v->waypoint_index, 0);
  Plan p = fleet_plan();
  p.fleet_summary.sum_time_s = 87.0;
  r = verify_plan(fleet_mission(), p);
  ASSERT_NE(first_of(r, ViolationKind::summary), nullptr) << kinds(r);
  EXPECT_NE(format_report(r).find("summary sum_time_s is 87, recomputed 88"), std::string::npos);
}

TEST(FleetVerify, TheFleetMustBeTheMissions) {
  Plan p = fleet_plan();
  p.fleet[1].id = "c";
  VerifyReport r = verify_plan(fleet_mission(), p);
  ASSERT_EQ(r.violations.size(), 1u) << format_report(r);
  EXPECT_EQ(r.violations[0].kind, ViolationKind::fleet);
  EXPECT_NE(r.violations[0].message.find("the plan's fleet is [a, c], the mission's is [a, b]"),
            std::string::npos);
  r = verify_plan(fleet_mission(), small_plan());
  ASSERT_EQ(r.violations.size(), 1u) << format_report(r);
  EXPECT_EQ(r.violations[0].kind, ViolationKind::fleet);
  r = verify_plan(small_mission(), fleet_plan());
  ASSERT_EQ(r.violations.size(), 1u) << format_report(r);
  EXPECT_EQ(r.violations[0].kind, ViolationKind::fleet);
}

TEST(FleetVerify, AnotherUavsStartIsAStationToo) {
  // No listed stations; a third UAV "c" starts at [0, 2] at 100 s, climbs 10 m and lands there
  // again (0.015 and 0.01 of a battery, 1 s each): a's recharge at [0, 2] is at a station.
  mission::Mission m = fleet_mission();
  m.power_stations.clear();
  m.fleet.push_back({"c", {0, 2}, {0, 2}, 100.0});
  Plan p = fleet_plan();
  FleetMember c;
  c.id = "c";
  c.feasible = true;
  c.route = {{{0, 2}, 1.0, false}};
  c.trajectory = {wp(100.0, 250, 50, 0, 1.0, WaypointEvent::takeoff), wp(101.0, 250, 50, 10, 0.985),
                  wp(102.0, 250, 50, 0, 0.975, WaypointEvent::land)};
  c.summary = {102.0, 20.0, 0.025, 0.975, 0, 0};
  p.fleet.push_back(c);
  p.fleet_summary = {102.0, 190.0, 13.0, 85.0, 105.0};
  p.pads = {{{0, 0}, 0, "a", 0.0, 0.0},     {{0, 0}, 0, "b", 2.0, 5.0},
            {{0, 2}, 0, "a", 21.0, 26.0},   {{0, 2}, 0, "c", 100.0, 100.0},
            {{0, 2}, 0, "c", 102.0, 102.0}, {{2, 0}, 0, "b", 39.0, 102.0},
            {{2, 2}, 0, "a", 49.0, 102.0}};
  const VerifyReport r = verify_plan(m, p);
  EXPECT_TRUE(r.ok()) << format_report(r);
  m.fleet.pop_back();  // without c, [0, 2] is no station: a recharges off a pad
  p.fleet.pop_back();
  EXPECT_EQ(verify_plan(m, p).count(ViolationKind::recharge_off_pad), 1u);
}

// The plan files of tests/app/fixtures/fleet (for the CLI tests and by hand) are these plans;
// UAVPLAN_WRITE_FIXTURES=1 rewrites them.
TEST(FleetVerify, TheCliFixturesAreThesePlans) {
  const std::filesystem::path dir =
      std::filesystem::path(UAVPLAN_SOURCE_DIR) / "tests" / "app" / "fixtures" / "fleet";
  const std::vector<std::pair<std::string, Plan>> plans{
      {"plan-ok.json", fleet_plan()},
      {"plan-overbooked.json", overbooked_plan()},
      {"plan-hover-drain.json", hover_drain_plan()},
      {"plan-pads-missing.json", pads_missing_plan()}};
  const char* write = std::getenv("UAVPLAN_WRITE_FIXTURES");
  for (const auto& [name, plan] : plans) {
    if (write != nullptr && std::string(write) == "1") write_plan_atomic(plan, dir / name);
    EXPECT_EQ(read_plan(dir / name), plan) << name;
  }
}

}  // namespace
}  // namespace uavplan::plan
