// The mission reader's geo-referenced fields (SPEC "Geo-referencing, station files"): `origin`,
// base and power stations by latitude/longitude (positions checked against hand-computed ENU
// coordinates), `station_files` merged into the base stations, and the errors with their
// pointers.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "mission/mission_io.hpp"
#include "mission/station_file.hpp"
#include "mission/update.hpp"
#include "tests/mission/test_support.hpp"

namespace {

using nlohmann::json;
using uavplan::mission::InputError;
using uavplan::mission::Mission;
using uavplan::mission::parse_mission;
using uavplan::mission::read_mission;
using uavplan::mission::StationFileCounts;
using uavplan::testing::TempDir;
namespace geometry = uavplan::geometry;

const json kOrigin = {{"lat_deg", 48.1}, {"lon_deg", 11.45}, {"alt_m", 520}};

/// A 20 × 20 mission of 800 m cells with SPEC's example origin.
json geo_mission() { return {{"start", {1, 1}}, {"destination", {14, 14}}, {"origin", kOrigin}}; }

Mission parse(const json& doc) { return parse_mission(doc.dump(), "m.json"); }

/// The error's "pointer: message" (what() without the file), or "" when the mission is read.
std::string error_of(const json& doc) {
  try {
    parse(doc);
  } catch (const InputError& e) {
    return e.pointer() + ": " + e.message();
  }
  return "";
}

// WGS84 by hand: radii of curvature at latitude φ, N = a / sqrt(1 − e² sin²φ) (prime vertical)
// and M = a (1 − e²) / (1 − e² sin²φ)^{3/2} (meridian). The tangent plane is at the origin's
// height h = 520 m, so lengths on it scale with N + h and M + h.
constexpr double kA = 6378137.0;
constexpr double kF = 1.0 / 298.257223563;
constexpr double kE2 = kF * (2.0 - kF);
double rad(double deg) { return deg * std::numbers::pi / 180.0; }
double n_radius(double lat_deg) {
  const double s = std::sin(rad(lat_deg));
  return kA / std::sqrt(1.0 - kE2 * s * s);
}
double m_radius(double lat_deg) {
  const double s = std::sin(rad(lat_deg));
  return kA * (1.0 - kE2) / std::pow(1.0 - kE2 * s * s, 1.5);
}

TEST(GeoMission, MissionsWithoutTheNewFieldsHaveNoOrigin) {
  const Mission m = parse(uavplan::testing::spec_example());
  EXPECT_FALSE(m.origin.has_value());
  EXPECT_TRUE(m.station_files.empty());
  EXPECT_EQ(m.base_stations.size(), 2u);
}

TEST(GeoMission, OriginIsKept) {
  const Mission m = parse(geo_mission());
  ASSERT_TRUE(m.origin.has_value());
  EXPECT_EQ(*m.origin, (uavplan::mission::GeoOrigin{48.1, 11.45, 520.0}));
}

TEST(GeoMission, BaseStationsByLatitudeLongitudeMatchHandComputedEnu) {
  json doc = geo_mission();
  doc["base_stations"] = {{{"id", "east"}, {"lat_deg", 48.1}, {"lon_deg", 11.46}, {"height_m", 30}},
                          {{"id", "north"},
                           {"lat_deg", 48.11},
                           {"lon_deg", 11.45},
                           {"height_m", 25},
                           {"type", "aerial"},
                           {"tx_power_dbm", 23}},
                          {{"id", "metric"}, {"position_m", {100, 200, 10}}}};
  const Mission m = parse(doc);
  ASSERT_EQ(m.base_stations.size(), 3u);
  const double h = 520.0;
  // 0.01° east on the origin's parallel: x = (N + h) cos φ sin Δλ, and the parallel curves away
  // from the plane's east axis towards the north by y = (N + h) cos φ (1 − cos Δλ) sin φ.
  const double phi = rad(48.1), dl = rad(0.01);
  const double r_east = (n_radius(48.1) + h) * std::cos(phi);
  const auto& east = m.base_stations[0].position_m;
  EXPECT_NEAR(east.x(), r_east * std::sin(dl), 0.01);                           // 744.871 m
  EXPECT_NEAR(east.y(), r_east * (1.0 - std::cos(dl)) * std::sin(phi), 0.001);  // 0.048 m
  EXPECT_EQ(east.z(), 30.0);  // height above the (level) ground
  // 0.01° north on the origin's meridian: x = 0, y = (M + h) Δφ with M at the mid latitude.
  const auto& north = m.base_stations[1].position_m;
  EXPECT_NEAR(north.x(), 0.0, 1e-6);
  EXPECT_NEAR(north.y(), (m_radius(48.105) + h) * rad(0.01), 0.01);  // 1112.014 m
  EXPECT_EQ(north.z(), 25.0);
  EXPECT_EQ(m.base_stations[1].type, uavplan::channel::StationType::aerial);
  EXPECT_EQ(m.base_stations[1].tx_power_dbm, 23.0);
  EXPECT_EQ(m.base_stations[2].position_m, Eigen::Vector3d(100, 200, 10));
}

TEST(GeoMission, PowerStationsByLatitudeLongitudeAreTheirMacroCell) {
  json doc = geo_mission();
  // 48.11 N, 11.46 E is x ≈ 744.9 m, y ≈ 1112.0 m: row 1, column 0 of 800 m cells.
  doc["power_stations"] = {{2, 2}, {{"lat_deg", 48.11}, {"lon_deg", 11.46}}};
  const Mission m = parse(doc);
  EXPECT_EQ(m.power_stations, (std::vector<geometry::MacroCell>{geometry::MacroCell{2, 2},
                                                                geometry::MacroCell{1, 0}}));
  // The same cell twice, once by position: refused as any duplicate cell.
  doc["power_stations"] = {{1, 0}, {{"lat_deg", 48.11}, {"lon_deg", 11.46}}};
  EXPECT_EQ(error_of(doc),
            "/power_stations/1: expected each cell once, got [1, 0] again (first at "
            "/power_stations/0)");
}

TEST(GeoMission, GeoPositionsNeedAnOrigin) {
  json doc = geo_mission();
  doc.erase("origin");
  doc["base_stations"] = {{{"id", "x"}, {"lat_deg", 48.1}, {"lon_deg", 11.46}, {"height_m", 30}}};
  EXPECT_EQ(error_of(doc),
            "/base_stations/0/lat_deg: expected a mission /origin (the WGS84 position of the "
            "area's corner) to place a base station by latitude/longitude, got no /origin");
  doc.erase("base_stations");
  doc["power_stations"] = {{2, 2}, {{"lon_deg", 11.46}, {"lat_deg", 48.11}}};
  EXPECT_EQ(error_of(doc),
            "/power_stations/1/lat_deg: expected a mission /origin (the WGS84 position of the "
            "area's corner) to place a power station by latitude/longitude, got no /origin");
}

TEST(GeoMission, GeoPositionsOutsideTheAreaNameTheCoordinate) {
  json doc = geo_mission();
  // West of the origin: x < 0, the longitude is at fault.
  doc["base_stations"] = {{{"id", "x"}, {"lat_deg", 48.15}, {"lon_deg", 11.44}, {"height_m", 30}}};
  EXPECT_EQ(error_of(doc),
            "/base_stations/0/lon_deg: expected a base station inside the area (x in [0, 16000) m "
            "east and y in [0, 16000) m north of the /origin), got lat_deg 48.15, lon_deg 11.44 "
            "at x = -744.1 m, y = 5560.1 m");
  // North of the area (0.2° ≈ 22 km): the latitude.
  doc["base_stations"] = {{{"id", "x"}, {"lat_deg", 48.3}, {"lon_deg", 11.5}, {"height_m", 30}}};
  EXPECT_EQ(error_of(doc).substr(0, 34), "/base_stations/0/lat_deg: expected");
  doc.erase("base_stations");
  doc["power_stations"] = {{{"lat_deg", 48.0}, {"lon_deg", 11.5}}};
  EXPECT_EQ(error_of(doc).substr(0, 50), "/power_stations/0/lat_deg: expected a power statio");
}

TEST(GeoMission, GeoFieldErrorsHavePointers) {
  const auto with_station = [](json s) {
    json doc = geo_mission();
    s["id"] = "s";
    doc["base_stations"] = {s};
    return error_of(doc);
  };
  EXPECT_EQ(
      with_station(
          {{"lat_deg", 48.1}, {"lon_deg", 11.46}, {"height_m", 30}, {"position_m", {1, 2, 3}}}),
      "/base_stations/0/position_m: expected either position_m or "
      "lat_deg/lon_deg/height_m, got both");
  EXPECT_EQ(with_station({{"lat_deg", 48.1}, {"lon_deg", 11.46}}),
            "/base_stations/0: missing required field \"height_m\"");
  EXPECT_EQ(with_station({{"lat_deg", 48.1}, {"height_m", 3}}),
            "/base_stations/0: missing required field \"lon_deg\"");
  EXPECT_EQ(with_station({{"lat_deg", 91}, {"lon_deg", 11.46}, {"height_m", 3}}),
            "/base_stations/0/lat_deg: expected a number in [-90, 90] deg, got 91");
  EXPECT_EQ(with_station({{"lat_deg", 48.1}, {"lon_deg", 11.46}, {"height_m", -1}}),
            "/base_stations/0/height_m: expected a number in [0, 100000] m, got -1");

  json doc = geo_mission();
  doc["origin"] = {{"lat_deg", 48.1}, {"lon_deg", 181}, {"alt_m", 520}};
  EXPECT_EQ(error_of(doc), "/origin/lon_deg: expected a number in [-180, 180] deg, got 181");
  doc["origin"] = {{"lat_deg", 48.1}, {"lon_deg", 11.45}};
  EXPECT_EQ(error_of(doc), "/origin: missing required field \"alt_m\"");
  doc["origin"] = {{"lat_deg", 48.1}, {"lon_deg", 11.45}, {"alt", 3}};
  EXPECT_EQ(error_of(doc), "/origin/alt: unknown field; did you mean \"alt_m\"?");
  doc["origin"] = {48.1, 11.45, 520};
  EXPECT_EQ(error_of(doc).substr(0, 27), "/origin: expected an object");
  doc = geo_mission();
  doc["power_stations"] = {{{"lat_deg", 48.11}, {"lon", 11.46}}};
  EXPECT_EQ(error_of(doc), "/power_stations/0/lon: unknown field; did you mean \"lon_deg\"?");
}

TEST(GeoMission, MapUpdatesPlaceStationsByLatitudeLongitudeWithTheMissionsOrigin) {
  const Mission m = parse(geo_mission());
  const auto u = uavplan::mission::parse_update(
      R"({ "add_base_stations": [ { "id": "n", "lat_deg": 48.11, "lon_deg": 11.45,
                                    "height_m": 25 } ] })",
      "u.json", m);
  const Mission n = uavplan::mission::apply_update(m, u);
  ASSERT_EQ(n.base_stations.size(), 1u);
  EXPECT_NEAR(n.base_stations[0].position_m.y(), 1112.014, 0.001);  // as in the test above
  EXPECT_EQ(n.origin, m.origin);
  // Without an origin the error names the update's field.
  json metric = geo_mission();
  metric.erase("origin");
  try {
    uavplan::mission::parse_update(
        R"({ "add_base_stations": [ { "id": "n", "lat_deg": 48.11, "lon_deg": 11.45,
                                      "height_m": 25 } ] })",
        "u.json", parse(metric));
    FAIL() << "parsed";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "u.json");
    EXPECT_EQ(e.pointer(), "/add_base_stations/0/lat_deg");
  }
}

// ---------------------------------------------------------------------------------------------
// station_files

/// A folder with the example tower file and a mission next to it.
struct StationFixture {
  TempDir dir;
  std::filesystem::path csv = dir.path() / "towers.csv";
  StationFixture() {
    std::filesystem::copy_file(UAVPLAN_SOURCE_DIR "/data/towers-example.csv", csv);
  }
  std::filesystem::path mission(const json& doc) const { return dir.write("m.json", doc.dump(2)); }
};

json station_file(json extra = json::object()) {
  json f = {{"path", "towers.csv"}, {"format", "opencellid"}, {"radio", {"LTE", "NR"}}};
  for (auto it = extra.begin(); it != extra.end(); ++it) f[it.key()] = it.value();
  return f;
}

/// The default mission's area and stations, geo-referenced (what data/towers-example.csv was
/// generated for).
json default_geo() {
  std::ifstream in(UAVPLAN_SOURCE_DIR "/data/default.json");
  json d = json::parse(in);
  d["origin"] = kOrigin;
  return d;
}

TEST(GeoMission, StationFilesAreMergedIntoTheBaseStations) {
  StationFixture fx;
  json doc = default_geo();
  doc["base_stations"] = {{{"id", "a1"}, {"type", "aerial"}, {"position_m", {10500, 5500, 300}}}};
  doc["station_files"] = {station_file({{"height_m", 30}, {"tx_power_dbm", 23}})};
  const Mission m = read_mission(fx.mission(doc));
  const Mission d = read_mission(UAVPLAN_SOURCE_DIR "/data/default.json");
  ASSERT_EQ(m.station_files.size(), 1u);
  EXPECT_EQ(m.station_files[0].path, fx.csv);
  EXPECT_EQ(m.station_files[0].format, "opencellid");
  EXPECT_EQ(m.station_files[0].counts, (StationFileCounts{300, 10, 120, 150, 20, true}));
  // The listed station first, then the 10 towers: the default mission's ground stations g1–g10.
  ASSERT_EQ(m.base_stations.size(), 11u);
  EXPECT_EQ(m.base_stations[0].id, "a1");
  for (std::size_t i = 0; i < 10; ++i) {
    const auto& t = m.base_stations[i + 1];
    EXPECT_EQ(t.id.substr(0, 4), "LTE-");
    EXPECT_EQ(t.type, uavplan::channel::StationType::ground);
    EXPECT_EQ(t.tx_power_dbm, 23.0);
    EXPECT_EQ(t.position_m.z(), 30.0);
    EXPECT_LT((t.position_m.head<2>() - d.base_stations[i].position_m.head<2>()).norm(), 0.1);
  }
}

TEST(GeoMission, StationFileDefaultsAndRadioFilter) {
  StationFixture fx;
  json doc = default_geo();
  doc.erase("base_stations");
  doc["station_files"] = {{{"path", "towers.csv"}, {"format", "opencellid"}}};
  const Mission m = read_mission(fx.mission(doc));
  // Every radio: the 120 GSM/UMTS/CDMA towers inside the area are kept too.
  EXPECT_EQ(m.station_files[0].counts, (StationFileCounts{300, 130, 0, 150, 20, true}));
  ASSERT_EQ(m.base_stations.size(), 130u);
  EXPECT_EQ(m.base_stations[0].position_m.z(), 25.0);  // default height_m
  EXPECT_EQ(m.base_stations[0].tx_power_dbm, 20.0);    // default tx_power_dbm
}

TEST(GeoMission, ATowerWithAnEarlierStationsIdIsADuplicate) {
  StationFixture fx;
  json doc = default_geo();
  doc["station_files"] = {station_file(), station_file()};  // the same file twice
  doc["base_stations"] = {{{"id", "LTE-262-1-40285-5145857"}, {"position_m", {1, 2, 3}}}};
  const Mission m = read_mission(fx.mission(doc));
  // The listed station keeps its id; the file's tower with it is counted as a duplicate, and
  // the second file adds nothing.
  EXPECT_EQ(m.station_files[0].counts, (StationFileCounts{300, 9, 120, 150, 21, true}));
  EXPECT_EQ(m.station_files[1].counts, (StationFileCounts{300, 0, 120, 150, 30, true}));
  EXPECT_EQ(uavplan::mission::summary_line(m.station_files[1].counts),
            "300 rows: 0 kept inside the area, 300 skipped: other radio 120, outside 150, "
            "duplicate 30");
  ASSERT_EQ(m.base_stations.size(), 10u);
  EXPECT_EQ(m.base_stations[0].position_m, Eigen::Vector3d(1, 2, 3));
}

TEST(GeoMission, StationFileErrors) {
  StationFixture fx;
  const auto error_with = [&](const json& file, bool origin = true) {
    json doc = default_geo();
    if (!origin) doc.erase("origin");
    doc["station_files"] = {file};
    try {
      read_mission(fx.mission(doc));
    } catch (const InputError& e) {
      return e.pointer() + ": " + e.message();
    }
    return std::string();
  };
  EXPECT_EQ(error_with(station_file(), false),
            "/station_files/0: expected a mission /origin (the WGS84 position of the area's "
            "corner) to place the towers of a station file, got no /origin");
  EXPECT_EQ(error_with(station_file({{"format", "csv"}})),
            "/station_files/0/format: expected \"opencellid\" (OpenCelliD's CSV layout), got "
            "\"csv\"");
  EXPECT_EQ(error_with({{"path", "towers.csv"}}),
            "/station_files/0: missing required field \"format\"");
  EXPECT_EQ(error_with(station_file({{"radio", {"LTE", "5G"}}})),
            "/station_files/0/radio/1: expected one of GSM, UMTS, CDMA, LTE, NR, got \"5G\"");
  EXPECT_EQ(error_with(station_file({{"radio", {"LTE", "LTE"}}})),
            "/station_files/0/radio/1: expected each radio once, got \"LTE\" again");
  EXPECT_EQ(error_with(station_file({{"radio", json::array()}})),
            "/station_files/0/radio: expected a non-empty array of radio names (GSM, UMTS, CDMA, "
            "LTE, NR), got []");
  EXPECT_EQ(error_with(station_file({{"height_m", -2}})),
            "/station_files/0/height_m: expected a number in [0, 100000] m, got -2");
  EXPECT_EQ(error_with(station_file({{"path", "nope.csv"}})),
            "/station_files/0/path: expected an existing OpenCelliD CSV file (relative to the "
            "mission's folder), got \"nope.csv\" (resolved to " +
                (fx.dir.path() / "nope.csv").string() + "): no such file");
  EXPECT_EQ(error_with(station_file({{"radius", 3}})),
            "/station_files/0/radius: unknown field; did you mean \"radio\"?");
}

TEST(GeoMission, AMalformedTowerRowNamesFileLineAndColumn) {
  StationFixture fx;
  fx.dir.write("bad.csv",
               "LTE,262,1,4711,1,0,11.46,48.11,1000,12,1,1459692397,1459692398,0\n"
               "LTE,262,1,4711,2,0,11.46,forty-eight,1000,12,1,1459692397,1459692398,0\n");
  json doc = default_geo();
  doc["station_files"] = {station_file({{"path", "bad.csv"}})};
  const auto file = fx.mission(doc);
  try {
    read_mission(file);
    FAIL() << "read";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), (fx.dir.path() / "bad.csv").string() +
                                         ":2: lat: expected a number in [-90, 90], got "
                                         "\"forty-eight\"");
  }
}

}  // namespace
