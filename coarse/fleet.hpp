// coarse/fleet — several UAVs on the coarse level, sharing the pads of power stations (SPEC
// "Several UAVs sharing power stations", docs/fleet.md): conflict-based search (Sharon, Stern,
// Felner & Sturtevant, "Conflict-based search for optimal multi-agent pathfinding", AIJ 2015)
// whose low level is an exact single-UAV search over (cell, battery, time).
//
// The model, in whole ticks of tick_s seconds (a move lasts ceil(time_s / tick_s) ticks, a
// recharge ceil(recharge_s / tick_s), a UAV is on its start pad from ceil(depart_s / tick_s)):
//  - a UAV is either airborne at a cell (it may hover one tick at a time, paying hover energy)
//    or on a pad of a station cell (waiting there is free; after the recharge ticks its battery
//    is 1). It holds the pad from the tick it takes it to the tick it leaves: [from, to).
//  - on its destination it lands and holds that pad for ever ([arrival, ∞)).
//  - at every tick, the holds of a cell never outnumber its pads.
// Objective: least sum of arrival ticks (or least makespan). CBS branches on an overloaded
// (cell, tick): for pads + 1 of the UAVs holding then, one child each forbids that UAV to hold
// the cell's pad during that tick — complete and optimal for this model whichever overloaded
// (cell, tick) is taken. The tick taken is the last one of the run, from an overload's first
// tick, during which all those UAVs keep holding the cell (a UAV pushed out of it then skips
// the whole overlap at once); in a 1-pad conflict with a UAV landed there (its destination,
// held for ever) the other UAV's child forbids the pad from that tick on for ever (if the
// landed UAV holds it then, it holds it for ever: target reasoning, Li et al., ICAPS 2020).
// The conflict is the first cardinal one (every child dearer) of the first four, else the
// first; a child of equal cost with fewer overloads replaces its parent's path instead of
// branching (bypass, Boyarski et al., IJCAI 2015). The low level is a label-setting search
// over the time-expanded (cell, mode) graph keeping, per tick and state, the fullest battery
// (exact: every transition is monotone in the battery). With a node limit reached, the search
// falls back to prioritized planning (UAVs in the order of their single-UAV optima, each
// around the pads the earlier ones hold), which is sound but neither complete nor optimal; the
// result says so.
//
// Leaf module: plain C++20. Units: seconds, ticks, full batteries.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "coarse/macro_map.hpp"

namespace uavplan::coarse {

/// One UAV's coarse question: its own map (kinds, costs, its start and destination, recharge_s,
/// min_battery) and its earliest departure.
struct FleetAgent {
  MacroMap map;
  double depart_s{0.0};
};

enum class FleetObjective { sum_of_arrivals, makespan };

/// A forbidden stretch of air for one UAV, fed back by the fine level when two UAVs meet in the
/// air there and no wait resolves it (docs/fleet.md): the UAV must not be airborne at `cell`
/// during ticks [from_tick, to_tick) — no air state there at those ticks (arriving, hovering,
/// or about to take its pad) and no departure from the cell (air or pad) at those ticks. Waiting
/// on the cell's pad through the window is allowed (on a pad a UAV is not airborne).
struct AirConstraint {
  int cell{0};
  int from_tick{0};
  int to_tick{0};
  friend bool operator==(const AirConstraint&, const AirConstraint&) = default;
};

/// The fleet's question.
struct FleetProblem {
  std::vector<FleetAgent> agents;
  /// Pads per cell (row-major index, every map has the same grid); 0 where no UAV may stop.
  std::vector<int> pads;
  double tick_s{60.0};                     ///< the time quantum of waits and holds
  double hover_energy_per_s{1.0 / 600.0};  ///< battery a second of hover costs
  FleetObjective objective{FleetObjective::sum_of_arrivals};
  std::int64_t max_nodes{20000};  ///< CBS nodes before the prioritized fallback
  /// Ticks the low level looks ahead beyond the latest constraint (bounds its search).
  int horizon_slack_ticks{0};  ///< 0 = auto (4 × the UAV's free duration + recharges + 64)
  /// Per UAV (empty, or one list per agent): air constraints every low-level search of that UAV
  /// respects, at the root of CBS as in every node (its lower bound is then the constrained one).
  std::vector<std::vector<AirConstraint>> air;
};

/// One stop of a UAV's schedule: the cell it reaches and what it does there.
struct FleetStop {
  Cell cell;
  int arrive_tick{0};
  int leave_tick{0};     ///< == arrive_tick when it flies straight on (destination: arrival)
  double battery{1.0};   ///< on arrival (before any recharge there)
  int hold_from{-1};     ///< pad hold [hold_from, hold_to) in ticks; -1 when none
  int hold_to{-1};       ///< kForever at the destination
  int hover_before{0};   ///< ticks hovered at the cell before taking its pad (or leaving)
  int hover_after{0};    ///< ticks hovered after leaving its pad, before flying on
  bool recharge{false};  ///< the battery was refilled here
  /// Holds [from, to) at this cell before [hold_from, hold_to), in time order: the UAV left the
  /// pad to hover (dodging a tick another UAV holds) and took it again.
  std::vector<std::pair<int, int>> earlier_holds;
};
inline constexpr int kForever = std::numeric_limits<int>::max();

/// Calls f(from, to) for every non-empty pad hold of a stop, earliest first.
template <class F>
void for_each_hold(const FleetStop& s, F&& f) {
  for (const auto& [from, to] : s.earlier_holds) {
    if (to > from) f(from, to);
  }
  if (s.hold_from >= 0 && s.hold_to > s.hold_from) f(s.hold_from, s.hold_to);
}

/// One UAV's answer.
struct FleetPath {
  bool feasible{false};
  std::string reason;
  std::vector<FleetStop> stops;  ///< start … destination
  int arrival_tick{0};
  /// Ticks spent waiting: on the pad beyond `recharge_ticks` at a recharge (all of it at the
  /// start and at a stop without recharge) plus every hover tick.
  int wait_ticks(int recharge_ticks) const;
  int hover_ticks() const;  ///< hover ticks only
};

struct FleetStats {
  std::int64_t cbs_nodes{0};        ///< expanded (a bypass counts as a new node)
  std::int64_t cbs_generated{0};    ///< added to the search tree (children and bypasses)
  std::int64_t low_level_calls{0};  ///< single-UAV searches, with those that classify conflicts
  int conflicts_resolved{0};        ///< branchings and bypasses on the way to the answer
  std::int64_t bypasses{0};         ///< expansions that adopted a child's path instead of branching
  bool optimal{false};              ///< CBS finished: optimal for the model
  bool fallback{false};             ///< prioritized planning after the node limit
};

struct FleetResult {
  bool feasible{false};
  std::string reason;     ///< names the UAV (agent index) and what blocks it
  int blocked_agent{-1};  ///< the UAV the reason is about (-1: the fleet as a whole)
  std::vector<FleetPath> paths;
  std::vector<int> lower_bound_ticks;  ///< per UAV: its arrival alone (pads ignored)
  int sum_ticks{0};
  int makespan_ticks{0};
  FleetStats stats;
};

/// A forbidden pad hold for one UAV: it must not hold `cell`'s pad during [tick, tick + 1).
struct PadConstraint {
  int cell{0};
  int tick{0};
  friend bool operator==(const PadConstraint&, const PadConstraint&) = default;
};

/// The low level: UAV `agent`'s earliest arrival under `constraints` (and `full_from`: per cell,
/// the tick from which it is blocked for ever, kForever for none; empty = none). Exact for the
/// model above.
FleetPath plan_fleet_agent(const FleetProblem& p, std::size_t agent,
                           const std::vector<PadConstraint>& constraints,
                           const std::vector<int>& full_from = {});

/// CBS over the whole fleet. Throws std::invalid_argument for an empty fleet, maps of different
/// sizes, pads of the wrong size, or tick_s ≤ 0.
FleetResult solve_fleet(const FleetProblem& p);

/// The first overloaded (cell, tick) of a set of paths and the UAVs holding the cell then;
/// `found` is false when the paths respect every pad count. For tests and the planner.
struct PadConflict {
  bool found{false};
  int cell{0};
  int tick{0};
  std::vector<int> agents;  ///< pads + 1 of the UAVs holding the cell at `tick`
};
PadConflict first_pad_conflict(const FleetProblem& p, const std::vector<FleetPath>& paths);

/// Ticks of a duration in seconds: ceil(seconds / tick_s), tolerant to rounding (1e-9).
int to_ticks(double seconds, double tick_s);

}  // namespace uavplan::coarse
