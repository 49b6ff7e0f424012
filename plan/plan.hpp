// plan — the plan as typed values (SPEC "Plan file"): the coarse route with its battery estimate
// and recharge stops, the policy map, the fine 3D trajectory and the summary. JSON I/O and the
// independent verifier sit beside it in this folder; neither can see the planner.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "geometry/grid.hpp"
#include "mission/mission.hpp"

namespace uavplan::plan {

/// One macro cell of the coarse route: battery on arrival (before any recharge there).
struct RouteStep {
  geometry::MacroCell cell;
  double battery{1.0};
  bool recharge{false};
  friend bool operator==(const RouteStep&, const RouteStep&) = default;
};

/// SPEC waypoint events; `wait` is a fleet's hover in place (docs/fleet.md).
enum class WaypointEvent { none, takeoff, recharge, land, wait };
const char* to_string(WaypointEvent e);  ///< "" for none
/// The event of a SPEC name ("takeoff", "recharge", "land", "wait"); std::nullopt for anything
/// else.
std::optional<WaypointEvent> waypoint_event_from_string(const std::string& s);

/// One waypoint of the trajectory; t_s and battery on arrival (before any recharge there).
struct Waypoint {
  double t_s{0.0};
  Eigen::Vector3d position_m{0.0, 0.0, 0.0};
  double battery{1.0};
  WaypointEvent event{WaypointEvent::none};
  /// Fleets (docs/fleet.md): seconds the UAV stays at the waypoint before it leaves, on top of
  /// recharge_s at a recharge. At a `wait` waypoint it hovers (hover energy, mission::
  /// hover_energy); at a `takeoff` or `recharge` waypoint it waits on its pad (free: the pad
  /// keeps the battery full). 0 everywhere in a one-UAV plan (and then not written).
  double wait_s{0.0};
  friend bool operator==(const Waypoint& a, const Waypoint& b) {
    return a.t_s == b.t_s && a.position_m == b.position_m && a.battery == b.battery &&
           a.event == b.event && a.wait_s == b.wait_s;
  }
};

/// SPEC `summary`.
struct PlanSummary {
  double time_s{0.0};
  double distance_m{0.0};
  double energy{0.0};  ///< total energy drawn, in full batteries
  double min_battery{1.0};
  int recharges{0};
  int coarse_steps{0};  ///< macro moves on the route
  friend bool operator==(const PlanSummary&, const PlanSummary&) = default;
};

/// One UAV of a fleet plan (SPEC plan `fleet`): its own coarse route, trajectory and summary, as
/// a one-UAV plan has them.
struct FleetMember {
  std::string id;
  bool feasible{false};
  std::string reason;  ///< set when !feasible: what blocks this UAV
  std::vector<RouteStep> route;
  std::vector<Waypoint> trajectory;  ///< empty in a coarse-only plan
  PlanSummary summary;
  friend bool operator==(const FleetMember&, const FleetMember&) = default;
};

/// SPEC fleet plan top-level `summary`, plus the lower bound the planner proves and the gap.
struct FleetSummary {
  double makespan_s{0.0};     ///< last arrival at a destination
  double sum_time_s{0.0};     ///< sum of the UAVs' arrival times (the objective)
  double wait_s{0.0};         ///< all wait_s of all UAVs (hover and on the pad)
  double lower_bound_s{0.0};  ///< sum of each UAV's single-UAV optimum, pads ignored
  double gap_s{0.0};          ///< sum_time_s − lower_bound_s
  friend bool operator==(const FleetSummary&, const FleetSummary&) = default;
};

/// SPEC plan `pads`: one hold of one pad by one UAV, from its arrival on the pad to its
/// departure (docs/fleet.md: takeoff, recharge and land waypoints hold pads; a destination pad
/// is held to the fleet's makespan, the UAV stays there).
struct PadHold {
  geometry::MacroCell cell;
  int pad{0};  ///< 0-based pad of the station
  std::string uav;
  double from_s{0.0};
  double to_s{0.0};
  friend bool operator==(const PadHold&, const PadHold&) = default;
};

/// A whole plan. coarse_only plans carry no trajectory (SPEC `--coarse-only`).
struct Plan {
  std::string mission;
  bool feasible{false};
  std::string reason;  ///< set when !feasible: a sentence naming what blocks the mission
  mission::CoarseMethod coarse_method{mission::CoarseMethod::energy};  ///< SPEC `coarse.method`
  mission::FineMethod fine_method{mission::FineMethod::q};             ///< SPEC `fine.method`
  std::uint64_t seed{1};
  bool coarse_only{false};
  std::vector<RouteStep> route;
  std::vector<std::string> policy;  ///< one string per row: U D L R, X no-fly, * destination
  std::vector<Waypoint> trajectory;
  PlanSummary summary;
  /// A fleet plan (SPEC "Several UAVs"): one member per UAV, in mission order; then route,
  /// policy, trajectory and summary above are unused and fleet_summary, pads and notes hold the
  /// fleet's. Empty for a one-UAV plan.
  std::vector<FleetMember> fleet;
  FleetSummary fleet_summary;
  std::vector<PadHold> pads;       ///< by cell, pad, from_s
  std::vector<std::string> notes;  ///< fleet plans: guarantees, fallbacks, conflicts resolved
  bool is_fleet() const { return !fleet.empty(); }
  /// Exact equality of every field (doubles with ==, no tolerance): what a JSON round trip keeps.
  friend bool operator==(const Plan&, const Plan&) = default;
};

}  // namespace uavplan::plan
