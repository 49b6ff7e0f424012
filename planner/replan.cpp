#include "planner/replan.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <stdexcept>

#include "geometry/grid.hpp"
#include "mission/mission_io.hpp"
#include "mission/uav_model.hpp"
#include "planner/trajectory.hpp"

namespace uavplan::planner {

// ---------------------------------------------------------------------------------------------

FlightState flight_state_at(const plan::Plan& p, const mission::UavParams& uav, double T) {
  const auto& w = p.trajectory;
  if (w.empty()) throw std::invalid_argument("flight_state_at: the plan has no trajectory");
  const double end = w.back().t_s;
  if (!(T >= 0.0 && T <= end)) {
    throw std::invalid_argument("flight_state_at: T outside [0, " + std::to_string(end) + "] s");
  }
  FlightState s;
  if (T >= end) {
    s.t_s = end;
    s.position_m = w.back().position_m;
    s.battery = w.back().battery;
    s.last_waypoint = w.size() - 1;
    s.landed = true;
    return s;
  }
  // 1. The last waypoint reached by T (t_s on arrival).
  const auto it = std::upper_bound(w.begin(), w.end(), T,
                                   [](double t, const plan::Waypoint& x) { return t < x.t_s; });
  const std::size_t i = static_cast<std::size_t>(std::distance(w.begin(), it)) - 1;
  const bool recharge = w[i].event == plan::WaypointEvent::recharge;
  // 2. When and with what it leaves that waypoint (SPEC: recharge_s later with battery 1).
  const double depart_s = w[i].t_s + (recharge ? uav.recharge_s : 0.0);
  const double leave_b = recharge ? 1.0 : w[i].battery;
  s.last_waypoint = i;
  if (T <= depart_s || w[i + 1].t_s <= depart_s) {
    s.t_s = depart_s;
    s.position_m = w[i].position_m;
    s.battery = leave_b;
    s.after_recharge = recharge;
    return s;
  }
  // 3. Inside the segment: constant speed, so the flown fraction is the time fraction; battery
  //    and time of the flown part from the SPEC energy model (what verify recomputes).
  const double f = (T - depart_s) / (w[i + 1].t_s - depart_s);
  s.position_m = w[i].position_m + f * (w[i + 1].position_m - w[i].position_m);
  s.battery = leave_b - mission::segment_energy(uav, w[i].position_m, s.position_m);
  s.t_s = depart_s + mission::segment_time_s(uav, w[i].position_m, s.position_m);
  s.interpolated = true;
  return s;
}

std::vector<plan::Waypoint> flown_prefix(const plan::Plan& p, const FlightState& s,
                                         const mission::UavParams& /*uav*/) {
  std::vector<plan::Waypoint> out(
      p.trajectory.begin(),
      p.trajectory.begin() + static_cast<std::ptrdiff_t>(s.last_waypoint) + 1);
  if (s.interpolated) {
    plan::Waypoint x;
    x.t_s = s.t_s;
    x.position_m = s.position_m;
    x.battery = s.battery;
    out.push_back(x);
  }
  return out;
}

WarmStart previous_coarse(const mission::Mission& original, const PlannerOptions& options) {
  PlannerOptions o = options;
  o.airborne.reset();
  o.coarse_warm_q.clear();
  o.coarse_energy_quantum = 0.0;
  PlannerResult r = plan_mission(original, o);
  WarmStart w;
  if (options.coarse_method == mission::CoarseMethod::energy) {
    w.q = std::move(r.coarse.q);
    w.energy_quantum = r.coarse.energy_quantum;
  }
  w.reproduced = std::move(r.plan);
  return w;
}

namespace {

// The macro cells the prefix flies through, with the old route's estimates where they agree.
std::vector<plan::RouteStep> flown_route(const plan::Plan& old,
                                         const std::vector<plan::Waypoint>& prefix,
                                         const geometry::GridSpec& g) {
  std::vector<plan::RouteStep> steps;
  for (const plan::Waypoint& w : prefix) {
    const auto c = geometry::macro_cell_of_checked(g, w.position_m.head<2>());
    if (!c) continue;
    if (steps.empty() || steps.back().cell != *c) steps.push_back({*c, w.battery, false});
    if (w.event == plan::WaypointEvent::recharge) steps.back().recharge = true;
  }
  for (std::size_t k = 0; k < steps.size() && k < old.route.size(); ++k) {
    if (old.route[k].cell != steps[k].cell) break;
    steps[k].battery = old.route[k].battery;
  }
  return steps;
}

}  // namespace

ReplanResult replan_mission(const mission::Mission& original, const plan::Plan& old_plan,
                            const mission::Mission& updated, double at_time_s,
                            const PlannerOptions& options, const WarmStart& warm) {
  if (!old_plan.feasible || old_plan.coarse_only || old_plan.trajectory.empty()) {
    throw std::invalid_argument("replan_mission: needs a feasible full plan (with a trajectory)");
  }
  if (options.coarse_only || options.coarse_method == mission::CoarseMethod::paper) {
    throw std::invalid_argument(
        "replan_mission: re-planning uses the energy or exact coarse method, not coarse-only");
  }
  if (original.name != updated.name || original.grid.rows != updated.grid.rows ||
      original.grid.cols != updated.grid.cols || original.start != updated.start ||
      original.destination != updated.destination) {
    throw std::invalid_argument("replan_mission: the updated mission must be the same mission");
  }
  ReplanResult res;
  res.state = flight_state_at(old_plan, original.uav, at_time_s);
  // T = 0: nothing flown — the re-plan is a fresh plan of the updated mission (cold: the warm
  // start's quantum would change the battery discretisation and with it possible ties).
  if (at_time_s <= 0.0) {
    PlannerOptions o = options;
    o.airborne.reset();
    o.coarse_warm_q.clear();
    o.coarse_energy_quantum = 0.0;
    res.planner = plan_mission(updated, o);
    res.plan = res.planner.plan;
    return res;
  }
  if (res.state.landed) {
    res.plan = old_plan;
    return res;
  }
  PlannerOptions o = options;
  o.airborne =
      AirborneStart{res.state.position_m, std::clamp(res.state.battery, 0.0, 1.0), res.state.t_s};
  if (options.coarse_method == mission::CoarseMethod::energy && !warm.q.empty()) {
    o.coarse_warm_q = warm.q;
    o.coarse_energy_quantum = warm.energy_quantum;
    res.warm_started = true;
  }
  res.planner = plan_mission(updated, o);
  const plan::Plan& np = res.planner.plan;
  res.plan = np;
  res.plan.mission = old_plan.mission;
  if (!np.feasible) {
    std::ostringstream why;
    why << "re-planning at t = " << at_time_s << " s: " << np.reason;
    res.plan.reason = why.str();
    res.plan.route.clear();
    res.plan.trajectory.clear();
    return res;
  }
  // Trajectory: the flown prefix, then the new part without its first point (the same state).
  std::vector<plan::Waypoint> traj = flown_prefix(old_plan, res.state, original.uav);
  traj.insert(traj.end(), np.trajectory.begin() + 1, np.trajectory.end());
  res.plan.trajectory = std::move(traj);
  // Route: the flown cells, then the new coarse route from the current cell on.
  std::vector<plan::RouteStep> route =
      flown_route(old_plan, flown_prefix(old_plan, res.state, original.uav), original.grid);
  if (!np.route.empty() && !route.empty() && route.back().cell == np.route.front().cell) {
    route.back().recharge = route.back().recharge || np.route.front().recharge;
    route.insert(route.end(), np.route.begin() + 1, np.route.end());
  } else {
    route.insert(route.end(), np.route.begin(), np.route.end());
  }
  res.plan.route = std::move(route);
  res.plan.summary = summarize(res.plan, updated.uav);
  return res;
}

}  // namespace uavplan::planner
