// A geo-referenced mission and a hand-built plan that lands to recharge, for the exporters'
// tests and the MAVLink check: paper-sized grid (20 × 20 cells of 800 m, 20 × 20 fine cells,
// altitudes 40–120 m), origin at SPEC's example position. The route flies at 60 m from the start
// pad [1, 1] east to [1, 5] (landing recharge), north to [5, 5] (landing recharge) and on to the
// destination [8, 5]; every cell's pad is a waypoint. One no-fly zone lies under the first leg
// (top 30 m: flown over), one elsewhere; two no-fly cells off the route.
#pragma once

#include <vector>

#include "export/export.hpp"
#include "geometry/grid.hpp"
#include "mission/mission.hpp"
#include "plan/plan.hpp"

namespace uavplan::testing {

inline const mission::GeoOrigin kExportOrigin{48.1, 11.45, 520.0};

inline mission::Mission export_mission() {
  mission::Mission m;
  m.name = "export-fixture";
  m.source = "geo-mission.json";
  m.start = {1, 1};
  m.destination = {8, 5};
  m.power_stations = {{1, 1}, {1, 5}, {5, 5}, {8, 5}, {12, 12}};
  m.no_fly_cells = {{3, 3}, {6, 7}};
  m.no_fly_zones = {{{2820.0, 1300.0}, 200.0, 30.0}, {{6000.0, 6000.0}, 300.0, 500.0}};
  m.base_stations = {{"g1", channel::StationType::ground, {1600, 1600, 25}, 20.0},
                     {"a1", channel::StationType::aerial, {9000, 6000, 300}, 20.0}};
  return m;
}

/// Pad centre of a macro cell at height z (the fine cell (10, 10): 420 m from the cell corner).
inline Eigen::Vector3d pad_at(const mission::Mission& m, geometry::MacroCell c, double z) {
  const Eigen::Vector2d p = geometry::macro_origin_W(m.grid, c) + Eigen::Vector2d(420, 420);
  return {p.x(), p.y(), z};
}

/// The fixture's plan. `recharge_z_m` is the height of the recharge waypoints: 0 for a plan
/// made with land_to_recharge, the cruise altitude for one that recharges hovering.
inline plan::Plan export_plan(const mission::Mission& m, double recharge_z_m = 0.0) {
  using geometry::MacroCell;
  const double cruise = 60.0;
  const std::vector<std::vector<MacroCell>> legs = {{{1, 1}, {1, 2}, {1, 3}, {1, 4}, {1, 5}},
                                                    {{1, 5}, {2, 5}, {3, 5}, {4, 5}, {5, 5}},
                                                    {{5, 5}, {6, 5}, {7, 5}, {8, 5}}};
  plan::Plan p;
  p.mission = m.name;
  p.feasible = true;
  double t = 0.0, battery = 1.0, energy = 0.0, distance = 0.0;
  Eigen::Vector3d at = pad_at(m, m.start, 0.0);
  const auto fly_to = [&](const Eigen::Vector3d& q, plan::WaypointEvent e) {
    const double len = (q - at).norm();
    const double climb = std::max(0.0, q.z() - at.z());
    const double used = (len / m.uav.speed_mps + climb * m.uav.climb_s_per_m) / m.uav.endurance_s;
    t += len / m.uav.speed_mps;
    battery -= used;
    energy += used;
    distance += len;
    at = q;
    p.trajectory.push_back({t, q, battery, e});
  };
  p.trajectory.push_back({0.0, at, 1.0, plan::WaypointEvent::takeoff});
  for (std::size_t l = 0; l < legs.size(); ++l) {
    const bool last_leg = l + 1 == legs.size();
    if (l == 0 || recharge_z_m == 0.0) fly_to(pad_at(m, legs[l].front(), cruise), {});
    for (std::size_t i = 1; i < legs[l].size(); ++i) fly_to(pad_at(m, legs[l][i], cruise), {});
    if (last_leg) {
      fly_to(pad_at(m, legs[l].back(), 0.0), plan::WaypointEvent::land);
    } else {
      if (recharge_z_m == 0.0) {
        fly_to(pad_at(m, legs[l].back(), 0.0), plan::WaypointEvent::recharge);
      } else {
        p.trajectory.back().event = plan::WaypointEvent::recharge;
      }
      battery = 1.0;
    }
  }
  for (std::size_t l = 0; l < legs.size(); ++l)
    for (std::size_t i = 0; i < legs[l].size(); ++i)
      if (i > 0 || l == 0)
        p.route.push_back({legs[l][i], 1.0, i + 1 == legs[l].size() && l + 1 < legs.size()});
  p.summary = {t, distance, energy, 0.5, 2, static_cast<int>(p.route.size()) - 1};
  return p;
}

inline exporter::ExportOptions export_options() {
  exporter::ExportOptions o;
  o.origin = kExportOrigin;
  o.land_to_recharge = true;
  o.plan_file = "plan.json";
  return o;
}

}  // namespace uavplan::testing
