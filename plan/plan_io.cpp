#include "plan/plan_io.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "util/atomic_write.hpp"
#include "util/json_reader.hpp"

namespace uavplan::plan {
namespace {

using json = nlohmann::json;

// ---------------------------------------------------------------------------------------------
// Writer. Hand-rolled so that the layout (one route step / waypoint per line) and the number
// rule are fixed here, not by a library version: doubles are the shortest decimal text that
// parses back to the same double (std::to_chars without a format, locale-independent), -0 → 0.

class Writer {
 public:
  std::string out;

  void raw(std::string_view s) { out += s; }

  void number(double v, const std::string& pointer) {
    if (!std::isfinite(v)) {
      throw std::invalid_argument("plan_to_json: " + pointer + " is not a finite number");
    }
    if (v == 0.0) v = 0.0;  // -0 → 0: the same plan must not print two ways
    std::array<char, 64> buf{};
    const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), v);
    out.append(buf.data(), res.ptr);
  }

  template <class Int>
  void integer(Int v) {
    std::array<char, 32> buf{};
    const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), v);
    out.append(buf.data(), res.ptr);
  }

  void string(const std::string& s) {
    // nlohmann escapes per RFC 8259; invalid UTF-8 is replaced rather than thrown.
    out += json(s).dump(-1, ' ', false, json::error_handler_t::replace);
  }

  void boolean(bool b) { out += b ? "true" : "false"; }
};

std::string idx(const char* base, std::size_t i, const char* field) {
  return std::string(base) + "/" + std::to_string(i) + "/" + field;
}

// ---------------------------------------------------------------------------------------------
// Reader helpers: every failure is an InputError(file, pointer, expectation).

using util::child;
using util::describe;

class Reader : public util::JsonReader {
 public:
  using JsonReader::JsonReader;

  int int32(const json& j, const std::string& pointer) const {
    return static_cast<int>(
        integer(j, pointer, std::numeric_limits<int>::min(), std::numeric_limits<int>::max()));
  }
};

// The member "cell" of object j at p: a macro cell [row, col].
geometry::MacroCell read_cell(const Reader& r, const json& j, const std::string& p) {
  const std::string pc = child(p, "cell");
  const json& cell = r.require(j, p, "cell");
  if (!cell.is_array() || cell.size() != 2) {
    r.fail(pc, "expected a macro cell [row, col], got " + describe(cell));
  }
  return {r.int32(cell[0], child(pc, 0)), r.int32(cell[1], child(pc, 1))};
}

RouteStep read_route_step(const Reader& r, const json& j, const std::string& p) {
  r.object(j, p);
  RouteStep s;
  s.cell = read_cell(r, j, p);
  s.battery = r.number(r.require(j, p, "battery"), child(p, "battery"));
  if (const json* v = r.find(j, "recharge")) s.recharge = r.boolean(*v, child(p, "recharge"));
  return s;
}

Waypoint read_waypoint(const Reader& r, const json& j, const std::string& p) {
  r.object(j, p);
  Waypoint w;
  w.t_s = r.number(r.require(j, p, "t_s"), child(p, "t_s"));
  const std::string pp = child(p, "position_m");
  const json& pos = r.require(j, p, "position_m");
  if (!pos.is_array() || pos.size() != 3) {
    r.fail(pp, "expected a position [x, y, z] in metres, got " + describe(pos));
  }
  for (std::size_t k = 0; k < 3; ++k) {
    w.position_m[static_cast<Eigen::Index>(k)] = r.number(pos[k], child(pp, k));
  }
  w.battery = r.number(r.require(j, p, "battery"), child(p, "battery"));
  if (const json* v = r.find(j, "event")) {
    const std::string pe = child(p, "event");
    const std::string name = r.string(*v, pe);
    const auto e = waypoint_event_from_string(name);
    if (!e) {
      r.fail(pe,
             "expected one of \"takeoff\", \"recharge\", \"land\", \"wait\", got " + describe(*v));
    }
    w.event = *e;
  }
  if (const json* v = r.find(j, "wait_s")) w.wait_s = r.number(*v, child(p, "wait_s"));
  return w;
}

mission::CoarseMethod read_coarse_method(const Reader& r, const json& coarse,
                                         const std::string& pc) {
  const json& method = r.require(coarse, pc, "method");
  const auto cm = mission::coarse_method_from_string(r.string(method, child(pc, "method")));
  if (!cm) {
    r.fail(child(pc, "method"),
           "expected \"paper\", \"energy\" or \"exact\", got " + describe(method));
  }
  return *cm;
}

PlanSummary read_summary(const Reader& r, const json& summary, const std::string& p) {
  r.object(summary, p);
  PlanSummary s;
  s.time_s = r.number(r.require(summary, p, "time_s"), p + "/time_s");
  s.distance_m = r.number(r.require(summary, p, "distance_m"), p + "/distance_m");
  s.energy = r.number(r.require(summary, p, "energy"), p + "/energy");
  s.min_battery = r.number(r.require(summary, p, "min_battery"), p + "/min_battery");
  s.recharges = static_cast<int>(r.integer(r.require(summary, p, "recharges"), p + "/recharges", 0,
                                           std::numeric_limits<int>::max()));
  s.coarse_steps =
      static_cast<int>(r.integer(r.require(summary, p, "coarse_steps"), p + "/coarse_steps", 0,
                                 std::numeric_limits<int>::max()));
  return s;
}

/// One member of a fleet plan's `fleet` array; `method` receives its coarse method.
FleetMember read_member(const Reader& r, const json& j, const std::string& p, Plan& plan) {
  r.object(j, p);
  FleetMember f;
  f.id = r.string(r.require(j, p, "id"), child(p, "id"));
  f.feasible = r.boolean(r.require(j, p, "feasible"), child(p, "feasible"));
  if (const json* v = r.find(j, "reason")) f.reason = r.string(*v, child(p, "reason"));
  const std::string pc = child(p, "coarse");
  const json* coarse = f.feasible ? &r.require(j, p, "coarse") : r.find(j, "coarse");
  if (coarse != nullptr) {
    r.object(*coarse, pc);
    plan.coarse_method = read_coarse_method(r, *coarse, pc);
    const std::string pr = child(pc, "route");
    const json& route = r.array(r.require(*coarse, pc, "route"), pr);
    for (std::size_t i = 0; i < route.size(); ++i)
      f.route.push_back(read_route_step(r, route[i], child(pr, i)));
  }
  if (const json* traj = r.find(j, "trajectory")) {
    const std::string pt = child(p, "trajectory");
    r.array(*traj, pt);
    for (std::size_t i = 0; i < traj->size(); ++i)
      f.trajectory.push_back(read_waypoint(r, (*traj)[i], child(pt, i)));
  } else {
    plan.coarse_only = true;
  }
  const json* summary = f.feasible ? &r.require(j, p, "summary") : r.find(j, "summary");
  if (summary != nullptr) f.summary = read_summary(r, *summary, child(p, "summary"));
  return f;
}

PadHold read_pad_hold(const Reader& r, const json& j, const std::string& p) {
  r.object(j, p);
  PadHold h;
  h.cell = read_cell(r, j, p);
  h.pad = static_cast<int>(
      r.integer(r.require(j, p, "pad"), child(p, "pad"), 0, std::numeric_limits<int>::max()));
  h.uav = r.string(r.require(j, p, "uav"), child(p, "uav"));
  h.from_s = r.number(r.require(j, p, "from_s"), child(p, "from_s"));
  h.to_s = r.number(r.require(j, p, "to_s"), child(p, "to_s"));
  return h;
}

/// The fleet plan's own fields (SPEC "Several UAVs"): fleet, summary, pads, notes.
void read_fleet_document(const Reader& r, const json& doc, const json& fleet, Plan& plan) {
  r.array(fleet, "/fleet");
  if (fleet.empty()) r.fail("/fleet", "expected at least one UAV, got []");
  for (std::size_t i = 0; i < fleet.size(); ++i)
    plan.fleet.push_back(read_member(r, fleet[i], child("/fleet", i), plan));
  const json* summary = plan.feasible ? &r.require(doc, "", "summary") : r.find(doc, "summary");
  if (summary != nullptr) {
    const std::string p = "/summary";
    r.object(*summary, p);
    FleetSummary& s = plan.fleet_summary;
    s.makespan_s = r.number(r.require(*summary, p, "makespan_s"), p + "/makespan_s");
    s.sum_time_s = r.number(r.require(*summary, p, "sum_time_s"), p + "/sum_time_s");
    s.wait_s = r.number(r.require(*summary, p, "wait_s"), p + "/wait_s");
    if (const json* v = r.find(*summary, "lower_bound_s"))
      s.lower_bound_s = r.number(*v, p + "/lower_bound_s");
    if (const json* v = r.find(*summary, "gap_s")) s.gap_s = r.number(*v, p + "/gap_s");
  }
  const json* pads = plan.feasible ? &r.require(doc, "", "pads") : r.find(doc, "pads");
  if (pads != nullptr) {
    r.array(*pads, "/pads");
    for (std::size_t i = 0; i < pads->size(); ++i)
      plan.pads.push_back(read_pad_hold(r, (*pads)[i], child("/pads", i)));
  }
  if (const json* notes = r.find(doc, "notes")) {
    r.array(*notes, "/notes");
    for (std::size_t i = 0; i < notes->size(); ++i)
      plan.notes.push_back(r.string((*notes)[i], child("/notes", i)));
  }
}

/// The project's extras after SPEC's fields: "fine" {"method"} and "seed".
void read_extras(const Reader& r, const json& doc, Plan& plan) {
  if (const json* fine = r.find(doc, "fine")) {
    r.object(*fine, "/fine");
    if (const json* m = r.find(*fine, "method")) {
      const auto fm = mission::fine_method_from_string(r.string(*m, "/fine/method"));
      if (!fm) r.fail("/fine/method", "expected \"q\" or \"exact\", got " + describe(*m));
      plan.fine_method = *fm;
    }
  }
  if (const json* seed = r.find(doc, "seed")) plan.seed = r.unsigned_integer(*seed, "/seed");
}

Plan read_document(const Reader& r, const json& doc) {
  Plan plan;
  r.object(doc, "");
  plan.mission = r.string(r.require(doc, "", "mission"), "/mission");
  plan.feasible = r.boolean(r.require(doc, "", "feasible"), "/feasible");
  if (const json* v = r.find(doc, "reason")) plan.reason = r.string(*v, "/reason");
  if (const json* fleet = r.find(doc, "fleet")) {
    read_fleet_document(r, doc, *fleet, plan);
    read_extras(r, doc, plan);
    return plan;
  }

  // An infeasible plan may stop after its reason; a feasible one needs coarse and summary.
  const json* coarse = plan.feasible ? &r.require(doc, "", "coarse") : r.find(doc, "coarse");
  if (coarse != nullptr) {
    r.object(*coarse, "/coarse");
    const json& method = r.require(*coarse, "/coarse", "method");
    const auto cm = mission::coarse_method_from_string(r.string(method, "/coarse/method"));
    if (!cm) {
      r.fail("/coarse/method",
             "expected \"paper\", \"energy\" or \"exact\", got " + describe(method));
    }
    plan.coarse_method = *cm;
    const json& route = r.array(r.require(*coarse, "/coarse", "route"), "/coarse/route");
    plan.route.reserve(route.size());
    for (std::size_t i = 0; i < route.size(); ++i) {
      plan.route.push_back(read_route_step(r, route[i], child("/coarse/route", i)));
    }
    if (const json* pol = r.find(*coarse, "policy")) {
      r.array(*pol, "/coarse/policy");
      for (std::size_t i = 0; i < pol->size(); ++i) {
        plan.policy.push_back(r.string((*pol)[i], child("/coarse/policy", i)));
      }
    }
  }

  const json* traj = r.find(doc, "trajectory");
  plan.coarse_only = traj == nullptr;
  if (traj != nullptr) {
    r.array(*traj, "/trajectory");
    plan.trajectory.reserve(traj->size());
    for (std::size_t i = 0; i < traj->size(); ++i) {
      plan.trajectory.push_back(read_waypoint(r, (*traj)[i], child("/trajectory", i)));
    }
  }

  const json* summary = plan.feasible ? &r.require(doc, "", "summary") : r.find(doc, "summary");
  if (summary != nullptr) {
    const std::string p = "/summary";
    r.object(*summary, p);
    PlanSummary& s = plan.summary;
    s.time_s = r.number(r.require(*summary, p, "time_s"), p + "/time_s");
    s.distance_m = r.number(r.require(*summary, p, "distance_m"), p + "/distance_m");
    s.energy = r.number(r.require(*summary, p, "energy"), p + "/energy");
    s.min_battery = r.number(r.require(*summary, p, "min_battery"), p + "/min_battery");
    s.recharges = static_cast<int>(r.integer(r.require(*summary, p, "recharges"), p + "/recharges",
                                             0, std::numeric_limits<int>::max()));
    s.coarse_steps =
        static_cast<int>(r.integer(r.require(*summary, p, "coarse_steps"), p + "/coarse_steps", 0,
                                   std::numeric_limits<int>::max()));
  }

  read_extras(r, doc, plan);
  return plan;
}

// The fleet layout (docs/fleet.md): the same route step / waypoint lines as a one-UAV plan,
// nested one level deeper under "fleet".
void write_route(Writer& w, const std::vector<RouteStep>& route, const std::string& base,
                 const char* indent) {
  w.raw("[");
  for (std::size_t i = 0; i < route.size(); ++i) {
    const RouteStep& s = route[i];
    w.raw(i == 0 ? "\n" : ",\n");
    w.raw(indent);
    w.raw("{\"cell\": [");
    w.integer(s.cell.row);
    w.raw(", ");
    w.integer(s.cell.col);
    w.raw("], \"battery\": ");
    w.number(s.battery, idx(base.c_str(), i, "battery"));
    if (s.recharge) w.raw(", \"recharge\": true");
    w.raw("}");
  }
  w.raw("]");
}

/// `close` goes before the closing bracket of a non-empty list (the one-UAV plan puts it on its
/// own line, the fleet's members do not).
void write_waypoints(Writer& w, const std::vector<Waypoint>& traj, const std::string& base,
                     const char* indent, const char* close = "") {
  w.raw("[");
  for (std::size_t i = 0; i < traj.size(); ++i) {
    const Waypoint& p = traj[i];
    w.raw(i == 0 ? "\n" : ",\n");
    w.raw(indent);
    w.raw("{\"t_s\": ");
    w.number(p.t_s, idx(base.c_str(), i, "t_s"));
    w.raw(", \"position_m\": [");
    for (Eigen::Index k = 0; k < 3; ++k) {
      if (k > 0) w.raw(", ");
      w.number(p.position_m[k], idx(base.c_str(), i, "position_m") + "/" + std::to_string(k));
    }
    w.raw("], \"battery\": ");
    w.number(p.battery, idx(base.c_str(), i, "battery"));
    if (p.wait_s != 0.0) {
      w.raw(", \"wait_s\": ");
      w.number(p.wait_s, idx(base.c_str(), i, "wait_s"));
    }
    if (p.event != WaypointEvent::none) {
      w.raw(", \"event\": \"");
      w.raw(to_string(p.event));
      w.raw("\"");
    }
    w.raw("}");
  }
  if (!traj.empty()) w.raw(close);
  w.raw("]");
}

void write_summary(Writer& w, const PlanSummary& s, const std::string& p) {
  w.raw("{\"time_s\": ");
  w.number(s.time_s, p + "/time_s");
  w.raw(", \"distance_m\": ");
  w.number(s.distance_m, p + "/distance_m");
  w.raw(", \"energy\": ");
  w.number(s.energy, p + "/energy");
  w.raw(", \"min_battery\": ");
  w.number(s.min_battery, p + "/min_battery");
  w.raw(", \"recharges\": ");
  w.integer(s.recharges);
  w.raw(", \"coarse_steps\": ");
  w.integer(s.coarse_steps);
  w.raw("}");
}

std::string fleet_plan_to_json(const Plan& plan) {
  Writer w;
  w.raw("{\n  \"mission\": ");
  w.string(plan.mission);
  w.raw(",\n  \"feasible\": ");
  w.boolean(plan.feasible);
  if (!plan.feasible || !plan.reason.empty()) {
    w.raw(",\n  \"reason\": ");
    w.string(plan.reason);
  }
  w.raw(",\n  \"fleet\": [");
  for (std::size_t u = 0; u < plan.fleet.size(); ++u) {
    const FleetMember& f = plan.fleet[u];
    const std::string pu = "/fleet/" + std::to_string(u);
    w.raw(u == 0 ? "\n    {\"id\": " : ",\n    {\"id\": ");
    w.string(f.id);
    w.raw(", \"feasible\": ");
    w.boolean(f.feasible);
    if (!f.feasible || !f.reason.empty()) {
      w.raw(", \"reason\": ");
      w.string(f.reason);
    }
    w.raw(",\n     \"coarse\": {\"method\": ");
    w.string(mission::to_string(plan.coarse_method));
    w.raw(", \"route\": ");
    write_route(w, f.route, pu + "/coarse/route", "       ");
    w.raw("}");
    if (!plan.coarse_only) {
      w.raw(",\n     \"trajectory\": ");
      write_waypoints(w, f.trajectory, pu + "/trajectory", "       ");
    }
    w.raw(",\n     \"summary\": ");
    write_summary(w, f.summary, pu + "/summary");
    w.raw("}");
  }
  w.raw(plan.fleet.empty() ? "]" : "\n  ]");
  const FleetSummary& s = plan.fleet_summary;
  w.raw(",\n  \"summary\": {\"makespan_s\": ");
  w.number(s.makespan_s, "/summary/makespan_s");
  w.raw(", \"sum_time_s\": ");
  w.number(s.sum_time_s, "/summary/sum_time_s");
  w.raw(", \"wait_s\": ");
  w.number(s.wait_s, "/summary/wait_s");
  w.raw(", \"lower_bound_s\": ");
  w.number(s.lower_bound_s, "/summary/lower_bound_s");
  w.raw(", \"gap_s\": ");
  w.number(s.gap_s, "/summary/gap_s");
  w.raw("},\n  \"pads\": [");
  for (std::size_t i = 0; i < plan.pads.size(); ++i) {
    const PadHold& h = plan.pads[i];
    w.raw(i == 0 ? "\n    {\"cell\": [" : ",\n    {\"cell\": [");
    w.integer(h.cell.row);
    w.raw(", ");
    w.integer(h.cell.col);
    w.raw("], \"pad\": ");
    w.integer(h.pad);
    w.raw(", \"uav\": ");
    w.string(h.uav);
    w.raw(", \"from_s\": ");
    w.number(h.from_s, idx("/pads", i, "from_s"));
    w.raw(", \"to_s\": ");
    w.number(h.to_s, idx("/pads", i, "to_s"));
    w.raw("}");
  }
  w.raw(plan.pads.empty() ? "]" : "\n  ]");
  w.raw(",\n  \"notes\": [");
  for (std::size_t i = 0; i < plan.notes.size(); ++i) {
    w.raw(i == 0 ? "\n    " : ",\n    ");
    w.string(plan.notes[i]);
  }
  w.raw(plan.notes.empty() ? "]" : "\n  ]");
  w.raw(",\n  \"fine\": {\"method\": ");
  w.string(mission::to_string(plan.fine_method));
  w.raw("},\n  \"seed\": ");
  w.integer(plan.seed);
  w.raw("\n}\n");
  return std::move(w.out);
}

}  // namespace

std::string plan_to_json(const Plan& plan) {
  if (plan.is_fleet()) return fleet_plan_to_json(plan);
  Writer w;
  w.raw("{\n  \"mission\": ");
  w.string(plan.mission);
  w.raw(",\n  \"feasible\": ");
  w.boolean(plan.feasible);
  if (!plan.feasible || !plan.reason.empty()) {
    w.raw(",\n  \"reason\": ");
    w.string(plan.reason);
  }
  w.raw(",\n  \"coarse\": {\n    \"method\": ");
  w.string(mission::to_string(plan.coarse_method));
  w.raw(",\n    \"route\": [");
  for (std::size_t i = 0; i < plan.route.size(); ++i) {
    const RouteStep& s = plan.route[i];
    w.raw(i == 0 ? "\n      {\"cell\": [" : ",\n      {\"cell\": [");
    w.integer(s.cell.row);
    w.raw(", ");
    w.integer(s.cell.col);
    w.raw("], \"battery\": ");
    w.number(s.battery, idx("/coarse/route", i, "battery"));
    if (s.recharge) w.raw(", \"recharge\": true");
    w.raw("}");
  }
  w.raw(plan.route.empty() ? "],\n    \"policy\": [" : "\n    ],\n    \"policy\": [");
  for (std::size_t i = 0; i < plan.policy.size(); ++i) {
    w.raw(i == 0 ? "\n      " : ",\n      ");
    w.string(plan.policy[i]);
  }
  w.raw(plan.policy.empty() ? "]\n  }" : "\n    ]\n  }");
  if (!plan.coarse_only) {
    w.raw(",\n  \"trajectory\": ");
    write_waypoints(w, plan.trajectory, "/trajectory", "    ", "\n  ");
  }
  w.raw(",\n  \"summary\": ");
  write_summary(w, plan.summary, "/summary");
  w.raw(",\n  \"fine\": {\"method\": ");
  w.string(mission::to_string(plan.fine_method));
  w.raw("},\n  \"seed\": ");
  w.integer(plan.seed);
  w.raw("\n}\n");
  return std::move(w.out);
}

void write_plan_atomic(const Plan& plan, const std::filesystem::path& file) {
  const std::string text = plan_to_json(plan);  // may throw before anything touches the disk
  util::write_file_atomic(file, text, "plan ");
}

Plan parse_plan(std::string_view json_text, const std::filesystem::path& source_name) {
  const Reader r(source_name.string());
  // Plans nest 4 levels (document, trajectory, waypoint, position); 16 leaves room and stops
  // "[[[[…" from exhausting the stack.
  constexpr int max_depth = 16;
  const json doc = util::parse_json_strict(json_text, r.file(), max_depth);
  return read_document(r, doc);
}

Plan read_plan(const std::filesystem::path& file) {
  const Reader r(file.string());
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    r.fail("", std::filesystem::exists(file, ec) ? "not a regular file" : "no such file");
  }
  constexpr std::uintmax_t max_bytes = 512u * 1024u * 1024u;
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec) r.fail("", "cannot read: " + ec.message());
  if (size > max_bytes) r.fail("", "file larger than 512 MiB");
  std::ifstream in(file, std::ios::binary);
  if (!in) r.fail("", "cannot open for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) r.fail("", "read error");
  return parse_plan(ss.str(), file);
}

}  // namespace uavplan::plan
