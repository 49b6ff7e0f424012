// planner/fleet — several UAVs sharing power stations (SPEC "Several UAVs sharing power
// stations", docs/fleet.md), on top of the single-UAV stages:
//  1. the fine world once; per UAV its hub fields and its coarse map (planner/macro_costs);
//  2. coarse: conflict-based search over pad holds (coarse/fleet.hpp), optimal for the coarse
//     model in ticks of FleetOptions::tick_s, or prioritized planning past the node limit;
//  3. fine: every UAV's route refined, smoothed and stitched as the single planner does (a
//     failed refinement closes the move, a battery overrun raises the leg's costs, and the
//     coarse search runs again);
//  4. waits: UAV by UAV (in the coarse schedule's order of arrival), the least ground waits on
//     the pad before each take-off and after each recharge such that no pad holds more UAVs than
//     it has and every two airborne UAVs keep uav.separation_m (closest approach of two straight
//     segments in time, exact). Waiting on a pad is free, so with ground waits only the battery
//     of every waypoint stays what the single-UAV accounting gives;
//  5. only when ground waits cannot schedule the fleet: the same with, per leg that ground waits
//     cannot clear, the least hover (a `wait` waypoint in the air, mission::hover_energy) at one
//     waypoint of the leg, the battery re-checked against min_battery;
//  6. a conflict neither resolves goes back to the coarse level as an air constraint
//     (coarse::AirConstraint) on one of the two UAVs — both branches, breadth first, at most
//     FleetOptions::max_feedback_rounds coarse re-solves — and stages 3–5 run again.
// Not proven optimal at the fine level: the plan's notes say what is guaranteed.
// Units: seconds, metres, full batteries.
#pragma once

#include <cstdint>

#include "coarse/fleet.hpp"
#include "mission/mission.hpp"
#include "planner/planner.hpp"

namespace uavplan::planner {

/// How a fleet is planned (defaults: docs/fleet.md).
struct FleetOptions {
  double tick_s{10.0};            ///< coarse time quantum of holds and waits
  std::int64_t max_nodes{20000};  ///< CBS nodes before the prioritized fallback
  coarse::FleetObjective objective{coarse::FleetObjective::sum_of_arrivals};
  double max_wait_s{7200.0};  ///< longest ground wait the fine level tries at one pad
  /// Hover waits at the fine level when ground waits cannot schedule the fleet.
  bool hover_waits{true};
  double max_hover_s{600.0};  ///< longest hover at one waypoint (the battery bounds it too)
  /// Coarse re-solves under air constraints fed back from unresolved fine conflicts (0: none).
  int max_feedback_rounds{4};
};

/// Counters of one fleet plan (bench, notes).
struct FleetStats {
  coarse::FleetStats coarse;
  double coarse_sum_s{0.0};          ///< the coarse schedule's sum of arrivals (tick model)
  double coarse_lower_bound_s{0.0};  ///< the coarse single-UAV optima, summed (tick model)
  int fine_conflicts_resolved{0};    ///< pad or separation conflicts the waits removed
  int hover_waits{0};                ///< hover waits the fine level added
  int feedback_rounds{0};            ///< coarse re-solves under fed-back air constraints
  int coarse_replans{0};
};

struct FleetPlannerResult {
  plan::Plan plan;  ///< a fleet plan (plan.fleet, fleet_summary, pads, notes)
  FleetStats stats;
  std::vector<std::string> notes;  ///< the planner's notes (cells made no-fly, ...)
};

/// Plans a mission with a `fleet`. Infeasible fleets come back with plan.feasible = false and a
/// reason naming the UAV; misuse (no fleet, a mid-air start) throws std::invalid_argument.
FleetPlannerResult plan_fleet(const mission::Mission& m, const PlannerOptions& options,
                              const FleetOptions& fleet = {});

}  // namespace uavplan::planner
