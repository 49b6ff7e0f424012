// The verifier's station index (plan/detail/station_index) against the scan it replaces: the same
// best station, SNR and verdict point by point (link_at is the oracle), and the same report from
// verify_plan with the index on and off, on the shared fixtures and on random station sets. The
// random sets put stations on a coarse lattice and repeat positions so that ties in received
// power are common (the scan keeps the lowest index; so must the index), mix powers, and place
// stations outside the area and in clusters (cells with many stations, most empty).
#include "plan/detail/station_index.hpp"

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "plan/detail/models.hpp"
#include "plan/verify.hpp"
#include "tests/plan/test_plans.hpp"

namespace uavplan::plan {
namespace {

using detail::Link;
using detail::link_at;
using detail::StationIndex;

/// n stations over [−margin, extent + margin]² (lattice of `step_m` when step_m > 0), height
/// 0–60 m, power from {10, 20, 30} dBm; every 7th repeats an earlier position and power (a tie).
std::vector<channel::BaseStation> random_stations(std::mt19937_64& rng, int n, double extent_m,
                                                  double step_m, bool clustered) {
  std::uniform_real_distribution<double> u(-0.1 * extent_m, 1.1 * extent_m), h(0.0, 60.0),
      near(-300.0, 300.0);
  std::uniform_int_distribution<int> power(0, 2);
  std::vector<channel::BaseStation> s;
  const auto snap = [&](double v) { return step_m > 0 ? std::round(v / step_m) * step_m : v; };
  for (int i = 0; i < n; ++i) {
    channel::BaseStation b;
    b.id = "s" + std::to_string(i);
    if (i % 7 == 6 && !s.empty()) {
      const auto& e = s[static_cast<std::size_t>(i) / 2];
      b.position_m = e.position_m;
      b.tx_power_dbm = e.tx_power_dbm;
    } else {
      double x = u(rng), y = u(rng);
      if (clustered && i % 3 != 0) {  // two thirds within 300 m of (0.3, 0.6)·extent
        x = 0.3 * extent_m + near(rng);
        y = 0.6 * extent_m + near(rng);
      }
      b.position_m = {snap(x), snap(y), snap(h(rng))};
      b.tx_power_dbm = 10.0 * (1 + power(rng));
    }
    s.push_back(std::move(b));
  }
  return s;
}

TEST(StationIndex, SameBestLinkAsTheScan) {
  std::mt19937_64 rng(12);
  channel::RadioParams radio;
  radio.min_snr_db = 20.0;  // reach of 20 dBm ≈ 600 m: points between stations go uncovered
  int points = 0, covered = 0;
  for (int n : {1, 2, 5, 16, 17, 100, 1000, 3000}) {
    for (double step : {0.0, 100.0}) {
      for (bool clustered : {false, true}) {
        const auto stations = random_stations(rng, n, 20000.0, step, clustered);
        const StationIndex index(stations, radio);
        std::uniform_real_distribution<double> u(-5000.0, 25000.0), z(0.0, 150.0);
        for (int k = 0; k < 200; ++k) {
          // Lattice points and stations' own positions make exact distance ties likely.
          Eigen::Vector3d p(u(rng), u(rng), z(rng));
          if (k % 4 == 1) p = {std::round(p.x() / 100) * 100, std::round(p.y() / 100) * 100, 50};
          if (k % 4 == 2) p = stations[static_cast<std::size_t>(k) % stations.size()].position_m;
          const Link a = link_at(stations, radio, p, 1e-9);
          const Link b = index.best_link(p, 1e-9);
          ASSERT_EQ(a.best, b.best)
              << "n " << n << " step " << step << " point " << k << " (" << p.transpose() << ")";
          ASSERT_EQ(a.snr_db, b.snr_db);
          ASSERT_EQ(a.covered, b.covered);
          ++points;
          covered += a.covered ? 1 : 0;
        }
      }
    }
  }
  // Both verdicts occur, often (else the comparison would prove little).
  EXPECT_GT(covered, points / 10);
  EXPECT_LT(covered, points - points / 10);
}

TEST(StationIndex, PointsFarOutsideTheStationsAndCoincidentStations) {
  channel::RadioParams radio;
  std::vector<channel::BaseStation> s(40);
  for (int i = 0; i < 40; ++i) {
    // Ten positions, each four times with equal power: every query is a four-way tie.
    s[static_cast<std::size_t>(i)] = {"t" + std::to_string(i),
                                      channel::StationType::ground,
                                      {1000.0 * (i % 10), 500.0 * (i % 3 == 0), 25.0},
                                      20.0};
  }
  const StationIndex index(s, radio);
  for (const Eigen::Vector3d& p :
       {Eigen::Vector3d(-1e7, -1e7, 0), Eigen::Vector3d(1e7, 3e6, 100),
        Eigen::Vector3d(4500, 250, 60), Eigen::Vector3d(0, 0, 25), Eigen::Vector3d(9000, 0, 25)}) {
    const Link a = link_at(s, radio, p, 0.0);
    const Link b = index.best_link(p, 0.0);
    EXPECT_EQ(a.best, b.best) << p.transpose();
    EXPECT_EQ(a.snr_db, b.snr_db) << p.transpose();
    EXPECT_EQ(a.covered, b.covered) << p.transpose();
  }
  EXPECT_EQ(index.memory_bytes(),
            (static_cast<std::size_t>(index.cells_x()) * index.cells_y() + 1 + 40) * 4);
}

TEST(StationIndex, EmptyListCoversEverything) {
  const StationIndex index({}, channel::RadioParams{});
  const Link l = index.best_link({1, 2, 3}, 0.0);
  EXPECT_EQ(l.best, -1);
  EXPECT_TRUE(l.covered);
}

/// verify_plan with and without the index: the same report, line for line, and the same counts.
void expect_same_report(const mission::Mission& m, const Plan& p, int& coverage_violations) {
  VerifyOptions scan;
  scan.station_index = false;
  const VerifyReport a = verify_plan(m, p, scan);
  const VerifyReport b = verify_plan(m, p);
  ASSERT_EQ(format_report(a), format_report(b));
  ASSERT_EQ(a.samples, b.samples);
  ASSERT_EQ(a.violations.size(), b.violations.size());
  for (std::size_t i = 0; i < a.violations.size(); ++i) {
    EXPECT_EQ(a.violations[i].samples, b.violations[i].samples);
    EXPECT_EQ(a.violations[i].position_m, b.violations[i].position_m);
  }
  coverage_violations += static_cast<int>(a.count(ViolationKind::coverage));
}

TEST(VerifyStationIndex, SameReportOnTheFixtures) {
  int coverage = 0;
  const mission::Mission m = testing::small_mission();
  expect_same_report(m, testing::small_plan(), coverage);
  expect_same_report(m, testing::small_coarse_plan(), coverage);
  Plan hole = testing::small_plan();
  hole.trajectory[6].position_m = {290, 290, 20};  // the coverage hole of verify_test
  expect_same_report(m, hole, coverage);
  EXPECT_GT(coverage, 0);
}

TEST(VerifyStationIndex, SameReportOnRandomStationSets) {
  // The fixture's 300 m × 300 m mission with its one station replaced by random sets: with
  // min_snr_db 40 a 20 dBm station reaches 60 m, 10 dBm 19 m, 30 dBm 189 m, so the plan's
  // samples meet covered and uncovered stretches, best servers change along segments, and the
  // coincident stations tie.
  std::mt19937_64 rng(2026);
  int coverage = 0, passed = 0;
  for (int trial = 0; trial < 40; ++trial) {
    mission::Mission m = testing::small_mission();
    m.radio.min_snr_db = 40.0;
    const int n = 1 + trial * 7;
    m.base_stations = random_stations(rng, n, 300.0, trial % 2 == 0 ? 0.0 : 25.0, trial % 3 == 0);
    for (auto& s : m.base_stations) s.position_m.z() = std::min(s.position_m.z(), 30.0);
    Plan p = testing::small_plan();
    int before = coverage;
    expect_same_report(m, p, coverage);
    if (coverage == before) ++passed;
  }
  EXPECT_GT(coverage, 0);
  EXPECT_GT(passed, 0);
}

}  // namespace
}  // namespace uavplan::plan
