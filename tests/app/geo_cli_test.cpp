// The geo-referenced mission through the command line (SPEC "Geo-referencing, station files",
// "Export"): `validate` prints the origin and one summary line per station file, geo errors are
// exit 2 with the file and the pointer (or FILE:LINE: COLUMN for a tower file), and `export`
// writes GeoJSON or refuses what cannot be flown.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/app/cli_support.hpp"
#include "tests/mission/test_support.hpp"

namespace {

using nlohmann::json;
using uavplan::testing::CliResult;
using uavplan::testing::run;
using uavplan::testing::TempDir;

bool has_line(const std::string& text, const std::string& line) {
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);)
    if (l == line) return true;
  return false;
}

/// data/default.json geo-referenced at SPEC's example origin, its ground stations replaced by
/// data/towers-example.csv (copied next to the mission) and its aerial ones given by position.
struct GeoMissionDir {
  TempDir dir;
  json doc;
  GeoMissionDir() {
    std::filesystem::copy_file(UAVPLAN_SOURCE_DIR "/data/towers-example.csv",
                               dir.path() / "towers.csv");
    std::ifstream in(UAVPLAN_SOURCE_DIR "/data/default.json");
    doc = json::parse(in);
    doc["origin"] = {{"lat_deg", 48.1}, {"lon_deg", 11.45}, {"alt_m", 520}};
    doc["base_stations"] = {{{"id", "a1"},
                             {"type", "aerial"},
                             {"lat_deg", 48.1493730042},
                             {"lon_deg", 11.5910990974},
                             {"height_m", 300}},
                            {{"id", "a2"}, {"type", "aerial"}, {"position_m", {4500, 10000, 300}}}};
    doc["station_files"] = {{{"path", "towers.csv"},
                             {"format", "opencellid"},
                             {"radio", {"LTE", "NR"}},
                             {"height_m", 25},
                             {"tx_power_dbm", 20}}};
  }
  std::string write() const { return dir.write("geo.json", doc.dump(2)).string(); }
};

TEST(GeoCli, ValidatePrintsTheOriginAndAStationFileSummary) {
  GeoMissionDir g;
  const std::string file = g.write();
  const CliResult r = run({"validate", file});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(has_line(r.out,
                       "origin      lat 48.1 deg, lon 11.45 deg, 520 m (WGS84 ellipsoidal "
                       "height)"))
      << r.out;
  EXPECT_TRUE(has_line(r.out, "stations    " + (g.dir.path() / "towers.csv").string() +
                                  ": 300 rows: 10 kept inside the area, 290 skipped: other radio "
                                  "120, outside 150, duplicate 20"))
      << r.out;
  EXPECT_NE(r.out.find(", 12 base stations (10 ground, 2 aerial)\n"), std::string::npos) << r.out;
  // The same coverage as the metric default mission: the towers are its ground stations (within
  // 0.1 m) and a1 is its a1.
  const CliResult d = run({"validate", UAVPLAN_SOURCE_DIR "/data/default.json"});
  ASSERT_EQ(d.code, 0);
  const auto table = [](const std::string& out) { return out.substr(out.find("coverage    ")); };
  EXPECT_EQ(table(r.out), table(d.out));
}

TEST(GeoCli, MissionsWithoutOriginPrintNoGeoLines) {
  const CliResult r = run({"validate", UAVPLAN_SOURCE_DIR "/data/default.json"});
  ASSERT_EQ(r.code, 0);
  EXPECT_EQ(r.out.find("origin "), std::string::npos);
  EXPECT_EQ(r.out.find("stations    "), std::string::npos);
}

TEST(GeoCli, GeoErrorsAreExitTwoWithFileAndPointer) {
  GeoMissionDir g;
  g.doc.erase("origin");
  std::string file = g.write();
  CliResult r = run({"validate", file});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, file +
                       ": /base_stations/0/lat_deg: expected a mission /origin (the WGS84 "
                       "position of the area's corner) to place a base station by "
                       "latitude/longitude, got no /origin\n");

  GeoMissionDir h;
  h.doc["power_stations"].push_back({{"lat_deg", 48.5}, {"lon_deg", 11.5}});
  file = h.write();
  r = run({"validate", file});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err.rfind(file + ": /power_stations/24/lat_deg: expected a power station inside "
                               "the area",
                        0),
            0u)
      << r.err;
}

TEST(GeoCli, AMalformedTowerRowIsExitTwoWithFileLineAndColumn) {
  GeoMissionDir g;
  std::ofstream(g.dir.path() / "towers.csv", std::ios::app)
      << "LTE,262,1,4711,2,0,11.46,forty-eight,1000,12,1,1459692397,1459692398,0\n";
  const CliResult r = run({"validate", g.write()});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, (g.dir.path() / "towers.csv").string() +
                       ":302: lat: expected a number in [-90, 90], got \"forty-eight\"\n");
}

// ---------------------------------------------------------------------------------------------
// export

/// A 3 × 5 mission of 400 m cells that the exact planners solve in a fraction of a second: from
/// [1, 0] over the power station placed by latitude/longitude in [1, 2] to [1, 4] (3 macro moves
/// a charge), one ground station by latitude/longitude.
json small_geo_mission() {
  return json::parse(R"({
  "name": "geo-small",
  "grid": { "rows": 3, "cols": 5, "cell_m": 400,
            "fine": { "rows": 10, "cols": 10, "altitudes_m": [40, 60] } },
  "uav": { "endurance_s": 100 },
  "origin": { "lat_deg": 48.1, "lon_deg": 11.45, "alt_m": 520 },
  "start": [1, 0],
  "destination": [1, 4],
  "power_stations": [{ "lat_deg": 48.1054, "lon_deg": 11.4634 }],
  "no_fly_cells": [[0, 2]],
  "no_fly_zones": [ { "center_m": [1000, 1000], "radius_m": 80, "top_m": 100 } ],
  "base_stations": [ { "id": "g1", "lat_deg": 48.1054, "lon_deg": 11.4630, "height_m": 25 } ],
  "coarse": { "method": "exact" },
  "fine": { "method": "exact" }
})");
}

/// Writes the mission, plans it through the CLI and returns the plan's path.
std::string plan_of(const TempDir& dir, const json& mission, const std::string& name) {
  const std::string m = dir.write(name + ".json", mission.dump(2)).string();
  const std::string p = (dir.path() / (name + "-plan.json")).string();
  const CliResult r = run({"plan", m, "-o", p, "-q"});
  EXPECT_EQ(r.code, 0) << r.err;
  return p;
}

json read_json(const std::filesystem::path& file) {
  std::ifstream in(file);
  return json::parse(in);
}

TEST(GeoCli, ExportGeoJsonWritesTheTrajectoryInWgs84) {
  TempDir dir;
  const json mission = small_geo_mission();
  const std::string m = dir.write("geo.json", mission.dump(2)).string();
  const std::string p = plan_of(dir, mission, "geo");
  const auto out = dir.path() / "out";
  const CliResult r = run({"export", m, p, "--format", "geojson", "-o", out.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "uavplan: wrote " + (out / "plan.geojson").string() + "\n");
  const json g = read_json(out / "plan.geojson");
  const json plan = read_json(p);
  EXPECT_EQ(g["type"], "FeatureCollection");
  const json* line = nullptr;
  for (const json& f : g["features"])
    if (f["properties"]["kind"] == "trajectory") line = &f;
  ASSERT_NE(line, nullptr);
  const json& coords = (*line)["geometry"]["coordinates"];
  ASSERT_EQ(coords.size(), plan["trajectory"].size());
  // The take-off pad (fine cell (5, 5) of [1, 0]: x = 220 m, y = 580 m) at 0.01° ≈ 744.87 m of
  // longitude and 0.01° ≈ 1112.01 m of latitude per metre there (tests/mission/geo_mission_test).
  EXPECT_NEAR(coords[0][0].get<double>(), 11.45 + 0.01 * 220.0 / 744.87, 1e-6);
  EXPECT_NEAR(coords[0][1].get<double>(), 48.1 + 0.01 * 580.0 / 1112.01, 1e-6);
  EXPECT_DOUBLE_EQ(coords[0][2].get<double>(), 520.0);  // on the ground: the origin's height
}

TEST(GeoCli, ExportQgcWritesOneLegPerChargeAndRemovesStaleLegs) {
  TempDir dir;
  json mission = small_geo_mission();
  mission["uav"]["land_to_recharge"] = true;
  const std::string m = dir.write("geo.json", mission.dump(2)).string();
  const std::string p = plan_of(dir, mission, "geo");
  const json plan = read_json(p);
  ASSERT_EQ(plan["summary"]["recharges"], 1);
  const auto out = dir.path() / "out";
  // An earlier export's legs 03 and 04 and an unrelated file.
  dir.write("out/leg-03.plan", "old");
  dir.write("out/leg-04.plan", "old");
  dir.write("out/readme.txt", "mine");
  const CliResult r = run({"export", m, p, "--format", "qgc", "-o", out.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "uavplan: wrote " + (out / "leg-01.plan").string() + "\nuavplan: wrote " +
                       (out / "leg-02.plan").string() + "\n");
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(out))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"leg-01.plan", "leg-02.plan", "readme.txt"}));
  // Leg 2 takes off at the recharge pad: its home is the recharge waypoint.
  const json leg2 = read_json(out / "leg-02.plan");
  const json& home = leg2["mission"]["plannedHomePosition"];
  std::size_t rc = 0;
  while (plan["trajectory"][rc].value("event", "") != "recharge") ++rc;
  const json& pad = plan["trajectory"][rc]["position_m"];
  EXPECT_EQ(pad[2].get<double>(), 0.0);
  // To first order (0.01° per 744.87 m east, 1112.01 m north at the origin's latitude; the
  // parallel's length changes by 1e-4 over the 600 m north, hence 3e-6° ≈ 0.2 m).
  EXPECT_NEAR(home[1].get<double>(), 11.45 + 0.01 * pad[0].get<double>() / 744.87, 3e-6);
  EXPECT_NEAR(home[0].get<double>(), 48.1 + 0.01 * pad[1].get<double>() / 1112.01, 3e-6);
}

TEST(GeoCli, ExportRefusesWhatCannotBeFlown) {
  TempDir dir;
  const json mission = small_geo_mission();
  const std::string m = dir.write("geo.json", mission.dump(2)).string();
  const std::string p = plan_of(dir, mission, "geo");
  const auto out = dir.path() / "out";
  // QGroundControl legs need a mission that lands to recharge; this one recharges in the air.
  CliResult r = run({"export", m, p, "--format", "qgc", "-o", out.string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err.rfind(m + ": /uav/land_to_recharge: expected true for QGroundControl legs", 0),
            0u)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));  // nothing written

  // A mission without origin.
  json metric = mission;
  metric.erase("origin");
  metric["power_stations"] = {{1, 2}};
  metric["base_stations"] = {{{"id", "g1"}, {"position_m", {980, 600, 25}}}};
  const std::string mm = dir.write("metric.json", metric.dump(2)).string();
  const std::string mp = plan_of(dir, metric, "metric");
  for (const char* format : {"geojson", "qgc"}) {
    r = run({"export", mm, mp, "--format", format, "-o", out.string()});
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(r.err.rfind(mm + ": /origin: expected an origin", 0), 0u) << r.err;
  }
  // The OctoMap of the route's voxel maps needs no origin: 40 m fine cells and slabs 30-50-70 m
  // lie on a 10 m lattice.
  const auto octo = dir.path() / "octomap";
  r = run({"export", mm, mp, "--format", "octomap", "-o", octo.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err.rfind("uavplan: wrote " + (octo / "route.bt").string() + ": 5 route cells, ", 0),
            0u)
      << r.err;
  EXPECT_NE(r.err.find("; resolution 10 m (every voxel box exact)\n"), std::string::npos) << r.err;
  EXPECT_GT(std::filesystem::file_size(octo / "route.bt"), 0u);
  // A plan of another mission.
  json renamed = mission;
  renamed["name"] = "other";
  const std::string rm = dir.write("other.json", renamed.dump(2)).string();
  r = run({"export", rm, p, "--format", "geojson", "-o", out.string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, p + ": /mission: expected a plan of mission \"other\", got \"geo-small\"\n");
  // A plan that breaks the mission: a no-fly zone added under the route fails verify (exit 1).
  json zoned = mission;
  zoned["no_fly_zones"].push_back({{"center_m", {600, 580}}, {"radius_m", 60}, {"top_m", 500}});
  const std::string zm = dir.write("zoned.json", zoned.dump(2)).string();
  r = run({"export", zm, p, "--format", "geojson", "-o", out.string()});
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("fails verify against its mission; nothing written"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(out));
  // Formats.
  r = run({"export", m, p, "--format", "kml", "-o", out.string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "--format: expected qgc, geojson or octomap, got \"kml\"\n");
  r = run({"export", m, p, "-o", out.string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--format is required"), std::string::npos) << r.err;
}

// ---------------------------------------------------------------------------------------------
// data/geo-example.json: the README's "Real maps" workflow

TEST(GeoExample, ValidatesPlansVerifiesAndExports) {
  const std::string mission = UAVPLAN_SOURCE_DIR "/data/geo-example.json";
  TempDir dir;
  CliResult r = run({"validate", mission});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(has_line(r.out, "stations    " UAVPLAN_SOURCE_DIR
                              "/data/towers-example.csv: 300 rows: 10 kept inside the area, 290 "
                              "skipped: other radio 120, outside 150, duplicate 20"))
      << r.out;
  EXPECT_NE(r.out.find("24 power stations (start included)"), std::string::npos) << r.out;

  const std::string plan = (dir.path() / "plan.json").string();
  r = run({"plan", mission, "-o", plan, "-q"});
  ASSERT_EQ(r.code, 0) << r.err;
  r = run({"verify", mission, plan});
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(r.out.rfind("verify: OK", 0), 0u) << r.out;

  const auto out = dir.path() / "export";
  r = run({"export", mission, plan, "--format", "geojson", "-o", out.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const json g = read_json(out / "plan.geojson");
  const json p = read_json(plan);
  std::size_t events = 0, cells = 0, stations = 0;
  for (const json& f : g["features"]) {
    const std::string kind = f["properties"]["kind"];
    if (kind == "trajectory") {
      EXPECT_EQ(f["geometry"]["coordinates"].size(), p["trajectory"].size());
    }
    events += kind == "event";
    cells += kind == "no_fly_cell";
    stations += kind == "base_station";
  }
  EXPECT_EQ(events, p["summary"]["recharges"].get<std::size_t>() + 2);  // take-off, land
  EXPECT_EQ(cells, 30u);
  EXPECT_EQ(stations, 12u);

  // QGroundControl: the mission lands to recharge, so every recharge is a leg's end.
  for (const json& wp : p["trajectory"]) {
    if (wp.value("event", "") == "recharge") {
      EXPECT_EQ(wp["position_m"][2].get<double>(), 0.0);
    }
  }
  const std::size_t legs = p["summary"]["recharges"].get<std::size_t>() + 1;
  r = run({"export", mission, plan, "--format", "qgc", "-o", out.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  for (std::size_t k = 1; k <= legs + 1; ++k) {
    const auto leg = out / ("leg-0" + std::to_string(k) + ".plan");
    ASSERT_EQ(std::filesystem::exists(leg), k <= legs) << leg;
    if (k > legs) break;
    const json q = read_json(leg);
    EXPECT_EQ(q["fileType"], "Plan");
    const json& items = q["mission"]["items"];
    ASSERT_GE(items.size(), 4u);
    EXPECT_EQ(items.front()["command"], 22);  // NAV_TAKEOFF
    EXPECT_EQ(items.back()["command"], 21);   // NAV_LAND
  }
}

}  // namespace
