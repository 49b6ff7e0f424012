// The UAV model (mission/uav_model.hpp) on hand-computed values: segment energy and time,
// take-off and landing, the --coarse-only macro move, and that the take-off formula is exactly
// the vertical segment the trajectory flies (the planner prices one and stitches the other).
#include "mission/uav_model.hpp"

#include <gtest/gtest.h>

namespace {

using uavplan::mission::UavParams;
namespace mission = uavplan::mission;

UavParams small_uav() {
  UavParams u;
  u.speed_mps = 10.0;
  u.endurance_s = 100.0;
  u.climb_s_per_m = 0.05;
  return u;
}

TEST(UavModel, SegmentEnergyHandValues) {
  const UavParams u = small_uav();
  // 100 m level at 10 m/s, 100 s endurance: 10 s of 100 → 0.1.
  EXPECT_DOUBLE_EQ(mission::segment_energy(u, {0, 0, 10}, {100, 0, 10}), 0.1);
  // Climb 10 m: (1 s + 10 · 0.05 s) / 100 = 0.015; descending costs only its length: 0.01.
  EXPECT_DOUBLE_EQ(mission::segment_energy(u, {0, 0, 0}, {0, 0, 10}), 0.015);
  EXPECT_DOUBLE_EQ(mission::segment_energy(u, {0, 0, 10}, {0, 0, 0}), 0.01);
  // A 3-4-5 diagonal climbing 4 m over 5 m: (0.5 s + 0.2 s) / 100.
  EXPECT_DOUBLE_EQ(mission::segment_energy(u, {0, 0, 0}, {3, 0, 4}), 0.007);
  EXPECT_DOUBLE_EQ(mission::flight_energy(u, 5.0, 4.0), 0.007);
}

TEST(UavModel, TimeIsLengthOverSpeed) {
  const UavParams u = small_uav();
  EXPECT_DOUBLE_EQ(mission::segment_time_s(u, {0, 0, 0}, {3, 0, 4}), 0.5);  // climbing is free
  EXPECT_DOUBLE_EQ(mission::flight_time_s(u, 250.0), 25.0);
}

TEST(UavModel, TakeoffAndLandingOfSpecExample) {
  // SPEC example: 40 m at 13.333 m/s (3 s), 600 s endurance, 0.05 s/m: take-off (3 + 2)/600
  // (the example's battery 0.991667 after it), landing 3/600.
  UavParams u;
  u.speed_mps = 40.0 / 3.0;
  EXPECT_NEAR(mission::takeoff_energy(u, 40.0), 5.0 / 600.0, 1e-15);
  EXPECT_NEAR(mission::landing_energy(u, 40.0), 3.0 / 600.0, 1e-15);
  EXPECT_DOUBLE_EQ(mission::takeoff_time_s(u, 40.0), 3.0);
  EXPECT_DOUBLE_EQ(mission::landing_time_s(u, 40.0), 3.0);
}

TEST(UavModel, TakeoffIsExactlyTheVerticalSegment) {
  // The hub fields price the take-off with takeoff_energy, the stitched trajectory pays the
  // segment from the ground: the two must agree to the bit for any altitude.
  const UavParams paper;
  for (double h : {30.0, 40.0, 37.5, 0.1, 123.456, 1e3 / 7.0}) {
    const Eigen::Vector3d ground(1220.0, 1220.0, 0.0), up(1220.0, 1220.0, h);
    EXPECT_EQ(mission::takeoff_energy(paper, h), mission::segment_energy(paper, ground, up)) << h;
    EXPECT_EQ(mission::landing_energy(paper, h), mission::segment_energy(paper, up, ground)) << h;
    EXPECT_EQ(mission::takeoff_time_s(paper, h), mission::segment_time_s(paper, ground, up)) << h;
  }
}

TEST(UavModel, MacroMoveOfThePaper) {
  const UavParams paper;  // 800/60 m/s, 600 s
  EXPECT_NEAR(mission::macro_move_energy(paper, 800.0), 0.1, 1e-15);
  EXPECT_NEAR(mission::macro_move_time_s(paper, 800.0), 60.0, 1e-12);
  EXPECT_NEAR(mission::battery_range_m(paper), 8000.0, 1e-9);
  UavParams reserve = paper;
  reserve.min_battery = 0.25;
  EXPECT_NEAR(mission::battery_range_m(reserve), 6000.0, 1e-9);
}

TEST(UavModel, BatteryRangeMovesAgreeWithSummedMoveEnergies) {
  // battery_range_moves is the coarse level's count: the largest k whose k moves keep the battery
  // ≥ min_battery − kBatteryTolerance.
  for (double speed : {800.0 / 60.0, 13.333, 10.0, 7.5}) {
    for (double min_battery : {0.0, 0.05, 0.3, 0.35}) {
      UavParams u;
      u.speed_mps = speed;
      u.min_battery = min_battery;
      const double e = mission::macro_move_energy(u, 800.0);
      const int k = mission::battery_range_moves(u, 800.0);
      EXPECT_GE(1.0 - k * e, min_battery - mission::kBatteryTolerance)
          << speed << " " << min_battery;
      EXPECT_LT(1.0 - (k + 1) * e, min_battery - mission::kBatteryTolerance)
          << speed << " " << min_battery;
    }
  }
}

// Zeng, Xu & Zhang 2019 eq. (12) with their Table I: values computed by hand (Python, the formula
// as printed) and the two speeds of their Fig. 3 (max endurance ≈ 10.2 m/s, max range ≈ 18.3).
TEST(RotaryWing, PowerMatchesEquation12AtHandComputedSpeeds) {
  const mission::RotaryWingParams r;
  EXPECT_DOUBLE_EQ(mission::propulsion_power_w(r, 0.0), 79.86 + 88.63);  // hover: P0 + Pi
  EXPECT_NEAR(mission::propulsion_power_w(r, 5.0), 143.61349030756, 1e-9);
  EXPECT_NEAR(mission::propulsion_power_w(r, 10.0), 126.0336867737212, 1e-9);
  EXPECT_NEAR(mission::propulsion_power_w(r, 800.0 / 60.0), 131.40445625203893, 1e-9);
  EXPECT_NEAR(mission::propulsion_power_w(r, 20.0), 178.30026668719796, 1e-9);
  EXPECT_NEAR(mission::propulsion_power_w(r, 30.0), 356.28865091975166, 1e-9);
  EXPECT_NEAR(mission::max_range_speed_mps(r), 18.295, 2e-3);
  // The max-range speed minimises energy per metre: its neighbours cost more.
  const double v = mission::max_range_speed_mps(r);
  const auto per_m = [&](double s) { return mission::propulsion_power_w(r, s) / s; };
  EXPECT_LT(per_m(v), per_m(v - 0.5));
  EXPECT_LT(per_m(v), per_m(v + 0.5));
}

TEST(RotaryWing, SegmentEnergyIsPowerTimesTimePlusPotentialEnergy) {
  UavParams u;
  u.energy_model = mission::EnergyModel::rotary_wing;
  const double battery_j = 89.2 * 3600.0;
  const double p_w = 131.40445625203893;  // P(800/60 m/s)
  // 800 m level: 60 s at P(V).
  EXPECT_NEAR(mission::flight_energy(u, 800.0, 0.0), p_w * 60.0 / battery_j, 1e-12);
  // Climbing 10 m on top: m·g·Δh = 2.04 · 9.80665 · 10 J.
  EXPECT_NEAR(mission::flight_energy(u, 800.0, 10.0),
              (p_w * 60.0 + 2.04 * 9.80665 * 10.0) / battery_j, 1e-12);
  EXPECT_NEAR(mission::segment_energy(u, {0, 0, 40}, {0, 0, 0}), p_w * 3.0 / battery_j,
              1e-12);  // descending 40 m: its length only
  EXPECT_NEAR(mission::macro_move_energy(u, 800.0), p_w * 60.0 / battery_j, 1e-12);
  EXPECT_NEAR(mission::cruise_endurance_s(u), battery_j / p_w, 1e-9);
  EXPECT_NEAR(mission::battery_range_m(u), 800.0 / 60.0 * battery_j / p_w, 1e-6);
  // 89.2 Wh at 9.855 J/m: 32.58 km, 40 macro moves of 800 m.
  EXPECT_EQ(mission::battery_range_moves(u, 800.0), 40);
  // endurance_s and climb_s_per_m do not enter the rotary-wing model.
  UavParams v = u;
  v.endurance_s = 1.0;
  v.climb_s_per_m = 100.0;
  EXPECT_EQ(mission::flight_energy(v, 800.0, 10.0), mission::flight_energy(u, 800.0, 10.0));
}

}  // namespace
