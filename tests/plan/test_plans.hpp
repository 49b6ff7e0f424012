// Hand-built mission and plans shared by the plan tests, and a scratch folder per test. Every
// number of the valid plan is computed by hand in the comments (energy model of SPEC "Models").
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "mission/mission.hpp"
#include "plan/plan.hpp"

namespace uavplan::plan::testing {

/// A fresh, empty folder per test under the build tree
/// (tests-plan-tmp/SUITE.TEST.PID; removed and re-created on each call).
inline std::filesystem::path scratch_dir() {
  namespace fs = std::filesystem;
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  fs::path d = fs::path(UAVPLAN_BINARY_DIR) / "tests-plan-tmp" /
               (std::string(info->test_suite_name()) + "." + info->name() + "." +
                std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// 3×3 macro cells of 100 m, fine 4×4 × {10, 20} m (fine cells 25 m; pads [25, 75) m from the
/// cell's corner on both axes). Start [0,0], destination [2,2], power station [0,2], no-fly cell
/// [1,1], one no-fly zone (centre (150, 100), r 20, top 100), one box (140,10,0)-(160,30,30), one
/// ground station at (150, 50, 25) with 20 dBm. UAV: 10 m/s, 100 s endurance, climb 0.05 s/m,
/// safety radius 2 m, recharge 5 s.
/// SNR(d) = 20 − (20·log10 d + 20·log10 2e9 − 147.55) + 94 = 75.5294 − 20·log10 d; with
/// min_snr_db = 28 the station covers d ≤ 237.9 m: the whole route (farthest point (250,250,0),
/// d = 225.0 m) but not the north-east corner ((290, 290, 20): d = 277.9 m).
inline mission::Mission small_mission() {
  mission::Mission m;
  m.name = "small";
  m.grid.rows = 3;
  m.grid.cols = 3;
  m.grid.cell_m = 100.0;
  m.grid.fine_rows = 4;
  m.grid.fine_cols = 4;
  m.grid.altitudes_m = {10.0, 20.0};
  m.uav.speed_mps = 10.0;
  m.uav.endurance_s = 100.0;
  m.uav.min_battery = 0.0;
  m.uav.climb_s_per_m = 0.05;
  m.uav.safety_radius_m = 2.0;
  m.uav.recharge_s = 5.0;
  m.start = {0, 0};
  m.destination = {2, 2};
  m.power_stations = {{0, 2}};
  m.no_fly_cells = {{1, 1}};
  m.no_fly_zones = {geometry::NoFlyZone{{150.0, 100.0}, 20.0, 100.0}};
  m.obstacles = {geometry::Box{{140.0, 10.0, 0.0}, {160.0, 30.0, 30.0}}};
  m.radio.min_snr_db = 28.0;
  m.base_stations = {
      channel::BaseStation{"g1", channel::StationType::ground, {150.0, 50.0, 25.0}, 20.0}};
  return m;
}

inline Waypoint wp(double t_s, double x, double y, double z, double battery,
                   WaypointEvent e = WaypointEvent::none) {
  return Waypoint{t_s, Eigen::Vector3d(x, y, z), battery, e};
}

/// The valid full plan. Energy per segment = (length/10 + climb·0.05)/100:
///  0→1 climb 10 m: (1 + 0.5)/100 = 0.015, 1 s        → t 1,  b 0.985
///  1→2 100 m east: 10/100 = 0.1, 10 s                → t 11, b 0.885
///  2→3 100 m east: 0.1, 10 s                         → t 21, b 0.785 (recharge: leaves t 26, b 1)
///  3→4 climb 10 m: 0.015, 1 s                        → t 27, b 0.985
///  4→5 100 m north: 0.1, 10 s                        → t 37, b 0.885
///  5→6 100 m north: 0.1, 10 s                        → t 47, b 0.785
///  6→7 descend 20 m: 2/100 = 0.02 (no climb), 2 s    → t 49, b 0.765
/// Distance 10+100+100+10+100+100+20 = 440 m, energy 0.45, min battery 0.765, 1 recharge.
inline Plan small_plan() {
  Plan p;
  p.mission = "small";
  p.feasible = true;
  p.coarse_method = mission::CoarseMethod::exact;
  p.fine_method = mission::FineMethod::exact;
  p.seed = 7;
  p.route = {{{0, 0}, 1.0, false},
             {{0, 1}, 0.9, false},
             {{0, 2}, 0.8, true},
             {{1, 2}, 0.9, false},
             {{2, 2}, 0.8, false}};
  p.policy = {"RRD", "UXD", "UR*"};
  p.trajectory = {
      wp(0.0, 50, 50, 0, 1.0, WaypointEvent::takeoff),
      wp(1.0, 50, 50, 10, 0.985),
      wp(11.0, 150, 50, 10, 0.885),
      wp(21.0, 250, 50, 10, 0.785, WaypointEvent::recharge),
      wp(27.0, 250, 50, 20, 0.985),
      wp(37.0, 250, 150, 20, 0.885),
      wp(47.0, 250, 250, 20, 0.785),
      wp(49.0, 250, 250, 0, 0.765, WaypointEvent::land),
  };
  p.summary = {49.0, 440.0, 0.45, 0.765, 1, 4};
  return p;
}

/// The same route as a --coarse-only plan with the paper's accounting: each move costs
/// 100/(10·100) = 0.1; arrival batteries 1, 0.9, 0.8 (recharge), 0.9, 0.8. Summary: 4 moves,
/// 400 m, 40 s + one recharge stop of 5 s = 45 s, energy 0.4, min battery 0.8.
inline Plan small_coarse_plan() {
  Plan p = small_plan();
  p.coarse_only = true;
  p.trajectory.clear();
  p.summary = {45.0, 400.0, 0.4, 0.8, 1, 4};
  return p;
}

/// A two-UAV fleet plan (docs/fleet.md): "a" flies small_plan's trajectory; "b" starts at the
/// same pad 5 s later, waits 6 s on it (its pad is held [5, 11]) and hovers 4 s at a `wait`
/// waypoint before landing next to "a". Holds: a's start pad [0, 0], b's [5, 11], a's recharge
/// pad [21, 27] (recharge_s 5 plus 1 s on the pad), destinations to the makespan.
inline Plan small_fleet_plan() {
  const Plan one = small_plan();
  Plan p;
  p.mission = "small-fleet";
  p.feasible = true;
  p.coarse_method = mission::CoarseMethod::exact;
  p.fine_method = mission::FineMethod::exact;
  p.seed = 7;
  FleetMember a{"a", true, "", one.route, one.trajectory, one.summary};
  a.trajectory[3].wait_s = 1.0;
  for (std::size_t i = 4; i < a.trajectory.size(); ++i) a.trajectory[i].t_s += 1.0;
  a.summary.time_s = 50.0;
  FleetMember b;
  b.id = "b";
  b.feasible = true;
  b.route = {{{0, 0}, 1.0, false}, {{0, 1}, 0.9, false}};
  b.trajectory = {wp(5.0, 50, 50, 0, 1.0, WaypointEvent::takeoff), wp(12.0, 50, 50, 10, 0.985),
                  wp(22.0, 150, 50, 10, 0.885, WaypointEvent::wait),
                  wp(27.0, 150, 50, 0, 0.825, WaypointEvent::land)};
  b.trajectory[0].wait_s = 6.0;
  b.trajectory[2].wait_s = 4.0;
  b.summary = {27.0, 120.0, 0.175, 0.825, 0, 1};
  p.fleet = {a, b};
  p.fleet_summary = {50.0, 77.0, 11.0, 75.0, 2.0};
  p.pads = {{{0, 0}, 0, "a", 0.0, 0.0},
            {{0, 0}, 0, "b", 5.0, 11.0},
            {{0, 1}, 0, "b", 27.0, 50.0},
            {{0, 2}, 0, "a", 21.0, 27.0},
            {{2, 2}, 0, "a", 50.0, 50.0}};
  p.notes = {"lower bound: the sum of single-UAV optima, pads ignored"};
  return p;
}

}  // namespace uavplan::plan::testing
