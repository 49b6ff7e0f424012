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
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include "geometry/world.hpp"
#include "mission/geo.hpp"
#include "mission/station_file.hpp"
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

/// field = o[key] when the object has it (a number in range); otherwise field keeps its default.
void read_optional(const Reader& r, const Obj& o, const char* key, double& field,
                   const Range& range) {
  if (const json* v = o.find(key)) field = r.number(*v, o.at(key), range);
}

UavParams read_uav(const Reader& r, const json& j) {
  const Obj o(r, j, "/uav",
              {"speed_mps", "endurance_s", "min_battery", "climb_s_per_m", "safety_radius_m",
               "recharge_s", "energy_model", "rotary_wing", "land_to_recharge", "separation_m"});
  UavParams u;
  if (const json* v = o.find("energy_model")) {
    const std::string name = v->is_string() ? v->get<std::string>() : std::string();
    if (name == "linear") {
      u.energy_model = EnergyModel::linear;
    } else if (name == "rotary-wing") {
      u.energy_model = EnergyModel::rotary_wing;
    } else {
      r.fail(o.at("energy_model"), "expected \"linear\" or \"rotary-wing\", got " + describe(*v));
    }
  }
  if (const json* v = o.find("rotary_wing")) {
    const Obj ro(r, *v, o.at("rotary_wing"),
                 {"blade_profile_power_w", "induced_power_w", "tip_speed_mps",
                  "mean_induced_velocity_mps", "fuselage_drag_ratio", "air_density_kg_m3",
                  "rotor_solidity", "rotor_disc_area_m2", "mass_kg", "battery_wh"});
    RotaryWingParams& w = u.rotary_wing;
    auto rw = [&](const char* key, double& field, const Range& range) {
      read_optional(r, ro, key, field, range);
    };
    rw("blade_profile_power_w", w.blade_profile_power_w, {0.0, 1e6, false, false, "W"});
    rw("induced_power_w", w.induced_power_w, {0.0, 1e6, false, false, "W"});
    rw("tip_speed_mps", w.tip_speed_mps, {0.0, 1000.0, true, false, "m/s"});
    rw("mean_induced_velocity_mps", w.mean_induced_velocity_mps, {0.0, 1000.0, true, false, "m/s"});
    rw("fuselage_drag_ratio", w.fuselage_drag_ratio, {0.0, 100.0, false, false, ""});
    rw("air_density_kg_m3", w.air_density_kg_m3, {0.0, 100.0, false, false, "kg/m^3"});
    rw("rotor_solidity", w.rotor_solidity, {0.0, 1.0, false, false, ""});
    rw("rotor_disc_area_m2", w.rotor_disc_area_m2, {0.0, 1000.0, false, false, "m^2"});
    rw("mass_kg", w.mass_kg, {0.0, 1e5, false, false, "kg"});
    rw("battery_wh", w.battery_wh, {0.0, 1e7, true, false, "Wh"});
    if (!(w.blade_profile_power_w + w.induced_power_w > 0.0)) {
      r.fail(ro.pointer(),
             "expected blade_profile_power_w + induced_power_w > 0 (a UAV that "
             "hovers for free cannot be planned), got 0");
    }
  }
  auto opt = [&](const char* key, double& field, const Range& range) {
    read_optional(r, o, key, field, range);
  };
  opt("speed_mps", u.speed_mps, {0.0, 1000.0, true, false, "m/s"});
  opt("endurance_s", u.endurance_s, {0.0, 1e7, true, false, "s"});
  opt("min_battery", u.min_battery, {0.0, 1.0, false, true, "(fraction of a full battery)"});
  opt("climb_s_per_m", u.climb_s_per_m, {0.0, 1000.0, false, false, "s/m"});
  opt("safety_radius_m", u.safety_radius_m, {0.0, 1000.0, false, false, "m"});
  opt("recharge_s", u.recharge_s, {0.0, 1e7, false, false, "s"});
  opt("separation_m", u.separation_m, {0.0, 1e5, false, false, "m"});
  if (const json* v = o.find("land_to_recharge"))
    u.land_to_recharge = r.boolean(*v, o.at("land_to_recharge"));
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
// A station file's towers stand this high unless it says otherwise (SPEC's example: 25 m).
constexpr double kDefaultTowerHeight_m = 25.0;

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

/// A file named by the mission (`octomap`, a station file's `path`): resolved against the
/// mission's folder, and required to exist as a regular file. `what` names it in messages
/// ("OctoMap file").
std::filesystem::path read_input_file(const Reader& r, const json& j, const std::string& p,
                                      const std::filesystem::path& source, const std::string& what,
                                      std::string& got) {
  const std::string name = r.string(j, p, 4096);
  std::filesystem::path path(name);
  if (path.is_relative()) path = source.parent_path() / path;
  path = path.lexically_normal();
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  got = describe(j) +
        (path.string() == name ? std::string() : " (resolved to " + path.string() + ")");
  if (ec || !std::filesystem::exists(st)) {
    r.fail(p, "expected an existing " + what + " (relative to the mission's folder), got " + got +
                  ": no such file");
  }
  if (std::filesystem::is_directory(st)) {
    r.fail(p, "expected an " + what + ", got " + got + ": a directory");
  }
  if (!std::filesystem::is_regular_file(st)) {
    r.fail(p, "expected an " + what + ", got " + got + ": not a regular file");
  }
  return path;
}

std::filesystem::path read_octomap(const Reader& r, const json& j,
                                   const std::filesystem::path& source) {
  const std::string p = "/octomap";
  std::string got;
  const std::filesystem::path path = read_input_file(r, j, p, source, "OctoMap file", got);
  // Open it now (as geometry::World will): a corrupt file is bad input here, at validate, not an
  // internal error half-way through planning.
  try {
    (void)geometry::count_octomap_occupied_leaves(path);
  } catch (const geometry::OctomapFileError& e) {
    r.fail(p, "expected an OctoMap .bt or .ot file, got " + got + ": " + e.reason());
  }
  return path;
}

// ---------------------------------------------------------------------------------------------
// Geo-referenced positions (SPEC "Geo-referencing"): latitude/longitude through the mission's
// GeoFrame, refused without an origin or outside the area.

GeoOrigin read_origin(const Reader& r, const json& j) {
  const Obj o(r, j, "/origin", {"lat_deg", "lon_deg", "alt_m"});
  GeoOrigin g;
  g.lat_deg = r.number(o.require("lat_deg"), o.at("lat_deg"), {-90.0, 90.0, false, false, "deg"});
  g.lon_deg = r.number(o.require("lon_deg"), o.at("lon_deg"), {-180.0, 180.0, false, false, "deg"});
  // Ellipsoidal heights of the ground lie within about [-110, 8900] m on Earth.
  g.alt_m = r.number(o.require("alt_m"), o.at("alt_m"),
                     {-1000.0, 10000.0, false, false, "m (WGS84 ellipsoidal height)"});
  return g;
}

/// The origin's own meridian and parallel come out of GeographicLib at ±1e-10 m: a position on
/// the area's west or south edge is inside (x or y = 0), not 1e-10 m outside it.
Eigen::Vector2d snap_to_area(Eigen::Vector2d xy) {
  constexpr double kEdgeTolerance_m = 1e-6;
  for (int k = 0; k < 2; ++k)
    if (xy[k] < 0.0 && xy[k] > -kEdgeTolerance_m) xy[k] = 0.0;
  return xy;
}

/// The world-frame x, y of the `lat_deg`/`lon_deg` pair of the object `o`, which must lie inside
/// the area. `what` names the thing placed ("a base station").
Eigen::Vector2d read_geo_xy(const Reader& r, const Obj& o, const std::optional<GeoFrame>& frame,
                            const geometry::GridSpec& g, const char* what) {
  if (!frame) {
    const char* key = o.find("lat_deg") ? "lat_deg" : "lon_deg";
    r.fail(o.at(key), std::string("expected a mission /origin (the WGS84 position of the area's "
                                  "corner) to place ") +
                          what + " by latitude/longitude, got no /origin");
  }
  const double lat =
      r.number(o.require("lat_deg"), o.at("lat_deg"), {-90.0, 90.0, false, false, "deg"});
  const double lon =
      r.number(o.require("lon_deg"), o.at("lon_deg"), {-180.0, 180.0, false, false, "deg"});
  const Eigen::Vector2d xy = snap_to_area(frame->horizontal_m(lat, lon));
  if (!geometry::macro_cell_of_checked(g, xy)) {
    // Name the coordinate that leaves the area: longitude for x (east), latitude for y (north).
    const bool x_out = !(xy.x() >= 0.0 && xy.x() < g.width_m());
    r.fail(o.at(x_out ? "lon_deg" : "lat_deg"),
           std::string("expected ") + what + " inside the area (x in [0, " + fmt(g.width_m()) +
               ") m east and y in [0, " + fmt(g.height_m()) +
               ") m north of the /origin), got lat_deg " + fmt(lat) + ", lon_deg " + fmt(lon) +
               " at x = " + fmt(std::round(xy.x() * 10.0) / 10.0) +
               " m, y = " + fmt(std::round(xy.y() * 10.0) / 10.0) + " m");
  }
  return xy;
}

/// Pads a fleet's station may have (SPEC `{ "cell": [r, c], "pads": N }`).
constexpr int kMaxPads = 64;

/// SPEC `power_stations`: cells [row, col], `{ "cell": [r, c], "pads": N }` or, with an origin,
/// {lat_deg, lon_deg[, pads]} (the macro cell holding that position); each cell once. The pads
/// of every entry (default 1) go to `pads`.
std::vector<geometry::MacroCell> read_power_stations(const Reader& r, const json& j,
                                                     const geometry::GridSpec& g,
                                                     const std::optional<GeoFrame>& frame,
                                                     std::vector<int>& pads) {
  const std::string p = "/power_stations";
  r.array(j, p, "cells [row, col]", g.macro_count());
  std::vector<geometry::MacroCell> cells;
  std::vector<int> first_index(g.macro_count(), -1);
  pads.clear();
  for (std::size_t i = 0; i < j.size(); ++i) {
    geometry::MacroCell c;
    int n = 1;
    if (j[i].is_object()) {
      // A geo-referenced entry without the fleet keys keeps its own key list (and the
      // "did you mean" of its messages).
      const bool fleet_keys = j[i].contains("cell") || j[i].contains("pads");
      const Obj o = fleet_keys ? Obj(r, j[i], child(p, i), {"cell", "lat_deg", "lon_deg", "pads"})
                               : Obj(r, j[i], child(p, i), {"lat_deg", "lon_deg"});
      if (const json* v = o.find("pads"))
        n = static_cast<int>(r.integer(*v, o.at("pads"), 1, kMaxPads));
      if (const json* v = o.find("cell")) {
        if (o.find("lat_deg") || o.find("lon_deg")) {
          r.fail(o.at("cell"), "expected either cell or lat_deg/lon_deg, got both");
        }
        c = r.cell(*v, o.at("cell"), g);
      } else if (o.find("lat_deg") || o.find("lon_deg")) {
        c = *geometry::macro_cell_of_checked(g, read_geo_xy(r, o, frame, g, "a power station"));
      } else {
        r.fail(o.pointer(),
               "expected a power station { \"cell\": [row, col], \"pads\": N } or "
               "{ \"lat_deg\", \"lon_deg\" }, got " +
                   describe(j[i]));
      }
    } else {
      c = r.cell(j[i], child(p, i), g);
    }
    int& first = first_index[geometry::macro_index(g, c)];
    if (first >= 0) {
      r.fail(child(p, i), "expected each cell once, got " + geometry::to_string(c) +
                              " again (first at " + child(p, static_cast<std::size_t>(first)) +
                              ")");
    }
    first = static_cast<int>(i);
    cells.push_back(c);
    pads.push_back(n);
  }
  return cells;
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
    read_optional(r, o, key, field, range);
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

const Range kHeight{0.0, 1e5, false, false, "m"};
const Range kTxPower{-30.0, 60.0, false, false, "dBm"};

std::vector<channel::BaseStation> read_base_stations(const Reader& r, const json& j,
                                                     const geometry::GridSpec& g,
                                                     const std::optional<GeoFrame>& frame) {
  const std::string p = "/base_stations";
  r.array(j, p, "stations", MissionLimits::max_base_stations);
  std::vector<channel::BaseStation> stations;
  stations.reserve(j.size());
  // id → index of its first station: a hash lookup per station, not a scan (10^6 stations).
  std::unordered_map<std::string, std::size_t> first_of_id;
  first_of_id.reserve(j.size());
  for (std::size_t i = 0; i < j.size(); ++i) {
    const Obj o(
        r, j[i], child(p, i),
        {"id", "type", "position_m", "lat_deg", "lon_deg", "height_m", "tx_power_dbm", "antenna"});
    channel::BaseStation s;
    s.id = r.string(o.require("id"), o.at("id"), 64);
    if (const auto [it, fresh] = first_of_id.emplace(s.id, i); !fresh) {
      r.fail(o.at("id"), "expected a unique station id, got " + describe(j[i]["id"]) +
                             " again (first at " + child(child(p, it->second), "id") + ")");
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
    if (o.find("lat_deg") || o.find("lon_deg") || o.find("height_m")) {
      // SPEC: with an origin, lat_deg/lon_deg/height_m instead of position_m.
      if (o.find("position_m")) {
        r.fail(o.at("position_m"),
               "expected either position_m or lat_deg/lon_deg/height_m, got both");
      }
      const Eigen::Vector2d xy = read_geo_xy(r, o, frame, g, "a base station");
      const double z = r.number(o.require("height_m"), o.at("height_m"), kHeight);
      s.position_m = {xy.x(), xy.y(), z};
    } else {
      const json& pos = o.require("position_m");
      const std::string pp = o.at("position_m");
      if (!pos.is_array() || pos.size() != 3) {
        r.fail(pp, "expected a point [x, y, z] (x, y in " + kCoordinate.text() +
                       ", z in [0, 100000] m), got " + describe(pos));
      }
      const double x = r.number(pos[0], child(pp, std::size_t{0}), kCoordinate);
      const double y = r.number(pos[1], child(pp, std::size_t{1}), kCoordinate);
      const double z = r.number(pos[2], child(pp, std::size_t{2}), kHeight);
      s.position_m = {x, y, z};
    }
    if (const json* v = o.find("tx_power_dbm")) {
      s.tx_power_dbm = r.number(*v, o.at("tx_power_dbm"), kTxPower);
    }
    if (const json* v = o.find("antenna")) s.antenna = read_antenna(r, *v, o.at("antenna"));
    stations.push_back(std::move(s));
  }
  return stations;
}

/// SPEC `station_files`: towers read from each file (mission/station_file), appended to the
/// mission's base stations as ground stations at height_m. A tower whose id an earlier station
/// already has (a listed one, or one from an earlier file) is a duplicate like a repeated row
/// within a file: the first is kept, the later one counted.
void read_station_files(const Reader& r, const json& j, const std::filesystem::path& source,
                        const std::optional<GeoFrame>& frame, Mission& m) {
  const std::string p = "/station_files";
  r.array(j, p, "station files", MissionLimits::max_station_files);
  std::unordered_set<std::string> ids;
  for (const auto& s : m.base_stations) ids.insert(s.id);
  std::size_t from_files = 0;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const std::string pi = child(p, i);
    const Obj o(r, j[i], pi, {"path", "format", "radio", "height_m", "tx_power_dbm"});
    const json& format = o.require("format");
    if (!format.is_string() || format.get_ref<const std::string&>() != "opencellid") {
      r.fail(o.at("format"),
             "expected \"opencellid\" (OpenCelliD's CSV layout), got " + describe(format));
    }
    StationFileFilter filter;
    if (const json* v = o.find("radio")) {
      const std::string pr = o.at("radio");
      std::string names;
      for (const char* k : kOpenCellIdRadios) names += std::string(names.empty() ? "" : ", ") + k;
      r.array(*v, pr, "radio names", std::size(kOpenCellIdRadios));
      if (v->empty())
        r.fail(pr, "expected a non-empty array of radio names (" + names + "), got []");
      for (std::size_t k = 0; k < v->size(); ++k) {
        const json& e = (*v)[k];
        const bool known =
            e.is_string() &&
            std::any_of(std::begin(kOpenCellIdRadios), std::end(kOpenCellIdRadios),
                        [&](const char* n) { return e.get_ref<const std::string&>() == n; });
        if (!known) r.fail(child(pr, k), "expected one of " + names + ", got " + describe(e));
        if (std::find(filter.radios.begin(), filter.radios.end(), e.get<std::string>()) !=
            filter.radios.end()) {
          r.fail(child(pr, k), "expected each radio once, got " + describe(e) + " again");
        }
        filter.radios.push_back(e.get<std::string>());
      }
    }
    double height_m = kDefaultTowerHeight_m;
    if (const json* v = o.find("height_m")) height_m = r.number(*v, o.at("height_m"), kHeight);
    double tx_power_dbm = channel::BaseStation{}.tx_power_dbm;
    if (const json* v = o.find("tx_power_dbm"))
      tx_power_dbm = r.number(*v, o.at("tx_power_dbm"), kTxPower);
    if (!frame) {
      r.fail(pi,
             "expected a mission /origin (the WGS84 position of the area's corner) to place "
             "the towers of a station file, got no /origin");
    }
    std::string got;
    const std::filesystem::path path =
        read_input_file(r, o.require("path"), o.at("path"), source, "OpenCelliD CSV file", got);

    const geometry::GridSpec& g = m.grid;
    filter.inside = [&g](const Eigen::Vector2d& xy) {
      return geometry::macro_cell_of_checked(g, snap_to_area(xy)).has_value();
    };
    // StationFileError (FILE:LINE: COLUMN: ...) is an InputError: it reaches the CLI as it is.
    StationFileResult file = read_opencellid(path, *frame, filter, path.string());
    StationFileSource info{path, "opencellid", file.counts};
    for (const CellTower& t : file.towers) {
      if (!ids.insert(t.id).second) {
        ++info.counts.duplicate;
        --info.counts.kept;
        continue;
      }
      if (++from_files > MissionLimits::max_station_file_towers) {
        r.fail(pi, "expected at most " + std::to_string(MissionLimits::max_station_file_towers) +
                       " towers kept from the station files in total (narrow the radio filter), "
                       "got more at " +
                       path.string() + ":" + std::to_string(t.line));
      }
      const Eigen::Vector2d xy = snap_to_area(t.position_m);
      m.base_stations.push_back(
          {t.id, channel::StationType::ground, {xy.x(), xy.y(), height_m}, tx_power_dbm});
    }
    m.station_files.push_back(std::move(info));
  }
}

/// Fleet size the reader accepts (the planner's joint search is about pads and time, not a swarm).
constexpr std::size_t kMaxFleet = 256;

/// SPEC `fleet`: UAVs with unique ids, start ≠ destination, depart_s ≥ 0.
std::vector<FleetUav> read_fleet(const Reader& r, const json& j, const geometry::GridSpec& g) {
  const std::string p = "/fleet";
  r.array(j, p, "UAVs { id, start, destination, depart_s }", kMaxFleet);
  if (j.empty())
    r.fail(p, "expected at least one UAV { id, start, destination, depart_s }, got []");
  std::vector<FleetUav> fleet;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const Obj o(r, j[i], child(p, i), {"id", "start", "destination", "depart_s"});
    FleetUav u;
    u.id = r.string(o.require("id"), o.at("id"), 64);
    if (u.id.empty()) r.fail(o.at("id"), "expected a non-empty UAV id, got \"\"");
    for (std::size_t k = 0; k < fleet.size(); ++k) {
      if (fleet[k].id == u.id) {
        r.fail(o.at("id"), "expected a unique UAV id, got " + describe(j[i]["id"]) +
                               " again (first at " + child(child(p, k), "id") + ")");
      }
    }
    u.start = r.cell(o.require("start"), o.at("start"), g);
    u.destination = r.cell(o.require("destination"), o.at("destination"), g);
    if (u.destination == u.start) {
      r.fail(o.at("destination"), "expected a cell other than the UAV's start " +
                                      geometry::to_string(u.start) + ", got " +
                                      geometry::to_string(u.destination));
    }
    if (const json* v = o.find("depart_s")) {
      u.depart_s = r.number(*v, o.at("depart_s"), {0.0, 1e7, false, false, "s"});
    }
    fleet.push_back(std::move(u));
  }
  return fleet;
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
  const Obj o(r, doc, "",
              {"name", "seed", "grid", "uav", "start", "destination", "power_stations",
               "no_fly_cells", "no_fly_zones", "obstacles", "octomap", "radio", "base_stations",
               "coarse", "fine", "origin", "station_files", "fleet"});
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
  std::optional<GeoFrame> frame;
  if (const json* v = o.find("origin")) {
    m.origin = read_origin(r, *v);
    frame.emplace(*m.origin);  // the ranges above are GeoFrame's: it does not throw
  }

  // Cells need the grid. The endpoints have no default: a plan to a default cell is never what a
  // user meant.
  const auto& g = m.grid;
  if (const json* v = o.find("fleet")) {
    // SPEC "Several UAVs": `fleet` replaces start / destination.
    for (const char* key : {"start", "destination"}) {
      if (o.find(key)) {
        r.fail(o.at(key), std::string("expected no /") + key +
                              " with a /fleet (each UAV has its own start and destination)");
      }
    }
    m.fleet = read_fleet(r, *v, g);
    m.start = m.fleet.front().start;
    m.destination = m.fleet.front().destination;
  } else {
    m.start = r.cell(o.require_field("start"), "/start", g);
    m.destination = r.cell(o.require_field("destination"), "/destination", g);
    if (m.destination == m.start) {
      r.fail("/destination", "expected a cell other than the start " +
                                 geometry::to_string(m.start) + ", got " +
                                 geometry::to_string(m.destination));
    }
  }
  if (const json* v = o.find("no_fly_cells"))
    m.no_fly_cells = read_cells(r, *v, "/no_fly_cells", g);
  for (std::size_t i = 0; i < m.no_fly_cells.size(); ++i) {
    const auto& c = m.no_fly_cells[i];
    if (m.fleet.empty() && (c == m.start || c == m.destination)) {
      r.fail(child("/no_fly_cells", i), std::string("expected a cell other than the ") +
                                            (c == m.start ? "start " : "destination ") +
                                            geometry::to_string(c) + ", got " +
                                            geometry::to_string(c));
    }
    for (std::size_t k = 0; k < m.fleet.size(); ++k) {
      const FleetUav& u = m.fleet[k];
      if (c == u.start || c == u.destination) {
        r.fail(child("/no_fly_cells", i),
               std::string("expected a cell other than the ") +
                   (c == u.start ? "start " : "destination ") + geometry::to_string(c) +
                   " of UAV \"" + u.id + "\" (" +
                   child(child("/fleet", k), c == u.start ? "start" : "destination") + "), got " +
                   geometry::to_string(c));
      }
    }
  }
  if (const json* v = o.find("power_stations"))
    m.power_stations = read_power_stations(r, *v, g, frame, m.power_station_pads);
  // One flag per macro cell, not a scan of no_fly_cells per power station: both lists may hold
  // up to the whole grid (4·10^6 cells).
  std::vector<std::uint8_t> no_fly(m.power_stations.empty() ? 0 : g.macro_count(), 0);
  if (!no_fly.empty()) {
    for (const auto& c : m.no_fly_cells) no_fly[geometry::macro_index(g, c)] = 1;
  }
  for (std::size_t i = 0; i < m.power_stations.size(); ++i) {
    if (no_fly[geometry::macro_index(g, m.power_stations[i])] != 0) {
      r.fail(child("/power_stations", i), "expected a cell that is not a no-fly cell, got " +
                                              geometry::to_string(m.power_stations[i]) +
                                              " (listed in /no_fly_cells)");
    }
  }
  if (const json* v = o.find("no_fly_zones")) m.no_fly_zones = read_zones(r, *v);
  if (const json* v = o.find("obstacles")) m.obstacles = read_obstacles(r, *v);
  if (const json* v = o.find("octomap")) m.octomap_path = read_octomap(r, *v, source);
  if (const json* v = o.find("radio")) m.radio = read_radio(r, *v);
  if (const json* v = o.find("base_stations"))
    m.base_stations = read_base_stations(r, *v, g, frame);
  if (const json* v = o.find("station_files")) read_station_files(r, *v, source, frame, m);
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
