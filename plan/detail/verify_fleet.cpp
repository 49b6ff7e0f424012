// verify_plan for fleet plans (SPEC "Several UAVs sharing power stations", docs/fleet.md):
// every UAV checked as a one-UAV plan by the Verifier (with its depart_s and its waits), then the
// fleet's summary, then pads and separation (fleet_verifier) on the recomputed times.
#include "plan/detail/verify_fleet.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "plan/detail/fleet_verifier.hpp"
#include "plan/detail/models.hpp"
#include "plan/detail/verifier.hpp"

namespace uavplan::plan::detail {

void Verifier::apply_wait(std::size_t i, Recomputed& rc) {
  const Waypoint& w = p_.trajectory[i];
  const bool on_pad = w.event == WaypointEvent::takeoff || w.event == WaypointEvent::recharge;
  if (!(std::isfinite(w.wait_s) && w.wait_s >= 0.0)) {
    add_at_waypoint(i, ViolationKind::event,
                    "wait_s " + num(w.wait_s) + " s: expected a finite number >= 0", rc.t_s[i]);
    return;
  }
  if (w.event == WaypointEvent::wait && w.wait_s == 0.0) {
    add_at_waypoint(i, ViolationKind::event, "a wait event without wait_s", rc.t_s[i]);
  }
  if (!on_pad && w.event != WaypointEvent::wait) {
    add_at_waypoint(i, ViolationKind::event,
                    std::string("wait_s at a waypoint whose event is ") +
                        (w.event == WaypointEvent::none ? "none" : to_string(w.event)) +
                        " (only wait, takeoff and recharge waypoints wait)",
                    rc.t_s[i]);
  }
  // The UAV leaves wait_s later; hovering costs energy, standing on a pad does not.
  const double e = wait_energy(m_.uav, on_pad, w.wait_s);
  rc.leave_t_s[i] += w.wait_s;
  rc.leave_battery[i] -= e;
  rc.energy += e;
  if (e > 0.0 && rc.leave_battery[i] < m_.uav.min_battery - o_.battery_tol) {
    add_at_waypoint(i, ViolationKind::battery_below_min,
                    "battery " + num(rc.leave_battery[i]) + " after hovering " + num(w.wait_s) +
                        " s is below min_battery " + num(m_.uav.min_battery),
                    rc.t_s[i]);
  }
}

std::vector<TimedWaypoint> Verifier::timed_waypoints() const {
  std::vector<TimedWaypoint> out;
  if (rc_.t_s.size() != p_.trajectory.size()) return out;
  for (std::size_t i = 0; i < p_.trajectory.size(); ++i) {
    const Waypoint& w = p_.trajectory[i];
    Hold h = Hold::none;
    if (w.event == WaypointEvent::takeoff || w.event == WaypointEvent::recharge) {
      h = Hold::until_leave;
    }
    if (w.event == WaypointEvent::land) h = Hold::until_end;
    out.push_back({w.position_m, rc_.t_s[i], rc_.leave_t_s[i], h});
  }
  return out;
}

namespace {

Violation fleet_viol(std::string msg) { return viol(ViolationKind::fleet, std::move(msg)); }

/// Member u of a fleet plan as a one-UAV plan.
Plan member_plan(const Plan& p, const FleetMember& f) {
  Plan one;
  one.mission = p.mission;
  one.feasible = f.feasible;
  one.reason = f.reason;
  one.coarse_method = p.coarse_method;
  one.fine_method = p.fine_method;
  one.seed = p.seed;
  one.coarse_only = p.coarse_only;
  one.route = f.route;
  one.trajectory = f.trajectory;
  one.summary = f.summary;
  return one;
}

}  // namespace

VerifyReport verify_fleet(const mission::Mission& m, const Plan& p, const VerifyOptions& o) {
  VerifyReport rep;
  rep.coarse_only = p.coarse_only;
  rep.uavs = std::max(m.fleet.size(), p.fleet.size());
  if (!p.feasible) {
    rep.violations.push_back(
        viol(ViolationKind::infeasible, "the plan says the fleet is infeasible" +
                                            (p.reason.empty() ? std::string() : ": " + p.reason) +
                                            "; nothing to verify"));
    return rep;
  }
  // 1. The same UAVs, in the mission's order.
  if (m.fleet.empty() || p.fleet.empty()) {
    rep.violations.push_back(fleet_viol(
        m.fleet.empty() ? "the plan is a fleet plan of " + std::to_string(p.fleet.size()) +
                              " UAVs, the mission has one UAV (no fleet)"
                        : "the mission has a fleet of " + std::to_string(m.fleet.size()) +
                              " UAVs, the plan is a one-UAV plan"));
    return rep;
  }
  if (p.mission != m.name) {
    rep.violations.push_back(
        viol(ViolationKind::mission_mismatch,
             "plan is for mission \"" + p.mission + "\", the mission is \"" + m.name + "\""));
  }
  bool same = m.fleet.size() == p.fleet.size();
  for (std::size_t u = 0; same && u < m.fleet.size(); ++u) same = m.fleet[u].id == p.fleet[u].id;
  if (!same) {
    std::string want, got;
    for (const auto& f : m.fleet) want += (want.empty() ? "" : ", ") + f.id;
    for (const auto& f : p.fleet) got += (got.empty() ? "" : ", ") + f.id;
    rep.violations.push_back(
        fleet_viol("the plan's fleet is [" + got + "], the mission's is [" + want + "]"));
    return rep;
  }
  // 2. Every UAV as a one-UAV plan, from its depart_s.
  FleetInput in;
  std::vector<double> arrival_s(m.fleet.size(), 0.0);
  double wait_s = 0.0;
  for (std::size_t u = 0; u < m.fleet.size(); ++u) {
    const FleetMember& f = p.fleet[u];
    mission::Mission mu = m.for_uav(u);
    // Every UAV's start is a power station of the fleet (docs/fleet.md): the others' starts
    // stay stations for this UAV too (it may recharge there).
    for (const mission::FleetUav& other : m.fleet) {
      if (!mu.is_power_station(other.start)) {
        mu.power_stations.push_back(other.start);
        mu.power_station_pads.resize(mu.power_stations.size() - 1, 1);
        mu.power_station_pads.push_back(m.pads_at(other.start));
      }
    }
    const Plan pu = member_plan(p, f);
    if (!f.feasible) {
      Violation v = fleet_viol("the fleet plan is feasible, but UAV " + f.id + " says it is not" +
                               (f.reason.empty() ? std::string() : ": " + f.reason));
      v.uav = f.id;
      rep.violations.push_back(std::move(v));
      continue;
    }
    Verifier ver(mu, pu, o, m.fleet[u].depart_s);
    VerifyReport r = ver.run();
    for (Violation& v : r.violations) {
      v.uav = f.id;
      rep.violations.push_back(std::move(v));
    }
    rep.waypoints += r.waypoints;
    rep.segments += r.segments;
    rep.samples += r.samples;
    auto timed = ver.timed_waypoints();
    arrival_s[u] = timed.empty() ? f.summary.time_s : timed.back().arrive_s;
    for (const Waypoint& w : f.trajectory) wait_s += w.wait_s;
    in.uavs.push_back({f.id, std::move(timed)});
  }
  // 3. The fleet's summary against the recomputed arrivals.
  const FleetSummary& s = p.fleet_summary;
  double makespan = 0.0, sum = 0.0;
  for (double a : arrival_s) {
    makespan = std::max(makespan, a);
    sum += a;
  }
  const auto cmp = [&](const char* name, double got, double want) {
    if (!(std::abs(got - want) <= o.time_rel_tol * (1.0 + std::abs(want)))) {
      rep.violations.push_back(
          viol(ViolationKind::summary,
               std::string("summary ") + name + " is " + num(got) + ", recomputed " + num(want)));
    }
  };
  if (p.coarse_only) {
    // A coarse schedule rounds every move up to its tick and waits on pads, neither of which
    // route steps carry: the recomputed times are lower bounds of what it may claim.
    const auto at_least = [&](const char* name, double got, double least) {
      if (!(got >= least - o.time_rel_tol * (1.0 + std::abs(least)))) {
        rep.violations.push_back(
            viol(ViolationKind::summary, std::string("summary ") + name + " is " + num(got) +
                                             ", below the recomputed least " + num(least)));
      }
    };
    at_least("makespan_s", s.makespan_s, makespan);
    at_least("sum_time_s", s.sum_time_s, sum);
    at_least("wait_s", s.wait_s, 0.0);
  } else {
    cmp("makespan_s", s.makespan_s, makespan);
    cmp("sum_time_s", s.sum_time_s, sum);
    cmp("wait_s", s.wait_s, wait_s);
  }
  cmp("gap_s", s.gap_s, s.sum_time_s - s.lower_bound_s);
  if (s.lower_bound_s > s.sum_time_s + o.time_rel_tol * (1.0 + std::abs(s.sum_time_s))) {
    rep.violations.push_back(viol(ViolationKind::summary,
                                  "summary lower_bound_s " + num(s.lower_bound_s) +
                                      " exceeds the plan's own sum_time_s " + num(s.sum_time_s)));
  }
  if (p.coarse_only || in.uavs.size() != m.fleet.size()) return rep;
  // 4. Pads and separation, on the recomputed times.
  for (const plan::PadHold& h : p.pads) {
    int uav = -1;
    for (std::size_t u = 0; u < m.fleet.size(); ++u) {
      if (m.fleet[u].id == h.uav) uav = static_cast<int>(u);
    }
    in.pads.push_back({h.cell, h.pad, uav, h.from_s, h.to_s});
  }
  const geometry::GridSpec& g = m.grid;
  in.cell_of = [&g](const Eigen::Vector3d& q) { return macro_cell_at(g, q.x(), q.y()); };
  in.pad_count = [&m](const geometry::MacroCell& c) { return m.pads_at(c); };
  in.end_s = makespan;
  in.separation_m = m.uav.separation_m;
  in.ground_m = o.position_tol_m;
  in.time_tol_s = o.time_rel_tol;
  in.distance_tol_m = o.position_tol_m;
  for (Violation& v : check_fleet(in)) rep.violations.push_back(std::move(v));
  return rep;
}

}  // namespace uavplan::plan::detail
