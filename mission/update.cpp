#include "mission/update.hpp"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>

#include "mission/mission_io.hpp"
#include "util/json_reader.hpp"

namespace uavplan::mission {
namespace {

using json = nlohmann::json;

using util::describe;

// The mission reader validates a list exactly as in a mission file: wrap the list into a mission
// document with the mission's grid and end cells, parse it, and move the pointer of any error
// from the mission field to the update field ("/no_fly_zones/2/top_m" →
// "/add_no_fly_zones/2/top_m").
Mission read_as_mission(const Mission& m, const std::string& mission_key,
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
  // Stations placed by latitude/longitude need the mission's origin.
  if (m.origin) {
    doc["origin"] = {
        {"lat_deg", m.origin->lat_deg}, {"lon_deg", m.origin->lon_deg}, {"alt_m", m.origin->alt_m}};
  }
  doc[mission_key] = list;
  try {
    return parse_mission(doc.dump(), source);
  } catch (const InputError& e) {
    std::string p = e.pointer();
    const std::string from = "/" + mission_key;
    if (p.rfind(from, 0) == 0) p = "/" + update_key + p.substr(from.size());
    throw InputError(source.string(), p, e.message());
  }
}

[[noreturn]] void fail(const std::filesystem::path& src, const std::string& pointer,
                       const std::string& msg) {
  throw InputError(src.string(), pointer, msg);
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
                       const Mission& m) {
  const json doc = util::parse_json_strict(json_text, src.string(), MissionLimits::max_json_depth);
  const util::JsonReader r(src.string());
  (void)util::JsonReader::Obj(r, doc, "",
                              {"move_base_stations", "remove_base_stations", "add_base_stations",
                               "add_no_fly_zones", "add_no_fly_cells", "add_obstacles"});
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
          fail(src, util::child(p, item.key()), "unknown field; expected id or position_m");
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
    const Mission w = read_as_mission(m, "base_stations", "move_base_stations", stations, src);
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
             "expected a cell that is not a power station, got " + geometry::to_string(c));
      }
    }
  }
  return u;
}

MapUpdate read_update(const std::filesystem::path& file, const Mission& m) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    fail(file, "", "expected an update file (JSON), but it does not exist or is not a file");
  }
  if (std::filesystem::file_size(file, ec) > MissionLimits::max_file_bytes) {
    fail(
        file, "",
        "expected at most " + std::to_string(MissionLimits::max_file_bytes >> 20) + " MiB of JSON");
  }
  std::ifstream f(file, std::ios::binary);
  std::ostringstream text;
  text << f.rdbuf();
  if (!f && !f.eof()) fail(file, "", "cannot read the file");
  return parse_update(text.str(), file, m);
}

Mission apply_update(const Mission& m, const MapUpdate& u) {
  Mission out = m;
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
      throw std::invalid_argument("apply_update: cell " + geometry::to_string(c) +
                                  " cannot become no-fly");
    }
    if (!out.is_no_fly_cell(c)) out.no_fly_cells.push_back(c);
  }
  return out;
}

}  // namespace uavplan::mission
