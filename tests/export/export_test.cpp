// export: QGroundControl legs and GeoJSON of the fixture plan (tests/export/export_fixtures.hpp).
// Checks what QGroundControl's loaders require (keys, types, versions), the item sequence, that
// every exported position converts back to its waypoint within 1 mm, that each leg's geodesic
// length matches the plan's horizontal length, the fences, the refusals, and RFC 7946's rules.
#include "export/export.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "mission/geo.hpp"
#include "tests/export/export_fixtures.hpp"
#include "tests/mission/test_support.hpp"

namespace uavplan::exporter {
namespace {

using nlohmann::json;
using testing::export_mission;
using testing::export_options;
using testing::export_plan;
using testing::kExportOrigin;

constexpr double kMm = 1e-3;

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const mission::InputError& e) {
    return e.what();
  }
  return "";
}

/// A JSON value's type is a number (QGroundControl: QJsonValue::Double).
bool is_number(const json& v) { return v.is_number(); }

TEST(Export, BatteryLegsSplitAtRecharges) {
  const auto m = export_mission();
  const auto p = export_plan(m);
  const auto legs = battery_legs(p);
  ASSERT_EQ(legs.size(), 3u);
  EXPECT_EQ(legs.size(), static_cast<std::size_t>(p.summary.recharges) + 1);
  EXPECT_EQ(legs.front().first, 0u);
  EXPECT_EQ(legs.back().last, p.trajectory.size() - 1);
  for (std::size_t i = 0; i + 1 < legs.size(); ++i) {
    EXPECT_EQ(legs[i].last, legs[i + 1].first);
    EXPECT_EQ(p.trajectory[legs[i].last].event, plan::WaypointEvent::recharge);
  }
  EXPECT_TRUE(battery_legs(plan::Plan{}).empty());
}

TEST(Export, QgcLegsHaveQGroundControlsKeysAndTypes) {
  const auto m = export_mission();
  const auto p = export_plan(m);
  const QgcExport e = export_qgc(m, p, export_options());
  ASSERT_EQ(e.legs.size(), 3u);  // recharges + 1
  for (std::size_t l = 0; l < e.legs.size(); ++l) {
    SCOPED_TRACE(e.legs[l].file_name);
    EXPECT_EQ(e.legs[l].file_name, "leg-0" + std::to_string(l + 1) + ".plan");
    const json j = json::parse(e.legs[l].text);
    EXPECT_EQ(j.at("fileType"), "Plan");
    EXPECT_EQ(j.at("version"), 1);
    EXPECT_TRUE(j.at("groundStation").is_string());
    const json& mj = j.at("mission");
    EXPECT_EQ(mj.at("version"), 2);
    EXPECT_EQ(mj.at("firmwareType"), 12);
    EXPECT_EQ(mj.at("vehicleType"), 2);
    EXPECT_DOUBLE_EQ(mj.at("cruiseSpeed").get<double>(), m.uav.speed_mps);
    EXPECT_DOUBLE_EQ(mj.at("hoverSpeed").get<double>(), m.uav.speed_mps);
    ASSERT_TRUE(mj.at("plannedHomePosition").is_array());
    ASSERT_EQ(mj.at("plannedHomePosition").size(), 3u);
    for (const auto& v : mj.at("plannedHomePosition")) EXPECT_TRUE(is_number(v));
    const json& items = mj.at("items");
    ASSERT_TRUE(items.is_array());
    for (std::size_t i = 0; i < items.size(); ++i) {
      const json& it = items[i];
      EXPECT_EQ(it.at("type"), "SimpleItem");
      EXPECT_TRUE(is_number(it.at("command")));
      EXPECT_EQ(it.at("frame"), 3);
      EXPECT_EQ(it.at("autoContinue"), true);
      EXPECT_EQ(it.at("doJumpId"), i + 1);  // numbered from 1
      const json& params = it.at("params");
      ASSERT_EQ(params.size(), 7u);
      for (int k = 0; k < 4; ++k) EXPECT_TRUE(is_number(params[k]) || params[k].is_null());
      for (int k = 4; k < 7; ++k) EXPECT_TRUE(is_number(params[k]));
    }
    const json& fence = j.at("geoFence");
    EXPECT_EQ(fence.at("version"), 2);
    for (const auto& poly : fence.at("polygons")) {
      EXPECT_EQ(poly.at("version"), 1);
      EXPECT_EQ(poly.at("inclusion"), false);
      ASSERT_EQ(poly.at("polygon").size(), 4u);
      for (const auto& v : poly.at("polygon")) EXPECT_EQ(v.size(), 2u);
    }
    for (const auto& c : fence.at("circles")) {
      EXPECT_EQ(c.at("version"), 1);
      EXPECT_EQ(c.at("inclusion"), false);
      EXPECT_EQ(c.at("circle").at("center").size(), 2u);
      EXPECT_TRUE(is_number(c.at("circle").at("radius")));
    }
    const json& rally = j.at("rallyPoints");
    EXPECT_EQ(rally.at("version"), 2);
    EXPECT_EQ(rally.at("points").size(), 5u);  // start [1, 1] once, four more stations
    for (const auto& pt : rally.at("points")) EXPECT_EQ(pt.size(), 3u);
  }
}

TEST(Export, ItemsTakeOffSetSpeedFlyEveryWaypointAndLand) {
  const auto m = export_mission();
  const auto p = export_plan(m);
  const QgcExport e = export_qgc(m, p, export_options());
  for (const QgcLeg& leg : e.legs) {
    SCOPED_TRACE(leg.file_name);
    const json items = json::parse(leg.text).at("mission").at("items");
    const std::size_t interior = leg.span.last - leg.span.first - 1;
    ASSERT_EQ(items.size(), interior + 3);
    EXPECT_EQ(items.front().at("command"), 22);  // NAV_TAKEOFF first
    EXPECT_EQ(items[1].at("command"), 178);      // DO_CHANGE_SPEED
    EXPECT_EQ(items[1].at("params")[0], 1);      // ground speed
    EXPECT_DOUBLE_EQ(items[1].at("params")[1].get<double>(), m.uav.speed_mps);
    for (std::size_t i = 2; i + 1 < items.size(); ++i) EXPECT_EQ(items[i].at("command"), 16);
    EXPECT_EQ(items.back().at("command"), 21);  // NAV_LAND last
    // Take-off to the first airborne waypoint's altitude (60 m), landing on the pad (0 m).
    EXPECT_DOUBLE_EQ(items.front().at("params")[6].get<double>(), 60.0);
    EXPECT_DOUBLE_EQ(items.back().at("params")[6].get<double>(), 0.0);
  }
}

TEST(Export, EveryExportedPositionRoundTripsToItsWaypointWithinAMillimetre) {
  const auto m = export_mission();
  const auto p = export_plan(m);
  const mission::GeoFrame frame(kExportOrigin);
  const QgcExport e = export_qgc(m, p, export_options());
  int checked = 0;
  for (const QgcLeg& leg : e.legs) {
    SCOPED_TRACE(leg.file_name);
    const json mj = json::parse(leg.text).at("mission");
    const json& home = mj.at("plannedHomePosition");
    const double home_h = home[2].get<double>();
    const auto world = [&](const json& params) {
      return frame.to_world(
          {params[4].get<double>(), params[5].get<double>(), home_h + params[6].get<double>()});
    };
    // Home at the take-off pad.
    EXPECT_LT((frame.to_world({home[0], home[1], home_h}) - p.trajectory[leg.span.first].position_m)
                  .norm(),
              kMm);
    const json& items = mj.at("items");
    const Eigen::Vector3d takeoff = world(items.front().at("params"));
    EXPECT_LT((takeoff.head<2>() - p.trajectory[leg.span.first].position_m.head<2>()).norm(), kMm);
    for (std::size_t k = 0; k + 3 < items.size(); ++k) {
      const Eigen::Vector3d& w = p.trajectory[leg.span.first + 1 + k].position_m;
      EXPECT_LT((world(items[2 + k].at("params")) - w).norm(), kMm) << "item " << 3 + k;
      ++checked;
    }
    EXPECT_LT((world(items.back().at("params")) - p.trajectory[leg.span.last].position_m).norm(),
              kMm);
    ++checked;
  }
  EXPECT_EQ(checked, static_cast<int>(p.trajectory.size()) - 1);
}

TEST(Export, GeodesicLengthOfEachLegIsThePlansHorizontalLength) {
  const auto m = export_mission();
  const auto p = export_plan(m);
  const QgcExport e = export_qgc(m, p, export_options());
  for (const QgcLeg& leg : e.legs) {
    SCOPED_TRACE(leg.file_name);
    double plan_m = 0.0;
    for (std::size_t i = leg.span.first; i < leg.span.last; ++i)
      plan_m += (p.trajectory[i + 1].position_m - p.trajectory[i].position_m).head<2>().norm();
    const json items = json::parse(leg.text).at("mission").at("items");
    double geodesic_m = 0.0;
    const json* prev = nullptr;
    for (const json& it : items) {
      if (it.at("command") == 178) continue;
      if (prev)
        geodesic_m += mission::geodesic_distance_m({(*prev)[4], (*prev)[5], 0.0},
                                                   {it.at("params")[4], it.at("params")[5], 0.0});
      prev = &it.at("params");
    }
    EXPECT_GT(plan_m, 2000.0);
    EXPECT_NEAR(geodesic_m, plan_m, 0.5);
    // The residual is the plane's height above the ellipsoid (520 m): factor R / (R + h).
    EXPECT_NEAR(geodesic_m, plan_m * 6371000.0 / (6371000.0 + kExportOrigin.alt_m), 0.02);
  }
}

TEST(Export, FencesLeaveOutWhatALegFliesOverAndSayWhy) {
  const auto m = export_mission();
  const auto p = export_plan(m);
  const QgcExport e = export_qgc(m, p, export_options());
  const auto fence = [&](std::size_t leg) { return json::parse(e.legs[leg].text).at("geoFence"); };
  // Leg 1 flies over zone 0 (top 30 m, the route at 60 m): only zone 1 is a circle there.
  EXPECT_EQ(fence(0).at("circles").size(), 1u);
  EXPECT_EQ(fence(1).at("circles").size(), 2u);
  EXPECT_EQ(fence(2).at("circles").size(), 2u);
  for (std::size_t l = 0; l < 3; ++l) EXPECT_EQ(fence(l).at("polygons").size(), 2u);
  EXPECT_THAT(e.notes, ::testing::ElementsAre(
                           "leg-01.plan: the route flies over /no_fly_zones/0 (top 30 m): left out "
                           "of the leg's fence (QGroundControl fences have no height)"));
  // The circle of zone 1: its centre and radius.
  const mission::GeoFrame frame(kExportOrigin);
  const json c = fence(0).at("circles")[0].at("circle");
  EXPECT_LT((frame.to_world({c.at("center")[0], c.at("center")[1], kExportOrigin.alt_m}) -
             Eigen::Vector3d(6000, 6000, 0))
                .norm(),
            kMm);
  EXPECT_EQ(c.at("radius"), 300);
  // The polygon of no-fly cell [3, 3]: its corners.
  const json poly = fence(0).at("polygons")[0].at("polygon");
  EXPECT_LT((frame.to_world({poly[2][0], poly[2][1], kExportOrigin.alt_m}) -
             Eigen::Vector3d(3200, 3200, 0))
                .norm(),
            kMm);
}

TEST(Export, QgcRefusesWhatCannotBeFlown) {
  const auto m = export_mission();
  const auto p = export_plan(m);
  auto o = export_options();
  o.land_to_recharge = false;
  EXPECT_THAT(error_of([&] { export_qgc(m, p, o); }),
              ::testing::StartsWith("geo-mission.json: /uav/land_to_recharge: expected true"));
  o = export_options();
  o.origin.reset();
  EXPECT_THAT(error_of([&] { export_qgc(m, p, o); }),
              ::testing::StartsWith("geo-mission.json: /origin: expected an origin"));
  EXPECT_THAT(error_of([&] { export_geojson(m, p, o); }),
              ::testing::StartsWith("geo-mission.json: /origin: expected an origin"));
  // A plan that recharges hovering (made without land_to_recharge) although the flag says so.
  const auto hover = export_plan(m, 60.0);
  std::size_t first_recharge = 0;
  while (hover.trajectory[first_recharge].event != plan::WaypointEvent::recharge) ++first_recharge;
  EXPECT_EQ(error_of([&] { export_qgc(m, hover, export_options()); }),
            "plan.json: /trajectory/" + std::to_string(first_recharge) +
                "/position_m: expected z = 0 at a recharge waypoint (a plan made with "
                "/uav/land_to_recharge recharges on the ground), got z = 60 m");
  auto bad = p;
  bad.summary.recharges = 1;
  EXPECT_EQ(error_of([&] { export_qgc(m, bad, export_options()); }),
            "plan.json: /summary/recharges: expected 2 (the recharge waypoints of the "
            "trajectory), got 1");
  bad = p;
  bad.feasible = false;
  bad.reason = "no route";
  EXPECT_EQ(error_of([&] { export_qgc(m, bad, export_options()); }),
            "plan.json: /feasible: expected a feasible plan to export, got false (no route)");
  bad = p;
  bad.trajectory.clear();
  bad.coarse_only = true;
  EXPECT_THAT(error_of([&] { export_qgc(m, bad, export_options()); }),
              ::testing::StartsWith("plan.json: /trajectory: expected a trajectory"));
  bad = p;
  bad.trajectory.back().position_m.z() = 5.0;
  EXPECT_EQ(error_of([&] { export_qgc(m, bad, export_options()); }),
            "plan.json: /trajectory/" + std::to_string(p.trajectory.size() - 1) +
                ": expected the landing on the ground (event \"land\", z = 0)");
  bad = p;
  bad.trajectory.front().event = plan::WaypointEvent::none;
  EXPECT_EQ(error_of([&] { export_qgc(m, bad, export_options()); }),
            "plan.json: /trajectory/0: expected the take-off on the ground (event \"takeoff\", "
            "z = 0)");
}

TEST(Export, OutputIsDeterministicAndWrittenAtomically) {
  const auto m = export_mission();
  const auto p = export_plan(m);
  const QgcExport a = export_qgc(m, p, export_options());
  const QgcExport b = export_qgc(m, p, export_options());
  for (std::size_t i = 0; i < a.legs.size(); ++i) EXPECT_EQ(a.legs[i].text, b.legs[i].text);
  EXPECT_EQ(export_geojson(m, p, export_options()), export_geojson(m, p, export_options()));

  const testing::TempDir dir;
  write_qgc(a, dir.path());
  write_geojson(export_geojson(m, p, export_options()), dir.path());
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir.path()))
    names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_THAT(names,
              ::testing::ElementsAre("leg-01.plan", "leg-02.plan", "leg-03.plan", "plan.geojson"));
  std::ifstream in(dir.path() / "leg-02.plan", std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), a.legs[1].text);
  EXPECT_THROW(write_qgc(a, dir.path() / "no-such-folder"), std::system_error);
}

TEST(Export, WriteQgcRemovesStaleLegsOfALongerExport) {
  const auto m = export_mission();
  const QgcExport three = export_qgc(m, export_plan(m), export_options());
  ASSERT_EQ(three.legs.size(), 3u);
  const testing::TempDir dir;
  write_qgc(three, dir.path());
  // Files that only look like legs, and a folder named like one, stay.
  dir.write("leg-1.plan", "x");
  dir.write("leg-01.plan.bak", "x");
  dir.write("notes.txt", "x");
  dir.write("leg-09.plan/inside", "x");
  QgcExport one = three;
  one.legs.resize(1);
  one.legs[0].text = "{}\n";
  write_qgc(one, dir.path());
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir.path()))
    names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_THAT(names, ::testing::ElementsAre("leg-01.plan", "leg-01.plan.bak", "leg-09.plan",
                                            "leg-1.plan", "notes.txt"));
  std::ifstream in(dir.path() / "leg-01.plan", std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "{}\n");
}

/// The number of decimals of the number at text[i] (i moves past it); -1 when there is none.
int decimals_at(const std::string& text, std::size_t& i) {
  const auto digit = [&](std::size_t k) {
    return k < text.size() && std::isdigit(static_cast<unsigned char>(text[k]));
  };
  const std::size_t start = i;
  if (i < text.size() && text[i] == '-') ++i;
  while (digit(i)) ++i;
  if (i == start || i >= text.size() || text[i] != '.') return -1;
  const std::size_t dot = i++;
  while (digit(i)) ++i;
  return static_cast<int>(i - dot - 1);
}

/// Signed area of a [lon, lat] ring (shoelace): > 0 for counter-clockwise.
double signed_area(const json& ring) {
  double a = 0.0;
  for (std::size_t i = 0; i + 1 < ring.size(); ++i)
    a += ring[i][0].get<double>() * ring[i + 1][1].get<double>() -
         ring[i + 1][0].get<double>() * ring[i][1].get<double>();
  return a / 2;
}

TEST(Export, GeoJsonFollowsRfc7946) {
  const auto m = export_mission();
  const auto p = export_plan(m);
  const mission::GeoFrame frame(kExportOrigin);
  const std::string text = export_geojson(m, p, export_options());
  const json j = json::parse(text);
  EXPECT_EQ(j.at("type"), "FeatureCollection");
  std::map<std::string, int> kinds;
  for (const json& f : j.at("features")) {
    EXPECT_EQ(f.at("type"), "Feature");
    const std::string kind = f.at("properties").at("kind");
    ++kinds[kind];
    const json& g = f.at("geometry");
    if (kind == "trajectory") {
      EXPECT_EQ(g.at("type"), "LineString");
      const json& coords = g.at("coordinates");
      ASSERT_EQ(coords.size(), p.trajectory.size());  // one position per waypoint
      for (std::size_t i = 0; i < coords.size(); ++i) {
        // [lon, lat, height]: longitude first.
        const Eigen::Vector3d back = frame.to_world({coords[i][1], coords[i][0], coords[i][2]});
        EXPECT_LT((back - p.trajectory[i].position_m).norm(), kMm) << "waypoint " << i;
      }
    } else if (kind == "event") {
      EXPECT_EQ(g.at("type"), "Point");
      const std::size_t i = f.at("properties").at("waypoint");
      EXPECT_EQ(f.at("properties").at("event"), plan::to_string(p.trajectory.at(i).event));
      EXPECT_DOUBLE_EQ(f.at("properties").at("t_s").get<double>(), p.trajectory[i].t_s);
      EXPECT_DOUBLE_EQ(f.at("properties").at("battery").get<double>(), p.trajectory[i].battery);
    } else if (kind == "no_fly_cell" || kind == "no_fly_zone") {
      EXPECT_EQ(g.at("type"), "Polygon");
      const json& ring = g.at("coordinates").at(0);
      EXPECT_EQ(ring.front(), ring.back());  // closed
      EXPECT_GT(signed_area(ring), 0.0);     // counter-clockwise
      EXPECT_EQ(ring.size(), kind == "no_fly_cell" ? 5u : 73u);
    } else {
      EXPECT_EQ(g.at("type"), "Point");
      EXPECT_TRUE(kind == "base_station" || kind == "power_station") << kind;
    }
  }
  EXPECT_EQ(kinds["trajectory"], 1);
  EXPECT_EQ(kinds["event"], 4);  // takeoff, 2 recharges, land
  EXPECT_EQ(kinds["no_fly_cell"], 2);
  EXPECT_EQ(kinds["no_fly_zone"], 2);
  EXPECT_EQ(kinds["base_station"], 2);
  EXPECT_EQ(kinds["power_station"], 5);
  // Every longitude and latitude is written with at least 8 decimals (here 10): each
  // "[number, number" that continues with "," or "]" is a position.
  int pairs = 0;
  for (std::size_t pos = text.find('['); pos != std::string::npos; pos = text.find('[', pos + 1)) {
    std::size_t i = pos + 1;
    const int lon_decimals = decimals_at(text, i);
    if (lon_decimals < 0 || text.compare(i, 2, ", ") != 0) continue;
    i += 2;
    const int lat_decimals = decimals_at(text, i);
    if (lat_decimals < 0 || i >= text.size() || (text[i] != ',' && text[i] != ']')) continue;
    ++pairs;
    EXPECT_GE(lon_decimals, 8) << text.substr(pos, 40);
    EXPECT_GE(lat_decimals, 8) << text.substr(pos, 40);
  }
  EXPECT_GT(pairs, 100);
}

TEST(Export, GeoJsonOfACoarseOnlyPlanShowsTheRoute) {
  const auto m = export_mission();
  auto p = export_plan(m);
  p.trajectory.clear();
  p.coarse_only = true;
  const json j = json::parse(export_geojson(m, p, export_options()));
  const json& route = j.at("features").at(0);
  EXPECT_EQ(route.at("properties").at("kind"), "coarse_route");
  EXPECT_EQ(route.at("geometry").at("coordinates").size(), p.route.size());
}

}  // namespace
}  // namespace uavplan::exporter
