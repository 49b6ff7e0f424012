// The geo-referenced mission through the command line (SPEC "Geo-referencing, station files"):
// `validate` prints the origin and one summary line per station file, and geo errors are exit 2
// with the file and the pointer (or FILE:LINE: COLUMN for a tower file).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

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

}  // namespace
