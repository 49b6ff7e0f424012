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

/// SPEC waypoint events.
enum class WaypointEvent { none, takeoff, recharge, land };
const char* to_string(WaypointEvent e);  ///< "" for none
/// The event of a SPEC name ("takeoff", "recharge", "land"); std::nullopt for anything else.
std::optional<WaypointEvent> waypoint_event_from_string(const std::string& s);

/// One waypoint of the trajectory; t_s and battery on arrival (before any recharge there).
struct Waypoint {
  double t_s{0.0};
  Eigen::Vector3d position_m{0.0, 0.0, 0.0};
  double battery{1.0};
  WaypointEvent event{WaypointEvent::none};
  friend bool operator==(const Waypoint& a, const Waypoint& b) {
    return a.t_s == b.t_s && a.position_m == b.position_m && a.battery == b.battery &&
           a.event == b.event;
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
  /// Exact equality of every field (doubles with ==, no tolerance): what a JSON round trip keeps.
  friend bool operator==(const Plan&, const Plan&) = default;
};

}  // namespace uavplan::plan
