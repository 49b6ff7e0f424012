#include "mission/mission.hpp"

#include <algorithm>
#include <cstdio>

namespace uavplan::mission {

const char* to_string(CoarseMethod m) {
  switch (m) {
    case CoarseMethod::paper:
      return "paper";
    case CoarseMethod::energy:
      return "energy";
    case CoarseMethod::exact:
      return "exact";
  }
  return "?";
}

const char* to_string(FineMethod m) { return m == FineMethod::q ? "q" : "exact"; }

std::optional<CoarseMethod> coarse_method_from_string(const std::string& s) {
  if (s == "paper") return CoarseMethod::paper;
  if (s == "energy") return CoarseMethod::energy;
  if (s == "exact") return CoarseMethod::exact;
  return std::nullopt;
}

std::optional<FineMethod> fine_method_from_string(const std::string& s) {
  if (s == "q") return FineMethod::q;
  if (s == "exact") return FineMethod::exact;
  return std::nullopt;
}

bool Mission::is_power_station(const geometry::MacroCell& c) const {
  return c == start ||
         std::find(power_stations.begin(), power_stations.end(), c) != power_stations.end();
}

bool Mission::is_no_fly_cell(const geometry::MacroCell& c) const {
  return std::find(no_fly_cells.begin(), no_fly_cells.end(), c) != no_fly_cells.end();
}

namespace {

/// Bytes below 0x20 and DEL as \n, \t, \r or \xHH: a message must stay one line, and keys or
/// ids taken from the input (a key "a\nb" in a pointer, an unknown id) may hold any of them.
std::string one_line(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (const char ch : s) {
    const auto u = static_cast<unsigned char>(ch);
    if (u >= 0x20 && u != 0x7f) {
      out += ch;
    } else if (ch == '\n') {
      out += "\\n";
    } else if (ch == '\t') {
      out += "\\t";
    } else if (ch == '\r') {
      out += "\\r";
    } else {
      char buf[5];
      std::snprintf(buf, sizeof buf, "\\x%02x", u);
      out += buf;
    }
  }
  return out;
}

std::string join_error(const std::string& file, const std::string& pointer,
                       const std::string& message) {
  std::string s = file.empty() ? std::string("<mission>") : file;
  s += ": ";
  if (!pointer.empty()) s += pointer + ": ";
  return one_line(s + message);
}

}  // namespace

InputError::InputError(std::string file, std::string pointer, std::string message)
    : std::runtime_error(join_error(file, pointer, message)),
      file_(std::move(file)),
      pointer_(std::move(pointer)),
      message_(std::move(message)) {}

}  // namespace uavplan::mission
