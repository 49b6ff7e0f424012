// The images of a fleet plan: what render_all writes for one (3D views with every UAV, the pad
// timeline, the battery of every UAV, coverage), and the plan → figure inputs it uses.
#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "render/render.hpp"

namespace uavplan::render {

namespace {

std::string cell_text(const geometry::MacroCell& c) {
  std::string s(1, '[');
  return s.append(std::to_string(c.row)).append(", ").append(std::to_string(c.col)).append("]");
}

int uav_index(const plan::Plan& p, const std::string& id) {
  for (std::size_t u = 0; u < p.fleet.size(); ++u) {
    if (p.fleet[u].id == id) return static_cast<int>(u);
  }
  throw std::invalid_argument("render: the plan's pads name UAV \"" + id +
                              "\", which is not in its fleet");
}

bool same_time(double a, double b) { return std::abs(a - b) <= 1e-6 * (1.0 + std::abs(a)); }

}  // namespace

PadTimeline pad_timeline_of(const mission::Mission& m, const plan::Plan& p) {
  PadTimeline t;
  for (const auto& f : p.fleet) t.uavs.push_back(f.id);
  // 1. One row per pad that the plan uses, by cell and pad.
  std::map<std::pair<std::pair<int, int>, int>, int> row_of;
  for (const plan::PadHold& h : p.pads) row_of[{{h.cell.row, h.cell.col}, h.pad}] = 0;
  for (auto& [key, row] : row_of) {
    row = static_cast<int>(t.rows.size());
    t.rows.push_back(cell_text({key.first.first, key.first.second}) + " pad " +
                     std::to_string(key.second));  // 0-based, as in the plan
  }
  // 2. A bar per hold; the part spent waiting (wait_s at the take-off or after the recharge
  //    that begins the hold) hatched.
  for (const plan::PadHold& h : p.pads) {
    PadBar b;
    b.row = row_of.at({{h.cell.row, h.cell.col}, h.pad});
    b.uav = uav_index(p, h.uav);
    b.from_s = h.from_s;
    b.to_s = h.to_s;
    for (const plan::Waypoint& w : p.fleet[static_cast<std::size_t>(b.uav)].trajectory) {
      if (w.wait_s <= 0.0 || !same_time(w.t_s, h.from_s)) continue;
      if (w.event == plan::WaypointEvent::takeoff) b.waits.emplace_back(w.t_s, w.t_s + w.wait_s);
      if (w.event == plan::WaypointEvent::recharge) {
        const double t0 = w.t_s + m.uav.recharge_s;
        b.waits.emplace_back(t0, t0 + w.wait_s);
      }
    }
    t.bars.push_back(std::move(b));
  }
  // 3. A row per UAV that hovers while it waits, its hovers hatched over their whole length.
  for (std::size_t u = 0; u < p.fleet.size(); ++u) {
    std::vector<PadBar> hovers;
    for (const plan::Waypoint& w : p.fleet[u].trajectory) {
      if (w.event != plan::WaypointEvent::wait || w.wait_s <= 0.0) continue;
      hovers.push_back({static_cast<int>(t.rows.size()),
                        static_cast<int>(u),
                        w.t_s,
                        w.t_s + w.wait_s,
                        {{w.t_s, w.t_s + w.wait_s}}});
    }
    if (hovers.empty()) continue;
    t.rows.push_back(p.fleet[u].id + " hovering");
    t.bars.insert(t.bars.end(), hovers.begin(), hovers.end());
  }
  return t;
}

std::vector<BatterySeries> battery_series_of(const mission::Mission& m, const plan::Plan& p) {
  std::vector<BatterySeries> out;
  for (const auto& f : p.fleet) {
    BatterySeries s;
    s.label = f.id;
    for (const plan::Waypoint& w : f.trajectory) {
      // Arrival, then the departure after a recharge (full) and a wait (a hover drains it).
      s.points.emplace_back(w.t_s, w.battery);
      double t = w.t_s, b = w.battery;
      if (w.event == plan::WaypointEvent::recharge) {
        s.recharges.emplace_back(w.t_s, w.battery);
        t += m.uav.recharge_s;
        b = 1.0;
        s.points.emplace_back(t, b);
      }
      if (w.wait_s > 0.0) {
        if (w.event == plan::WaypointEvent::wait) b -= mission::hover_energy(m.uav, w.wait_s);
        s.points.emplace_back(t + w.wait_s, b);
      }
    }
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<FleetTrack> fleet_tracks_of(const mission::Mission& m, const plan::Plan& p) {
  std::vector<FleetTrack> out;
  const auto& alts = m.grid.altitudes_m;
  const double z = alts.empty() ? 100.0 : alts[alts.size() / 2];
  for (std::size_t u = 0; u < p.fleet.size(); ++u) {
    const auto& f = p.fleet[u];
    FleetTrack t;
    t.id = f.id;
    t.start = u < m.fleet.size() ? m.fleet[u].start : m.start;
    t.destination = u < m.fleet.size() ? m.fleet[u].destination : m.destination;
    t.trajectory = f.trajectory;
    if (t.trajectory.empty()) {
      // A coarse-only plan: the route centre to centre at the middle altitude (as one UAV's).
      for (const plan::RouteStep& r : f.route) {
        const Eigen::Vector2d c = geometry::macro_center_W(m.grid, r.cell);
        plan::Waypoint w;
        w.position_m = {c.x(), c.y(), z};
        w.battery = r.battery;
        if (r.recharge) w.event = plan::WaypointEvent::recharge;
        t.trajectory.push_back(w);
      }
    }
    out.push_back(std::move(t));
  }
  return out;
}

std::vector<std::filesystem::path> render_fleet_all(const mission::Mission& m,
                                                    const plan::Plan& plan,
                                                    const std::filesystem::path& dir,
                                                    const RenderAllOptions& o) {
  std::filesystem::create_directories(dir);
  std::vector<std::filesystem::path> out;
  const std::vector<FleetTrack> tracks = fleet_tracks_of(m, plan);
  RenderOptions v = o.view3d;
  v.view = View::overview;
  out.push_back(dir / "3d_overview.png");
  render_fleet_3d(m, tracks, v, out.back());
  v.view = View::top;
  out.push_back(dir / "3d_top.png");
  render_fleet_3d(m, tracks, v, out.back());
  const bool trajectories = std::any_of(plan.fleet.begin(), plan.fleet.end(),
                                        [](const auto& f) { return !f.trajectory.empty(); });
  if (trajectories && !plan.pads.empty()) {
    out.push_back(dir / "pads.png");
    FigureOptions f = o.figures;
    if (f.title.empty()) f.title = m.name + " — pad timeline";
    render_pad_timeline(pad_timeline_of(m, plan), f, out.back());
  }
  if (trajectories) {
    out.push_back(dir / "battery.png");
    FigureOptions f = o.figures;
    if (f.title.empty()) f.title = m.name + " — battery of every UAV";
    render_fleet_battery(battery_series_of(m, plan), m.uav.min_battery, f, out.back());
  }
  if (!m.base_stations.empty()) {
    const auto& alts = m.grid.altitudes_m;
    const double alt = o.coverage_altitude_m.value_or(alts.empty() ? 100.0 : alts[alts.size() / 2]);
    out.push_back(dir / "coverage.png");
    render_coverage_map(m, alt, o.figures, out.back());
  }
  return out;
}

}  // namespace uavplan::render
