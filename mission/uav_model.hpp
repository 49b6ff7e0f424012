// mission/uav_model — the UAV's parameters and its energy and time model (SPEC "Models the plan
// must honour"), in one place for every layer that plans: the fine MDP's move costs, the
// smoother's objective, the planner's hub fields, stitching and battery feedback, re-planning's
// interpolated state and the CLI's battery range all call these functions.
//
// The model (linear in distance, the paper's §II "10 min of flight on a full battery"):
//   energy of flying length_m and climbing climb_m = (length_m / speed_mps + climb_m ·
//   climb_s_per_m) / endurance_s, in full batteries; climb_m is the height gained (descending
//   costs only its length); time = length_m / speed_mps (climbing costs energy, not time).
// Take-off and landing are the vertical segments between the ground and the first altitude.
// SPEC's --coarse-only accounting charges every macro move cell_m / (speed_mps · endurance_s).
//
// Every function takes the UavParams, so that another energy model (a field of UavParams that
// these functions dispatch on) can replace the linear one without changing a caller. The
// independent verifier (plan/verify.cpp) keeps its own implementation on purpose; its tests
// compare the two. Units: metres, seconds, full batteries.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>

namespace uavplan::mission {

/// UAV energy and motion parameters (SPEC mission `uav`).
struct UavParams {
  double speed_mps{800.0 / 60.0};  ///< paper §II: 800 m/min
  double endurance_s{600.0};       ///< paper §II: 10 min of flight on a full battery
  double min_battery{0.0};         ///< paper eq. 4: e ≥ e_min
  double climb_s_per_m{0.05};      ///< extra energy (seconds of flight) per metre climbed
  double safety_radius_m{2.0};     ///< clearance to obstacles
  double recharge_s{0.0};          ///< paper: recharge time ignored
};

/// Tolerance on battery comparisons, in full batteries: energies are sums of floating point
/// values (0.1 is not exact in binary), so "battery ≥ min_battery" is tested as battery ≥
/// min_battery − kBatteryTolerance. 1e-9 of a battery is ~0.6 µs of flight with the paper's
/// values. The coarse layer (a leaf that cannot see this header) uses the same value as
/// coarse::kBatteryTol; the planner checks that they agree.
inline constexpr double kBatteryTolerance = 1e-9;

/// Energy of flying length_m with climb_m of height gained (SPEC):
/// (length_m / speed_mps + climb_m · climb_s_per_m) / endurance_s.
inline double flight_energy(const UavParams& uav, double length_m, double climb_m) {
  return (length_m / uav.speed_mps + climb_m * uav.climb_s_per_m) / uav.endurance_s;
}

/// Time of flying length_m: length_m / speed_mps (climbing costs energy, not time).
inline double flight_time_s(const UavParams& uav, double length_m) {
  return length_m / uav.speed_mps;
}

/// SPEC energy of the straight segment a → b (climb = height gained).
inline double segment_energy(const UavParams& uav, const Eigen::Vector3d& a_m,
                             const Eigen::Vector3d& b_m) {
  const double length_m = (b_m - a_m).norm();
  const double climb_m = std::max(0.0, b_m.z() - a_m.z());
  return flight_energy(uav, length_m, climb_m);
}

/// SPEC time of the straight segment a → b.
inline double segment_time_s(const UavParams& uav, const Eigen::Vector3d& a_m,
                             const Eigen::Vector3d& b_m) {
  return flight_time_s(uav, (b_m - a_m).norm());
}

/// Take-off: the vertical segment from the ground (z = 0) up to altitude_m (the first altitude
/// level, SPEC event `takeoff`), climbing all of it.
inline double takeoff_energy(const UavParams& uav, double altitude_m) {
  return flight_energy(uav, altitude_m, altitude_m);
}
inline double takeoff_time_s(const UavParams& uav, double altitude_m) {
  return flight_time_s(uav, altitude_m);
}

/// Landing: the vertical segment from altitude_m down to the ground (SPEC event `land`).
inline double landing_energy(const UavParams& uav, double altitude_m) {
  return flight_energy(uav, altitude_m, 0.0);
}
inline double landing_time_s(const UavParams& uav, double altitude_m) {
  return flight_time_s(uav, altitude_m);
}

/// SPEC --coarse-only accounting: one macro move (centre to centre, level) costs
/// cell_m / (speed_mps · endurance_s) of a battery (0.1 with the paper's values), spelled as
/// SPEC writes it (flight_energy(cell_m, 0) is the same quantity but may round differently in
/// the last bit).
inline double macro_move_energy(const UavParams& uav, double cell_m) {
  return cell_m / (uav.speed_mps * uav.endurance_s);
}
/// Time of one macro move in the same accounting: cell_m / speed_mps.
inline double macro_move_time_s(const UavParams& uav, double cell_m) {
  return flight_time_s(uav, cell_m);
}

/// Level distance a full battery flies down to min_battery: (1 − min_battery) · speed_mps ·
/// endurance_s metres.
inline double battery_range_m(const UavParams& uav) {
  return (1.0 - uav.min_battery) * uav.speed_mps * uav.endurance_s;
}
/// The same range in macro cells of cell_m.
inline double battery_range_cells(const UavParams& uav, double cell_m) {
  return battery_range_m(uav) / cell_m;
}
/// Macro moves a full charge pays for in the --coarse-only accounting: the largest k with
/// k · macro_move_energy ≤ 1 − min_battery + kBatteryTolerance, the coarse level's rule (the
/// tolerance absorbs the rounding of 800/60 · 600 / 800, exactly 10, without turning 9.99975
/// into 10). Capped at the largest int.
inline int battery_range_moves(const UavParams& uav, double cell_m) {
  const double moves =
      battery_range_cells(uav, cell_m) + kBatteryTolerance / macro_move_energy(uav, cell_m);
  return static_cast<int>(
      std::floor(std::min(moves, static_cast<double>(std::numeric_limits<int>::max()))));
}

}  // namespace uavplan::mission
