#include "planner/trajectory.hpp"

#include <algorithm>

#include "mission/uav_model.hpp"

namespace uavplan::planner {

// battery0 / t0 / airborne: re-planning from a mid-air state (no take-off event).
Stitched stitch(const std::vector<Piece>& pieces, const mission::Mission& m,
                const std::optional<AirborneStart>& air) {
  Stitched st;
  double battery = air ? air->battery : 1.0, t = air ? air->t_s : 0.0;
  st.min_battery = battery;
  for (std::size_t p = 0; p < pieces.size(); ++p) {
    const Piece& piece = pieces[p];
    for (std::size_t j = 0; j < piece.points.size(); ++j) {
      const Eigen::Vector3d& x = piece.points[j];
      if (!st.waypoints.empty()) {
        const Eigen::Vector3d& prev = st.waypoints.back().position_m;
        if ((x - prev).norm() < 1e-9) {
          // The same point ends one piece and starts the next (the pad at a recharge stop).
          continue;
        }
        const double e = mission::segment_energy(m.uav, prev, x);
        const double len = (x - prev).norm();
        battery -= e;
        t += mission::segment_time_s(m.uav, prev, x);
        st.distance_m += len;
        st.energy += e;
      }
      plan::Waypoint w;
      w.t_s = t;
      w.position_m = x;
      w.battery = battery;
      st.waypoints.push_back(w);
      st.waypoint_route_index.push_back(piece.route_index);
      st.min_battery = std::min(st.min_battery, battery);
      if (battery < m.uav.min_battery - 1e-12 && st.first_violation_route_index < 0) {
        st.first_violation_route_index = piece.route_index;
      }
    }
    if (piece.ends_in_recharge && !st.waypoints.empty()) {
      st.waypoints.back().event = plan::WaypointEvent::recharge;
      battery = 1.0;
      t += m.uav.recharge_s;
    }
  }
  if (!st.waypoints.empty()) {
    if (!air) st.waypoints.front().event = plan::WaypointEvent::takeoff;
    st.waypoints.back().event = plan::WaypointEvent::land;
  }
  return st;
}

}  // namespace uavplan::planner
