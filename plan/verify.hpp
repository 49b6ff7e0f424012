// plan/verify — the independent check of a plan against its mission (SPEC "Models the plan must
// honour", `uavplan verify`). It trusts nothing of the planner and links none of it: path loss,
// SNR/SINR coverage, box clearance, no-fly cells and zones, pads and the energy model are
// re-implemented here from the SPEC text (plan/detail/models.hpp), and the mission's OctoMap file
// is read again with OctoMap itself.
//
// What is checked, with the sampling step and tolerances, is listed in docs/plan.md. In short:
//  * route: starts at the start, ends at the destination, 4-adjacent steps, no no-fly cell,
//    recharge flags only at power stations (start included); coarse-only plans: the paper's
//    battery accounting (each macro move costs cell_m/(speed·endurance)) reproduced step by step;
//  * trajectory: take-off on the ground at the start pad, landing on the ground at the destination
//    pad; every segment ≥ safety_radius_m from boxes and occupied OctoMap voxels over its whole
//    length (exact closest approach, not sampled); every waypoint and every segment sampled at
//    ≤ sample_step_m inside the area and the altitude range, outside no-fly cells and zones,
//    covered — sampling can miss a violation shorter than the step between two samples (every
//    point is within sample_step_m / 2 of a tested one); battery and time recomputed from the
//    energy model with recharges only over power-station pads; t_s non-decreasing;
//    battery ≥ min_battery; summary consistent.
// A plan that says feasible: false is not verified: the report holds one `infeasible` entry.
// Fleet plans (SPEC "Several UAVs sharing power stations", docs/fleet.md): every UAV as above
// from its depart_s, with its waits (hover energy in the air, free on a pad); the fleet summary;
// no more UAVs on a station than it has pads at any instant (holds derived from the trajectories
// and matched against the plan's `pads`); airborne UAVs ≥ separation_m apart at every instant
// (exact closest approach of each pair of straight constant-velocity segments, not sampled).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "geometry/grid.hpp"
#include "mission/mission.hpp"
#include "plan/plan.hpp"

namespace uavplan::plan {

/// What a violation is about. to_string() gives the snake_case name printed in reports.
enum class ViolationKind {
  infeasible,          ///< the plan says feasible: false; nothing else was checked
  mission_mismatch,    ///< plan "mission" is not the mission's name
  route_start,         ///< route empty or not starting at the start cell
  route_end,           ///< route not ending at the destination
  route_adjacency,     ///< consecutive route cells not 4-adjacent (or a cell outside the grid)
  route_no_fly,        ///< a route cell is a no_fly_cell
  route_recharge,      ///< a route recharge flag at a cell that is not a power station
  route_battery,       ///< coarse-only: route battery differs from the paper accounting
  policy,              ///< policy shape or letters wrong
  takeoff,             ///< first waypoint not a take-off on the ground at the start pad
  landing,             ///< last waypoint not a landing on the ground at the destination pad
  event,               ///< take-off / land event in the middle of the trajectory
  out_of_bounds,       ///< outside the area or the altitude range (or not finite)
  no_fly_cell,         ///< inside a no_fly_cell
  no_fly_zone,         ///< inside a no_fly_zone cylinder
  obstacle_clearance,  ///< closer than safety_radius_m to an obstacle box
  octomap_clearance,   ///< closer than safety_radius_m to an occupied OctoMap voxel
  coverage,            ///< best-server SNR (or SINR) below the mission's threshold
  recharge_off_pad,    ///< recharge event not over a power-station pad
  recharge_in_air,     ///< uav.land_to_recharge set, and a recharge waypoint is not at z = 0
  battery_mismatch,    ///< waypoint battery differs from the energy model's
  battery_below_min,   ///< battery below min_battery
  time_mismatch,       ///< waypoint t_s differs from length/speed + recharge_s
  time_order,          ///< t_s decreases
  summary,             ///< a summary field disagrees with the recomputed one
  // Fleets (SPEC "Several UAVs sharing power stations").
  pad_overbooked,  ///< a station holds more UAVs than it has pads at some instant
  pad_schedule,    ///< the plan's `pads` list disagrees with the holds its trajectories make
  separation,      ///< two airborne UAVs closer than uav.separation_m
  fleet,           ///< the plan's fleet does not match the mission's (ids, count, summary)
};
const char* to_string(ViolationKind k);

/// One violation and where it is. Index fields are −1 and optionals empty when not applicable.
/// Segment i joins waypoints i and i+1.
struct Violation {
  ViolationKind kind{ViolationKind::summary};
  std::string message;  ///< one line, with the numbers (found vs expected)
  int route_index{-1};
  int waypoint_index{-1};
  int segment_index{-1};
  std::optional<Eigen::Vector3d> position_m;
  std::optional<geometry::MacroCell> cell;
  std::optional<double> t_s;  ///< recomputed time at the place
  std::string uav;  ///< fleet plans: the UAV's id ("u1"; "u1, u2" for a pair); empty otherwise
  int samples{0};   ///< sampled checks: how many samples of the segment fail (the first is shown);
                    ///< 0 for the exact segment clearance
};

/// Sampling step and tolerances (docs/plan.md explains each choice).
struct VerifyOptions {
  double sample_step_m{2.0};      ///< SPEC "Models": segments sampled at ≤ 2 m
  double battery_tol{1e-6};       ///< absolute, in full batteries
  double time_rel_tol{1e-6};      ///< |Δt| ≤ time_rel_tol·(1 + t)
  double distance_rel_tol{1e-6};  ///< summary distance: |Δ| ≤ tol·(1 + d)
  double position_tol_m{1e-6};    ///< ground (z = 0), altitude ceiling and clearance slack
  double coverage_tol_db{1e-9};   ///< SNR/SINR threshold slack (floating-point rounding only)
  /// true: the best server of a sample is found with the verifier's own spatial index of the
  /// stations (plan/detail/station_index.hpp; the same verdicts and messages as the scan, in time
  /// that follows the stations nearby); false: every station is scanned per sample, the reference
  /// the index is tested against. The index applies to free space with isotropic stations and no
  /// min_sinr_db; otherwise every sample scans all stations whatever this says.
  bool station_index{true};
  bool check_pad_segment_coverage{true};  ///< false: the vertical take-off/landing segments and
                                          ///< their ground waypoints skip the coverage test only
  /// Time window of the space checks, for re-planned plans (docs/replan.md): a plan re-planned
  /// at T on a changed map is checked from T on against the updated mission (from_time_s = T)
  /// and up to T against the original one (until_time_s = T). Only waypoints whose recomputed
  /// time lies in the window and segments that leave and arrive inside it get the space tests
  /// (bounds, no-fly cells and zones, clearance, coverage); a route cell gets the no-fly test
  /// only when a waypoint in the window lies in it. Battery, time, events, take-off, landing,
  /// route shape and summary are always checked over the whole plan. Empty = no bound.
  /// std::invalid_argument when not finite or from > until.
  std::optional<double> from_time_s{};
  std::optional<double> until_time_s{};
};

/// The verdict: empty violations means the plan honours the mission.
struct VerifyReport {
  std::vector<Violation> violations;
  bool coarse_only{false};
  std::size_t uavs{0};       ///< fleet plans: the number of UAVs (0 for a one-UAV plan)
  std::size_t waypoints{0};  ///< fleet plans: of every UAV
  std::size_t segments{0};
  std::size_t samples{0};  ///< points tested for bounds / zones / coverage (and waypoints'
                           ///< clearance); segment clearance is exact, not sampled

  bool ok() const { return violations.empty(); }
  std::size_t count(ViolationKind k) const;
};

/// Checks the plan against the mission. Throws mission::InputError when the mission's OctoMap
/// file cannot be read (bad input, exit 2) and std::invalid_argument for bad options.
VerifyReport verify_plan(const mission::Mission& mission, const Plan& plan,
                         const VerifyOptions& options = {});

/// Human-readable report: one line per violation,
/// `coverage segment 12 (waypoints 12-13) t=123.4 s at (x, y, z) m cell [r, c]: message`,
/// then a last line `verify: OK ...` or `verify: N violations ...`. Ends with a newline.
std::string format_report(const VerifyReport& report);

/// Exit status of `uavplan verify` for a report (SPEC): 0 ok, 1 violations.
inline int exit_code(const VerifyReport& report) { return report.ok() ? 0 : 1; }

}  // namespace uavplan::plan
