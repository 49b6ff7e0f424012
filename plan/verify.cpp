#include "plan/verify.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "plan/detail/verifier.hpp"
#include "plan/detail/verify_fleet.hpp"

namespace uavplan::plan {

using detail::cell_text;
using detail::num;
using detail::point_text;

const char* to_string(ViolationKind k) {
  switch (k) {
    case ViolationKind::infeasible:
      return "infeasible";
    case ViolationKind::mission_mismatch:
      return "mission_mismatch";
    case ViolationKind::route_start:
      return "route_start";
    case ViolationKind::route_end:
      return "route_end";
    case ViolationKind::route_adjacency:
      return "route_adjacency";
    case ViolationKind::route_no_fly:
      return "route_no_fly";
    case ViolationKind::route_recharge:
      return "route_recharge";
    case ViolationKind::route_battery:
      return "route_battery";
    case ViolationKind::policy:
      return "policy";
    case ViolationKind::takeoff:
      return "takeoff";
    case ViolationKind::landing:
      return "landing";
    case ViolationKind::event:
      return "event";
    case ViolationKind::out_of_bounds:
      return "out_of_bounds";
    case ViolationKind::no_fly_cell:
      return "no_fly_cell";
    case ViolationKind::no_fly_zone:
      return "no_fly_zone";
    case ViolationKind::obstacle_clearance:
      return "obstacle_clearance";
    case ViolationKind::octomap_clearance:
      return "octomap_clearance";
    case ViolationKind::coverage:
      return "coverage";
    case ViolationKind::recharge_off_pad:
      return "recharge_off_pad";
    case ViolationKind::recharge_in_air:
      return "recharge_in_air";
    case ViolationKind::battery_mismatch:
      return "battery_mismatch";
    case ViolationKind::battery_below_min:
      return "battery_below_min";
    case ViolationKind::time_mismatch:
      return "time_mismatch";
    case ViolationKind::time_order:
      return "time_order";
    case ViolationKind::summary:
      return "summary";
    case ViolationKind::pad_overbooked:
      return "pad_overbooked";
    case ViolationKind::pad_schedule:
      return "pad_schedule";
    case ViolationKind::separation:
      return "separation";
    case ViolationKind::fleet:
      return "fleet";
  }
  return "?";
}

std::size_t VerifyReport::count(ViolationKind k) const {
  return static_cast<std::size_t>(std::count_if(violations.begin(), violations.end(),
                                                [k](const Violation& v) { return v.kind == k; }));
}

VerifyReport verify_plan(const mission::Mission& mission, const Plan& plan,
                         const VerifyOptions& options) {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  const auto non_negative = [](double v) { return std::isfinite(v) && v >= 0.0; };
  if (!positive(options.sample_step_m)) {
    throw std::invalid_argument("verify_plan: sample_step_m must be a positive number");
  }
  if (!non_negative(options.battery_tol) || !non_negative(options.time_rel_tol) ||
      !non_negative(options.distance_rel_tol) || !non_negative(options.position_tol_m) ||
      !non_negative(options.coverage_tol_db)) {
    throw std::invalid_argument("verify_plan: tolerances must be finite and >= 0");
  }
  if ((options.from_time_s && !std::isfinite(*options.from_time_s)) ||
      (options.until_time_s && !std::isfinite(*options.until_time_s)) ||
      (options.from_time_s && options.until_time_s &&
       *options.from_time_s > *options.until_time_s)) {
    throw std::invalid_argument("verify_plan: the time window must be finite with from <= until");
  }
  const auto& g = mission.grid;
  if (g.rows <= 0 || g.cols <= 0 || g.fine_rows <= 0 || g.fine_cols <= 0 || !positive(g.cell_m) ||
      !positive(mission.uav.speed_mps) || !positive(mission.uav.endurance_s)) {
    throw std::invalid_argument("verify_plan: the mission's grid or UAV parameters are not valid");
  }
  if (plan.is_fleet() || !mission.fleet.empty())
    return detail::verify_fleet(mission, plan, options);
  detail::Verifier v(mission, plan, options);
  return v.run();
}

std::string format_report(const VerifyReport& report) {
  std::string out;
  for (const Violation& v : report.violations) {
    std::string line = to_string(v.kind);
    if (!v.uav.empty()) line += " uav " + v.uav;
    if (v.route_index >= 0) line += " route step " + std::to_string(v.route_index);
    if (v.waypoint_index >= 0) line += " waypoint " + std::to_string(v.waypoint_index);
    if (v.segment_index >= 0) {
      line += " segment " + std::to_string(v.segment_index) + " (waypoints " +
              std::to_string(v.segment_index) + "-" + std::to_string(v.segment_index + 1) + ")";
    }
    if (v.t_s && std::isfinite(*v.t_s)) line += " t=" + num(*v.t_s) + " s";
    if (v.position_m) line += " at " + point_text(*v.position_m) + " m";
    if (v.cell) line += " cell " + cell_text(*v.cell);
    line += ": " + v.message + "\n";
    out += line;
  }
  const std::string fleet =
      report.uavs > 0 ? "fleet of " + std::to_string(report.uavs) + " UAVs, " : std::string();
  const std::string what =
      fleet + (report.coarse_only ? std::string("coarse-only plan")
                                  : std::to_string(report.waypoints) + " waypoints, " +
                                        std::to_string(report.samples) + " points sampled");
  if (report.ok()) {
    out += "verify: OK (" + what + ")\n";
  } else {
    out += "verify: " + std::to_string(report.violations.size()) + " violation" +
           (report.violations.size() == 1 ? "" : "s") + " (" + what + ")\n";
  }
  return out;
}

}  // namespace uavplan::plan
