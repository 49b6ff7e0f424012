// The verifier's fleet checks (plan/detail/fleet_checks) on hand-computed cases: closest
// approach of two constant-velocity segments (crossing, offset in time, parallel, head-on,
// touching and disjoint intervals, a vertex outside the interval, a near miss that sampling at
// 1 s misses), airborne parts, timelines, pad holds, the pad sweep and hover energy.
#include "plan/detail/fleet_checks.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace uavplan::plan::detail {
namespace {

using Vec3 = Eigen::Vector3d;

TEST(FleetClosestApproach, CrossingSegmentsMeetAtTheirMiddle) {
  // p = (10t, 0, 50), q = (50, −50 + 10t, 60): Δ = (10t − 50, 50 − 10t, −10),
  // |Δ|² = 2·(10t − 50)² + 100, least at t = 5: 10 m.
  const Motion p{{0, 0, 50}, {100, 0, 50}, 0, 10};
  const Motion q{{50, -50, 60}, {50, 50, 60}, 0, 10};
  const auto a = closest_approach(p, q);
  ASSERT_TRUE(a);
  EXPECT_NEAR(a->distance_m, 10.0, 1e-12);
  EXPECT_NEAR(a->t_s, 5.0, 1e-12);
  const auto b = closest_approach(q, p);  // symmetric
  ASSERT_TRUE(b);
  EXPECT_NEAR(b->distance_m, 10.0, 1e-12);
}

TEST(FleetClosestApproach, CrossingTwoSecondsLater) {
  // q flies 2 s later: q = (50, −70 + 10t, 60) on [2, 12]; Δ = (10t − 50, 70 − 10t, −10),
  // d|Δ|²/dt = 20(10t − 50) − 20(70 − 10t) = 0 at t = 6: Δ = (10, 10, −10), √300 m.
  const Motion p{{0, 0, 50}, {100, 0, 50}, 0, 10};
  const Motion q{{50, -50, 60}, {50, 50, 60}, 2, 12};
  const auto a = closest_approach(p, q);
  ASSERT_TRUE(a);
  EXPECT_NEAR(a->distance_m, std::sqrt(300.0), 1e-12);
  EXPECT_NEAR(a->t_s, 6.0, 1e-12);
}

TEST(FleetClosestApproach, ParallelSameVelocityKeepsItsDistance) {
  const Motion p{{0, 0, 40}, {100, 0, 40}, 0, 10};
  const Motion q{{0, 20, 40}, {100, 20, 40}, 0, 10};
  const auto a = closest_approach(p, q);
  ASSERT_TRUE(a);
  EXPECT_DOUBLE_EQ(a->distance_m, 20.0);
  EXPECT_DOUBLE_EQ(a->t_s, 0.0);  // no relative motion: the first instant
}

TEST(FleetClosestApproach, HeadOnThirtyMetresApartInHeight) {
  // Opposite directions on the same line, 30 m apart vertically: they pass at t = 5.
  const Motion p{{0, 0, 40}, {100, 0, 40}, 0, 10};
  const Motion q{{100, 0, 70}, {0, 0, 70}, 0, 10};
  const auto a = closest_approach(p, q);
  ASSERT_TRUE(a);
  EXPECT_NEAR(a->distance_m, 30.0, 1e-12);
  EXPECT_NEAR(a->t_s, 5.0, 1e-12);
}

TEST(FleetClosestApproach, TouchingIntervalsGiveTheSharedInstant) {
  // p ends at (100, 0, 40) at t = 10; q starts at (100, 10, 40) at t = 10: 10 m at t = 10.
  const Motion p{{0, 0, 40}, {100, 0, 40}, 0, 10};
  const Motion q{{100, 10, 40}, {100, 110, 40}, 10, 20};
  const auto a = closest_approach(p, q);
  ASSERT_TRUE(a);
  EXPECT_DOUBLE_EQ(a->distance_m, 10.0);
  EXPECT_DOUBLE_EQ(a->t_s, 10.0);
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
  const auto a = closest_approach(p, q);
  ASSERT_TRUE(a);
  EXPECT_DOUBLE_EQ(a->distance_m, 100.0);
  EXPECT_DOUBLE_EQ(a->t_s, 10.0);
}

TEST(FleetClosestApproach, FindsTheNearMissThatSamplingAtOneSecondMisses) {
  // 100 m/s each, crossing at right angles, q 0.3 s behind: p = (−1000 + 100t, 0),
  // q = (0, −1030 + 100t); Δ = (100t − 1000, 1030 − 100t) is least at t = 10.15:
  // (15, 15) → 21.21 m. At t = 10 s and 11 s the distances are 30 m and 122 m: a 1 s sampling
  // of a 30 m separation sees no violation.
  const Motion p{{-1000, 0, 50}, {1000, 0, 50}, 0, 20};
  const Motion q{{0, -1000, 50}, {0, 1000, 50}, 0.3, 20.3};
  const auto a = closest_approach(p, q);
  ASSERT_TRUE(a);
  EXPECT_NEAR(a->distance_m, std::sqrt(450.0), 1e-9);
  EXPECT_NEAR(a->t_s, 10.15, 1e-12);
  EXPECT_NEAR((p.at(10) - q.at(10)).norm(), 30.0, 1e-9);
  EXPECT_GT((p.at(11) - q.at(11)).norm(), 100.0);
}

TEST(FleetClosestApproach, AJumpStandsAtBothEnds) {
  // A zero-duration motion with distinct ends (a time error) is taken at both ends.
  const Motion p{{0, 0, 40}, {100, 0, 40}, 5, 5};
  const Motion q{{100, 5, 40}, {100, 5, 40}, 0, 10};
  const auto a = closest_approach(p, q);
  ASSERT_TRUE(a);
  EXPECT_DOUBLE_EQ(a->distance_m, 5.0);
  EXPECT_DOUBLE_EQ(a->t_s, 5.0);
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

// Cells of 100 m, pads [40, 60) m from each cell's corner on both axes; stations [0, 0] and
// [0, 2].
std::optional<geometry::MacroCell> test_pad(const Vec3& p) {
  const auto on = [](double v) {
    const double f = std::fmod(v, 100.0);
    return f >= 40.0 && f < 60.0;
  };
  if (!on(p.x()) || !on(p.y()) || p.y() >= 100.0) return std::nullopt;
  const int col = static_cast<int>(p.x() / 100.0);
  if (col != 0 && col != 2) return std::nullopt;
  return geometry::MacroCell{0, col};
}

TEST(FleetPadHolds, StopsHoldPadsAndFlyOversDoNot) {
  // Take-off at [0, 0] (0 s), climb (1 s), fly over [0, 2]'s pad without stopping (21 s), come
  // back to it, recharge there 31 s → 36 s, fly away, return and land at [0, 0] at 60 s.
  const std::vector<TimedWaypoint> w{{{50, 50, 0}, 0, 0, true},      {{50, 50, 10}, 1, 1, false},
                                     {{250, 50, 10}, 21, 21, false}, {{300, 50, 10}, 26, 26, false},
                                     {{250, 50, 10}, 31, 36, true},  {{150, 50, 10}, 46, 46, false},
                                     {{50, 50, 10}, 56, 56, false},  {{50, 50, 0}, 60, 60, true}};
  const auto h = pad_holds(7, w, test_pad);
  ASSERT_EQ(h.size(), 3u);
  EXPECT_EQ(h[0].uav, 7);
  EXPECT_EQ(h[0].cell, (geometry::MacroCell{0, 0}));
  EXPECT_EQ(h[0].from_s, 0.0);
  EXPECT_EQ(h[0].to_s, 1.0);  // until it leaves the pad column at altitude
  EXPECT_EQ(h[1].cell, (geometry::MacroCell{0, 2}));
  EXPECT_EQ(h[1].from_s, 31.0);
  EXPECT_EQ(h[1].to_s, 36.0);
  EXPECT_EQ(h[2].from_s, 56.0);
  EXPECT_EQ(h[2].to_s, kForever);  // landed for good
}

TEST(FleetTimeline, DwellsAndFlights) {
  const std::vector<TimedWaypoint> w{
      {{0, 0, 0}, 0, 0, true}, {{0, 0, 10}, 1, 31, true}, {{100, 0, 10}, 41, 41, false}};
  const auto t = timeline(w);
  ASSERT_EQ(t.size(), 3u);  // flight 0→1, wait at 1, flight 1→2
  EXPECT_EQ(t[0].t0_s, 0.0);
  EXPECT_EQ(t[0].t1_s, 1.0);
  EXPECT_EQ(t[1].a, t[1].b);
  EXPECT_EQ(t[1].t0_s, 1.0);
  EXPECT_EQ(t[1].t1_s, 31.0);
  EXPECT_EQ(t[2].t0_s, 31.0);
  EXPECT_EQ(t[2].t1_s, 41.0);
}

int one_pad(const geometry::MacroCell&) { return 1; }

TEST(FleetOverbooking, BackToBackHoldsShareOnePad) {
  const std::vector<PadHold> h{{0, {3, 4}, 0, 100}, {1, {3, 4}, 100, 200}};
  EXPECT_TRUE(overbookings(h, one_pad, 1e-6).empty());
}

TEST(FleetOverbooking, DoubleBookedByOneSecond) {
  const std::vector<PadHold> h{{0, {3, 4}, 0, 100}, {1, {3, 4}, 99, 200}, {2, {5, 5}, 50, 150}};
  const auto o = overbookings(h, one_pad, 1e-6);
  ASSERT_EQ(o.size(), 1u);
  EXPECT_EQ(o[0].cell, (geometry::MacroCell{3, 4}));
  EXPECT_EQ(o[0].from_s, 99.0);
  EXPECT_NEAR(o[0].to_s, 100.0, 1e-6);
  EXPECT_EQ(o[0].holders, 2);
  EXPECT_EQ(o[0].pads, 1);
  EXPECT_EQ(o[0].uavs, (std::vector<int>{0, 1}));
  // The same overlap within the tolerance is rounding, not a double booking.
  EXPECT_TRUE(overbookings(h, one_pad, 1.5).empty());
}

TEST(FleetOverbooking, TwoPadsTakeTwoButNotThree) {
  const auto two = [](const geometry::MacroCell&) { return 2; };
  const std::vector<PadHold> ok{{0, {1, 1}, 0, 100}, {1, {1, 1}, 10, 90}, {2, {1, 1}, 90, 120}};
  EXPECT_TRUE(overbookings(ok, two, 1e-6).empty());
  const std::vector<PadHold> bad{{0, {1, 1}, 0, 100}, {1, {1, 1}, 10, 90}, {2, {1, 1}, 50, 120}};
  const auto o = overbookings(bad, two, 1e-6);
  ASSERT_EQ(o.size(), 1u);
  EXPECT_EQ(o[0].holders, 3);
  EXPECT_EQ(o[0].from_s, 50.0);
  EXPECT_NEAR(o[0].to_s, 90.0, 1e-6);
  EXPECT_EQ(o[0].uavs, (std::vector<int>{0, 1, 2}));
}

TEST(FleetOverbooking, ALandedUavHoldsItsPadForGood) {
  const std::vector<PadHold> h{{0, {2, 2}, 500, kForever}, {1, {2, 2}, 600, 700}};
  const auto o = overbookings(h, one_pad, 1e-6);
  ASSERT_EQ(o.size(), 1u);
  EXPECT_EQ(o[0].from_s, 600.0);
  EXPECT_NEAR(o[0].to_s, 700.0, 1e-6);
  const std::vector<PadHold> both{{0, {2, 2}, 500, kForever}, {1, {2, 2}, 600, kForever}};
  const auto f = overbookings(both, one_pad, 1e-6);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].to_s, kForever);
}

TEST(FleetHover, LinearAndRotaryWing) {
  mission::UavParams uav;  // linear, endurance 600 s
  EXPECT_DOUBLE_EQ(hover_energy(uav, 30.0), 0.05);
  EXPECT_DOUBLE_EQ(wait_energy(uav, {0, 0, 40}, 30.0, 1e-6), 0.05);
  EXPECT_EQ(wait_energy(uav, {0, 0, 0}, 30.0, 1e-6), 0.0);  // on the ground: free
  uav.energy_model = mission::EnergyModel::rotary_wing;
  // Eq. 12 at V = 0 is P0 + Pi = 79.86 + 88.63 = 168.49 W (the defaults); 89.2 Wh = 321 120 J:
  // 30 s of hover take 5054.7 J = 0.0157408 of a battery.
  EXPECT_NEAR(hover_energy(uav, 30.0), 168.49 * 30.0 / 321120.0, 1e-12);
}

}  // namespace
}  // namespace uavplan::plan::detail
