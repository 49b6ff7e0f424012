// Tests of verify_plan: the hand-built valid plans pass, and each tampering fails with the
// violation kind (and place) it should.
#include "plan/verify.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <octomap/OcTree.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "channel/channel.hpp"
#include "tests/plan/test_plans.hpp"

namespace uavplan::plan {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::scratch_dir;
using testing::small_coarse_plan;
using testing::small_mission;
using testing::small_plan;

std::string kinds(const VerifyReport& r) {
  std::string s;
  for (const auto& v : r.violations) s += std::string(to_string(v.kind)) + " ";
  return s;
}

/// The only violation of the report, which must have exactly one.
const Violation& only(const VerifyReport& r) {
  EXPECT_EQ(r.violations.size(), 1u) << format_report(r);
  static const Violation none{};
  return r.violations.empty() ? none : r.violations.front();
}

const Violation* first_of(const VerifyReport& r, ViolationKind k) {
  for (const auto& v : r.violations) {
    if (v.kind == k) return &v;
  }
  return nullptr;
}

TEST(Verify, HandBuiltPlanIsValid) {
  const VerifyReport r = verify_plan(small_mission(), small_plan());
  EXPECT_TRUE(r.ok()) << format_report(r);
  EXPECT_EQ(r.segments, 7u);
  // Waypoints + interior samples at ≤ 2 m: 10 m → 4, 100 m → 49 each, 20 m → 9.
  EXPECT_EQ(r.samples, 8u + 4 + 49 + 49 + 4 + 49 + 49 + 9);
  EXPECT_EQ(exit_code(r), 0);
  EXPECT_THAT(format_report(r), HasSubstr("verify: OK (8 waypoints"));
}

TEST(Verify, HandBuiltCoarsePlanIsValid) {
  const VerifyReport r = verify_plan(small_mission(), small_coarse_plan());
  EXPECT_TRUE(r.ok()) << format_report(r);
  EXPECT_TRUE(r.coarse_only);
}

TEST(Verify, PreconditionsOfTheFixture) {
  // The fixture's radio numbers, from channel/ (the oracle): route covered, corner not.
  const auto m = small_mission();
  const auto covered = [&](double x, double y, double z) {
    return channel::best_server(m.base_stations, {x, y, z}, m.radio).covered;
  };
  EXPECT_TRUE(covered(250, 250, 0));
  EXPECT_TRUE(covered(50, 50, 0));
  EXPECT_FALSE(covered(290, 290, 20));
}

TEST(Verify, WaypointMovedIntoObstacle) {
  Plan p = small_plan();
  p.trajectory[2].position_m = {150, 20, 10};  // inside the box (140,10,0)-(160,30,30)
  const VerifyReport r = verify_plan(small_mission(), p);
  const Violation* v = first_of(r, ViolationKind::obstacle_clearance);
  ASSERT_NE(v, nullptr) << kinds(r);
  EXPECT_EQ(v->waypoint_index, 2);
  EXPECT_THAT(v->message, HasSubstr("0 m from obstacle box 0"));
  EXPECT_EQ(exit_code(r), 1);
}

TEST(Verify, WaypointWithinSafetyRadiusOfObstacle) {
  Plan p = small_plan();
  // 1.5 m north of the box's face y = 30 (at the same altitude as its inside): 1.5 < 2 m.
  p.trajectory[2].position_m = {150, 31.5, 10};
  const VerifyReport r = verify_plan(small_mission(), p);
  ASSERT_NE(first_of(r, ViolationKind::obstacle_clearance), nullptr) << kinds(r);
  EXPECT_THAT(first_of(r, ViolationKind::obstacle_clearance)->message, HasSubstr("1.5 m from"));
  // Reported once, at the waypoint: both its segments come closest there.
  EXPECT_EQ(r.count(ViolationKind::obstacle_clearance), 1u) << format_report(r);
  // 2.5 m: clear (only the geometry changed, so battery/time differ, but no clearance issue).
  p.trajectory[2].position_m = {150, 32.5, 10};
  EXPECT_EQ(verify_plan(small_mission(), p).count(ViolationKind::obstacle_clearance), 0u);
}

TEST(Verify, PolePassedAt1p8MetresBetweenTwoSamples) {
  // Segment 1 runs (50, 50, 10) → (150, 50, 10); its 2 m samples sit at even x. A 0.2 m pole
  // centred on x = 101, 1.8 m north of it: the nearest samples (x = 100, 102) are
  // sqrt(0.9² + 1.8²) = 2.01 m away, the segment itself 1.8 m.
  auto m = small_mission();
  m.obstacles.push_back(geometry::Box{{100.9, 51.8, 0.0}, {101.1, 60.0, 30.0}});
  const VerifyReport r = verify_plan(m, small_plan());
  const Violation& v = only(r);
  EXPECT_EQ(v.kind, ViolationKind::obstacle_clearance);
  EXPECT_EQ(v.segment_index, 1);
  EXPECT_EQ(v.samples, 0);
  EXPECT_THAT(v.message, HasSubstr("1.8 m from obstacle box 1"));
  ASSERT_TRUE(v.position_m.has_value());
  EXPECT_NEAR(v.position_m->x(), 100.9, 1e-9);   // where the closest stretch begins
  EXPECT_NEAR(*v.t_s, 1.0 + 50.9 / 10.0, 1e-9);  // leaves waypoint 1 at t = 1 s, 10 m/s
  // 2.1 m north: clear.
  m.obstacles.back() = geometry::Box{{100.9, 52.1, 0.0}, {101.1, 60.0, 30.0}};
  EXPECT_TRUE(verify_plan(m, small_plan()).ok());
  // Across the segment, both waypoints far: 0 m.
  m.obstacles.back() = geometry::Box{{100.9, 45.0, 0.0}, {101.1, 55.0, 30.0}};
  EXPECT_THAT(only(verify_plan(m, small_plan())).message, HasSubstr("0 m from obstacle box 1"));
}

TEST(Verify, WaypointMovedIntoCoverageHole) {
  Plan p = small_plan();
  p.trajectory[6].position_m = {290, 290, 20};  // d = 277.9 m from g1: SNR 26.6 dB < 28
  const VerifyReport r = verify_plan(small_mission(), p);
  const Violation* v = first_of(r, ViolationKind::coverage);
  ASSERT_NE(v, nullptr) << kinds(r);
  EXPECT_EQ(v->waypoint_index, 6);
  EXPECT_THAT(v->message, HasSubstr("best server g1"));
  EXPECT_THAT(v->message, HasSubstr("< min_snr_db 28"));
}

TEST(Verify, SinrThresholdIsChecked) {
  auto m = small_mission();
  // A second, strong co-channel station near the route: SNR stays fine, SINR does not.
  m.base_stations.push_back({"g2", channel::StationType::ground, {250, 150, 25}, 20.0});
  m.radio.min_sinr_db = 3.0;
  const VerifyReport r = verify_plan(m, small_plan());
  const Violation* v = first_of(r, ViolationKind::coverage);
  ASSERT_NE(v, nullptr) << kinds(r);
  EXPECT_THAT(v->message, HasSubstr("SINR"));
  // Cross-check one flagged place with channel/.
  ASSERT_TRUE(v->position_m.has_value());
  EXPECT_FALSE(channel::best_server(m.base_stations, *v->position_m, m.radio).covered);
}

TEST(Verify, BatteryValueEdited) {
  Plan p = small_plan();
  p.trajectory[4].battery = 0.99;  // the energy model gives 0.985
  const VerifyReport r = verify_plan(small_mission(), p);
  const Violation& v = only(r);
  EXPECT_EQ(v.kind, ViolationKind::battery_mismatch);
  EXPECT_EQ(v.waypoint_index, 4);
  EXPECT_THAT(v.message, HasSubstr("battery 0.99 on arrival, the energy model gives 0.985"));
}

TEST(Verify, BatteryWithinToleranceIsAccepted) {
  Plan p = small_plan();
  p.trajectory[4].battery = 0.985 + 5e-7;
  EXPECT_TRUE(verify_plan(small_mission(), p).ok());
  p.trajectory[4].battery = 0.985 + 2e-6;
  EXPECT_EQ(verify_plan(small_mission(), p).count(ViolationKind::battery_mismatch), 1u);
}

TEST(Verify, RechargeAwayFromPowerStation) {
  Plan p = small_plan();
  p.trajectory[3].event = WaypointEvent::none;
  p.trajectory[6].event = WaypointEvent::recharge;  // over the destination pad: not a station
  const VerifyReport r = verify_plan(small_mission(), p);
  const Violation* v = first_of(r, ViolationKind::recharge_off_pad);
  ASSERT_NE(v, nullptr) << kinds(r);
  EXPECT_EQ(v->waypoint_index, 6);
  EXPECT_EQ(r.count(ViolationKind::recharge_off_pad), 1u);
}

TEST(Verify, RechargeInStationCellButOffItsPad) {
  Plan p = small_plan();
  // Pad of [0, 2]: x ∈ [225, 275), y ∈ [25, 75). x = 280 is in the cell, not on the pad.
  p.trajectory[3].position_m = {280, 50, 10};
  const VerifyReport r = verify_plan(small_mission(), p);
  const Violation* v = first_of(r, ViolationKind::recharge_off_pad);
  ASSERT_NE(v, nullptr) << kinds(r);
  EXPECT_EQ(v->waypoint_index, 3);
  // The pad edge: 274.9 is still on it, only battery/time move.
  p.trajectory[3].position_m = {274.9, 50, 10};
  EXPECT_EQ(verify_plan(small_mission(), p).count(ViolationKind::recharge_off_pad), 0u);
}

TEST(Verify, RechargeAtAltitudeOverStartPadIsAllowed) {
  // SPEC: a recharge happens over a power-station pad at any altitude; the start is a station.
  Plan p = small_plan();
  p.trajectory[1].event = WaypointEvent::recharge;  // (50, 50, 10) over the start pad
  // Leaving waypoint 1 at t 1 + 5 with battery 1: every later time +5 s, batteries +0.015 up to
  // the next recharge at waypoint 3, which resets anyway.
  for (std::size_t i = 2; i < p.trajectory.size(); ++i) p.trajectory[i].t_s += 5.0;
  p.trajectory[2].battery = 0.9;
  p.trajectory[3].battery = 0.8;
  p.summary.time_s = 54.0;
  p.summary.recharges = 2;
  const VerifyReport r = verify_plan(small_mission(), p);
  EXPECT_TRUE(r.ok()) << format_report(r);
}

TEST(Verify, TimeShortened) {
  Plan p = small_plan();
  p.trajectory[5].t_s = 35.0;  // 100 m at 10 m/s after t 27 is 37
  const VerifyReport r = verify_plan(small_mission(), p);
  const Violation& v = only(r);
  EXPECT_EQ(v.kind, ViolationKind::time_mismatch);
  EXPECT_EQ(v.waypoint_index, 5);
  ASSERT_TRUE(v.t_s.has_value());
  EXPECT_DOUBLE_EQ(*v.t_s, 37.0);
}

TEST(Verify, TimeGoingBackwards) {
  Plan p = small_plan();
  p.trajectory[5].t_s = 26.0;
  const VerifyReport r = verify_plan(small_mission(), p);
  EXPECT_EQ(r.count(ViolationKind::time_order), 1u) << kinds(r);
  EXPECT_EQ(r.count(ViolationKind::time_mismatch), 1u);
}

TEST(Verify, SegmentCrossingNoFlyZone) {
  auto m = small_mission();
  // A zone of radius 3 m on the middle of segment 1 ((50,50,10) → (150,50,10)); both of its
  // waypoints are outside, so only the sampling can find it.
  m.no_fly_zones.push_back({{100.0, 50.0}, 3.0, 50.0});
  const VerifyReport r = verify_plan(m, small_plan());
  const Violation& v = only(r);
  EXPECT_EQ(v.kind, ViolationKind::no_fly_zone);
  EXPECT_EQ(v.segment_index, 1);
  EXPECT_EQ(v.waypoint_index, -1);
  // Samples every 2 m at x = 52, 54, …: x ∈ [97, 103] holds 98, 100, 102.
  EXPECT_EQ(v.samples, 3);
  EXPECT_THAT(v.message, HasSubstr("inside no-fly zone 1"));
  // A zone below the flight altitude is no obstacle.
  m.no_fly_zones.back().top_m = 9.0;
  EXPECT_TRUE(verify_plan(m, small_plan()).ok());
}

TEST(Verify, WaypointMovedIntoZone) {
  Plan p = small_plan();
  p.trajectory[2].position_m = {150, 85, 10};  // 15 m from the zone's axis, r = 20
  const VerifyReport r = verify_plan(small_mission(), p);
  const Violation* v = first_of(r, ViolationKind::no_fly_zone);
  ASSERT_NE(v, nullptr) << kinds(r);
  EXPECT_EQ(v->waypoint_index, 2);
}

TEST(Verify, WaypointInNoFlyCell) {
  Plan p = small_plan();
  p.trajectory[5].position_m = {150, 150, 20};  // cell [1, 1]
  const VerifyReport r = verify_plan(small_mission(), p);
  const Violation* v = first_of(r, ViolationKind::no_fly_cell);
  ASSERT_NE(v, nullptr) << kinds(r);
  EXPECT_EQ(v->waypoint_index, 5);
  ASSERT_TRUE(v->cell.has_value());
  EXPECT_EQ(*v->cell, (geometry::MacroCell{1, 1}));
  EXPECT_EQ(r.count(ViolationKind::no_fly_zone), 0u) << kinds(r);
}

TEST(Verify, RouteThroughNoFlyCell) {
  auto m = small_mission();
  m.no_fly_cells.push_back({1, 2});  // on the route and under segments 4-5
  const VerifyReport r = verify_plan(m, small_plan());
  const Violation* v = first_of(r, ViolationKind::route_no_fly);
  ASSERT_NE(v, nullptr) << kinds(r);
  EXPECT_EQ(v->route_index, 3);
  EXPECT_GE(r.count(ViolationKind::no_fly_cell), 1u);
  EXPECT_GE(r.count(ViolationKind::policy), 1u);  // the policy map does not mark it X
}

TEST(Verify, RouteNotAdjacent) {
  Plan p = small_plan();
  p.route.erase(p.route.begin() + 1);  // [0,0] → [0,2]
  p.summary.coarse_steps = 3;
  const VerifyReport r = verify_plan(small_mission(), p);
  const Violation& v = only(r);
  EXPECT_EQ(v.kind, ViolationKind::route_adjacency);
  EXPECT_EQ(v.route_index, 1);
}

TEST(Verify, RouteEndpointsAndRecharges) {
  Plan p = small_plan();
  p.route.front().cell = {1, 0};
  p.route.front().recharge = true;  // [1, 0] is no power station either
  p.route[3].recharge = true;       // [1, 2] is no power station
  p.route.pop_back();
  p.summary.coarse_steps = 3;
  const VerifyReport r = verify_plan(small_mission(), p);
  EXPECT_EQ(r.count(ViolationKind::route_start), 1u) << kinds(r);
  EXPECT_EQ(r.count(ViolationKind::route_end), 1u);
  // Neither the moved first step [1, 0] nor [1, 2] is a power station.
  ASSERT_EQ(r.count(ViolationKind::route_recharge), 2u);
  std::vector<int> at;
  for (const auto& v : r.violations) {
    if (v.kind == ViolationKind::route_recharge) at.push_back(v.route_index);
  }
  EXPECT_EQ(at, (std::vector<int>{0, 3}));
}

TEST(Verify, BatteryBelowMinimum) {
  auto m = small_mission();
  m.uav.min_battery = 0.78;  // landing arrives with 0.765; 0.785 elsewhere is fine
  const VerifyReport r = verify_plan(m, small_plan());
  const Violation& v = only(r);
  EXPECT_EQ(v.kind, ViolationKind::battery_below_min);
  EXPECT_EQ(v.waypoint_index, 7);
}

TEST(Verify, TakeoffAndLandingAtPads) {
  Plan p = small_plan();
  p.trajectory[0].position_m = {10, 10, 0};  // start cell but not its pad [25, 75)²
  p.trajectory[1].position_m = {10, 10, 10};
  VerifyReport r = verify_plan(small_mission(), p);
  EXPECT_EQ(r.count(ViolationKind::takeoff), 1u) << kinds(r);
  p = small_plan();
  p.trajectory.back().position_m.z() = 0.5;  // landing not on the ground
  r = verify_plan(small_mission(), p);
  EXPECT_EQ(r.count(ViolationKind::landing), 1u) << kinds(r);
  p = small_plan();
  p.trajectory.front().event = WaypointEvent::none;
  p.trajectory[3].event = WaypointEvent::land;
  r = verify_plan(small_mission(), p);
  EXPECT_EQ(r.count(ViolationKind::takeoff), 1u) << kinds(r);
  EXPECT_EQ(r.count(ViolationKind::event), 1u);
}

TEST(Verify, OutOfBoundsAndAltitude) {
  Plan p = small_plan();
  p.trajectory[5].position_m = {250, 150, 25};  // above the top level 20 m
  VerifyReport r = verify_plan(small_mission(), p);
  ASSERT_NE(first_of(r, ViolationKind::out_of_bounds), nullptr) << kinds(r);
  EXPECT_EQ(first_of(r, ViolationKind::out_of_bounds)->waypoint_index, 5);
  p = small_plan();
  p.trajectory[5].position_m = {301, 150, 20};  // east of the area
  r = verify_plan(small_mission(), p);
  ASSERT_NE(first_of(r, ViolationKind::out_of_bounds), nullptr) << kinds(r);
}

TEST(Verify, SummaryChecked) {
  Plan p = small_plan();
  p.summary.distance_m = 400.0;
  p.summary.recharges = 0;
  const VerifyReport r = verify_plan(small_mission(), p);
  EXPECT_EQ(r.count(ViolationKind::summary), 2u) << format_report(r);
}

TEST(Verify, CoarseOnlyRechargeAtStartCounts) {
  // A recharge flag at the start changes no battery (the UAV leaves full) but is a stop: it
  // counts in summary.recharges and takes recharge_s (5 s) like any other.
  Plan p = small_coarse_plan();
  p.route[0].recharge = true;
  EXPECT_EQ(verify_plan(small_mission(), p).count(ViolationKind::summary), 2u);
  p.summary.recharges = 2;
  p.summary.time_s = 50.0;
  const VerifyReport r = verify_plan(small_mission(), p);
  EXPECT_TRUE(r.ok()) << format_report(r);
}

TEST(Verify, CoarseOnlyRouteBatteryWrong) {
  Plan p = small_coarse_plan();
  p.route[1].battery = 0.85;  // one move costs 0.1: 0.9
  const VerifyReport r = verify_plan(small_mission(), p);
  const Violation& v = only(r);
  EXPECT_EQ(v.kind, ViolationKind::route_battery);
  EXPECT_EQ(v.route_index, 1);
  EXPECT_THAT(v.message, HasSubstr("paper accounting gives 0.9"));
}

TEST(Verify, CoarseOnlyMissingRechargeIsBelowMinimum) {
  auto m = small_mission();
  m.uav.min_battery = 0.65;
  Plan p = small_coarse_plan();
  p.route[2].recharge = false;  // then 1 − 0.1·k: 0.9, 0.8, 0.7, 0.6 at the destination
  p.route[3].battery = 0.7;
  p.route[4].battery = 0.6;
  p.summary = {40.0, 400.0, 0.4, 0.6, 0, 4};
  const VerifyReport r = verify_plan(m, p);
  const Violation& v = only(r);
  EXPECT_EQ(v.kind, ViolationKind::battery_below_min);
  EXPECT_EQ(v.route_index, 4);
}

TEST(Verify, InfeasiblePlanIsNotVerified) {
  Plan p;
  p.mission = "small";
  p.feasible = false;
  p.reason = "no power station in reach of [0, 0]";
  const VerifyReport r = verify_plan(small_mission(), p);
  const Violation& v = only(r);
  EXPECT_EQ(v.kind, ViolationKind::infeasible);
  EXPECT_THAT(v.message, HasSubstr("no power station in reach"));
  EXPECT_EQ(exit_code(r), 1);
}

TEST(Verify, MissionNameMustMatch) {
  Plan p = small_plan();
  p.mission = "other";
  EXPECT_EQ(only(verify_plan(small_mission(), p)).kind, ViolationKind::mission_mismatch);
}

TEST(Verify, PadSegmentCoverageOption) {
  auto m = small_mission();
  // Threshold between the SNR at (250,250,20) (d 223.66 m, 28.537 dB) and on the landing pad
  // (250,250,0) (d 225.0 m, 28.486 dB): only the landing segment's lower part is uncovered.
  m.radio.min_snr_db = 28.51;
  ASSERT_TRUE(channel::best_server(m.base_stations, {250, 250, 20}, m.radio).covered);
  ASSERT_FALSE(channel::best_server(m.base_stations, {250, 250, 0}, m.radio).covered);
  const VerifyReport strict = verify_plan(m, small_plan());
  EXPECT_EQ(strict.count(ViolationKind::coverage), 2u) << format_report(strict);  // wp 7, seg 6
  VerifyOptions o;
  o.check_pad_segment_coverage = false;
  const VerifyReport lenient = verify_plan(m, small_plan(), o);
  EXPECT_TRUE(lenient.ok()) << format_report(lenient);
}

TEST(Verify, OctomapClearance) {
  const fs::path d = scratch_dir();
  auto m = small_mission();
  // Resolution 1 m: the voxel holding (100.5, 51.5, 10.5) is [100, 101]×[51, 52]×[10, 11], 1 m
  // from segment 1 (y = 50, z = 10): closer than 2 m. A voxel at y ∈ [56, 57] is 6 m away.
  {
    octomap::OcTree tree(1.0);
    tree.updateNode(octomap::point3d(100.5f, 56.5f, 10.5f), true);
    ASSERT_TRUE(tree.writeBinary((d / "far.bt").string()));
    tree.updateNode(octomap::point3d(100.5f, 51.5f, 10.5f), true);
    ASSERT_TRUE(tree.writeBinary((d / "near.bt").string()));
  }
  m.octomap_path = d / "far.bt";
  EXPECT_TRUE(verify_plan(m, small_plan()).ok());
  m.octomap_path = d / "near.bt";
  const VerifyReport r = verify_plan(m, small_plan());
  const Violation& v = only(r);
  EXPECT_EQ(v.kind, ViolationKind::octomap_clearance);
  EXPECT_EQ(v.segment_index, 1);
  // Exact, not sampled: the closest approach is 1 m, along x ∈ [100, 101].
  EXPECT_EQ(v.samples, 0);
  ASSERT_TRUE(v.position_m.has_value());
  EXPECT_GE(v.position_m->x(), 100.0 - 1e-9);
  EXPECT_LE(v.position_m->x(), 101.0 + 1e-9);
  EXPECT_NEAR(v.position_m->y(), 50.0, 1e-9);
  EXPECT_THAT(v.message, HasSubstr("1 m from an occupied OctoMap voxel"));
  EXPECT_THAT(v.message, HasSubstr("closest approach"));
  // A 0.1 m voxel passed between two 2 m samples: [100.9, 101]×[51.8, 51.9]×[10, 10.1] is
  // 1.8 m from the segment, sqrt(0.9² + 1.8²) = 2.01 m from the nearest samples (x = 100, 102).
  {
    octomap::OcTree tree(0.1);
    tree.updateNode(octomap::point3d(100.95f, 51.85f, 10.05f), true);
    ASSERT_TRUE(tree.writeBinary((d / "thin.bt").string()));
  }
  m.octomap_path = d / "thin.bt";
  const VerifyReport thin_report = verify_plan(m, small_plan());
  const Violation& thin = only(thin_report);
  EXPECT_EQ(thin.segment_index, 1);
  EXPECT_THAT(thin.message, HasSubstr(" m from an occupied OctoMap voxel"));
  // The leaf's faces come from float keys: 1.8 m within a few micrometres.
  EXPECT_NEAR(std::stod(thin.message), 1.8, 1e-5) << thin.message;
  // An unreadable map is bad input (exit 2), not a violation.
  m.octomap_path = d / "missing.bt";
  EXPECT_THROW(verify_plan(m, small_plan()), mission::InputError);
  fs::remove_all(d);
}

TEST(Verify, FormatReportNamesThePlace) {
  Plan p = small_plan();
  p.trajectory[4].battery = 0.99;
  const std::string text = format_report(verify_plan(small_mission(), p));
  EXPECT_EQ(text,
            "battery_mismatch waypoint 4 t=27 s at (250, 50, 20) m cell [0, 2]: battery 0.99 on "
            "arrival, the energy model gives 0.985\n"
            "verify: 1 violation (8 waypoints, 221 points sampled)\n");
}

TEST(Verify, BadOptionsThrow) {
  VerifyOptions o;
  o.sample_step_m = 0.0;
  EXPECT_THROW(verify_plan(small_mission(), small_plan(), o), std::invalid_argument);
}

}  // namespace
}  // namespace uavplan::plan
