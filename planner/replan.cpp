#include "planner/replan.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <iterator>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

#include "fine/free_space.hpp"
#include "geometry/grid.hpp"
#include "mission/mission_io.hpp"
#include "mission/uav_model.hpp"
#include "planner/incremental_world.hpp"
#include "planner/macro_costs.hpp"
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
  o.reuse_world.reset();
  o.keep_world = true;
  PlannerResult r = plan_mission(original, o);
  WarmStart w;
  w.world = std::move(r.world);
  if (options.coarse_method == mission::CoarseMethod::energy) {
    w.q = std::move(r.coarse.q);
    w.energy_quantum = r.coarse.energy_quantum;
  }
  w.reproduced = std::move(r.plan);
  return w;
}

// --- touched cells ------------------------------------------------------------------------------

namespace {

// A closed axis-aligned rectangle of the ground plane, metres.
struct Rect {
  double x0, y0, x1, y1;
};

// The plus-shaped region whose points a cell's voxel map reads (fine/voxel_map.cpp): the voxel
// centres' rectangle (inner segments, pads' ground segments) and the four face strips reaching
// half a fine cell into each neighbour (the crossing segments).
std::array<Rect, 5> map_region(const geometry::GridSpec& g, const geometry::MacroCell& c) {
  const double x0 = c.col * g.cell_m, x1 = x0 + g.cell_m;
  const double y0 = c.row * g.cell_m, y1 = y0 + g.cell_m;
  const double hx = 0.5 * g.fine_cell_x_m(), hy = 0.5 * g.fine_cell_y_m();
  return {Rect{x0 + hx, y0 + hy, x1 - hx, y1 - hy}, Rect{x0 - hx, y0 + hy, x0 + hx, y1 - hy},
          Rect{x1 - hx, y0 + hy, x1 + hx, y1 - hy}, Rect{x0 + hx, y0 - hy, x1 - hx, y0 + hy},
          Rect{x0 + hx, y1 - hy, x1 - hx, y1 + hy}};
}

double distance_to_rect_m(const Eigen::Vector2d& p, const Rect& r) {
  const double dx = std::max({r.x0 - p.x(), 0.0, p.x() - r.x1});
  const double dy = std::max({r.y0 - p.y(), 0.0, p.y() - r.y1});
  return std::hypot(dx, dy);
}

bool overlaps(const Rect& a, const Rect& b) {
  return a.x0 <= b.x1 && b.x0 <= a.x1 && a.y0 <= b.y1 && b.y0 <= a.y1;
}

// Marks the cells whose region meets `hits` (a predicate on a region rectangle), among those
// whose cell overlaps `bounds` grown by a cell (the region reaches half a fine cell beyond).
template <typename Hit>
void mark(const geometry::GridSpec& g, const Rect& bounds, Hit hits,
          std::vector<std::uint8_t>& out) {
  if (!(bounds.x0 <= bounds.x1 && bounds.y0 <= bounds.y1)) return;
  const auto clamp_index = [](double v, int n) {
    return static_cast<int>(std::clamp(std::floor(v), -1.0, static_cast<double>(n)));
  };
  const int c0 = std::max(0, clamp_index(bounds.x0 / g.cell_m, g.cols) - 1);
  const int c1 = std::min(g.cols - 1, clamp_index(bounds.x1 / g.cell_m, g.cols) + 1);
  const int r0 = std::max(0, clamp_index(bounds.y0 / g.cell_m, g.rows) - 1);
  const int r1 = std::min(g.rows - 1, clamp_index(bounds.y1 / g.cell_m, g.rows) + 1);
  for (int r = r0; r <= r1; ++r) {
    for (int c = c0; c <= c1; ++c) {
      const geometry::MacroCell cell{r, c};
      const auto region = map_region(g, cell);
      if (std::any_of(region.begin(), region.end(), hits)) out[geometry::macro_index(g, cell)] = 1;
    }
  }
}

void mark_disc(const geometry::GridSpec& g, const Eigen::Vector2d& centre, double radius_m,
               std::vector<std::uint8_t>& out) {
  mark(
      g,
      Rect{centre.x() - radius_m, centre.y() - radius_m, centre.x() + radius_m,
           centre.y() + radius_m},
      [&](const Rect& r) { return distance_to_rect_m(centre, r) <= radius_m; }, out);
}

void mark_rect(const geometry::GridSpec& g, const Rect& rect, std::vector<std::uint8_t>& out) {
  mark(
      g, rect, [&](const Rect& r) { return overlaps(rect, r); }, out);
}

bool same_antenna(const std::optional<channel::SectorAntenna>& a,
                  const std::optional<channel::SectorAntenna>& b) {
  if (a.has_value() != b.has_value()) return false;
  return !a || (a->azimuth_deg == b->azimuth_deg && a->downtilt_deg == b->downtilt_deg &&
                a->elements == b->elements);
}

bool same_station(const channel::BaseStation& a, const channel::BaseStation& b) {
  return a.id == b.id && a.type == b.type && a.position_m == b.position_m &&
         a.tx_power_dbm == b.tx_power_dbm && same_antenna(a.antenna, b.antenna);
}

bool same_radio(const channel::RadioParams& a, const channel::RadioParams& b) {
  return a.carrier_hz == b.carrier_hz && a.bandwidth_hz == b.bandwidth_hz &&
         a.noise_dbm == b.noise_dbm && a.min_snr_db == b.min_snr_db &&
         a.min_sinr_db == b.min_sinr_db && a.model == b.model &&
         a.min_coverage_probability == b.min_coverage_probability;
}

bool same_zone(const geometry::NoFlyZone& a, const geometry::NoFlyZone& b) {
  return a.center_m == b.center_m && a.radius_m == b.radius_m && a.top_m == b.top_m;
}

bool same_box(const geometry::Box& a, const geometry::Box& b) {
  return a.min_m == b.min_m && a.max_m == b.max_m;
}

// The items of `a` that `b` lacks, as a multiset difference (each match used once).
template <typename T, typename Same>
std::vector<T> missing_from(const std::vector<T>& a, const std::vector<T>& b, Same same) {
  std::vector<std::uint8_t> used(b.size(), 0);
  std::vector<T> out;
  for (const T& x : a) {
    bool found = false;
    for (std::size_t j = 0; j < b.size() && !found; ++j) {
      if (!used[j] && same(x, b[j])) {
        used[j] = 1;
        found = true;
      }
    }
    if (!found) out.push_back(x);
  }
  return out;
}

// Why the locality argument does not hold between the two missions (empty when it does) for
// everything but the station list.
std::string global_difference(const mission::Mission& a, const mission::Mission& b) {
  const geometry::GridSpec &ga = a.grid, &gb = b.grid;
  if (ga.rows != gb.rows || ga.cols != gb.cols || ga.cell_m != gb.cell_m ||
      ga.fine_rows != gb.fine_rows || ga.fine_cols != gb.fine_cols ||
      ga.altitudes_m != gb.altitudes_m) {
    return "the grid differs";
  }
  if (!(a.uav == b.uav)) return "the UAV differs";
  if (!same_radio(a.radio, b.radio)) return "the radio differs";
  if (a.octomap_path != b.octomap_path) return "the OctoMap differs";
  if (a.start != b.start || a.destination != b.destination) {
    return "the start or the destination differs";
  }
  return {};
}

bool paper_model(const mission::Mission& m) {
  return m.radio.model == channel::RadioModel::free_space &&
         std::none_of(m.base_stations.begin(), m.base_stations.end(),
                      [](const channel::BaseStation& s) { return s.antenna.has_value(); });
}

bool unique_ids(const std::vector<channel::BaseStation>& s) {
  std::set<std::string> ids;
  for (const auto& b : s) {
    if (!ids.insert(b.id).second) return false;
  }
  return true;
}

}  // namespace

TouchedCells touched_cells(const mission::Mission& original, const mission::Mission& updated) {
  const geometry::GridSpec& g = original.grid;
  TouchedCells t;
  t.cells.assign(g.macro_count(), 0);
  const auto all = [&](std::string why) {
    std::fill(t.cells.begin(), t.cells.end(), std::uint8_t{1});
    t.count = t.cells.size();
    t.all = true;
    t.why_all = std::move(why);
    return t;
  };
  if (std::string why = global_difference(original, updated); !why.empty()) return all(why);

  // 1. Stations: changed ones by id, old and new positions with their reach.
  const auto& sa = original.base_stations;
  const auto& sb = updated.base_stations;
  if (!unique_ids(sa) || !unique_ids(sb)) return all("a station id appears twice");
  std::vector<std::pair<const channel::BaseStation*, double>> discs;  // (station, reach)
  const auto changed = [](const std::vector<channel::BaseStation>& from,
                          const std::vector<channel::BaseStation>& to) {
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < from.size(); ++i) {
      const auto it =
          std::find_if(to.begin(), to.end(), [&](const auto& s) { return s.id == from[i].id; });
      if (it == to.end() || !same_station(from[i], *it)) out.push_back(i);
    }
    return out;
  };
  const std::vector<std::size_t> gone = changed(sa, sb), come = changed(sb, sa);
  if (!gone.empty() || !come.empty()) {
    if (original.radio.min_sinr_db) {
      return all(
          "min_sinr_db is set: every station interferes with every link, so a station "
          "change can change the coverage of every cell");
    }
    if (sa.empty() != sb.empty()) {
      return all(
          "without base stations coverage is no constraint: adding the first or "
          "removing the last station changes every cell");
    }
    if (paper_model(original) != paper_model(updated)) {
      return all(
          "the coverage model changes between eq. 1 and the generic link budget (a "
          "station with an antenna appears or goes)");
    }
    const channel::CoverageField fa = fine::make_coverage(original);
    const channel::CoverageField fb = fine::make_coverage(updated);
    for (std::size_t i : gone) discs.push_back({&sa[i], fa.reach_m()[i]});
    for (std::size_t i : come) discs.push_back({&sb[i], fb.reach_m()[i]});
  }
  for (const auto& [s, reach_m] : discs) {
    if (!std::isfinite(reach_m)) return all("station \"" + s->id + "\" has an unbounded reach");
    // The bucket grid's margin (channel.cpp): rounding, and distances clamped at 1 m.
    mark_disc(g, s->position_m.head<2>(), reach_m * (1.0 + 1e-9) + 1.0, t.cells);
  }
  // 2. Zones, boxes and no-fly cells present in one mission only.
  constexpr double kMarginM = 1e-3;  // rounding of the distance tests
  const auto zone = [&](const geometry::NoFlyZone& z) {
    mark_disc(g, z.center_m, z.radius_m * (1.0 + 1e-9) + kMarginM, t.cells);
  };
  for (const auto& z : missing_from(original.no_fly_zones, updated.no_fly_zones, same_zone))
    zone(z);
  for (const auto& z : missing_from(updated.no_fly_zones, original.no_fly_zones, same_zone))
    zone(z);
  const double inflate_m = original.uav.safety_radius_m + kMarginM;
  const double top_m = g.altitudes_m.back();
  const auto box = [&](const geometry::Box& b) {
    if (b.min_m.z() - inflate_m > top_m || b.max_m.z() + inflate_m < 0.0) return;
    mark_rect(g,
              Rect{b.min_m.x() - inflate_m, b.min_m.y() - inflate_m, b.max_m.x() + inflate_m,
                   b.max_m.y() + inflate_m},
              t.cells);
  };
  for (const auto& b : missing_from(original.obstacles, updated.obstacles, same_box)) box(b);
  for (const auto& b : missing_from(updated.obstacles, original.obstacles, same_box)) box(b);
  const auto cell = [&](const geometry::MacroCell& c) {
    mark_rect(
        g, Rect{c.col * g.cell_m, c.row * g.cell_m, (c.col + 1) * g.cell_m, (c.row + 1) * g.cell_m},
        t.cells);
  };
  const auto same_cell = [](const geometry::MacroCell& a, const geometry::MacroCell& b) {
    return a == b;
  };
  for (const auto& c : missing_from(original.no_fly_cells, updated.no_fly_cells, same_cell))
    cell(c);
  for (const auto& c : missing_from(updated.no_fly_cells, original.no_fly_cells, same_cell))
    cell(c);
  t.count = rebuilt_count(ReusedWorld{nullptr, t.cells});
  return t;
}

// ---------------------------------------------------------------------------------------------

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

// Incremental re-planning: reuse warm.world for every cell the update does not touch
// (PlannerOptions
// ::reuse_world); returns the note that says what was rebuilt (empty without a world).
std::string reuse_previous_world(const WarmStart& warm, const mission::Mission& original,
                                 const mission::Mission& updated, PlannerOptions& o) {
  if (!warm.world) return {};
  TouchedCells t = touched_cells(original, updated);
  const std::size_t n = t.cells.size();
  std::string note = t.all ? "incremental re-plan: every voxel map rebuilt (" + t.why_all + ")"
                           : "incremental re-plan: " + std::to_string(t.count) + " of " +
                                 std::to_string(n) + " voxel maps rebuilt, the others reused";
  o.reuse_world = std::make_shared<const ReusedWorld>(ReusedWorld{warm.world, std::move(t.cells)});
  return note;
}

void add_note(PlannerResult& r, std::string note) {
  if (!note.empty()) r.stats.notes.push_back(std::move(note));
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
    std::string note = reuse_previous_world(warm, original, updated, o);
    res.planner = plan_mission(updated, o);
    add_note(res.planner, std::move(note));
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
  std::string note = reuse_previous_world(warm, original, updated, o);
  res.planner = plan_mission(updated, o);
  add_note(res.planner, std::move(note));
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
