// planner/replan — re-planning on a changed map (docs/replan.md). The paper stresses maps that
// change while the UAV flies (§I: aerial base stations move, zones appear): given a mission, its
// plan, the time T at which the map changes and the change (a MapUpdate), re-plan from the UAV's
// state at T — position and battery interpolated along the plan's trajectory (after the recharge
// when T falls in one) — warm-starting the coarse energy learner from its previous Q table (a
// changed map changes some transitions; the previous Q is a valid starting point), and return a
// plan whose trajectory is the flown prefix up to T followed by the new part.
//
// The update file (JSON, every key optional; docs/replan.md):
//   { "move_base_stations":   [ { "id": "a1", "position_m": [x, y, z] } ],
//     "remove_base_stations": [ "g3" ],
//     "add_base_stations":    [ { "id": ..., "type": ..., "position_m": ..., "tx_power_dbm": ... }
//     ], "add_no_fly_zones":     [ { "center_m": [x, y], "radius_m": r, "top_m": h } ],
//     "add_no_fly_cells":     [ [r, c] ],
//     "add_obstacles":        [ { "min_m": [x, y, z], "max_m": [x, y, z] } ] }
// validated with the mission reader's own rules (mission::InputError: file, JSON pointer,
// expectation). Units: metres, seconds, full batteries, world frame.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "mission/mission.hpp"
#include "mission/update.hpp"
#include "plan/plan.hpp"
#include "planner/planner.hpp"

namespace uavplan::planner {

/// The UAV's state at time T along a plan's trajectory (SPEC: t_s and battery on arrival,
/// recharge_s spent at a recharge waypoint). Between waypoints the position is interpolated
/// linearly in time (segments are flown at constant speed), the battery by the SPEC energy model
/// of the flown part; inside a recharge the state is the one after it.
struct FlightState {
  double t_s{0.0};  ///< when the UAV leaves this state (≥ T; > T only after a recharge)
  Eigen::Vector3d position_m{0.0, 0.0, 0.0};
  double battery{1.0};           ///< on leaving the state
  std::size_t last_waypoint{0};  ///< last waypoint of the plan reached by T
  bool interpolated{false};      ///< the state lies strictly inside segment last_waypoint → +1
  bool after_recharge{false};    ///< T fell into the recharge at last_waypoint
  bool landed{false};            ///< T is the end of the plan: nothing is left to fly
};

/// Throws std::invalid_argument when the plan has no trajectory or T ∉ [0, end of the plan].
FlightState flight_state_at(const plan::Plan& p, const mission::UavParams& uav, double at_time_s);

/// The flown part: the plan's waypoints up to the state, plus the interpolated waypoint (event
/// none, t_s and battery from the energy model) when the state lies inside a segment.
std::vector<plan::Waypoint> flown_prefix(const plan::Plan& p, const FlightState& s,
                                         const mission::UavParams& uav);

/// The previous coarse learner's Q table (the warm start): the plan file does not carry it, so it
/// is re-derived by planning the original mission again with the same options (deterministic:
/// the same mission, seed and flags give the same plan, hence the same table). Empty q for the
/// exact method (nothing to warm-start).
struct WarmStart {
  std::vector<double> q;
  double energy_quantum{0.0};
  plan::Plan reproduced;  ///< the plan that run produced (the CLI compares it with PLAN)
};
WarmStart previous_coarse(const mission::Mission& original, const PlannerOptions& options);

/// What a re-plan produced.
struct ReplanResult {
  plan::Plan plan;           ///< prefix + new part (feasible) or feasible: false with a reason
  FlightState state;         ///< the UAV's state the new part starts from
  PlannerResult planner;     ///< the planner's run on the updated mission (stats, coarse answer)
  bool warm_started{false};  ///< the coarse energy learner started from WarmStart::q
};

/// Re-plans `old_plan` (a feasible full plan of `original`) from its state at `at_time_s` on the
/// `updated` mission. options: coarse method energy or exact (the paper learner cannot start
/// mid-flight), not coarse_only. With a non-empty warm.q (energy method) the learner starts from
/// it with warm.energy_quantum. T = 0 (nothing flown yet) is a fresh plan of the updated mission,
/// cold, byte-identical to plan_mission(updated, options); T = end of the plan returns old_plan.
/// The new plan's trajectory is flown_prefix(...) followed by the planner's part from the state;
/// its route is the flown cells (the old route's estimates where they agree) followed by the new
/// coarse route; policy and coarse answer are the new ones; the summary covers the whole flight.
/// Throws std::invalid_argument for misuse (infeasible or coarse-only plan, T outside the plan,
/// unsupported options, missions with different grids or names).
ReplanResult replan_mission(const mission::Mission& original, const plan::Plan& old_plan,
                            const mission::Mission& updated, double at_time_s,
                            const PlannerOptions& options, const WarmStart& warm = {});

}  // namespace uavplan::planner
