// QGroundControl plan files (docs/export.md): keys and types as QGroundControl's loaders check
// them — PlanMasterController (fileType "Plan", version 1, groundStation), MissionController
// (mission version 2: plannedHomePosition, items, firmwareType; vehicleType, cruiseSpeed,
// hoverSpeed), MissionItem (type "SimpleItem", frame, command, params[7], autoContinue,
// doJumpId), GeoFenceController (version 2, polygons, circles; each version 1 with "inclusion")
// and RallyPointController (version 2, points [lat, lon, alt]).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "export/detail/common.hpp"
#include "export/detail/json_text.hpp"
#include "export/export.hpp"

namespace uavplan::exporter {

namespace {

using detail::fixed;
using detail::kDegreeDecimals;
using detail::kMetreDecimals;
using detail::shortest;

// MAVLink (common.xml) command ids and the frame used here.
constexpr int kNavWaypoint = 16;      // MAV_CMD_NAV_WAYPOINT
constexpr int kNavLand = 21;          // MAV_CMD_NAV_LAND
constexpr int kNavTakeoff = 22;       // MAV_CMD_NAV_TAKEOFF
constexpr int kDoChangeSpeed = 178;   // MAV_CMD_DO_CHANGE_SPEED
constexpr int kFrameRelativeAlt = 3;  // MAV_FRAME_GLOBAL_RELATIVE_ALT
// A pad waypoint is "on the ground" when its z is within this of 0 (plans store exact zeros).
constexpr double kGroundTolerance_m = 1e-6;

std::string lat_lon(const mission::GeoPoint& g) {
  return fixed(g.lat_deg, kDegreeDecimals) + ", " + fixed(g.lon_deg, kDegreeDecimals);
}

/// One SimpleItem on one line. p1–p4 are text ("null" is QGroundControl's NaN: the autopilot's
/// default, e.g. keep the current heading for a yaw).
std::string item(int command, int jump_id, const std::string& p1_to_p4, const std::string& lat,
                 const std::string& lon, const std::string& alt) {
  return "{\"autoContinue\": true, \"command\": " + std::to_string(command) +
         ", \"doJumpId\": " + std::to_string(jump_id) +
         ", \"frame\": " + std::to_string(kFrameRelativeAlt) + ", \"params\": [" + p1_to_p4 + ", " +
         lat + ", " + lon + ", " + alt + "], \"type\": \"SimpleItem\"}";
}

/// Distance in the horizontal plane from c to the segment a–b.
double distance_to_segment_m(const Eigen::Vector2d& c, const Eigen::Vector2d& a,
                             const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((c - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - c).norm();
}

/// True when the segment a–b passes through the open square [lo, hi] (touching an edge or
/// running along it is not entering): Liang–Barsky clipping against the shrunken square.
bool crosses_square(const Eigen::Vector2d& a, const Eigen::Vector2d& b, Eigen::Vector2d lo,
                    Eigen::Vector2d hi) {
  constexpr double eps = 1e-6;
  lo.array() += eps;
  hi.array() -= eps;
  double t0 = 0.0, t1 = 1.0;
  const Eigen::Vector2d d = b - a;
  for (int k = 0; k < 2; ++k) {
    if (d[k] == 0.0) {
      if (a[k] <= lo[k] || a[k] >= hi[k]) return false;
      continue;
    }
    double ta = (lo[k] - a[k]) / d[k], tb = (hi[k] - a[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 >= t1) return false;
  }
  return true;
}

std::string leg_file_name(std::size_t index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "leg-%02zu.plan", index + 1);
  return buf;
}

void check_plan(const mission::Mission& m, const plan::Plan& p, const ExportOptions& o) {
  const std::string pf = detail::plan_name(o);
  if (!o.land_to_recharge)
    throw mission::InputError(detail::mission_name(m), "/uav/land_to_recharge",
                              "expected true for QGroundControl legs: every leg takes off and "
                              "lands (PX4 disarms on landing), so the plan must recharge on the "
                              "ground; plan the mission again with land_to_recharge");
  if (!p.feasible)
    throw mission::InputError(pf, "/feasible",
                              "expected a feasible plan to export, got false (" + p.reason + ")");
  if (p.coarse_only || p.trajectory.size() < 2)
    throw mission::InputError(pf, "/trajectory",
                              "expected a trajectory of at least two waypoints (a plan made "
                              "without --coarse-only)");
  const auto& w = p.trajectory;
  if (w.front().event != plan::WaypointEvent::takeoff ||
      std::abs(w.front().position_m.z()) > kGroundTolerance_m)
    throw mission::InputError(pf, "/trajectory/0",
                              "expected the take-off on the ground (event \"takeoff\", z = 0)");
  const std::size_t last = w.size() - 1;
  if (w.back().event != plan::WaypointEvent::land ||
      std::abs(w.back().position_m.z()) > kGroundTolerance_m)
    throw mission::InputError(pf, "/trajectory/" + std::to_string(last),
                              "expected the landing on the ground (event \"land\", z = 0)");
  int recharges = 0;
  for (std::size_t i = 1; i < last; ++i) {
    if (w[i].event != plan::WaypointEvent::recharge) continue;
    ++recharges;
    if (std::abs(w[i].position_m.z()) > kGroundTolerance_m)
      throw mission::InputError(pf, "/trajectory/" + std::to_string(i) + "/position_m",
                                "expected z = 0 at a recharge waypoint (a plan made with "
                                "/uav/land_to_recharge recharges on the ground), got z = " +
                                    shortest(w[i].position_m.z()) + " m");
  }
  if (recharges != p.summary.recharges)
    throw mission::InputError(pf, "/summary/recharges",
                              "expected " + std::to_string(recharges) +
                                  " (the recharge waypoints of the trajectory), got " +
                                  std::to_string(p.summary.recharges));
}

}  // namespace

QgcExport export_qgc(const mission::Mission& m, const plan::Plan& p, const ExportOptions& o) {
  const mission::GeoFrame frame = detail::require_frame(m, o);
  check_plan(m, p, o);
  const auto& w = p.trajectory;
  const std::vector<LegSpan> spans = battery_legs(p);

  // Rally points: the power-station pads at the highest altitude level (a safe height to
  // approach them; altitude relative to home like the items).
  const double rally_alt_m = m.grid.altitudes_m.empty() ? 0.0 : m.grid.altitudes_m.back();
  std::string rally;
  {
    const auto cells = detail::power_station_cells(m);
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const Eigen::Vector2d pad = detail::pad_center_W(m.grid, cells[i]);
      rally += std::string(i ? ",\n" : "") + "      [" +
               lat_lon(frame.to_wgs84({pad.x(), pad.y(), 0.0})) + ", " +
               fixed(rally_alt_m, kMetreDecimals) + "]";
    }
  }

  QgcExport out;
  for (std::size_t leg = 0; leg < spans.size(); ++leg) {
    const LegSpan span = spans[leg];
    const std::string name = leg_file_name(leg);
    // The first airborne waypoint gives the take-off altitude.
    std::size_t airborne = span.first + 1;
    while (airborne < span.last && w[airborne].position_m.z() <= kGroundTolerance_m) ++airborne;
    if (airborne >= span.last)
      throw mission::InputError(detail::plan_name(o), "/trajectory/" + std::to_string(span.first),
                                "expected the leg from waypoint " + std::to_string(span.first) +
                                    " to " + std::to_string(span.last) + " to leave the ground");
    // Frame 3 altitudes are relative to the home pad; pads are at z = 0, so they are the z.
    const Eigen::Vector3d home_W = w[span.first].position_m;
    const mission::GeoPoint home = frame.to_wgs84(home_W);
    const auto rel_alt = [&](double z_m) { return fixed(z_m - home_W.z(), kMetreDecimals); };

    std::vector<std::string> items;
    int jump = 0;
    items.push_back(item(kNavTakeoff, ++jump, "0, 0, 0, null", fixed(home.lat_deg, kDegreeDecimals),
                         fixed(home.lon_deg, kDegreeDecimals),
                         rel_alt(w[airborne].position_m.z())));
    // Speed type 1 (ground speed), the cruise speed, throttle −1 (no change).
    items.push_back(
        item(kDoChangeSpeed, ++jump, "1, " + shortest(m.uav.speed_mps) + ", -1, 0", "0", "0", "0"));
    for (std::size_t i = span.first + 1; i < span.last; ++i) {
      const mission::GeoPoint g = frame.to_wgs84(w[i].position_m);
      items.push_back(item(kNavWaypoint, ++jump, "0, 0, 0, null", fixed(g.lat_deg, kDegreeDecimals),
                           fixed(g.lon_deg, kDegreeDecimals), rel_alt(w[i].position_m.z())));
    }
    const mission::GeoPoint pad = frame.to_wgs84(w[span.last].position_m);
    items.push_back(item(kNavLand, ++jump, "0, 0, 0, null", fixed(pad.lat_deg, kDegreeDecimals),
                         fixed(pad.lon_deg, kDegreeDecimals),
                         rel_alt(w[span.last].position_m.z())));

    // Fences this leg does not cross horizontally.
    const auto leg_crosses = [&](auto&& crosses) {
      for (std::size_t i = span.first; i < span.last; ++i)
        if (crosses(w[i].position_m.head<2>(), w[i + 1].position_m.head<2>())) return true;
      return false;
    };
    std::string polygons, circles;
    for (std::size_t k = 0; k < m.no_fly_cells.size(); ++k) {
      const auto corners = detail::cell_corners_ccw(m.grid, m.no_fly_cells[k]);
      if (leg_crosses([&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
            return crosses_square(a, b, corners[0], corners[2]);
          })) {
        out.notes.push_back(name + ": the route crosses /no_fly_cells/" + std::to_string(k) + " " +
                            geometry::to_string(m.no_fly_cells[k]) +
                            ": left out of the leg's fence");
        continue;
      }
      std::string ring;
      for (std::size_t c = 0; c < corners.size(); ++c)
        ring += std::string(c ? ", " : "") + "[" +
                lat_lon(frame.to_wgs84({corners[c].x(), corners[c].y(), 0.0})) + "]";
      polygons += std::string(polygons.empty() ? "" : ",\n") +
                  "      {\"inclusion\": false, \"polygon\": [" + ring + "], \"version\": 1}";
    }
    for (std::size_t k = 0; k < m.no_fly_zones.size(); ++k) {
      const geometry::NoFlyZone& z = m.no_fly_zones[k];
      if (leg_crosses([&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
            return distance_to_segment_m(z.center_m, a, b) < z.radius_m;
          })) {
        out.notes.push_back(name + ": the route flies over /no_fly_zones/" + std::to_string(k) +
                            " (top " + shortest(z.top_m) +
                            " m): left out of the leg's fence (QGroundControl fences have no "
                            "height)");
        continue;
      }
      circles += std::string(circles.empty() ? "" : ",\n") + "      {\"circle\": {\"center\": [" +
                 lat_lon(frame.to_wgs84({z.center_m.x(), z.center_m.y(), 0.0})) +
                 "], \"radius\": " + shortest(z.radius_m) +
                 "}, \"inclusion\": false, \"version\": 1}";
    }

    std::ostringstream s;
    s << "{\n  \"fileType\": \"Plan\",\n  \"version\": 1,\n  \"groundStation\": "
      << detail::quote(o.ground_station) << ",\n  \"mission\": {\n    \"version\": 2,\n"
      << "    \"firmwareType\": " << o.firmware_type << ",\n    \"vehicleType\": " << o.vehicle_type
      << ",\n    \"cruiseSpeed\": " << shortest(m.uav.speed_mps)
      << ",\n    \"hoverSpeed\": " << shortest(m.uav.speed_mps)
      << ",\n    \"plannedHomePosition\": [" << lat_lon(home) << ", "
      << fixed(home.alt_m, kMetreDecimals) << "],\n    \"items\": [\n";
    for (std::size_t i = 0; i < items.size(); ++i)
      s << "      " << items[i] << (i + 1 < items.size() ? ",\n" : "\n");
    s << "    ]\n  },\n  \"geoFence\": {\n    \"version\": 2,\n    \"polygons\": ["
      << (polygons.empty() ? "" : "\n" + polygons + "\n    ") << "],\n    \"circles\": ["
      << (circles.empty() ? "" : "\n" + circles + "\n    ") << "]\n  },\n"
      << "  \"rallyPoints\": {\n    \"version\": 2,\n    \"points\": ["
      << (rally.empty() ? "" : "\n" + rally + "\n    ") << "]\n  }\n}\n";
    out.legs.push_back({name, s.str(), span});
  }
  return out;
}

}  // namespace uavplan::exporter
