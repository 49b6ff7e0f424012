// plan/detail/fleet_verifier — the checks between the UAVs of a fleet plan (SPEC "Several UAVs
// sharing power stations"): pads and separation. Each UAV's own plan is checked by the single-plan
// Verifier; this part sees every UAV's timed waypoints (with the times the energy model gives)
// and the plan's `pads` list, and knows nothing of how the planner made them.
//  * pads: the holds are derived from the trajectories (fleet_checks' pad_holds, docs/fleet.md:
//    take-off and recharge waypoints from arrival to departure, landings to the makespan),
//    swept in time against the cell's pad count (pad_overbooked), and matched one to one
//    against the plan's `pads` entries, whose own pad numbers must not be double-booked
//    (pad_schedule);
//  * separation: every pair of UAVs, every pair of their airborne motions that share time (not
//    the stays that hold a pad: a UAV on a station is not airborne), by the exact closest
//    approach (no sampling); one violation per pair at its closest approach.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "geometry/grid.hpp"
#include "plan/detail/fleet_checks.hpp"
#include "plan/verify.hpp"

namespace uavplan::plan::detail {

/// One entry of the plan's `pads` list, with the UAV as an index into FleetInput::uavs
/// (−1: an id that is not in the fleet).
struct PadEntry {
  geometry::MacroCell cell;
  int pad{0};  ///< 0-based pad number at the station
  int uav{-1};
  double from_s{0.0};
  double to_s{0.0};  ///< +inf: held for good
};

/// What the fleet checks need, independent of the plan's types.
struct FleetInput {
  struct Uav {
    std::string id;
    std::vector<TimedWaypoint> waypoints;
  };
  std::vector<Uav> uavs;
  std::vector<PadEntry> pads;
  /// The macro cell holding a point (nullopt outside the area).
  std::function<std::optional<geometry::MacroCell>(const Eigen::Vector3d&)> cell_of;
  /// The pad count of a cell (mission::Mission::pads_at).
  std::function<int(const geometry::MacroCell&)> pad_count;
  double end_s{0.0};  ///< the makespan: landed UAVs hold their pads until then
  double separation_m{30.0};
  double ground_m{1e-6};    ///< at or below: on the ground (not airborne)
  double time_tol_s{1e-6};  ///< absolute slack on hold times and overlaps
  double distance_tol_m{1e-6};
};

/// The pad and separation violations of a fleet, in that order: pad_overbooked (by station,
/// then time), pad_schedule, separation (by pair).
std::vector<Violation> check_fleet(const FleetInput& in);

}  // namespace uavplan::plan::detail
