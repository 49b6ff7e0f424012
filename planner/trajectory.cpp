#include "planner/trajectory.hpp"

#include <algorithm>

#include "mission/uav_model.hpp"

namespace uavplan::planner {

namespace {

/// Points closer than this are one waypoint: the same point ends one piece and starts the next
/// (the pad at a recharge stop, a face crossing).
constexpr double kSamePointM = 1e-9;

// The macro move out of route position i.
coarse::Move move_out(const RouteCells& route, int i) {
  const auto k = static_cast<std::size_t>(i);
  return to_coarse(move_between(route.cells[k], route.cells[k + 1]));
}

}  // namespace

Stitched stitch(const std::vector<Piece>& pieces, const mission::UavParams& uav,
                const std::optional<AirborneStart>& air) {
  Stitched st;
  double battery = air ? air->battery : 1.0, t = air ? air->t_s : 0.0;
  st.min_battery = battery;
  for (const Piece& piece : pieces) {
    for (const Eigen::Vector3d& x : piece.points) {
      if (!st.waypoints.empty()) {
        const Eigen::Vector3d& prev = st.waypoints.back().position_m;
        if ((x - prev).norm() < kSamePointM) continue;
        const double e = mission::segment_energy(uav, prev, x);
        battery -= e;
        t += mission::segment_time_s(uav, prev, x);
        st.energy += e;
      }
      plan::Waypoint w;
      w.t_s = t;
      w.position_m = x;
      w.battery = battery;
      st.waypoints.push_back(w);
      st.waypoint_route_index.push_back(piece.route_index);
      st.min_battery = std::min(st.min_battery, battery);
      if (battery < uav.min_battery - mission::kBatteryTolerance &&
          st.first_violation_route_index < 0) {
        st.first_violation_route_index = piece.route_index;
      }
    }
    if (piece.ends_in_recharge && !st.waypoints.empty()) {
      st.waypoints.back().event = plan::WaypointEvent::recharge;
      battery = 1.0;
      t += uav.recharge_s;
    }
  }
  if (!st.waypoints.empty()) {
    if (!air) st.waypoints.front().event = plan::WaypointEvent::takeoff;
    st.waypoints.back().event = plan::WaypointEvent::land;
  }
  return st;
}

plan::PlanSummary summarize(const plan::Plan& p, const mission::UavParams& uav) {
  plan::PlanSummary s;
  const std::vector<plan::Waypoint>& w = p.trajectory;
  s.time_s = w.empty() ? 0.0 : w.back().t_s;
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (i > 0) {
      s.distance_m += (w[i].position_m - w[i - 1].position_m).norm();
      s.energy += mission::segment_energy(uav, w[i - 1].position_m, w[i].position_m);
    }
    s.min_battery = std::min(s.min_battery, w[i].battery);
    if (w[i].event == plan::WaypointEvent::recharge) ++s.recharges;
  }
  s.coarse_steps = p.route.empty() ? 0 : static_cast<int>(p.route.size()) - 1;
  return s;
}

plan::PlanSummary summarize(const coarse::Route& route, const plan::Plan& p,
                            const mission::Mission& m) {
  plan::PlanSummary s;
  s.time_s = route.time_s;
  s.distance_m = route.moves() * m.grid.cell_m;
  s.energy = route.moves() * mission::macro_move_energy(m.uav, m.grid.cell_m);
  s.min_battery = route.min_battery;
  s.recharges = static_cast<int>(std::count_if(
      p.route.begin(), p.route.end(), [](const plan::RouteStep& r) { return r.recharge; }));
  s.coarse_steps = route.moves();
  return s;
}

LegOverrun measure_overrun(const Stitched& st, const RouteCells& route, const coarse::MacroMap& map,
                           const mission::UavParams& uav) {
  LegOverrun o;
  o.last = st.first_violation_route_index;
  o.first = std::max(o.last - 1, 0);
  while (o.first > 0 && !route.recharge[static_cast<std::size_t>(o.first)]) --o.first;
  for (int i = o.first; i < o.last; ++i) {
    o.estimate +=
        map.energy(to_coarse(route.cells[static_cast<std::size_t>(i)]), move_out(route, i));
  }
  for (std::size_t w = 1; w < st.waypoints.size(); ++w) {
    const int ri = st.waypoint_route_index[w];
    if (ri > o.first && ri <= o.last) {
      o.real +=
          mission::segment_energy(uav, st.waypoints[w - 1].position_m, st.waypoints[w].position_m);
    }
  }
  // estimate > 0 (every macro move costs energy); the guard only keeps the ratio finite.
  o.ratio = std::max(kMinCostRaise, kCostRaiseMargin * o.real / std::max(o.estimate, 1e-12));
  return o;
}

void raise_leg_costs(coarse::MacroMap& map, const RouteCells& route, const LegOverrun& o) {
  for (int i = o.first; i < o.last; ++i) {
    const coarse::Cell c = to_coarse(route.cells[static_cast<std::size_t>(i)]);
    const coarse::Move mv = move_out(route, i);
    map.set_energy(c, mv, map.energy(c, mv) * o.ratio);
  }
}

}  // namespace uavplan::planner
