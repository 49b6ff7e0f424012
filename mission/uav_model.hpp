// mission/uav_model — the UAV's parameters and its energy and time model (SPEC "Models the plan
// must honour"), in one place for every layer that plans: the fine MDP's move costs, the
// smoother's objective, the planner's hub fields, stitching and battery feedback, re-planning's
// interpolated state and the CLI's battery range all call these functions.
//
// The default model (linear in distance, the paper's §II "10 min of flight on a full battery"):
//   energy of flying length_m and climbing climb_m = (length_m / speed_mps + climb_m ·
//   climb_s_per_m) / endurance_s, in full batteries; climb_m is the height gained (descending
//   costs only its length); time = length_m / speed_mps (climbing costs energy, not time).
// Take-off and landing are the vertical segments between the ground and the first altitude.
// SPEC's --coarse-only accounting charges every macro move cell_m / (speed_mps · endurance_s).
//
// Every function takes the UavParams and dispatches on uav.energy_model: the rotary-wing model
// (Zeng, Xu & Zhang 2019, eq. 12) replaces the linear one without changing a caller. The
// independent verifier (plan/verify.cpp) keeps its own implementation on purpose; its tests
// compare the two. Units: metres, seconds, full batteries.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>

namespace uavplan::mission {

/// Which energy model a UAV flies under (mission `uav.energy_model`).
enum class EnergyModel {
  linear,       ///< SPEC's model above (the paper's 10 min of flight): the default
  rotary_wing,  ///< Zeng, Xu & Zhang, IEEE TWC 2019, eq. (12), with m·g·Δh for climbing
};

/// Rotary-wing propulsion parameters: Zeng, Xu & Zhang, "Energy Minimization for Wireless
/// Communication With Rotary-Wing UAV", IEEE TWC 2019, Table I (their 20 N UAV: 2.04 kg).
/// battery_wh is ours (no value in the paper): a 89.2 Wh pack, a DJI Phantom 4's.
struct RotaryWingParams {
  double blade_profile_power_w{79.86};     ///< P0
  double induced_power_w{88.63};           ///< Pi
  double tip_speed_mps{120.0};             ///< U_tip
  double mean_induced_velocity_mps{4.03};  ///< v0, in hover
  double fuselage_drag_ratio{0.6};         ///< d0
  double air_density_kg_m3{1.225};         ///< ρ
  double rotor_solidity{0.05};             ///< s
  double rotor_disc_area_m2{0.503};        ///< A
  double mass_kg{2.04};                    ///< climbing pays m·g·Δh
  double battery_wh{89.2};                 ///< a full battery
  friend bool operator==(const RotaryWingParams&, const RotaryWingParams&) = default;
};

inline constexpr double kGravityMps2 = 9.80665;

/// Zeng et al. eq. (12): the propulsion power at level speed V (m/s), in watts:
/// P0·(1 + 3V²/U_tip²) + Pi·(sqrt(1 + V⁴/(4v0⁴)) − V²/(2v0²))^½ + ½·d0·ρ·s·A·V³.
/// P(0) = P0 + Pi (hovering).
inline double propulsion_power_w(const RotaryWingParams& r, double speed_mps) {
  const double v2 = speed_mps * speed_mps;
  const double v02 = r.mean_induced_velocity_mps * r.mean_induced_velocity_mps;
  const double blade =
      r.blade_profile_power_w * (1.0 + 3.0 * v2 / (r.tip_speed_mps * r.tip_speed_mps));
  const double induced = r.induced_power_w *
                         std::sqrt(std::sqrt(1.0 + v2 * v2 / (4.0 * v02 * v02)) - v2 / (2.0 * v02));
  const double parasite = 0.5 * r.fuselage_drag_ratio * r.air_density_kg_m3 * r.rotor_solidity *
                          r.rotor_disc_area_m2 * v2 * speed_mps;
  return blade + induced + parasite;
}

/// UAV energy and motion parameters (SPEC mission `uav`).
struct UavParams {
  double speed_mps{800.0 / 60.0};  ///< paper §II: 800 m/min
  double endurance_s{600.0};       ///< paper §II: 10 min of flight on a full battery
  double min_battery{0.0};         ///< paper eq. 4: e ≥ e_min
  double climb_s_per_m{0.05};      ///< extra energy (seconds of flight) per metre climbed
  double safety_radius_m{2.0};     ///< clearance to obstacles
  double recharge_s{0.0};          ///< paper: recharge time ignored
  EnergyModel energy_model{EnergyModel::linear};
  RotaryWingParams rotary_wing{};  ///< used when energy_model is rotary_wing
  /// SPEC uav.land_to_recharge: every recharge on the ground at the pad (z = 0), reached by a
  /// descent from the first altitude and left by a climb to it, both paid by the energy model.
  bool land_to_recharge{false};
  /// SPEC uav.separation_m: the least distance between two airborne UAVs of a fleet.
  double separation_m{30.0};
  friend bool operator==(const UavParams&, const UavParams&) = default;
};

/// Energy of hovering wait_s seconds in place (SPEC `wait` waypoints), in full batteries:
/// wait_s / endurance_s (linear), P(0) · wait_s / (battery_wh · 3600) (rotary_wing).
inline double hover_energy(const UavParams& uav, double wait_s) {
  if (uav.energy_model == EnergyModel::rotary_wing) {
    return propulsion_power_w(uav.rotary_wing, 0.0) * wait_s /
           (uav.rotary_wing.battery_wh * 3600.0);
  }
  return wait_s / uav.endurance_s;
}

/// Tolerance on battery comparisons, in full batteries: energies are sums of floating point
/// values (0.1 is not exact in binary), so "battery ≥ min_battery" is tested as battery ≥
/// min_battery − kBatteryTolerance. 1e-9 of a battery is ~0.6 µs of flight with the paper's
/// values. The coarse layer (a leaf that cannot see this header) uses the same value as
/// coarse::kBatteryTol; the planner checks that they agree.
inline constexpr double kBatteryTolerance = 1e-9;

/// Energy of flying length_m with climb_m of height gained, in full batteries.
/// linear (SPEC): (length_m / speed_mps + climb_m · climb_s_per_m) / endurance_s.
/// rotary_wing: (P(speed_mps) · length_m / speed_mps + m·g·climb_m) / (battery_wh · 3600): the
/// segment flown at cruise speed, climbing paying the potential energy on top (vertical
/// segments, take-off and landing included, are costed the same way; endurance_s and
/// climb_s_per_m are not used).
inline double flight_energy(const UavParams& uav, double length_m, double climb_m) {
  if (uav.energy_model == EnergyModel::rotary_wing) {
    const RotaryWingParams& r = uav.rotary_wing;
    const double joules = propulsion_power_w(r, uav.speed_mps) * length_m / uav.speed_mps +
                          r.mass_kg * kGravityMps2 * climb_m;
    return joules / (r.battery_wh * 3600.0);
  }
  return (length_m / uav.speed_mps + climb_m * uav.climb_s_per_m) / uav.endurance_s;
}

/// The level speed that flies farthest on a battery under rotary_wing: argmin P(V)/V over
/// (0, 100] m/s, by golden-section search on the unimodal energy per metre (18.3 m/s with Zeng et
/// al.'s Table I). For validate's summary: the planner flies at speed_mps.
inline double max_range_speed_mps(const RotaryWingParams& r) {
  const auto per_metre = [&r](double v) { return propulsion_power_w(r, v) / v; };
  double lo = 0.1, hi = 100.0;
  const double phi = (std::sqrt(5.0) - 1.0) / 2.0;
  double a = hi - phi * (hi - lo), b = lo + phi * (hi - lo);
  double fa = per_metre(a), fb = per_metre(b);
  for (int i = 0; i < 200 && hi - lo > 1e-9; ++i) {
    if (fa < fb) {
      hi = b;
      b = a;
      fb = fa;
      a = hi - phi * (hi - lo);
      fa = per_metre(a);
    } else {
      lo = a;
      a = b;
      fa = fb;
      b = lo + phi * (hi - lo);
      fb = per_metre(b);
    }
  }
  return 0.5 * (lo + hi);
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
  if (uav.energy_model == EnergyModel::rotary_wing) return flight_energy(uav, cell_m, 0.0);
  return cell_m / (uav.speed_mps * uav.endurance_s);
}

/// The seconds of level cruise a full battery holds: endurance_s (linear), battery_wh · 3600 /
/// P(speed_mps) (rotary_wing). The coarse leaf charges a macro move cell_m / (speed_mps · this).
inline double cruise_endurance_s(const UavParams& uav) {
  if (uav.energy_model == EnergyModel::rotary_wing) {
    return uav.rotary_wing.battery_wh * 3600.0 / propulsion_power_w(uav.rotary_wing, uav.speed_mps);
  }
  return uav.endurance_s;
}
/// Time of one macro move in the same accounting: cell_m / speed_mps.
inline double macro_move_time_s(const UavParams& uav, double cell_m) {
  return flight_time_s(uav, cell_m);
}

/// Level distance a full battery flies down to min_battery: (1 − min_battery) · speed_mps ·
/// endurance_s metres.
inline double battery_range_m(const UavParams& uav) {
  return (1.0 - uav.min_battery) * uav.speed_mps * cruise_endurance_s(uav);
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
