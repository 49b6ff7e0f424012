// planner/trajectory — the refined pieces of a route stitched into one trajectory, with the
// battery and time along it by the UAV model (mission/uav_model.hpp, SPEC "Models the plan must
// honour"); the plan's summary; and the battery feedback to the coarse level: when the stitched
// trajectory breaks min_battery on a leg, the leg's macro moves cost more than the coarse level
// assumed, and their energies are raised by the measured ratio before the coarse route is
// planned again (DESIGN.md, "feed the true cost back").
// Units: energy in full batteries, time in seconds, metres, world frame.
#pragma once

#include <optional>
#include <vector>

#include "coarse/macro_map.hpp"
#include "mission/mission.hpp"
#include "plan/plan.hpp"
#include "planner/coarse_adapter.hpp"
#include "planner/planner.hpp"
#include "planner/refine.hpp"

namespace uavplan::planner {

/// One trajectory from the pieces of a refinement.
struct Stitched {
  std::vector<plan::Waypoint> waypoints;
  std::vector<int> waypoint_route_index;  ///< route index of the piece each waypoint ends
  double min_battery{1.0};                ///< lowest battery on arrival anywhere
  /// First piece whose battery fell below min_battery − mission::kBatteryTolerance, or -1.
  int first_violation_route_index{-1};
  double energy{0.0};  ///< drawn along the whole trajectory
};

/// Stitches the pieces (a point that ends one piece and starts the next is kept once), with time
/// and battery on arrival at every waypoint: take-off event first and full battery, or from a
/// mid-air start (`air`: its battery and time, no take-off event); recharge events at the pieces
/// that end in one (battery 1 after recharge_s); the landing event last.
Stitched stitch(const std::vector<Piece>& pieces, const mission::UavParams& uav,
                const std::optional<AirborneStart>& air = std::nullopt);

/// SPEC `summary` of a plan with a trajectory: time of the last waypoint, summed segment lengths
/// and energies, lowest battery on arrival, recharge events, macro moves of the route.
plan::PlanSummary summarize(const plan::Plan& p, const mission::UavParams& uav);

/// SPEC `summary` of a coarse-only plan (its --coarse-only accounting, no trajectory): the time
/// and lowest battery the coarse level simulated for `route`, cell_m and
/// mission::macro_move_energy per macro move, the route's recharge stops.
plan::PlanSummary summarize(const coarse::Route& route, const plan::Plan& p,
                            const mission::Mission& m);

/// A leg's energies raised after an overrun are multiplied by max(kMinCostRaise,
/// kCostRaiseMargin · real / estimate): the margin lets the re-planned route absorb the small
/// differences between coarse costs (hub to hub) and what refinement and smoothing produce, and
/// the minimum raise makes repeated feedback on one leg grow the costs geometrically, so that
/// PlannerOptions::max_replans bounds it.
inline constexpr double kMinCostRaise = 1.05;
inline constexpr double kCostRaiseMargin = 1.02;

/// The first leg whose stitched battery broke min_battery: it begins at the last recharge stop
/// (or the take-off) before route index `last`, where the violation was found.
struct LegOverrun {
  int first{0};          ///< route index of the leg's first cell
  int last{0};           ///< route index of the cell where the battery broke min
  double estimate{0.0};  ///< the coarse map's energy of the leg's macro moves
  double real{0.0};      ///< the stitched trajectory's energy over the same pieces
  double ratio{1.0};     ///< what the leg's move energies are multiplied by
};
/// The overrun of a stitched trajectory that has one (first_violation_route_index ≥ 0).
LegOverrun measure_overrun(const Stitched& st, const RouteCells& route, const coarse::MacroMap& map,
                           const mission::UavParams& uav);
/// Multiplies the energy of the leg's macro moves in the map by o.ratio.
void raise_leg_costs(coarse::MacroMap& map, const RouteCells& route, const LegOverrun& o);

}  // namespace uavplan::planner
