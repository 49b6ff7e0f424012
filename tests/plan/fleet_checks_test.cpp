// The verifier's fleet checks (plan/detail/fleet_checks) on hand-computed cases: closest
// approach of two constant-velocity segments (crossing, offset in time, parallel, head-on,
// touching and disjoint intervals, a vertex outside the interval, a near miss that sampling at
// 1 s misses), airborne parts, timelines, pad holds, the pad sweep and hover energy.
#include "plan/detail/fleet_checks.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "plan/detail/fleet_verifier.hpp"

namespace uavplan::plan::detail {
namespace {

using Vec3 = Eigen::Vector3d;

/// closest_approach(p, q) exists and is distance_m at t_s (each within tol); a failure prints
/// what it gave.
::testing::AssertionResult ApproachIs(const Motion& p, const Motion& q, double distance_m,
                                      double t_s, double tol = 1e-12) {
  const auto a = closest_approach(p, q);
  if (!a) return ::testing::AssertionFailure() << "no closest approach";
  if (std::abs(a->distance_m - distance_m) > tol || std::abs(a->t_s - t_s) > tol) {
    return ::testing::AssertionFailure()
           << "closest approach " << a->distance_m << " m at " << a->t_s << " s, want "
           << distance_m << " m at " << t_s << " s (±" << tol << ")";
  }
  return ::testing::AssertionSuccess();
}

TEST(FleetClosestApproach, CrossingSegmentsMeetAtTheirMiddle) {
  // p = (10t, 0, 50), q = (50, −50 + 10t, 60): Δ = (10t − 50, 50 − 10t, −10),
  // |Δ|² = 2·(10t − 50)² + 100, least at t = 5: 10 m.
  const Motion p{{0, 0, 50}, {100, 0, 50}, 0, 10};
  const Motion q{{50, -50, 60}, {50, 50, 60}, 0, 10};
  EXPECT_TRUE(ApproachIs(p, q, 10.0, 5.0));
  EXPECT_TRUE(ApproachIs(q, p, 10.0, 5.0));  // symmetric
}

TEST(FleetClosestApproach, CrossingTwoSecondsLater) {
  // q flies 2 s later: q = (50, −70 + 10t, 60) on [2, 12]; Δ = (10t − 50, 70 − 10t, −10),
  // d|Δ|²/dt = 20(10t − 50) − 20(70 − 10t) = 0 at t = 6: Δ = (10, 10, −10), √300 m.
  const Motion p{{0, 0, 50}, {100, 0, 50}, 0, 10};
  const Motion q{{50, -50, 60}, {50, 50, 60}, 2, 12};
  EXPECT_TRUE(ApproachIs(p, q, std::sqrt(300.0), 6.0));
}

TEST(FleetClosestApproach, ParallelSameVelocityKeepsItsDistance) {
  const Motion p{{0, 0, 40}, {100, 0, 40}, 0, 10};
  const Motion q{{0, 20, 40}, {100, 20, 40}, 0, 10};
  EXPECT_TRUE(ApproachIs(p, q, 20.0, 0.0));  // no relative motion: the first instant
}

TEST(FleetClosestApproach, HeadOnThirtyMetresApartInHeight) {
  // Opposite directions on the same line, 30 m apart vertically: they pass at t = 5.
  const Motion p{{0, 0, 40}, {100, 0, 40}, 0, 10};
  const Motion q{{100, 0, 70}, {0, 0, 70}, 0, 10};
  EXPECT_TRUE(ApproachIs(p, q, 30.0, 5.0));
}

TEST(FleetClosestApproach, TouchingIntervalsGiveTheSharedInstant) {
  // p ends at (100, 0, 40) at t = 10; q starts at (100, 10, 40) at t = 10: 10 m at t = 10.
  const Motion p{{0, 0, 40}, {100, 0, 40}, 0, 10};
  const Motion q{{100, 10, 40}, {100, 110, 40}, 10, 20};
  EXPECT_TRUE(ApproachIs(p, q, 10.0, 10.0));
}

TEST(FleetClosestApproach, DisjointIntervalsHaveNone) {
  const Motion p{{0, 0, 40}, {100, 0, 40}, 0, 10};
  const Motion q{{100, 0, 40}, {200, 0, 40}, 10.5, 20};
  EXPECT_FALSE(closest_approach(p, q));
}

TEST(FleetClosestApproach, VertexOutsideTheCommonIntervalIsClamped) {
  // p approaches a hovering q at (200, 0, 0) but stops at x = 100 at t = 10: 100 m at t = 10
  // (the unconstrained vertex would be at t = 20).
  const Motion p{{0, 0, 0}, {100, 0, 0}, 0, 10};
  const Motion q{{200, 0, 0}, {200, 0, 0}, 0, 30};
  EXPECT_TRUE(ApproachIs(p, q, 100.0, 10.0));
}

TEST(FleetClosestApproach, FindsTheNearMissThatSamplingAtOneSecondMisses) {
  // 100 m/s each, crossing at right angles, q 0.3 s behind: p = (−1000 + 100t, 0),
  // q = (0, −1030 + 100t); Δ = (100t − 1000, 1030 − 100t) is least at t = 10.15:
  // (15, 15) → 21.21 m. At t = 10 s and 11 s the distances are 30 m and 122 m: a 1 s sampling
  // of a 30 m separation sees no violation.
  const Motion p{{-1000, 0, 50}, {1000, 0, 50}, 0, 20};
  const Motion q{{0, -1000, 50}, {0, 1000, 50}, 0.3, 20.3};
  EXPECT_TRUE(ApproachIs(p, q, std::sqrt(450.0), 10.15, 1e-9));
  EXPECT_NEAR((p.at(10) - q.at(10)).norm(), 30.0, 1e-9);
  EXPECT_GT((p.at(11) - q.at(11)).norm(), 100.0);
}

TEST(FleetClosestApproach, AJumpStandsAtBothEnds) {
  // A zero-duration motion with distinct ends (a time error) is taken at both ends.
  const Motion p{{0, 0, 40}, {100, 0, 40}, 5, 5};
  const Motion q{{100, 5, 40}, {100, 5, 40}, 0, 10};
  EXPECT_TRUE(ApproachIs(p, q, 5.0, 5.0));
}

TEST(FleetAirborne, TakeOffAndLandingAreClippedAtTheGround) {
  const Motion up{{50, 50, 0}, {50, 50, 40}, 0, 2};
  const auto a = airborne_part(up, 10.0);  // z > 10 from f = 0.25: t = 0.5
  ASSERT_TRUE(a);
  EXPECT_DOUBLE_EQ(a->t0_s, 0.5);
  EXPECT_DOUBLE_EQ(a->a.z(), 10.0);
  EXPECT_DOUBLE_EQ(a->t1_s, 2.0);
  const Motion down{{50, 50, 40}, {50, 50, 0}, 10, 14};
  const auto d = airborne_part(down, 10.0);  // f = 0.75: t = 13
  ASSERT_TRUE(d);
  EXPECT_DOUBLE_EQ(d->t1_s, 13.0);
  EXPECT_DOUBLE_EQ(d->b.z(), 10.0);
  EXPECT_FALSE(airborne_part(Motion{{0, 0, 0}, {0, 0, 0}, 0, 100}, 1e-6));  // on the ground
  const Motion level{{0, 0, 40}, {100, 0, 40}, 0, 10};
  const auto l = airborne_part(level, 1e-6);
  ASSERT_TRUE(l);
  EXPECT_EQ(l->b, level.b);
}

// Cells of 100 m: the macro cell of a point (rows along y, columns along x).
std::optional<geometry::MacroCell> cell_of(const Vec3& p) {
  if (p.x() < 0 || p.y() < 0 || p.x() >= 400 || p.y() >= 400) return std::nullopt;
  return geometry::MacroCell{static_cast<int>(p.y() / 100.0), static_cast<int>(p.x() / 100.0)};
}

constexpr Hold kNone = Hold::none, kPad = Hold::until_leave, kEnd = Hold::until_end;

TEST(FleetPadHolds, TakeOffRechargeAndLandingHoldPadsAndFlyOversDoNot) {
  // Take off at [0, 0] after waiting 4 s on the pad (0 → 4 s), climb, fly over [0, 2]'s pad
  // without stopping (24 s), come back to it and recharge there 34 → 39 s, fly back and land at
  // [0, 0] at 63 s; the fleet's makespan is 80 s.
  const std::vector<TimedWaypoint> w{{{50, 50, 0}, 0, 4, kPad},      {{50, 50, 10}, 5, 5, kNone},
                                     {{250, 50, 10}, 24, 24, kNone}, {{300, 50, 10}, 29, 29, kNone},
                                     {{250, 50, 10}, 34, 39, kPad},  {{150, 50, 10}, 49, 49, kNone},
                                     {{50, 50, 10}, 59, 59, kNone},  {{50, 50, 0}, 63, 63, kEnd}};
  const auto h = pad_holds(7, w, cell_of, 80.0);
  ASSERT_EQ(h.size(), 3u);
  EXPECT_EQ(h[0].uav, 7);
  EXPECT_EQ(h[0].cell, (geometry::MacroCell{0, 0}));
  EXPECT_EQ(h[0].from_s, 0.0);
  EXPECT_EQ(h[0].to_s, 4.0);
  EXPECT_EQ(h[1].cell, (geometry::MacroCell{0, 2}));
  EXPECT_EQ(h[1].from_s, 34.0);
  EXPECT_EQ(h[1].to_s, 39.0);
  EXPECT_EQ(h[2].from_s, 63.0);
  EXPECT_EQ(h[2].to_s, 80.0);  // a landed UAV stays on its pad
}

TEST(FleetTimeline, StaysAndFlights) {
  const std::vector<TimedWaypoint> w{
      {{0, 0, 0}, 0, 0, kPad}, {{0, 0, 10}, 1, 31, kNone}, {{100, 0, 10}, 41, 41, kNone}};
  const auto t = timeline(w);
  ASSERT_EQ(t.size(), 3u);  // flight 0→1, hover at 1, flight 1→2
  EXPECT_EQ(t[0].t0_s, 0.0);
  EXPECT_EQ(t[0].t1_s, 1.0);
  EXPECT_FALSE(t[0].on_pad);
  EXPECT_EQ(t[1].a, t[1].b);
  EXPECT_EQ(t[1].t0_s, 1.0);
  EXPECT_EQ(t[1].t1_s, 31.0);
  EXPECT_FALSE(t[1].on_pad);  // a hover is airborne
  EXPECT_EQ(t[2].t0_s, 31.0);
  EXPECT_EQ(t[2].t1_s, 41.0);
  const std::vector<TimedWaypoint> r{{{0, 0, 10}, 0, 5, kPad}, {{100, 0, 10}, 15, 15, kNone}};
  EXPECT_TRUE(timeline(r)[0].on_pad);  // a recharge over the pad holds it
}

int one_pad(const geometry::MacroCell&) { return 1; }

TEST(FleetOverbooking, BackToBackHoldsShareOnePad) {
  const std::vector<HoldInterval> h{{0, {3, 4}, 0, 100}, {1, {3, 4}, 100, 200}};
  EXPECT_TRUE(overbookings(h, one_pad, 1e-6).empty());
}

TEST(FleetOverbooking, DoubleBookedByOneSecond) {
  const std::vector<HoldInterval> h{
      {0, {3, 4}, 0, 100}, {1, {3, 4}, 99, 200}, {2, {5, 5}, 50, 150}};
  const auto o = overbookings(h, one_pad, 1e-6);
  ASSERT_EQ(o.size(), 1u);
  EXPECT_EQ(o[0].cell, (geometry::MacroCell{3, 4}));
  EXPECT_EQ(o[0].from_s, 99.0);
  EXPECT_EQ(o[0].to_s, 100.0);
  EXPECT_EQ(o[0].holders, 2);
  EXPECT_EQ(o[0].pads, 1);
  EXPECT_EQ(o[0].uavs, (std::vector<int>{0, 1}));
  // The same overlap within the tolerance is rounding, not a double booking.
  EXPECT_TRUE(overbookings(h, one_pad, 1.5).empty());
}

TEST(FleetOverbooking, TwoPadsTakeTwoButNotThree) {
  const auto two = [](const geometry::MacroCell&) { return 2; };
  const std::vector<HoldInterval> ok{
      {0, {1, 1}, 0, 100}, {1, {1, 1}, 10, 90}, {2, {1, 1}, 90, 120}};
  EXPECT_TRUE(overbookings(ok, two, 1e-6).empty());
  const std::vector<HoldInterval> bad{
      {0, {1, 1}, 0, 100}, {1, {1, 1}, 10, 90}, {2, {1, 1}, 50, 120}};
  const auto o = overbookings(bad, two, 1e-6);
  ASSERT_EQ(o.size(), 1u);
  EXPECT_EQ(o[0].holders, 3);
  EXPECT_EQ(o[0].from_s, 50.0);
  EXPECT_EQ(o[0].to_s, 90.0);
  EXPECT_EQ(o[0].uavs, (std::vector<int>{0, 1, 2}));
}

TEST(FleetOverbooking, ALandedUavHoldsItsPadForGood) {
  const std::vector<HoldInterval> h{{0, {2, 2}, 500, kForever}, {1, {2, 2}, 600, 700}};
  const auto o = overbookings(h, one_pad, 1e-6);
  ASSERT_EQ(o.size(), 1u);
  EXPECT_EQ(o[0].from_s, 600.0);
  EXPECT_EQ(o[0].to_s, 700.0);
  const std::vector<HoldInterval> both{{0, {2, 2}, 500, kForever}, {1, {2, 2}, 600, kForever}};
  const auto f = overbookings(both, one_pad, 1e-6);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].to_s, kForever);
}

TEST(FleetHover, LinearAndRotaryWing) {
  mission::UavParams uav;  // linear, endurance 600 s
  EXPECT_DOUBLE_EQ(detail::hover_energy(uav, 30.0), 0.05);
  EXPECT_DOUBLE_EQ(wait_energy(uav, false, 30.0), 0.05);
  EXPECT_EQ(wait_energy(uav, true, 30.0), 0.0);  // on a pad: free
  uav.energy_model = mission::EnergyModel::rotary_wing;
  // Eq. 12 at V = 0 is P0 + Pi = 79.86 + 88.63 = 168.49 W (the defaults); 89.2 Wh = 321 120 J:
  // 30 s of hover take 5054.7 J = 0.0157408 of a battery.
  EXPECT_NEAR(detail::hover_energy(uav, 30.0), 168.49 * 30.0 / 321120.0, 1e-12);
  // The planner's model (mission::hover_energy) is the oracle the verifier's own copy must match.
  for (const auto model : {mission::EnergyModel::linear, mission::EnergyModel::rotary_wing}) {
    uav.energy_model = model;
    for (double w : {0.5, 30.0, 600.0}) {
      EXPECT_NEAR(detail::hover_energy(uav, w), mission::hover_energy(uav, w), 1e-12) << w;
    }
  }
}

}  // namespace
}  // namespace uavplan::plan::detail

// check_fleet on hand-built fleets over the test pads above ([0, 0] and [0, 2], 1 pad each).
namespace uavplan::plan::detail {
namespace {

std::string kinds(const std::vector<Violation>& v) {
  std::string s;
  for (const auto& x : v) s += std::string(to_string(x.kind)) + " ";
  return s;
}

FleetInput input() {
  FleetInput in;
  in.cell_of = cell_of;
  in.end_s = 1000.0;
  in.pad_count = [](const geometry::MacroCell&) { return 1; };
  in.separation_m = 30.0;
  return in;
}

// u1 flies (0, 0, 50) → (100, 0, 50) over [0, 10]; u2 (50, −50, z) → (50, 50, z) over [0, 10].
// No stops: no pads. At z = 60 they pass 10 m apart at t = 5; at z = 80 exactly 30 m.
FleetInput crossing(double z2) {
  FleetInput in = input();
  in.uavs = {{"u1", {{{0, 0, 50}, 0, 0, kNone}, {{100, 0, 50}, 10, 10, kNone}}},
             {"u2", {{{50, -50, z2}, 0, 0, kNone}, {{50, 50, z2}, 10, 10, kNone}}}};
  return in;
}

TEST(FleetVerifier, CrossingTenMetresApartIsASeparationViolation) {
  const auto v = check_fleet(crossing(60.0));
  ASSERT_EQ(v.size(), 1u) << kinds(v);
  EXPECT_EQ(v[0].kind, ViolationKind::separation);
  EXPECT_EQ(v[0].uav, "u1, u2");
  ASSERT_TRUE(v[0].t_s);
  EXPECT_NEAR(*v[0].t_s, 5.0, 1e-12);
  EXPECT_NE(v[0].message.find("are 10 m apart, separation 30 m"), std::string::npos)
      << v[0].message;
  EXPECT_TRUE(check_fleet(crossing(80.0)).empty());  // exactly the separation is allowed
}

TEST(FleetVerifier, UavsOnTheGroundAreNotAirborne) {
  // u1 waits on the ground at (50, 150, 0) (no pad there) from 0 to 100 s; u2 flies straight
  // over it at 10 m: 10 m apart, but u1 is not airborne.
  FleetInput in = input();
  in.uavs = {{"u1", {{{50, 150, 0}, 0, 100, kNone}}},
             {"u2", {{{0, 150, 10}, 0, 0, kNone}, {{100, 150, 10}, 10, 10, kNone}}}};
  EXPECT_TRUE(check_fleet(in).empty()) << kinds(check_fleet(in));
  in.uavs[0].waypoints[0].p_m.z() = 5.0;  // hovering at 5 m: airborne, 5 m from u2 at t = 5
  const auto v = check_fleet(in);
  ASSERT_EQ(v.size(), 1u) << kinds(v);
  EXPECT_EQ(v[0].kind, ViolationKind::separation);
}

// u1 recharges at [0, 2]'s pad at 10 m over [31, 36]; u2 comes to the same pad from the north at
// 80 m and recharges there for 5 s from arrive_s on (70 m above u1: no separation issue).
FleetInput sharing(double u2_arrive_s) {
  FleetInput in = input();
  in.uavs = {{"u1",
              {{{150, 50, 80}, 21, 21, kNone},
               {{250, 50, 10}, 31, 36, kPad},
               {{350, 50, 10}, 46, 46, kNone}}},
             {"u2",
              {{{250, 250, 80}, u2_arrive_s - 10, u2_arrive_s - 10, kNone},
               {{250, 50, 80}, u2_arrive_s, u2_arrive_s + 5, kPad},
               {{250, 150, 80}, u2_arrive_s + 15, u2_arrive_s + 15, kNone}}}};
  in.pads = {{{0, 2}, 0, 0, 31, 36}, {{0, 2}, 0, 1, u2_arrive_s, u2_arrive_s + 5}};
  return in;
}

TEST(FleetVerifier, BackToBackRechargesShareOnePad) {
  const auto v = check_fleet(sharing(36.0));
  EXPECT_TRUE(v.empty()) << kinds(v);
}

TEST(FleetVerifier, APadDoubleBookedByOneSecond) {
  const auto v = check_fleet(sharing(35.0));
  // The sweep over the derived holds, and the plan's own pad 0 assigned twice.
  ASSERT_EQ(v.size(), 2u) << kinds(v);
  EXPECT_EQ(v[0].kind, ViolationKind::pad_overbooked);
  EXPECT_EQ(v[0].uav, "u1, u2");
  EXPECT_EQ(v[0].cell, (geometry::MacroCell{0, 2}));
  ASSERT_TRUE(v[0].t_s);
  EXPECT_EQ(*v[0].t_s, 35.0);
  EXPECT_NE(v[0].message.find("holds 2 UAVs (u1, u2) on 1 pad from 35 s to 36 s"),
            std::string::npos)
      << v[0].message;
  EXPECT_EQ(v[1].kind, ViolationKind::pad_schedule);
  // With two pads at the station and u2 on pad 1, nothing is wrong.
  FleetInput two = sharing(35.0);
  two.pad_count = [](const geometry::MacroCell&) { return 2; };
  two.pads[1].pad = 1;
  EXPECT_TRUE(check_fleet(two).empty()) << kinds(check_fleet(two));
}

TEST(FleetVerifier, ThePadsListMustMatchTheTrajectories) {
  FleetInput in = sharing(36.0);
  in.pads[1].from_s = 37.0;  // no hold starts there, and u2's hold has no entry
  auto v = check_fleet(in);
  ASSERT_EQ(v.size(), 2u) << kinds(v);
  EXPECT_EQ(v[0].kind, ViolationKind::pad_schedule);
  EXPECT_EQ(v[0].uav, "u2");
  EXPECT_NE(v[0].message.find("no such entry"), std::string::npos) << v[0].message;
  EXPECT_NE(v[1].message.find("is no hold of the UAV's trajectory"), std::string::npos)
      << v[1].message;
  in = sharing(36.0);
  in.pads[1].pad = 1;  // the station has one pad, numbered 0
  v = check_fleet(in);
  ASSERT_EQ(v.size(), 1u) << kinds(v);
  EXPECT_NE(v[0].message.find("the station has 1 pad (numbered from 0)"), std::string::npos)
      << v[0].message;
  in = sharing(36.0);
  in.pads.pop_back();
  v = check_fleet(in);
  ASSERT_EQ(v.size(), 1u) << kinds(v);
  EXPECT_EQ(v[0].kind, ViolationKind::pad_schedule);
}

}  // namespace
}  // namespace uavplan::plan::detail
