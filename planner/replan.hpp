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
#include <memory>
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

/// What a re-plan takes over from the plan it re-plans: the previous coarse learner's Q table
/// (the warm start) and the fine world the plan was made on (voxel maps and hub fields, reused
/// for every cell the update does not touch). The plan file carries neither: previous_coarse
/// re-derives both by planning the original mission again with the same options (deterministic:
/// the same mission, seed and flags give the same plan, hence the same table and world), or a
/// state saved beside the plan provides them (planner/replan_state.hpp). Empty q for the exact
/// method (nothing to warm-start).
struct WarmStart {
  std::vector<double> q;
  double energy_quantum{0.0};
  plan::Plan reproduced;  ///< the plan that run produced (the CLI compares it with PLAN)
  std::shared_ptr<const FineWorld> world;  ///< null: the re-plan builds every voxel map
};
WarmStart previous_coarse(const mission::Mission& original, const PlannerOptions& options);

/// The macro cells whose voxel maps (fine/voxel_map.hpp) may differ between two missions of the
/// same area that differ in base stations, no-fly zones, no-fly cells and obstacles (what an
/// update file changes). A cell's map reads the world only in its region: the voxel centres and
/// the segments between them, the face crossings up to half a fine cell into each neighbour
/// (a plus-shaped area) and the pads' ground segments, from the ground to the top altitude. So:
/// - a station added, removed or changed (moved, other power or antenna): the cells whose region
///   meets the disc of its reach (channel::CoverageField::reach_m: eq. 1's radius, or
///   reach_bound_m for the 3GPP models and antennas) around its old and its new position —
///   without min_sinr_db coverage is "some station covers the point", and a station covers
///   nothing beyond its reach;
/// - a zone, a box (inflated by the UAV's safety radius) or a no-fly cell added or removed: the
///   cells whose region it overlaps (a no-fly cell: itself and its four neighbours).
/// Every cell (all = true, with the reason) when the locality argument does not hold: stations
/// changed under min_sinr_db (every station interferes everywhere), a change between no
/// stations (no coverage constraint) and some, between the paper's model and the generic one
/// (an antenna appears), an unbounded reach, or a difference elsewhere (grid, UAV, radio,
/// OctoMap, start, destination, duplicate station ids).
struct TouchedCells {
  std::vector<std::uint8_t> cells;  ///< per macro_index: 1 = its voxel map may differ
  std::size_t count{0};             ///< cells marked
  bool all{false};                  ///< every cell, for the reason in why_all
  std::string why_all;
};
TouchedCells touched_cells(const mission::Mission& original, const mission::Mission& updated);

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
