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

RouteStep read_route_step(const Reader& r, const json& j, const std::string& p) {
  r.object(j, p);
  RouteStep s;
  const std::string pc = child(p, "cell");
  const json& cell = r.require(j, p, "cell");
  if (!cell.is_array() || cell.size() != 2) {
    r.fail(pc, "expected a macro cell [row, col], got " + describe(cell));
  }
  s.cell.row = r.int32(cell[0], child(pc, 0));
  s.cell.col = r.int32(cell[1], child(pc, 1));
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
    if (!e) r.fail(pe, "expected one of \"takeoff\", \"recharge\", \"land\", got " + describe(*v));
    w.event = *e;
  }
  return w;
}

Plan read_document(const Reader& r, const json& doc) {
  Plan plan;
  r.object(doc, "");
  plan.mission = r.string(r.require(doc, "", "mission"), "/mission");
  plan.feasible = r.boolean(r.require(doc, "", "feasible"), "/feasible");
  if (const json* v = r.find(doc, "reason")) plan.reason = r.string(*v, "/reason");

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

  if (const json* fine = r.find(doc, "fine")) {
    r.object(*fine, "/fine");
    if (const json* m = r.find(*fine, "method")) {
      const auto fm = mission::fine_method_from_string(r.string(*m, "/fine/method"));
      if (!fm) r.fail("/fine/method", "expected \"q\" or \"exact\", got " + describe(*m));
      plan.fine_method = *fm;
    }
  }
  if (const json* seed = r.find(doc, "seed")) plan.seed = r.unsigned_integer(*seed, "/seed");
  return plan;
}

}  // namespace

std::string plan_to_json(const Plan& plan) {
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
    w.raw(",\n  \"trajectory\": [");
    for (std::size_t i = 0; i < plan.trajectory.size(); ++i) {
      const Waypoint& p = plan.trajectory[i];
      w.raw(i == 0 ? "\n    {\"t_s\": " : ",\n    {\"t_s\": ");
      w.number(p.t_s, idx("/trajectory", i, "t_s"));
      w.raw(", \"position_m\": [");
      for (Eigen::Index k = 0; k < 3; ++k) {
        if (k > 0) w.raw(", ");
        w.number(p.position_m[k], idx("/trajectory", i, "position_m") + "/" + std::to_string(k));
      }
      w.raw("], \"battery\": ");
      w.number(p.battery, idx("/trajectory", i, "battery"));
      if (p.event != WaypointEvent::none) {
        w.raw(", \"event\": \"");
        w.raw(to_string(p.event));
        w.raw("\"");
      }
      w.raw("}");
    }
    w.raw(plan.trajectory.empty() ? "]" : "\n  ]");
  }
  const PlanSummary& s = plan.summary;
  w.raw(",\n  \"summary\": {\"time_s\": ");
  w.number(s.time_s, "/summary/time_s");
  w.raw(", \"distance_m\": ");
  w.number(s.distance_m, "/summary/distance_m");
  w.raw(", \"energy\": ");
  w.number(s.energy, "/summary/energy");
  w.raw(", \"min_battery\": ");
  w.number(s.min_battery, "/summary/min_battery");
  w.raw(", \"recharges\": ");
  w.integer(s.recharges);
  w.raw(", \"coarse_steps\": ");
  w.integer(s.coarse_steps);
  w.raw("},\n  \"fine\": {\"method\": ");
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
