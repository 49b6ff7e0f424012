// The strict mission reader (SPEC "Mission file"). One pass over the parsed document: every
// object checks its keys against the known ones first (unknown → error with the nearest name),
// then reads each field with its type and range; cross-field rules (cells inside the grid,
// start/destination not no-fly, duplicates) follow once the grid is known.
#include "mission/mission_io.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <system_error>
#include <utility>

#include "mission/detail/json_read.hpp"

namespace uavplan::mission {
namespace {

using json = nlohmann::json;

// ---------------------------------------------------------------------------------------------
// Text helpers

/// Bounds and parameters as text: integral values without exponent ("10000000", not "1e+07").
std::string fmt(double v) {
  if (std::abs(v) < 1e15 && v == std::floor(v)) return std::to_string(static_cast<std::int64_t>(v));
  std::array<char, 64> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return std::string(buf.data(), r.ptr);
}

using detail::child;
using detail::describe;
using detail::escape_pointer_token;

struct Range {
  double lo;
  double hi;
  bool lo_open{false};
  bool hi_open{false};
  const char* unit{""};

  bool contains(double v) const {
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  std::string text() const {
    // Appending (not "(" + fmt(...)) sidesteps a GCC 12 -Wrestrict false positive.
    std::string s(lo_open ? "(" : "[");
    s += fmt(lo);
    s += ", ";
    s += fmt(hi);
    s += hi_open ? ")" : "]";
    if (*unit) {
      s += ' ';
      s += unit;
    }
    return s;
  }
};

/// Levenshtein distance, case-insensitive: for "did you mean" suggestions.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  auto lower = [](char ch) {
    return (ch >= 'A' && ch <= 'Z') ? static_cast<char>(ch - 'A' + 'a') : ch;
  };
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t subst = prev[j - 1] + (lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, subst});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

// ---------------------------------------------------------------------------------------------
// The reader

class Reader : public detail::JsonReader {
 public:
  using JsonReader::JsonReader;

  /// An object with a fixed set of known keys. Unknown keys are rejected on construction.
  class Obj {
   public:
    Obj(const Reader& r, const json& j, std::string pointer,
        std::initializer_list<const char*> known)
        : r_(r), j_(j), pointer_(std::move(pointer)), known_(known) {
      if (!j.is_object()) {
        std::string fields;
        for (const char* k : known_) fields += (fields.empty() ? "" : ", ") + std::string(k);
        r.fail(pointer_, "expected an object (fields: " + fields + "), got " + describe(j));
      }
      for (const auto& item : j.items()) {
        const std::string& key = item.key();
        if (std::find_if(known_.begin(), known_.end(), [&](const char* k) { return key == k; }) ==
            known_.end()) {
          r.fail(child(pointer_, key), unknown_message(key));
        }
      }
    }
    const json* find(const char* key) const {
      const auto it = j_.find(key);
      return it == j_.end() ? nullptr : &*it;
    }
    const json& require(const char* key) const {
      const json* v = find(key);
      if (v == nullptr) r_.fail(pointer_, std::string("missing required field \"") + key + "\"");
      return *v;
    }
    std::string at(const char* key) const { return child(pointer_, key); }
    const std::string& pointer() const { return pointer_; }

   private:
    std::string unknown_message(const std::string& key) const {
      const char* best = nullptr;
      std::size_t best_d = std::numeric_limits<std::size_t>::max();
      for (const char* k : known_) {
        const std::size_t d = edit_distance(key, k);
        if (d < best_d) {
          best_d = d;
          best = k;
        }
      }
      const std::string_view b = best ? best : "";
      const bool prefix =
          !key.empty() && (b.starts_with(key) || std::string_view(key).starts_with(b));
      if (best && (best_d <= std::max<std::size_t>(2, b.size() / 3) || prefix)) {
        return std::string("unknown field; did you mean \"") + best + "\"?";
      }
      std::string fields;
      for (const char* k : known_) fields += (fields.empty() ? "" : ", ") + std::string(k);
      return "unknown field; expected one of: " + fields;
    }

    const Reader& r_;
    const json& j_;
    std::string pointer_;
    std::vector<const char*> known_;
  };

  double number(const json& j, const std::string& pointer, const Range& range) const {
    if (!j.is_number())
      fail(pointer, "expected a number in " + range.text() + ", got " + describe(j));
    const double v = j.get<double>();
    if (!std::isfinite(v) || !range.contains(v)) {
      fail(pointer, "expected a number in " + range.text() + ", got " + describe(j));
    }
    return v;
  }

  std::string string(const json& j, const std::string& pointer, std::size_t max_bytes) const {
    const std::string expect =
        "expected a non-empty string of at most " + std::to_string(max_bytes) + " bytes";
    if (!j.is_string()) fail(pointer, expect + ", got " + describe(j));
    const auto& s = j.get_ref<const std::string&>();
    if (s.empty() || s.size() > max_bytes) fail(pointer, expect + ", got " + describe(j));
    return s;
  }

  /// An array of exactly `n` numbers in `range` (vectors such as position_m).
  std::vector<double> numbers(const json& j, const std::string& pointer, std::size_t n,
                              const char* shape, const Range& range) const {
    if (!j.is_array() || j.size() != n) {
      fail(pointer, std::string("expected ") + shape + " (" + std::to_string(n) + " numbers in " +
                        range.text() + "), got " + describe(j));
    }
    std::vector<double> v;
    for (std::size_t i = 0; i < n; ++i) v.push_back(number(j[i], child(pointer, i), range));
    return v;
  }

  /// A macro cell [row, col] inside the grid.
  geometry::MacroCell cell(const json& j, const std::string& pointer,
                           const geometry::GridSpec& g) const {
    if (!j.is_array() || j.size() != 2) {
      fail(pointer, "expected a cell [row, col] with row in [0, " + std::to_string(g.rows - 1) +
                        "] and col in [0, " + std::to_string(g.cols - 1) + "], got " + describe(j));
    }
    const auto row = integer(j[0], child(pointer, std::size_t{0}), 0, g.rows - 1);
    const auto col = integer(j[1], child(pointer, std::size_t{1}), 0, g.cols - 1);
    return {static_cast<int>(row), static_cast<int>(col)};
  }

  const json& array(const json& j, const std::string& pointer, const char* of,
                    std::size_t max_size) const {
    const std::string expect =
        std::string("expected an array of at most ") + std::to_string(max_size) + " " + of;
    if (!j.is_array()) fail(pointer, expect + ", got " + describe(j));
    if (j.size() > max_size) {
      fail(pointer, expect + ", got " + std::to_string(j.size()) + " elements");
    }
    return j;
  }
};

using Obj = Reader::Obj;

// ---------------------------------------------------------------------------------------------
// Sections

geometry::GridSpec read_grid(const Reader& r, const json& j) {
  const Obj o(r, j, "/grid", {"rows", "cols", "cell_m", "fine"});
  geometry::GridSpec g;
  if (const json* v = o.find("rows")) {
    g.rows = static_cast<int>(r.integer(*v, o.at("rows"), 1, MissionLimits::max_rows));
  }
  if (const json* v = o.find("cols")) {
    g.cols = static_cast<int>(r.integer(*v, o.at("cols"), 1, MissionLimits::max_rows));
  }
  if (const json* v = o.find("cell_m"))
    g.cell_m = r.number(*v, o.at("cell_m"), {1.0, 1e5, false, false, "m"});
  if (const json* f = o.find("fine")) {
    const Obj fo(r, *f, o.at("fine"), {"rows", "cols", "altitudes_m"});
    if (const json* v = fo.find("rows")) {
      g.fine_rows = static_cast<int>(r.integer(*v, fo.at("rows"), 1, MissionLimits::max_fine));
    }
    if (const json* v = fo.find("cols")) {
      g.fine_cols = static_cast<int>(r.integer(*v, fo.at("cols"), 1, MissionLimits::max_fine));
    }
    if (const json* v = fo.find("altitudes_m")) {
      const std::string p = fo.at("altitudes_m");
      const Range alt{0.0, 1e4, true, false, "m"};
      if (!v->is_array() || v->empty() || v->size() > MissionLimits::max_altitudes) {
        r.fail(p, "expected an array of 1 to " + std::to_string(MissionLimits::max_altitudes) +
                      " altitudes in " + alt.text() + ", strictly increasing, got " + describe(*v));
      }
      g.altitudes_m.clear();
      for (std::size_t i = 0; i < v->size(); ++i) {
        const double a = r.number((*v)[i], child(p, i), alt);
        if (!g.altitudes_m.empty() && a <= g.altitudes_m.back()) {
          r.fail(child(p, i), "expected an altitude above the previous one (" +
                                  fmt(g.altitudes_m.back()) +
                                  " m): altitudes must be strictly "
                                  "increasing, got " +
                                  describe((*v)[i]));
        }
        g.altitudes_m.push_back(a);
      }
    }
  }
  // Bound the total before anyone allocates per-voxel storage.
  const std::uint64_t voxels = static_cast<std::uint64_t>(g.rows) *
                               static_cast<std::uint64_t>(g.cols) *
                               static_cast<std::uint64_t>(g.fine_rows) *
                               static_cast<std::uint64_t>(g.fine_cols) * g.altitudes_m.size();
  if (voxels > MissionLimits::max_voxels) {
    r.fail("/grid", "expected at most " + std::to_string(MissionLimits::max_voxels) +
                        " fine voxels in total (rows·cols·fine.rows·fine.cols·altitudes), got " +
                        std::to_string(voxels));
  }
  return g;
}

UavParams read_uav(const Reader& r, const json& j) {
  const Obj o(r, j, "/uav",
              {"speed_mps", "endurance_s", "min_battery", "climb_s_per_m", "safety_radius_m",
               "recharge_s"});
  UavParams u;
  auto opt = [&](const char* key, double& field, const Range& range) {
    if (const json* v = o.find(key)) field = r.number(*v, o.at(key), range);
  };
  opt("speed_mps", u.speed_mps, {0.0, 1000.0, true, false, "m/s"});
  opt("endurance_s", u.endurance_s, {0.0, 1e7, true, false, "s"});
  opt("min_battery", u.min_battery, {0.0, 1.0, false, true, "(fraction of a full battery)"});
  opt("climb_s_per_m", u.climb_s_per_m, {0.0, 1000.0, false, false, "s/m"});
  opt("safety_radius_m", u.safety_radius_m, {0.0, 1000.0, false, false, "m"});
  opt("recharge_s", u.recharge_s, {0.0, 1e7, false, false, "s"});
  return u;
}

/// A list of distinct macro cells (power stations, no-fly cells).
std::vector<geometry::MacroCell> read_cells(const Reader& r, const json& j, const std::string& p,
                                            const geometry::GridSpec& g) {
  r.array(j, p, "cells [row, col]", g.macro_count());
  std::vector<geometry::MacroCell> cells;
  std::vector<int> first_index(g.macro_count(), -1);
  for (std::size_t i = 0; i < j.size(); ++i) {
    const auto c = r.cell(j[i], child(p, i), g);
    int& first = first_index[geometry::macro_index(g, c)];
    if (first >= 0) {
      r.fail(child(p, i), "expected each cell once, got " + geometry::to_string(c) +
                              " again (first at " + child(p, static_cast<std::size_t>(first)) +
                              ")");
    }
    first = static_cast<int>(i);
    cells.push_back(c);
  }
  return cells;
}

const Range kCoordinate{-1e7, 1e7, false, false, "m"};

std::vector<geometry::NoFlyZone> read_zones(const Reader& r, const json& j) {
  const std::string p = "/no_fly_zones";
  r.array(j, p, "zones", MissionLimits::max_zones);
  std::vector<geometry::NoFlyZone> zones;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const Obj o(r, j[i], child(p, i), {"center_m", "radius_m", "top_m"});
    geometry::NoFlyZone z;
    const auto c =
        r.numbers(o.require("center_m"), o.at("center_m"), 2, "a point [x, y]", kCoordinate);
    z.center_m = {c[0], c[1]};
    z.radius_m = r.number(o.require("radius_m"), o.at("radius_m"), {0.0, 1e6, true, false, "m"});
    z.top_m = r.number(o.require("top_m"), o.at("top_m"), {0.0, 1e5, true, false, "m"});
    zones.push_back(z);
  }
  return zones;
}

std::vector<geometry::Box> read_obstacles(const Reader& r, const json& j) {
  const std::string p = "/obstacles";
  r.array(j, p, "boxes", MissionLimits::max_obstacles);
  std::vector<geometry::Box> boxes;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const Obj o(r, j[i], child(p, i), {"min_m", "max_m"});
    const auto lo =
        r.numbers(o.require("min_m"), o.at("min_m"), 3, "a point [x, y, z]", kCoordinate);
    const auto hi =
        r.numbers(o.require("max_m"), o.at("max_m"), 3, "a point [x, y, z]", kCoordinate);
    for (std::size_t k = 0; k < 3; ++k) {
      if (hi[k] < lo[k]) {
        r.fail(child(o.at("max_m"), k), "expected a value ≥ min_m[" + std::to_string(k) +
                                            "] = " + fmt(lo[k]) + " m, got " + fmt(hi[k]));
      }
    }
    boxes.push_back({{lo[0], lo[1], lo[2]}, {hi[0], hi[1], hi[2]}});
  }
  return boxes;
}

std::filesystem::path read_octomap(const Reader& r, const json& j,
                                   const std::filesystem::path& source) {
  const std::string p = "/octomap";
  const std::string name = r.string(j, p, 4096);
  std::filesystem::path path(name);
  if (path.is_relative()) path = source.parent_path() / path;
  path = path.lexically_normal();
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  const std::string got =
      describe(j) +
      (path.string() == name ? std::string() : " (resolved to " + path.string() + ")");
  if (ec || !std::filesystem::exists(st)) {
    r.fail(p, "expected an existing OctoMap file (relative to the mission's folder), got " + got +
                  ": no such file");
  }
  if (std::filesystem::is_directory(st)) {
    r.fail(p, "expected an OctoMap file, got " + got + ": a directory");
  }
  if (!std::filesystem::is_regular_file(st)) {
    r.fail(p, "expected an OctoMap file, got " + got + ": not a regular file");
  }
  return path;
}

channel::RadioParams read_radio(const Reader& r, const json& j) {
  const Obj o(r, j, "/radio",
              {"carrier_hz", "bandwidth_hz", "noise_dbm", "min_snr_db", "min_sinr_db"});
  channel::RadioParams radio;
  auto opt = [&](const char* key, double& field, const Range& range) {
    if (const json* v = o.find(key)) field = r.number(*v, o.at(key), range);
  };
  opt("carrier_hz", radio.carrier_hz, {1e6, 1e12, false, false, "Hz"});
  opt("bandwidth_hz", radio.bandwidth_hz, {0.0, 1e12, true, false, "Hz"});
  opt("noise_dbm", radio.noise_dbm, {-200.0, 30.0, false, false, "dBm"});
  opt("min_snr_db", radio.min_snr_db, {-50.0, 100.0, false, false, "dB"});
  if (const json* v = o.find("min_sinr_db")) {
    const Range range{-50.0, 100.0, false, false, "dB"};
    if (v->is_null()) {
      radio.min_sinr_db.reset();
    } else if (v->is_number()) {
      radio.min_sinr_db = r.number(*v, o.at("min_sinr_db"), range);
    } else {
      r.fail(o.at("min_sinr_db"),
             "expected null or a number in " + range.text() + ", got " + describe(*v));
    }
  }
  return radio;
}

std::vector<channel::BaseStation> read_base_stations(const Reader& r, const json& j) {
  const std::string p = "/base_stations";
  r.array(j, p, "stations", MissionLimits::max_base_stations);
  std::vector<channel::BaseStation> stations;
  std::vector<std::pair<std::string, std::size_t>> ids;  // sorted (id, index) for duplicates
  for (std::size_t i = 0; i < j.size(); ++i) {
    const Obj o(r, j[i], child(p, i), {"id", "type", "position_m", "tx_power_dbm"});
    channel::BaseStation s;
    s.id = r.string(o.require("id"), o.at("id"), 64);
    for (std::size_t k = 0; k < stations.size(); ++k) {
      if (stations[k].id == s.id) {
        r.fail(o.at("id"), "expected a unique station id, got " + describe(j[i]["id"]) +
                               " again (first at " + child(child(p, k), "id") + ")");
      }
    }
    if (const json* v = o.find("type")) {
      if (v->is_string() && v->get_ref<const std::string&>() == "ground") {
        s.type = channel::StationType::ground;
      } else if (v->is_string() && v->get_ref<const std::string&>() == "aerial") {
        s.type = channel::StationType::aerial;
      } else {
        r.fail(o.at("type"), "expected \"ground\" or \"aerial\", got " + describe(*v));
      }
    }
    const json& pos = o.require("position_m");
    const std::string pp = o.at("position_m");
    if (!pos.is_array() || pos.size() != 3) {
      r.fail(pp, "expected a point [x, y, z] (x, y in " + kCoordinate.text() +
                     ", z in [0, 100000] m), got " + describe(pos));
    }
    const double x = r.number(pos[0], child(pp, std::size_t{0}), kCoordinate);
    const double y = r.number(pos[1], child(pp, std::size_t{1}), kCoordinate);
    const double z = r.number(pos[2], child(pp, std::size_t{2}), {0.0, 1e5, false, false, "m"});
    s.position_m = {x, y, z};
    if (const json* v = o.find("tx_power_dbm")) {
      s.tx_power_dbm = r.number(*v, o.at("tx_power_dbm"), {-30.0, 60.0, false, false, "dBm"});
    }
    stations.push_back(std::move(s));
  }
  return stations;
}

CoarseConfig read_coarse(const Reader& r, const json& j) {
  const Obj o(r, j, "/coarse", {"method", "episodes", "gamma", "alpha", "rewards"});
  CoarseConfig c;
  if (const json* v = o.find("method")) {
    const auto m = v->is_string() ? coarse_method_from_string(v->get<std::string>()) : std::nullopt;
    if (!m)
      r.fail(o.at("method"), "expected \"paper\", \"energy\" or \"exact\", got " + describe(*v));
    c.method = *m;
  }
  if (const json* v = o.find("episodes"))
    c.episodes = r.integer(*v, o.at("episodes"), 1, 1'000'000'000);
  if (const json* v = o.find("gamma"))
    c.gamma = r.number(*v, o.at("gamma"), {0.0, 1.0, false, false, ""});
  if (const json* v = o.find("alpha"))
    c.alpha = r.number(*v, o.at("alpha"), {0.0, 1.0, true, false, ""});
  if (const json* rw = o.find("rewards")) {
    const Obj ro(r, *rw, o.at("rewards"), {"power_station", "regular", "destination", "no_fly"});
    const Range range{-1e9, 1e9, false, false, ""};
    auto opt = [&](const char* key, double& field) {
      if (const json* v = ro.find(key)) field = r.number(*v, ro.at(key), range);
    };
    opt("power_station", c.rewards.power_station);
    opt("regular", c.rewards.regular);
    opt("destination", c.rewards.destination);
    opt("no_fly", c.rewards.no_fly);
  }
  return c;
}

FineConfig read_fine(const Reader& r, const json& j) {
  const Obj o(r, j, "/fine", {"method"});
  FineConfig f;
  if (const json* v = o.find("method")) {
    const auto m = v->is_string() ? fine_method_from_string(v->get<std::string>()) : std::nullopt;
    if (!m) r.fail(o.at("method"), "expected \"q\" or \"exact\", got " + describe(*v));
    f.method = *m;
  }
  return f;
}

Mission read_document(const Reader& r, const json& doc, const std::filesystem::path& source) {
  const Obj o(
      r, doc, "",
      {"name", "seed", "grid", "uav", "start", "destination", "power_stations", "no_fly_cells",
       "no_fly_zones", "obstacles", "octomap", "radio", "base_stations", "coarse", "fine"});
  Mission m;
  m.source = source;
  if (const json* v = o.find("name")) m.name = r.string(*v, "/name", MissionLimits::max_name_bytes);
  if (const json* v = o.find("seed")) {
    if (!v->is_number_unsigned()) {
      r.fail("/seed",
             "expected a non-negative integer (at most 18446744073709551615), got " + describe(*v));
    }
    m.seed = v->get<std::uint64_t>();
  }
  if (const json* v = o.find("grid")) m.grid = read_grid(r, *v);
  if (const json* v = o.find("uav")) m.uav = read_uav(r, *v);

  // Cells need the grid; defaults are checked against it too (a 5×5 grid has no [14, 14]).
  const auto& g = m.grid;
  auto default_cell = [&](const char* key, const geometry::MacroCell& c) {
    if (!geometry::contains(g, c)) {
      r.fail("", std::string("missing field \"") + key + "\": its default " +
                     geometry::to_string(c) + " lies outside the " + std::to_string(g.rows) + "×" +
                     std::to_string(g.cols) + " grid");
    }
  };
  if (const json* v = o.find("start")) {
    m.start = r.cell(*v, "/start", g);
  } else {
    default_cell("start", m.start);
  }
  if (const json* v = o.find("destination")) {
    m.destination = r.cell(*v, "/destination", g);
  } else {
    default_cell("destination", m.destination);
  }
  if (m.destination == m.start) {
    r.fail("/destination", "expected a cell other than the start " + geometry::to_string(m.start) +
                               ", got " + geometry::to_string(m.destination));
  }
  if (const json* v = o.find("no_fly_cells"))
    m.no_fly_cells = read_cells(r, *v, "/no_fly_cells", g);
  for (std::size_t i = 0; i < m.no_fly_cells.size(); ++i) {
    const auto& c = m.no_fly_cells[i];
    if (c == m.start || c == m.destination) {
      r.fail(child("/no_fly_cells", i), std::string("expected a cell other than the ") +
                                            (c == m.start ? "start " : "destination ") +
                                            geometry::to_string(c) + ", got " +
                                            geometry::to_string(c));
    }
  }
  if (const json* v = o.find("power_stations"))
    m.power_stations = read_cells(r, *v, "/power_stations", g);
  for (std::size_t i = 0; i < m.power_stations.size(); ++i) {
    if (m.is_no_fly_cell(m.power_stations[i])) {
      r.fail(child("/power_stations", i), "expected a cell that is not a no-fly cell, got " +
                                              geometry::to_string(m.power_stations[i]) +
                                              " (listed in /no_fly_cells)");
    }
  }
  if (const json* v = o.find("no_fly_zones")) m.no_fly_zones = read_zones(r, *v);
  if (const json* v = o.find("obstacles")) m.obstacles = read_obstacles(r, *v);
  if (const json* v = o.find("octomap")) m.octomap_path = read_octomap(r, *v, source);
  if (const json* v = o.find("radio")) m.radio = read_radio(r, *v);
  if (const json* v = o.find("base_stations")) m.base_stations = read_base_stations(r, *v);
  if (const json* v = o.find("coarse")) m.coarse = read_coarse(r, *v);
  if (const json* v = o.find("fine")) m.fine = read_fine(r, *v);
  return m;
}

// ---------------------------------------------------------------------------------------------
// Parsing with duplicate-key detection and a nesting limit (nlohmann keeps the last of two equal
// keys silently; a strict reader must not).

struct Frame {
  bool object{false};
  std::string token;     ///< current key (object) or element index (array), as a pointer token
  std::size_t count{0};  ///< elements seen so far (array)
  std::set<std::string> keys;
};

std::string pointer_of(const std::vector<Frame>& frames) {
  std::string p;
  for (const auto& f : frames) p += "/" + f.token;
  return p;
}

json parse_strict(const Reader& r, std::string_view text) {
  std::vector<Frame> frames;
  // An element starts inside an array: give it the next index.
  auto begin_element = [&frames] {
    if (!frames.empty() && !frames.back().object) {
      frames.back().token = std::to_string(frames.back().count++);
    }
  };
  json::parser_callback_t cb = [&](int /*depth*/, json::parse_event_t event, json& parsed) -> bool {
    switch (event) {
      case json::parse_event_t::object_start:
      case json::parse_event_t::array_start: {
        begin_element();
        if (frames.size() >= static_cast<std::size_t>(MissionLimits::max_json_depth)) {
          r.fail(pointer_of(frames), "expected at most " +
                                         std::to_string(MissionLimits::max_json_depth) +
                                         " levels of nested arrays/objects, got more");
        }
        Frame f;
        f.object = event == json::parse_event_t::object_start;
        frames.push_back(std::move(f));
        break;
      }
      case json::parse_event_t::key: {
        Frame& f = frames.back();
        const auto& key = parsed.get_ref<const std::string&>();
        f.token = escape_pointer_token(key);
        if (!f.keys.insert(key).second) {
          r.fail(pointer_of(frames), "expected each field once, got \"" + key + "\" twice");
        }
        break;
      }
      case json::parse_event_t::value:
        begin_element();
        break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        frames.pop_back();
        break;
    }
    return true;
  };
  try {
    return json::parse(text.begin(), text.end(), cb, /*allow_exceptions=*/true,
                       /*ignore_comments=*/false);
  } catch (const json::parse_error& e) {
    // what() = "[json.exception.parse_error.101] parse error at line 1, column 5: ...".
    std::string what = e.what();
    if (const auto pos = what.find("] ");
        what.starts_with("[json.exception") && pos != std::string::npos) {
      what = what.substr(pos + 2);
    }
    r.fail("", "not valid JSON: " + what + " (byte " + std::to_string(e.byte) + ")");
  } catch (const json::out_of_range& e) {
    // nlohmann refuses numbers beyond a double's range (406 "number overflow parsing '1e400'")
    // while lexing them: the frames still say where the value was (an array element not counted).
    begin_element();
    const std::string p = pointer_of(frames);
    std::string what = e.what();
    std::string literal = "a number outside the range of a double";
    if (const auto q0 = what.find('\''), q1 = what.rfind('\'');
        q0 != std::string::npos && q1 > q0) {
      literal = what.substr(q0 + 1, q1 - q0 - 1);
    }
    r.fail(p,
           "expected a finite number (magnitude at most 1.7976931348623157e308), got " + literal);
  } catch (const json::exception& e) {
    r.fail("", std::string("not valid JSON: ") + e.what());
  }
}

}  // namespace

Mission parse_mission(std::string_view json_text, const std::filesystem::path& source_name) {
  const Reader r(source_name.string());
  const bool blank = std::all_of(json_text.begin(), json_text.end(), [](char ch) {
    return ch == ' ' || ch == '\t' || ch == '\n' || ch == '\r';
  });
  if (blank) r.fail("", "empty file, expected a JSON object (a mission)");
  const json doc = parse_strict(r, json_text);
  if (!doc.is_object()) {
    r.fail("", "expected a JSON object (a mission) at the top level, got " + describe(doc));
  }
  return read_document(r, doc, source_name);
}

Mission read_mission(const std::filesystem::path& file) {
  const Reader r(file.string());
  std::error_code ec;
  const auto st = std::filesystem::status(file, ec);
  if (ec || !std::filesystem::exists(st)) r.fail("", "cannot open the mission file: no such file");
  if (std::filesystem::is_directory(st)) r.fail("", "is a directory, expected a mission JSON file");
  if (!std::filesystem::is_regular_file(st))
    r.fail("", "not a regular file, expected a mission JSON file");
  const auto size = std::filesystem::file_size(file, ec);
  if (ec) r.fail("", "cannot read the mission file: " + ec.message());
  if (size > MissionLimits::max_file_bytes) {
    r.fail("", "expected a mission file of at most " +
                   std::to_string(MissionLimits::max_file_bytes) + " bytes, got " +
                   std::to_string(size));
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) r.fail("", "cannot read the mission file: permission denied or I/O error");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) r.fail("", "cannot read the mission file: I/O error");
  return parse_mission(buffer.str(), file);
}

}  // namespace uavplan::mission
