// plan/detail/fleet_checks — the verifier's own checks of SPEC "Several UAVs sharing power
// stations", on small value types that know nothing of the planner or of the plan's fleet
// fields: the exact closest approach of two UAVs flying straight at constant velocity (no
// sampling), the airborne part of a motion, a UAV's timeline of motions from its waypoints, the
// pad holds derived from that timeline, the sweep that finds instants at which a station holds
// more UAVs than it has pads, and the hover energy of a `wait` waypoint.
// Units: metres, seconds, full batteries; world frame.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "geometry/grid.hpp"
#include "mission/uav_model.hpp"

namespace uavplan::plan::detail {

/// A straight motion at constant velocity: at a at t0_s, at b at t1_s (t0_s ≤ t1_s). a == b is
/// hovering (or standing on the ground). t0_s == t1_s with a ≠ b is a jump: at that one instant
/// the UAV is taken to be at both ends (the conservative reading; verify reports the time error
/// separately).
struct Motion {
  Eigen::Vector3d a{0, 0, 0}, b{0, 0, 0};
  double t0_s{0.0}, t1_s{0.0};
  bool on_pad{false};                    ///< a stay that holds a pad: on the station, not airborne
  Eigen::Vector3d at(double t_s) const;  ///< position at t_s (clamped to [t0_s, t1_s])
};

/// Where two motions come closest.
struct Approach2 {
  double distance_m{0.0};
  double t_s{0.0};
};

/// Exact least distance between two motions over their common time interval
/// [max(t0), min(t1)] — the minimum of |Δ(t)|², a quadratic in t, at its vertex or an end of the
/// interval — and when. std::nullopt when the intervals do not meet; intervals that only touch
/// give the distance at that instant.
std::optional<Approach2> closest_approach(const Motion& p, const Motion& q);

/// The part of m at z > ground_m (the UAV is airborne there; at or below it stands on the
/// ground), as a motion over the closure of that time interval; std::nullopt when m never
/// leaves the ground. z is linear in t, so the airborne part is one interval.
std::optional<Motion> airborne_part(const Motion& m, double ground_m);

/// Whether a waypoint holds a pad (docs/fleet.md "Pads"): a take-off or a recharge from arrival
/// to departure, a landing from arrival to the end of the mission (the UAV stays there).
enum class Hold { none, until_leave, until_end };

/// A waypoint as the fleet checks see it: where, when the UAV arrives and when it leaves (after
/// a recharge and any wait there), and the pad it holds.
struct TimedWaypoint {
  Eigen::Vector3d p_m{0, 0, 0};
  double arrive_s{0.0};
  double leave_s{0.0};
  Hold hold{Hold::none};
};

/// The motions of one UAV in time order: a stay at every waypoint it stays at
/// (leave_s > arrive_s; on_pad when the waypoint holds a pad) and the straight flight from each
/// waypoint's departure to the next one's arrival.
std::vector<Motion> timeline(std::span<const TimedWaypoint> w);

/// One UAV on one station's pads, from its arrival on the pad to its departure.
struct HoldInterval {
  int uav{0};
  geometry::MacroCell cell;
  double from_s{0.0};
  double to_s{0.0};  ///< may be +inf (held for good)
};

/// The holds of one UAV derived from its waypoints: one per waypoint that holds a pad, in the
/// macro cell holding the waypoint (cell_of; a waypoint outside the area holds nothing: it is
/// reported by the single-plan checks), [arrive_s, leave_s] or [arrive_s, end_s] for a landing.
/// Flying over a pad holds nothing.
std::vector<HoldInterval> pad_holds(
    int uav, std::span<const TimedWaypoint> w,
    const std::function<std::optional<geometry::MacroCell>(const Eigen::Vector3d&)>& cell_of,
    double end_s);

/// A period in which a station holds more UAVs than it has pads.
struct Overbooking {
  geometry::MacroCell cell;
  double from_s{0.0}, to_s{0.0};  ///< the period (to_s may be +inf)
  int holders{0};                 ///< the largest number of UAVs at once in the period
  int pads{0};
  std::vector<int> uavs;  ///< every UAV on the station in the period, sorted
};

/// Sweeps the holds of every station in time: a hold counts on [from_s, to_s), so a UAV may
/// arrive the instant another leaves; overlaps no longer than tol_s are not counted (times
/// carry the plan's rounding). pads(cell) is the station's pad count. Sorted by cell, then time.
std::vector<Overbooking> overbookings(std::span<const HoldInterval> holds,
                                      const std::function<int(const geometry::MacroCell&)>& pads,
                                      double tol_s);

/// The energy of hovering wait_s seconds, in full batteries: wait_s / endurance_s (linear
/// model; flying endurance_s empties a battery, and SPEC counts a hover the same), or
/// P(0)·wait_s / battery (rotary-wing: Zeng et al. eq. 12 at V = 0).
double hover_energy(const mission::UavParams& uav, double wait_s);

/// The energy of a wait: 0 on a pad (at a take-off or recharge waypoint: the UAV stands on the
/// station, and after a recharge the pad keeps the battery full), hover_energy elsewhere (a
/// `wait` waypoint hovers in the air). docs/fleet.md "Waits".
double wait_energy(const mission::UavParams& uav, bool on_pad, double wait_s);

inline constexpr double kForever = std::numeric_limits<double>::infinity();

}  // namespace uavplan::plan::detail
