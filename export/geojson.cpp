// GeoJSON (RFC 7946): positions are [longitude, latitude, height] (§3.1.1, WGS84, height in
// metres above the ellipsoid), polygon rings are closed and their exterior counter-clockwise
// (§3.1.6). One Feature per line, so that a diff shows what changed.
#include <cmath>
#include <numbers>
#include <sstream>

#include "export/detail/common.hpp"
#include "export/detail/json_text.hpp"
#include "export/export.hpp"

namespace uavplan::exporter {

namespace {

using detail::fixed;
using detail::kDegreeDecimals;
using detail::kMetreDecimals;
using detail::quote;
using detail::shortest;

// A no-fly zone's circle as a polygon: 72 vertices (every 5°); the chord sags by
// r·(1 − cos 2.5°) < 0.1 % of the radius.
constexpr int kCircleVertices = 72;

std::string position(const mission::GeoFrame& f, const Eigen::Vector3d& p_W) {
  const mission::GeoPoint g = f.to_wgs84(p_W);
  // Appended piecewise: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string.
  std::string s(1, '[');
  s.append(fixed(g.lon_deg, kDegreeDecimals))
      .append(", ")
      .append(fixed(g.lat_deg, kDegreeDecimals))
      .append(", ")
      .append(fixed(g.alt_m, kMetreDecimals));
  return s.append("]");
}

std::string position_2d(const mission::GeoFrame& f, const Eigen::Vector2d& p_W) {
  const mission::GeoPoint g = f.to_wgs84({p_W.x(), p_W.y(), 0.0});
  std::string s(1, '[');
  s.append(fixed(g.lon_deg, kDegreeDecimals))
      .append(", ")
      .append(fixed(g.lat_deg, kDegreeDecimals));
  return s.append("]");
}

/// A closed ring from counter-clockwise world-frame vertices (x east, y north keeps the turn
/// direction in longitude/latitude).
std::string ring(const mission::GeoFrame& f, const std::vector<Eigen::Vector2d>& ccw) {
  std::string s = "[[";
  for (const auto& v : ccw) s += position_2d(f, v) + ", ";
  return s + position_2d(f, ccw.front()) + "]]";
}

std::string feature(const std::string& properties, const std::string& geometry) {
  return "{\"type\": \"Feature\", \"properties\": {" + properties + "}, \"geometry\": " + geometry +
         "}";
}

std::string cell_json(const geometry::MacroCell& c) {
  std::string s(1, '[');
  return s.append(std::to_string(c.row)).append(", ").append(std::to_string(c.col)).append("]");
}

}  // namespace

std::string export_geojson(const mission::Mission& m, const plan::Plan& p, const ExportOptions& o) {
  const mission::GeoFrame f = detail::require_frame(m, o);
  std::vector<std::string> features;
  const std::string mission_name = quote(p.mission.empty() ? m.name : p.mission);

  if (!p.trajectory.empty()) {
    std::string coords;
    for (std::size_t i = 0; i < p.trajectory.size(); ++i)
      coords += std::string(i ? ", " : "") + position(f, p.trajectory[i].position_m);
    features.push_back(feature("\"kind\": \"trajectory\", \"mission\": " + mission_name +
                                   ", \"waypoints\": " + std::to_string(p.trajectory.size()),
                               "{\"type\": \"LineString\", \"coordinates\": [" + coords + "]}"));
    for (std::size_t i = 0; i < p.trajectory.size(); ++i) {
      const plan::Waypoint& w = p.trajectory[i];
      if (w.event == plan::WaypointEvent::none) continue;
      features.push_back(
          feature("\"kind\": \"event\", \"event\": " + quote(plan::to_string(w.event)) +
                      ", \"waypoint\": " + std::to_string(i) + ", \"t_s\": " + shortest(w.t_s) +
                      ", \"battery\": " + shortest(w.battery),
                  "{\"type\": \"Point\", \"coordinates\": " + position(f, w.position_m) + "}"));
    }
  } else if (!p.route.empty()) {
    // A coarse-only plan: the route through the macro cells' centres, on the ground.
    std::string coords;
    for (std::size_t i = 0; i < p.route.size(); ++i) {
      const Eigen::Vector2d c = geometry::macro_center_W(m.grid, p.route[i].cell);
      coords += std::string(i ? ", " : "") + position(f, {c.x(), c.y(), 0.0});
    }
    features.push_back(feature("\"kind\": \"coarse_route\", \"mission\": " + mission_name +
                                   ", \"cells\": " + std::to_string(p.route.size()),
                               "{\"type\": \"LineString\", \"coordinates\": [" + coords + "]}"));
  }

  for (std::size_t k = 0; k < m.no_fly_cells.size(); ++k)
    features.push_back(
        feature("\"kind\": \"no_fly_cell\", \"cell\": " + cell_json(m.no_fly_cells[k]),
                "{\"type\": \"Polygon\", \"coordinates\": " +
                    ring(f, detail::cell_corners_ccw(m.grid, m.no_fly_cells[k])) + "}"));
  for (const geometry::NoFlyZone& z : m.no_fly_zones) {
    std::vector<Eigen::Vector2d> ccw;
    for (int i = 0; i < kCircleVertices; ++i) {
      const double a = 2.0 * std::numbers::pi * i / kCircleVertices;
      ccw.push_back(z.center_m + z.radius_m * Eigen::Vector2d(std::cos(a), std::sin(a)));
    }
    features.push_back(feature("\"kind\": \"no_fly_zone\", \"radius_m\": " + shortest(z.radius_m) +
                                   ", \"top_m\": " + shortest(z.top_m),
                               "{\"type\": \"Polygon\", \"coordinates\": " + ring(f, ccw) + "}"));
  }
  for (const channel::BaseStation& b : m.base_stations)
    features.push_back(
        feature("\"kind\": \"base_station\", \"id\": " + quote(b.id) +
                    ", \"type\": " + quote(channel::to_string(b.type)) + ", \"height_m\": " +
                    shortest(b.position_m.z()) + ", \"tx_power_dbm\": " + shortest(b.tx_power_dbm),
                "{\"type\": \"Point\", \"coordinates\": " + position(f, b.position_m) + "}"));
  for (const geometry::MacroCell& c : detail::power_station_cells(m)) {
    const Eigen::Vector2d pad = detail::pad_center_W(m.grid, c);
    features.push_back(feature(
        "\"kind\": \"power_station\", \"cell\": " + cell_json(c),
        "{\"type\": \"Point\", \"coordinates\": " + position(f, {pad.x(), pad.y(), 0.0}) + "}"));
  }

  std::ostringstream s;
  s << "{\"type\": \"FeatureCollection\", \"features\": [\n";
  for (std::size_t i = 0; i < features.size(); ++i)
    s << features[i] << (i + 1 < features.size() ? ",\n" : "\n");
  s << "]}\n";
  return s.str();
}

}  // namespace uavplan::exporter
