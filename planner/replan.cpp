#include "planner/replan.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>

#include "fine/fine_mdp.hpp"
#include "geometry/grid.hpp"
#include "mission/mission_io.hpp"

namespace uavplan::planner {
namespace {

using json = nlohmann::json;

constexpr const char* kKeys[] = {"move_base_stations", "remove_base_stations", "add_base_stations",
                                 "add_no_fly_zones",   "add_no_fly_cells",     "add_obstacles"};

std::string describe(const json& j) {
  std::string text = j.dump(-1, ' ', false, json::error_handler_t::replace);
  if (text.size() > 60) text = text.substr(0, 56) + "...";
  return text;
}

std::string cell_text(const geometry::MacroCell& c) {
  std::ostringstream s;
  s << '[' << c.row << ", " << c.col << ']';
  return s.str();
}

// The mission reader validates a list exactly as in a mission file: wrap the list into a mission
// document with the mission's grid and end cells, parse it, and move the pointer of any error
// from the mission field to the update field ("/no_fly_zones/2/top_m" →
// "/add_no_fly_zones/2/top_m").
mission::Mission read_as_mission(const mission::Mission& m, const std::string& mission_key,
                                 const std::string& update_key, const json& list,
                                 const std::filesystem::path& source) {
  json doc;
  doc["grid"] = {{"rows", m.grid.rows},
                 {"cols", m.grid.cols},
                 {"cell_m", m.grid.cell_m},
                 {"fine",
                  {{"rows", m.grid.fine_rows},
                   {"cols", m.grid.fine_cols},
                   {"altitudes_m", m.grid.altitudes_m}}}};
  doc["start"] = {m.start.row, m.start.col};
  doc["destination"] = {m.destination.row, m.destination.col};
  doc[mission_key] = list;
  try {
    return mission::parse_mission(doc.dump(), source);
  } catch (const mission::InputError& e) {
    std::string p = e.pointer();
    const std::string from = "/" + mission_key;
    if (p.rfind(from, 0) == 0) p = "/" + update_key + p.substr(from.size());
    throw mission::InputError(source.string(), p, e.message());
  }
}

[[noreturn]] void fail(const std::filesystem::path& src, const std::string& pointer,
                       const std::string& msg) {
  throw mission::InputError(src.string(), pointer, msg);
}

const json& require_array(const json& doc, const char* key, const std::filesystem::path& src) {
  const json& v = doc.at(key);
  if (!v.is_array()) fail(src, std::string("/") + key, "expected an array, got " + describe(v));
  return v;
}

bool has_station(const std::vector<channel::BaseStation>& s, const std::string& id) {
  return std::any_of(s.begin(), s.end(), [&](const auto& b) { return b.id == id; });
}

}  // namespace

MapUpdate parse_update(std::string_view json_text, const std::filesystem::path& src,
                       const mission::Mission& m) {
  json doc;
  try {
    doc = json::parse(json_text);
  } catch (const json::parse_error& e) {
    fail(src, "", std::string("expected JSON text (") + e.what() + ")");
  }
  std::string known;
  for (const char* k : kKeys) known += (known.empty() ? "" : ", ") + std::string(k);
  if (!doc.is_object())
    fail(src, "", "expected an object (fields: " + known + "), got " + describe(doc));
  for (const auto& item : doc.items()) {
    if (std::none_of(std::begin(kKeys), std::end(kKeys),
                     [&](const char* k) { return item.key() == k; })) {
      fail(src, "/" + item.key(), "unknown field; expected one of " + known);
    }
  }
  MapUpdate u;
  // 1. Removals: ids of the mission's stations, each once.
  if (doc.contains("remove_base_stations")) {
    const json& a = require_array(doc, "remove_base_stations", src);
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string p = "/remove_base_stations/" + std::to_string(i);
      if (!a[i].is_string())
        fail(src, p, "expected a station id (a string), got " + describe(a[i]));
      const std::string id = a[i].get<std::string>();
      if (!has_station(m.base_stations, id)) {
        fail(src, p, "expected the id of one of the mission's base stations, got \"" + id + "\"");
      }
      if (std::find(u.remove_base_stations.begin(), u.remove_base_stations.end(), id) !=
          u.remove_base_stations.end()) {
        fail(src, p, "expected each id once, got \"" + id + "\" again");
      }
      u.remove_base_stations.push_back(id);
    }
  }
  // 2. Moves: {id, position_m}, of a station that stays, each once; the position with the reader's
  //    base-station rules.
  if (doc.contains("move_base_stations")) {
    const json& a = require_array(doc, "move_base_stations", src);
    json stations = json::array();
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string p = "/move_base_stations/" + std::to_string(i);
      if (!a[i].is_object()) {
        fail(src, p, "expected an object {\"id\", \"position_m\"}, got " + describe(a[i]));
      }
      for (const auto& item : a[i].items()) {
        if (item.key() != "id" && item.key() != "position_m") {
          fail(src, p + "/" + item.key(), "unknown field; expected id or position_m");
        }
      }
      if (!a[i].contains("id") || !a[i]["id"].is_string()) {
        fail(src, p + "/id", "expected a station id (a string)");
      }
      if (!a[i].contains("position_m")) fail(src, p + "/position_m", "expected a point [x, y, z]");
      const std::string id = a[i]["id"].get<std::string>();
      if (!has_station(m.base_stations, id)) {
        fail(src, p + "/id",
             "expected the id of one of the mission's base stations, got \"" + id + "\"");
      }
      if (std::find(u.remove_base_stations.begin(), u.remove_base_stations.end(), id) !=
          u.remove_base_stations.end()) {
        fail(src, p + "/id", "expected a station that is not removed, got \"" + id + "\"");
      }
      for (const auto& mv : u.move_base_stations) {
        if (mv.id == id)
          fail(src, p + "/id", "expected each station moved once, got \"" + id + "\" again");
      }
      u.move_base_stations.push_back({id, {}});
      stations.push_back({{"id", id}, {"position_m", a[i]["position_m"]}});
    }
    const mission::Mission w =
        read_as_mission(m, "base_stations", "move_base_stations", stations, src);
    for (std::size_t i = 0; i < w.base_stations.size(); ++i) {
      u.move_base_stations[i].position_m = w.base_stations[i].position_m;
    }
  }
  // 3. Additions, each list with the reader's own rules; added station ids must be new.
  if (doc.contains("add_base_stations")) {
    const json& a = require_array(doc, "add_base_stations", src);
    u.add_base_stations =
        read_as_mission(m, "base_stations", "add_base_stations", a, src).base_stations;
    for (std::size_t i = 0; i < u.add_base_stations.size(); ++i) {
      const std::string& id = u.add_base_stations[i].id;
      const bool removed = std::find(u.remove_base_stations.begin(), u.remove_base_stations.end(),
                                     id) != u.remove_base_stations.end();
      if (has_station(m.base_stations, id) && !removed) {
        fail(src, "/add_base_stations/" + std::to_string(i) + "/id",
             "expected an id not used by the mission's stations, got \"" + id + "\"");
      }
    }
  }
  if (doc.contains("add_no_fly_zones")) {
    const json& a = require_array(doc, "add_no_fly_zones", src);
    u.add_no_fly_zones =
        read_as_mission(m, "no_fly_zones", "add_no_fly_zones", a, src).no_fly_zones;
  }
  if (doc.contains("add_obstacles")) {
    const json& a = require_array(doc, "add_obstacles", src);
    u.add_obstacles = read_as_mission(m, "obstacles", "add_obstacles", a, src).obstacles;
  }
  if (doc.contains("add_no_fly_cells")) {
    const json& a = require_array(doc, "add_no_fly_cells", src);
    u.add_no_fly_cells =
        read_as_mission(m, "no_fly_cells", "add_no_fly_cells", a, src).no_fly_cells;
    for (std::size_t i = 0; i < u.add_no_fly_cells.size(); ++i) {
      const auto& c = u.add_no_fly_cells[i];
      if (m.is_power_station(c)) {
        fail(src, "/add_no_fly_cells/" + std::to_string(i),
             "expected a cell that is not a power station, got " + cell_text(c));
      }
    }
  }
  return u;
}

MapUpdate read_update(const std::filesystem::path& file, const mission::Mission& m) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    fail(file, "", "expected an update file (JSON), but it does not exist or is not a file");
  }
  if (std::filesystem::file_size(file, ec) > mission::MissionLimits::max_file_bytes) {
    fail(file, "", "expected at most 16 MiB of JSON");
  }
  std::ifstream f(file, std::ios::binary);
  std::ostringstream text;
  text << f.rdbuf();
  if (!f && !f.eof()) fail(file, "", "cannot read the file");
  return parse_update(text.str(), file, m);
}

mission::Mission apply_update(const mission::Mission& m, const MapUpdate& u) {
  mission::Mission out = m;
  auto& bs = out.base_stations;
  for (const std::string& id : u.remove_base_stations) {
    const auto it = std::find_if(bs.begin(), bs.end(), [&](const auto& b) { return b.id == id; });
    if (it == bs.end()) throw std::invalid_argument("apply_update: no base station \"" + id + "\"");
    bs.erase(it);
  }
  for (const auto& mv : u.move_base_stations) {
    const auto it =
        std::find_if(bs.begin(), bs.end(), [&](const auto& b) { return b.id == mv.id; });
    if (it == bs.end())
      throw std::invalid_argument("apply_update: no base station \"" + mv.id + "\"");
    it->position_m = mv.position_m;
  }
  for (const auto& s : u.add_base_stations) {
    if (has_station(bs, s.id))
      throw std::invalid_argument("apply_update: station \"" + s.id + "\" exists");
    bs.push_back(s);
  }
  out.no_fly_zones.insert(out.no_fly_zones.end(), u.add_no_fly_zones.begin(),
                          u.add_no_fly_zones.end());
  out.obstacles.insert(out.obstacles.end(), u.add_obstacles.begin(), u.add_obstacles.end());
  for (const auto& c : u.add_no_fly_cells) {
    if (!geometry::contains(m.grid, c) || c == m.start || c == m.destination ||
        m.is_power_station(c)) {
      throw std::invalid_argument("apply_update: cell " + cell_text(c) + " cannot become no-fly");
    }
    if (!out.is_no_fly_cell(c)) out.no_fly_cells.push_back(c);
  }
  return out;
}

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
  s.battery = leave_b - fine::segment_energy(w[i].position_m, s.position_m, uav);
  s.t_s = depart_s + fine::segment_time_s(w[i].position_m, s.position_m, uav);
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

void fill_summary(plan::Plan& p, const mission::UavParams& uav) {
  plan::PlanSummary& s = p.summary;
  const auto& w = p.trajectory;
  s.time_s = w.back().t_s;
  s.distance_m = 0.0;
  s.energy = 0.0;
  s.min_battery = 1.0;
  s.recharges = 0;
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (i > 0) {
      s.distance_m += (w[i].position_m - w[i - 1].position_m).norm();
      s.energy += fine::segment_energy(w[i - 1].position_m, w[i].position_m, uav);
    }
    s.min_battery = std::min(s.min_battery, w[i].battery);
    if (w[i].event == plan::WaypointEvent::recharge) ++s.recharges;
  }
  s.coarse_steps = static_cast<int>(p.route.size()) - 1;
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
  fill_summary(res.plan, updated.uav);
  return res;
}

}  // namespace uavplan::planner
