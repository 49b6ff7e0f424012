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

#include "geometry/world.hpp"
#include "util/json_reader.hpp"

namespace uavplan::mission {
namespace {

using json = nlohmann::json;

using util::child;
using util::describe;
using util::escape_pointer_token;
using util::Range;
/// Bounds and parameters as text (util::format_number).
std::string fmt(double v) { return util::format_number(v); }

// ---------------------------------------------------------------------------------------------
// The reader: util's strict getters plus the mission's own value types.

class Reader : public util::JsonReader {
 public:
  using JsonReader::JsonReader;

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
  // Open it now (as geometry::World will): a corrupt file is bad input here, at validate, not an
  // internal error half-way through planning.
  try {
    (void)geometry::count_octomap_occupied_leaves(path);
  } catch (const geometry::OctomapFileError& e) {
    r.fail(p, "expected an OctoMap .bt or .ot file, got " + got + ": " + e.reason());
  }
  return path;
}

channel::RadioParams read_radio(const Reader& r, const json& j) {
  const Obj o(r, j, "/radio",
              {"carrier_hz", "bandwidth_hz", "noise_dbm", "min_snr_db", "min_sinr_db", "model",
               "min_coverage_probability"});
  channel::RadioParams radio;
  if (const json* v = o.find("model")) {
    const auto model = v->is_string() ? channel::parse_radio_model(v->get_ref<const std::string&>())
                                      : std::nullopt;
    if (!model) {
      r.fail(o.at("model"),
             "expected \"free_space\", \"3gpp-uma-av\", \"3gpp-umi-av\" or \"3gpp-rma-av\", got " +
                 describe(*v));
    }
    radio.model = *model;
  }
  auto opt = [&](const char* key, double& field, const Range& range) {
    if (const json* v = o.find(key)) field = r.number(*v, o.at(key), range);
  };
  opt("carrier_hz", radio.carrier_hz, {1e6, 1e12, false, false, "Hz"});
  opt("bandwidth_hz", radio.bandwidth_hz, {0.0, 1e12, true, false, "Hz"});
  opt("noise_dbm", radio.noise_dbm, {-200.0, 30.0, false, false, "dBm"});
  opt("min_snr_db", radio.min_snr_db, {-50.0, 100.0, false, false, "dB"});
  opt("min_coverage_probability", radio.min_coverage_probability, {0.0, 1.0, true, false, ""});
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

/// SPEC "Radio models": a 3GPP sector antenna (TR 38.901 element times a vertical array).
channel::SectorAntenna read_antenna(const Reader& r, const json& j, const std::string& p) {
  const Obj o(r, j, p, {"type", "azimuth_deg", "downtilt_deg", "elements"});
  const json& type = o.require("type");
  if (!type.is_string() || type.get_ref<const std::string&>() != "3gpp-sector") {
    r.fail(o.at("type"), "expected \"3gpp-sector\", got " + describe(type));
  }
  channel::SectorAntenna a;
  if (const json* v = o.find("azimuth_deg")) {
    a.azimuth_deg = r.number(*v, o.at("azimuth_deg"), {0.0, 360.0, false, true, "degrees"});
  }
  if (const json* v = o.find("downtilt_deg")) {
    a.downtilt_deg = r.number(*v, o.at("downtilt_deg"), {-90.0, 90.0, false, false, "degrees"});
  }
  if (const json* v = o.find("elements")) {
    a.elements = static_cast<int>(r.integer(*v, o.at("elements"), 1, 64));
  }
  return a;
}

std::vector<channel::BaseStation> read_base_stations(const Reader& r, const json& j) {
  const std::string p = "/base_stations";
  r.array(j, p, "stations", MissionLimits::max_base_stations);
  std::vector<channel::BaseStation> stations;
  std::vector<std::pair<std::string, std::size_t>> ids;  // sorted (id, index) for duplicates
  for (std::size_t i = 0; i < j.size(); ++i) {
    const Obj o(r, j[i], child(p, i), {"id", "type", "position_m", "tx_power_dbm", "antenna"});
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
    if (const json* v = o.find("antenna")) s.antenna = read_antenna(r, *v, o.at("antenna"));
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

  // Cells need the grid. The endpoints have no default: a plan to a default cell is never what a
  // user meant.
  const auto& g = m.grid;
  m.start = r.cell(o.require_field("start"), "/start", g);
  m.destination = r.cell(o.require_field("destination"), "/destination", g);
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

}  // namespace

Mission parse_mission(std::string_view json_text, const std::filesystem::path& source_name) {
  const Reader r(source_name.string());
  const bool blank = std::all_of(json_text.begin(), json_text.end(), [](char ch) {
    return ch == ' ' || ch == '\t' || ch == '\n' || ch == '\r';
  });
  if (blank) r.fail("", "empty file, expected a JSON object (a mission)");
  const json doc = util::parse_json_strict(json_text, r.file(), MissionLimits::max_json_depth);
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
