// `uavplan validate` on good missions: exit 0, the summary's figures (area, counts, battery range
// in macro moves, eq. 1 radii, covered fraction) against values computed by hand or by an
// independent oracle (channel::best_server over the same sample points).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli.hpp"
#include "app/commands.hpp"
#include "channel/channel.hpp"
#include "mission/mission_io.hpp"
#include "tests/app/cli_support.hpp"
#include "tests/mission/test_support.hpp"

namespace {

using nlohmann::json;
using uavplan::testing::CliResult;
using uavplan::testing::spec_example;
using uavplan::testing::TempDir;

CliResult validate(const std::string& file) { return uavplan::testing::run({"validate", file}); }

bool has_line(const std::string& text, const std::string& line) {
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) {
    if (l == line) return true;
  }
  return false;
}

const std::string kDefault = std::string(UAVPLAN_SOURCE_DIR) + "/data/default.json";

TEST(ValidateSummary, DefaultMissionSummary) {
  const CliResult r = validate(kDefault);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_TRUE(has_line(r.out, kDefault + ": valid mission \"paper-like-16km\" (seed 1)")) << r.out;
  EXPECT_TRUE(has_line(r.out, "grid        20 x 20 macro cells of 800 m = 16 x 16 km (256 km^2)"))
      << r.out;
  EXPECT_TRUE(has_line(r.out,
                       "fine grid   20 x 20 cells of 40 x 40 m per macro cell, 5 altitudes "
                       "(40, 60, 80, 100, 120 m)"))
      << r.out;
  EXPECT_TRUE(has_line(r.out, "route       start [1, 1], destination [14, 14]")) << r.out;
  // 800/60 m/s × 600 s = 8000 m = 10 cells of 800 m (paper §II).
  EXPECT_NE(r.out.find("battery     10 macro moves per charge"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("= 10.000000 cells"), std::string::npos) << r.out;
  // Hand-computed eq. 1 radius, ground station at 25 m, UAV at 40 m: reach² = 10^((20+94-10)/10)
  // / β0 with ξ(1 m) = 20·log10(2e9) − 147.55 = 38.4712 dB → reach = 1890.04 m;
  // R = sqrt(1890.04² − 15²) = 1889.98 m → printed 1890 m.
  EXPECT_NE(r.out.find("            40 m      1890 m"), std::string::npos) << r.out;
}

TEST(ValidateSummary, SpecSpeedRoundingGivesNineMoves) {
  TempDir dir;
  json m = spec_example();
  m["uav"]["speed_mps"] = 13.333;  // SPEC: 13.333 m/s × 600 s = 7999.8 m → 9 moves of 800 m
  const CliResult r = validate(dir.write("m.json", m.dump()).string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("battery     9 macro moves per charge"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("= 9.999750 cells"), std::string::npos) << r.out;
}

TEST(ValidateSummary, NoBaseStationsMeansNoCoverageConstraint) {
  TempDir dir;
  json m = spec_example();
  m.erase("base_stations");
  const CliResult r = validate(dir.write("m.json", m.dump()).string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(has_line(r.out, "coverage    no base stations: coverage is no constraint (SPEC)"))
      << r.out;
}

TEST(ValidateSummary, StationOutOfReachAtAltitudeSaysNone) {
  // 0 dBm, S_min 10 dB: reach = 189.0 m; from 25 m a UAV at 250 m is 225 m above → no disc.
  TempDir dir;
  json m = spec_example();
  m["grid"]["fine"]["altitudes_m"] = {40, 250};
  m["base_stations"] = {{{"id", "g"}, {"position_m", {8000, 8000, 25}}, {"tx_power_dbm", 0}}};
  const CliResult r = validate(dir.write("m.json", m.dump()).string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("            250 m     none                   -                      0.0 %"),
            std::string::npos)
      << r.out;
}

// Oracle: best_server (dB arithmetic, one point at a time) over every fine-cell centre.
TEST(ValidateSummary, CoveredFractionMatchesBestServerOracle) {
  const auto m = uavplan::mission::read_mission(kDefault);
  const auto summary = uavplan::app::summarize_coverage(m);
  ASSERT_EQ(summary.levels.size(), m.grid.altitudes_m.size());
  EXPECT_FALSE(summary.subsampled);
  EXPECT_EQ(summary.samples_x, 400);
  EXPECT_EQ(summary.samples_y, 400);
  const double d = m.grid.cell_m / m.grid.fine_cols;
  for (std::size_t k = 0; k < m.grid.altitudes_m.size(); ++k) {
    long long covered = 0;
    for (int i = 0; i < 400; ++i) {
      for (int j = 0; j < 400; ++j) {
        const Eigen::Vector3d p((j + 0.5) * d, (i + 0.5) * d, m.grid.altitudes_m[k]);
        covered += uavplan::channel::best_server(m.base_stations, p, m.radio).covered ? 1 : 0;
      }
    }
    // Points within rounding of a disc edge may differ: allow a few in 160 000.
    EXPECT_NEAR(summary.levels[k].covered_fraction, static_cast<double>(covered) / 160000.0,
                5.0 / 160000.0)
        << k;
  }
}

TEST(ValidateSummary, HugeGridIsSubsampledNotExhausted) {
  // 2000 × 2000 macro cells × 10 × 10 fine cells = 4·10^8 sample points: the lattice is capped.
  uavplan::mission::Mission m;
  m.grid.rows = 2000;
  m.grid.cols = 2000;
  m.grid.fine_rows = 10;
  m.grid.fine_cols = 10;
  m.grid.altitudes_m = {50.0};
  m.base_stations = {{"g", uavplan::channel::StationType::ground, {1000.0, 1000.0, 25.0}, 20.0}};
  const auto s = uavplan::app::summarize_coverage(m);
  EXPECT_TRUE(s.subsampled);
  EXPECT_LE(s.samples_x * s.samples_y, 20'000'000);
  EXPECT_GE(s.samples_x, 1000);
  // One disc of 1.89 km in 1600 km × 1600 km: π·1889.3²/(1.6e6)² ≈ 4.4e-6 of the area.
  EXPECT_LT(s.levels[0].covered_fraction, 1e-4);
  EXPECT_GT(s.levels[0].covered_fraction, 0.0);
}

TEST(ValidateSummary, LargeMissionReportsMemorySamplingAndProgress) {
  // 12 000 listed stations (above the reader's old limits: a "large" mission) on a 60 × 60 grid:
  // validate prints the memory line, budgets the coverage lattice by the bucket lists, says how
  // coarse its sample is, and shows progress on stderr unless --quiet. A small mission (the
  // default) has neither line nor progress.
  const TempDir dir;
  const auto path = dir.path() / "large.json";
  {
    std::ofstream f(path);
    f << R"({"name": "large", "grid": {"rows": 60, "cols": 60}, "start": [1, 1],
             "destination": [58, 58], "base_stations": [)";
    for (int i = 0; i < 12000; ++i) {
      // A 120 × 100 lattice, 400 m × 480 m apart, over the 48 km square.
      f << (i ? "," : "") << R"({"id": "s)" << i << R"(", "position_m": [)" << 200 + 400 * (i % 120)
        << ", " << 240 + 480 * (i / 120) << ", 25]}";
    }
    f << "]}";
  }
  const CliResult r = validate(path.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("\nmemory      12000 base stations: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" B/station), coverage field "), std::string::npos) << r.out;
  // 90 stations per bucket list on average (a 1.9 km reach over a 400 m lattice): subsampled,
  // and the text says how coarse the sample is.
  EXPECT_NE(r.out.find(" regularly spaced fine-cell centres per altitude"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("(a sample: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" of 1200 x 1200 fine-cell centres, "), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("coverage scan [#########################] 5/5 altitudes"),
            std::string::npos)
      << r.err;
  const CliResult q = uavplan::testing::run({"validate", "--quiet", path.string()});
  EXPECT_EQ(q.out, r.out);
  EXPECT_EQ(q.err, "");
  const CliResult d = validate(kDefault);
  EXPECT_EQ(d.out.find("memory "), std::string::npos);
  EXPECT_EQ(d.err, "");
}

TEST(ValidateSummary, LargeMissionSampleSaysHowCoarseItIs) {
  // 2000 × 2000 macro cells (large by area) with 100 stations: the lattice budget follows the
  // bucket lists; the extra line gives the share of the fine-cell centres sampled and the
  // largest distance from any point to a sample.
  uavplan::mission::Mission m;
  m.grid.rows = 2000;
  m.grid.cols = 2000;
  m.grid.altitudes_m = {60.0};
  for (int i = 0; i < 100; ++i) {
    m.base_stations.push_back({std::string("g").append(std::to_string(i)),
                               uavplan::channel::StationType::ground,
                               {8000.0 * (i % 10) + 400.0, 8000.0 * (i / 10) + 400.0, 25.0},
                               20.0});
  }
  ASSERT_TRUE(uavplan::mission::large_mission(m));
  const auto s = uavplan::app::summarize_coverage(m);
  EXPECT_TRUE(s.subsampled);
  EXPECT_EQ(s.fine_x, 40000);
  EXPECT_GE(s.samples_x * s.samples_y, 4'000'000);  // > the all-stations budget's 200 x 200
  EXPECT_LE(s.samples_x * s.samples_y, 20'000'000);
  EXPECT_GT(s.levels[0].covered_fraction, 0.0);
  EXPECT_LT(s.levels[0].covered_fraction, 1e-3);
}

}  // namespace
