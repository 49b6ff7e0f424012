// `uavplan radio` through the whole CLI: the columns of SPEC "Radio models" against values computed
// here from TR 36.777's formulas (UMa-AV, h = 80 m, d_2D = 1000 m, 2 GHz, BS 25 m: P_LoS 0.8318,
// PL_LoS 100.035 dB, PL_NLoS 119.019 dB, σ_LoS 2.7366 dB, σ_NLoS 6 dB), free space's eq. 2, and
// bad CSV naming file, line and column.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "tests/app/cli_support.hpp"
#include "tests/mission/test_support.hpp"

namespace {

using nlohmann::json;
using ::testing::HasSubstr;
using uavplan::testing::CliResult;
using uavplan::testing::run;
using uavplan::testing::TempDir;

json one_station_mission(const char* model) {
  return json::parse(std::string(R"({
    "grid": { "rows": 4, "cols": 4, "cell_m": 800 },
    "start": [0, 0], "destination": [3, 3],
    "radio": { "model": ")") +
                     model + R"(" },
    "base_stations": [ { "id": "b", "position_m": [0, 0, 25], "tx_power_dbm": 20 },
                       { "id": "a", "position_m": [0, 0, 25], "tx_power_dbm": 20 } ] })");
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  for (std::string f; std::getline(s, f, ',');) out.push_back(f);
  return out;
}

double q_function(double x) { return 0.5 * std::erfc(x / std::sqrt(2.0)); }

TEST(RadioCli, UmaAvColumnsMatchTheTrFormulas) {
  TempDir dir;
  const auto mission = dir.write("m.json", one_station_mission("3gpp-uma-av").dump());
  const auto points = dir.write("p.csv", "x_m,y_m,z_m\n1000,0,80\n");
  const CliResult r = run({"radio", mission.string(), "--points", points.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  std::stringstream out(r.out);
  std::string header, row;
  std::getline(out, header);
  std::getline(out, row);
  EXPECT_EQ(header,
            "x_m,y_m,z_m,best_id,d2d_m,d3d_m,p_los,pl_los_db,pl_nlos_db,gain_db,p_covered,covered");
  const auto f = split(row);
  ASSERT_EQ(f.size(), 12U) << row;
  EXPECT_EQ(f[3], "a");  // equal p: the lowest id
  EXPECT_EQ(std::stod(f[4]), 1000.0);
  EXPECT_NEAR(std::stod(f[5]), std::hypot(1000.0, 55.0), 1e-9);
  EXPECT_NEAR(std::stod(f[6]), 0.8318, 5e-5);
  EXPECT_NEAR(std::stod(f[7]), 100.035, 5e-4);
  EXPECT_NEAR(std::stod(f[8]), 119.019, 5e-4);
  EXPECT_EQ(std::stod(f[9]), 0.0);  // isotropic
  // p with PL_max = 20 + 0 − (−94) − 10 = 104 dB.
  const double p = 0.8318 * q_function((100.035 - 104.0) / 2.7366) +
                   (1 - 0.8318) * q_function((119.019 - 104.0) / 6.0);
  EXPECT_NEAR(std::stod(f[10]), p, 2e-4);
  EXPECT_EQ(f[11], "0");  // p ≈ 0.77 < 0.9
}

TEST(RadioCli, FreeSpaceHasPLosOneAndEquationTwoAndAStepCoverage) {
  TempDir dir;
  const auto mission = dir.write("m.json", one_station_mission("free_space").dump());
  const auto points = dir.write("p.csv", "x_m,y_m,z_m\r\n100,0,25\r\n\r\n5000,0,25\r\n");
  const auto out_csv = dir.path() / "out.csv";
  const CliResult r = run(
      {"radio", mission.string(), "--points", points.string(), "-o", out_csv.string(), "--quiet"});
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in(out_csv);
  std::string header, near_row, far_row;
  std::getline(in, header);
  std::getline(in, near_row);
  std::getline(in, far_row);
  const auto a = split(near_row), b = split(far_row);
  ASSERT_EQ(a.size(), 12U);
  ASSERT_EQ(b.size(), 12U);
  EXPECT_EQ(a[6], "1");
  // Eq. 2 at 100 m and 2 GHz: 20·log10(100) + 20·log10(2e9) − 147.55 = 78.4703 dB.
  EXPECT_NEAR(std::stod(a[7]), 40.0 + 20.0 * std::log10(2e9) - 147.55, 1e-9);
  EXPECT_EQ(a[7], a[8]);
  EXPECT_EQ(a[10], "1");
  EXPECT_EQ(a[11], "1");
  EXPECT_EQ(b[10], "0");  // eq. 1 radius 1890 m: 5 km is out
  EXPECT_EQ(b[11], "0");
}

TEST(RadioCli, BadPointsAreExitTwoWithFileLineAndColumn) {
  TempDir dir;
  const auto mission = dir.write("m.json", one_station_mission("3gpp-umi-av").dump());
  const auto bad = dir.write("p.csv", "x_m,y_m,z_m\n1,2,3\n4,five,6\n");
  CliResult r = run({"radio", mission.string(), "--points", bad.string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, bad.string() +
                       ":3: y_m: expected a number in [-10000000, 10000000] m, got "
                       "\"five\"\n");
  const auto header = dir.write("h.csv", "x,y,z\n1,2,3\n");
  r = run({"radio", mission.string(), "--points", header.string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr(":1: expected the header x_m,y_m,z_m, got \"x,y,z\""));
  const auto short_row = dir.write("s.csv", "x_m,y_m,z_m\n1,2\n");
  r = run({"radio", mission.string(), "--points", short_row.string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr(":2: expected 3 columns (x_m,y_m,z_m), got 2"));
}

}  // namespace
