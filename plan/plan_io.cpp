#include "plan/plan_io.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "mission/detail/json_read.hpp"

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

using mission::detail::child;
using mission::detail::describe;

class Reader : public mission::detail::JsonReader {
 public:
  using JsonReader::JsonReader;

  const json& object(const json& j, const std::string& pointer) const {
    if (!j.is_object()) fail(pointer, "expected an object, got " + describe(j));
    return j;
  }
  const json& array(const json& j, const std::string& pointer) const {
    if (!j.is_array()) fail(pointer, "expected an array, got " + describe(j));
    return j;
  }
  const json* find(const json& obj, const char* key) const {
    const auto it = obj.find(key);
    return it == obj.end() ? nullptr : &*it;
  }
  const json& require(const json& obj, const std::string& pointer, const char* key) const {
    const json* v = find(obj, key);
    if (v == nullptr) fail(pointer, std::string("missing required field \"") + key + "\"");
    return *v;
  }
  double number(const json& j, const std::string& pointer) const {
    if (!j.is_number()) fail(pointer, "expected a number, got " + describe(j));
    const double v = j.get<double>();
    if (!std::isfinite(v))
      fail(pointer, "expected a number, got a number outside the range of a double");
    return v;
  }
  std::uint64_t unsigned_integer(const json& j, const std::string& pointer) const {
    if (!j.is_number_unsigned()) {
      fail(pointer, "expected an integer in [0, 18446744073709551615], got " + describe(j));
    }
    return j.get<std::uint64_t>();
  }
  int int32(const json& j, const std::string& pointer) const {
    return static_cast<int>(
        integer(j, pointer, std::numeric_limits<int>::min(), std::numeric_limits<int>::max()));
  }
  bool boolean(const json& j, const std::string& pointer) const {
    if (!j.is_boolean()) fail(pointer, "expected true or false, got " + describe(j));
    return j.get<bool>();
  }
  std::string string(const json& j, const std::string& pointer) const {
    if (!j.is_string()) fail(pointer, "expected a string, got " + describe(j));
    return j.get<std::string>();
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

/// Depth of nesting, checked before parsing into a DOM so that "[[[[…" cannot exhaust the stack.
bool nesting_within(std::string_view text, int max_depth) {
  int depth = 0;
  bool in_string = false;
  bool escape = false;
  for (char ch : text) {
    if (in_string) {
      if (escape) {
        escape = false;
      } else if (ch == '\\') {
        escape = true;
      } else if (ch == '"') {
        in_string = false;
      }
      continue;
    }
    if (ch == '"') {
      in_string = true;
    } else if (ch == '[' || ch == '{') {
      if (++depth > max_depth) return false;
    } else if (ch == ']' || ch == '}') {
      --depth;
    }
  }
  return true;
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
  const std::filesystem::path dir =
      file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
  // Hidden sibling ".NAME.tmp-XXXXXX" (appended piecewise: GCC 12 warns falsely on "." + s).
  std::string tmp_name(1, '.');
  tmp_name.append(file.filename().string()).append(".tmp-XXXXXX");
  std::string tmpl = (dir / tmp_name).string();
  const auto fail = [&](const std::string& what, int err) {
    throw std::system_error(err, std::generic_category(),
                            "cannot write plan " + file.string() + ": " + what);
  };
  const int fd = ::mkstemp(tmpl.data());
  if (fd < 0) fail("cannot create a temporary file in " + dir.string(), errno);
  const auto abandon = [&](const std::string& what) {
    const int err = errno;
    ::close(fd);
    ::unlink(tmpl.c_str());
    fail(what, err);
  };
  // mkstemp creates 0600; a plan is an ordinary document: 0644 (less the umask) like any file.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  if (::fchmod(fd, static_cast<mode_t>(0644) & ~mask) != 0) abandon("fchmod of " + tmpl);
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      abandon("write to " + tmpl);
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) abandon("fsync of " + tmpl);
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmpl.c_str());
    fail("close of " + tmpl, err);
  }
  if (::rename(tmpl.c_str(), file.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmpl.c_str());
    fail("rename of " + tmpl, err);
  }
  // Make the rename itself durable; a failure here leaves a complete file, so it is not fatal.
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

Plan parse_plan(std::string_view json_text, const std::filesystem::path& source_name) {
  const Reader r(source_name.string());
  constexpr int max_depth = 16;
  if (!nesting_within(json_text, max_depth)) {
    r.fail("", "nesting deeper than " + std::to_string(max_depth) + " levels");
  }
  json doc;
  try {
    doc = json::parse(json_text.begin(), json_text.end());
  } catch (const json::parse_error& e) {
    // Byte offset → line and column for a human.
    std::size_t line = 1, col = 1;
    const std::size_t end = std::min<std::size_t>(e.byte == 0 ? 0 : e.byte - 1, json_text.size());
    for (std::size_t i = 0; i < end; ++i) {
      if (json_text[i] == '\n') {
        ++line;
        col = 1;
      } else {
        ++col;
      }
    }
    r.fail("", "not valid JSON (line " + std::to_string(line) + ", column " + std::to_string(col) +
                   ")");
  } catch (const json::exception& e) {
    // nlohmann refuses numbers beyond a double's range (out_of_range 406, "1e400") while lexing.
    std::string what = e.what();  // "[json.exception.out_of_range.406] number overflow ..."
    if (const auto pos = what.find("] "); pos != std::string::npos) what = what.substr(pos + 2);
    r.fail("", "not a valid plan: " + what);
  }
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
