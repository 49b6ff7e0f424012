// Channel model against hand-computed values (paper eqs. 1–2) and against itself: the closed-form
// coverage disc of eq. 1 must agree with the pointwise SNR test.
#include "channel/channel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

using namespace uavplan::channel;

namespace {
BaseStation ground(double x, double y, double z = 25.0, double dbm = 20.0) {
  return {"g", StationType::ground, {x, y, z}, dbm};
}
}  // namespace

TEST(PathLoss, HandComputedAt2GHz) {
  // 20·log10(800) + 20·log10(2e9) − 147.55 = 58.0618 + 186.0206 − 147.55 = 96.532
  EXPECT_NEAR(path_loss_db(800.0, 2.0e9), 96.53, 0.005);
  // 60 + 186.0206 − 147.55 = 98.4706
  EXPECT_NEAR(path_loss_db(1000.0, 2.0e9), 98.47, 0.005);
  // Doubling the distance adds 20·log10(2) = 6.0206 dB.
  EXPECT_NEAR(path_loss_db(2000.0, 2.0e9) - path_loss_db(1000.0, 2.0e9), 6.0206, 1e-4);
}

TEST(PathLoss, ClampsBelowOneMetre) {
  EXPECT_DOUBLE_EQ(path_loss_db(0.0, 2.0e9), path_loss_db(1.0, 2.0e9));
  EXPECT_NEAR(path_loss_db(1.0, 2.0e9), 38.4706, 1e-3);
}

TEST(Snr, HandComputed) {
  RadioParams radio;  // −94 dBm noise, 2 GHz
  const BaseStation s = ground(0, 0, 0, 20.0);
  // 20 − 98.4706 + 94 = 15.529 dB at 1 km.
  EXPECT_NEAR(snr_db(s, {1000, 0, 0}, radio), 15.5294, 1e-3);
  EXPECT_NEAR(received_power_dbm(s, {0, 1000, 0}, radio.carrier_hz), -78.4706, 1e-3);
}

TEST(Sinr, TwoEqualEquidistantStations) {
  RadioParams radio;
  std::vector<BaseStation> st{ground(-1000, 0, 0), ground(1000, 0, 0)};
  const Eigen::Vector3d p(0, 0, 0);
  // S = I: SINR = S/(N + S) = SNR − 10·log10(1 + SNR_linear).
  const double snr = snr_db(st[0], p, radio);
  const double snr_lin = std::pow(10.0, snr / 10.0);
  const double expected = 10.0 * std::log10(snr_lin / (1.0 + snr_lin));
  EXPECT_NEAR(sinr_db(st, 0, p, radio), expected, 1e-9);
  EXPECT_NEAR(sinr_db(st, 1, p, radio), expected, 1e-9);
  EXPECT_LT(sinr_db(st, 0, p, radio), 0.0);  // equal interferer: SINR below 0 dB
  EXPECT_THROW(sinr_db(st, 2, p, radio), std::out_of_range);
}

TEST(Sinr, SingleStationEqualsSnr) {
  RadioParams radio;
  std::vector<BaseStation> st{ground(0, 0)};
  EXPECT_NEAR(sinr_db(st, 0, {300, 400, 80}, radio), snr_db(st[0], {300, 400, 80}, radio), 1e-9);
}

TEST(CoverageRadius, ClosedFormMatchesHandComputation) {
  RadioParams radio;
  radio.min_snr_db = 10.0;
  const BaseStation s = ground(0, 0, 25.0, 20.0);
  // γ0/S_min: 20 dBm − ξ(1 m) + 94 − 10 = 20 − 38.4706 + 94 − 10 = 65.5294 dB → d = 10^(65.5294/20)
  const double reach_m = std::pow(10.0, 65.529394 / 20.0);
  const double dh = 100.0 - 25.0;
  const auto r = coverage_radius_m(s, 100.0, radio);
  ASSERT_TRUE(r.has_value());
  EXPECT_NEAR(*r, std::sqrt(reach_m * reach_m - dh * dh), 0.01);
  EXPECT_NEAR(*r, 1888.55, 0.01);  // 10^(65.5294/20) = 1890.04 m slant reach; sqrt(1890.04² − 75²)
}

TEST(CoverageRadius, NoneWhenAltitudeOutOfReach) {
  RadioParams radio;
  radio.min_snr_db = 60.0;  // γ0/S_min = 15.53 dB → reach 5.97 m
  const BaseStation s = ground(0, 0, 25.0, 20.0);
  EXPECT_FALSE(coverage_radius_m(s, 100.0, radio).has_value());
  EXPECT_TRUE(coverage_radius_m(s, 28.0, radio).has_value());
}

TEST(CoverageRadius, DiscEdgeFallsOnTheRightSide) {
  RadioParams radio;
  radio.min_snr_db = 25.0;
  std::vector<BaseStation> ground_and_aerial{ground(2400, 2400, 25.0, 20.0),
                                             {"a", StationType::aerial, {9000, 6000, 300}, 23.0}};
  for (const auto& s : ground_and_aerial) {
    for (double h : {40.0, 80.0, 120.0}) {
      const auto r = coverage_radius_m(s, h, radio);
      ASSERT_TRUE(r.has_value());
      for (double angle : {0.0, 0.7, 2.0, 4.5}) {
        const Eigen::Vector3d dir(std::cos(angle), std::sin(angle), 0.0);
        const Eigen::Vector3d base(s.position_m.x(), s.position_m.y(), h);
        const Eigen::Vector3d inside = base + dir * (*r * (1.0 - 1e-6));
        const Eigen::Vector3d outside = base + dir * (*r * (1.0 + 1e-6));
        std::vector<BaseStation> one{s};
        EXPECT_TRUE(best_server(one, inside, radio).covered) << s.id << " h=" << h;
        EXPECT_FALSE(best_server(one, outside, radio).covered) << s.id << " h=" << h;
        CoverageField field(one, radio);
        EXPECT_TRUE(field.covered(inside));
        EXPECT_FALSE(field.covered(outside));
      }
    }
  }
}

TEST(CoverageRadius, AgreesWithSnrTestOnDenseSample) {
  RadioParams radio;
  radio.min_snr_db = 22.0;
  const BaseStation s = ground(1000, 1000, 25.0, 18.0);
  std::vector<BaseStation> one{s};
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> xy(-2000.0, 4000.0);
  const double h = 60.0;
  const double r = *coverage_radius_m(s, h, radio);
  int agree = 0, total = 0, inside_count = 0;
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector3d p(xy(rng), xy(rng), h);
    const double horiz = std::hypot(p.x() - 1000.0, p.y() - 1000.0);
    if (std::abs(horiz - r) < 1e-6 * r) continue;  // too close to the edge to call
    const bool disc = horiz <= r;
    inside_count += disc;
    agree += disc == best_server(one, p, radio).covered;
    ++total;
  }
  EXPECT_EQ(agree, total);
  EXPECT_GT(inside_count, 100);  // the sample actually straddles the disc
  EXPECT_LT(inside_count, total - 100);
}

TEST(BestServer, PicksStrongestAndAppliesSinr) {
  RadioParams radio;
  std::vector<BaseStation> st{ground(0, 0, 25, 20), ground(3000, 0, 25, 20)};
  const Eigen::Vector3d near_second(2900, 0, 60);
  const auto q = best_server(st, near_second, radio);
  EXPECT_EQ(q.best_station, 1);
  EXPECT_TRUE(q.covered);
  // Midpoint: SNR is high but SINR ≈ 0 dB; requiring 3 dB SINR uncovers it.
  radio.min_sinr_db = 3.0;
  const Eigen::Vector3d mid(1500, 0, 25);
  EXPECT_FALSE(best_server(st, mid, radio).covered);
  EXPECT_TRUE(best_server(st, near_second, radio).covered);
  CoverageField field(st, radio);
  EXPECT_FALSE(field.covered(mid));
  EXPECT_TRUE(field.covered(near_second));
}

TEST(BestServer, NoStationsMeansNoConstraint) {
  RadioParams radio;
  std::vector<BaseStation> none;
  EXPECT_TRUE(best_server(none, {1, 2, 3}, radio).covered);
  EXPECT_EQ(best_server(none, {1, 2, 3}, radio).best_station, -1);
  EXPECT_TRUE(CoverageField(none, radio).covered({1, 2, 3}));
}

TEST(CoverageField, BatchMatchesPointwiseAndBestServer) {
  RadioParams radio;
  radio.min_snr_db = 24.0;
  radio.min_sinr_db = 0.0;
  std::vector<BaseStation> st{ground(1000, 1000),
                              ground(5000, 3000, 25, 23),
                              {"a1", StationType::aerial, {3000, 6000, 300}, 20}};
  CoverageField field(st, radio);
  std::vector<Eigen::Vector3d> pts;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> xy(0.0, 8000.0), z(0.0, 150.0);
  for (int i = 0; i < 5000; ++i) pts.emplace_back(xy(rng), xy(rng), z(rng));
  std::vector<std::uint8_t> out(pts.size());
  field.covered_batch(pts, out);
  int covered = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    EXPECT_EQ(out[i] != 0, best_server(st, pts[i], radio).covered) << i;
    EXPECT_NEAR(field.best_snr_db(pts[i]), best_server(st, pts[i], radio).snr_db, 1e-9);
    covered += out[i];
  }
  EXPECT_GT(covered, 50);
  EXPECT_LT(covered, 4950);
  std::vector<std::uint8_t> wrong(3);
  EXPECT_THROW(field.covered_batch(pts, wrong), std::invalid_argument);
}

TEST(CoverageField, BucketedQueriesMatchTheFullScanWithManyStations) {
  // ≥ 16 stations without SINR switch CoverageField to its bucket grid: answers must not change.
  RadioParams radio;
  radio.min_snr_db = 12.0;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> xy(0.0, 20000.0), dbm(5.0, 25.0);
  std::vector<BaseStation> st;
  for (int i = 0; i < 200; ++i) {
    const bool aerial = i % 7 == 0;
    st.push_back({std::to_string(i),
                  aerial ? StationType::aerial : StationType::ground,
                  {xy(rng), xy(rng), aerial ? 300.0 : 25.0},
                  dbm(rng)});
  }
  const CoverageField field(st, radio);
  std::uniform_real_distribution<double> wide(-3000.0, 23000.0), z(0.0, 400.0);
  int covered = 0;
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector3d p(wide(rng), wide(rng), z(rng));
    const bool expected = best_server(st, p, radio).covered;
    ASSERT_EQ(field.covered(p), expected) << p.transpose();
    covered += expected;
  }
  EXPECT_GT(covered, 2000);
  EXPECT_LT(covered, 18000);
  // Right at a rim: the bucket lists must be conservative.
  for (const auto& s : st) {
    const double r = *coverage_radius_m(s, 60.0, radio);
    const Eigen::Vector3d in =
        s.position_m + Eigen::Vector3d(r * (1 - 1e-7), 0.0, 60.0 - s.position_m.z());
    EXPECT_TRUE(field.covered(in)) << s.id;
  }
}

TEST(CoverageField, BestSnrFromThePositionGridEqualsTheScan) {
  // ≥ 16 stations: best_snr_db searches a grid by station position in rings. The oracle is the
  // largest single-station field's answer (a field of one station scans): exactly equal, at
  // covered and uncovered points, inside, between and far outside the stations, and on stations.
  RadioParams radio;
  radio.min_snr_db = 25.0;
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> xy(0.0, 30000.0), dbm(5.0, 35.0), cluster(-200, 200);
  std::vector<BaseStation> st;
  for (int i = 0; i < 300; ++i) {
    const bool clustered = i % 4 == 0;  // a dense knot of stations among sparse ones
    st.push_back({std::to_string(i),
                  StationType::ground,
                  {clustered ? 5000 + cluster(rng) : xy(rng),
                   clustered ? 9000 + cluster(rng) : xy(rng), 25.0},
                  i % 5 == 0 ? 20.0 : dbm(rng)});
  }
  std::vector<CoverageField> single;
  for (const auto& s : st) single.emplace_back(std::vector<BaseStation>{s}, radio);
  const CoverageField field(st, radio);
  std::uniform_real_distribution<double> wide(-40000.0, 70000.0), z(0.0, 300.0);
  int covered = 0;
  for (int i = 0; i < 3000; ++i) {
    Eigen::Vector3d p(wide(rng), wide(rng), z(rng));
    if (i % 10 == 0) p = st[static_cast<std::size_t>(i) % st.size()].position_m;
    double expected = -std::numeric_limits<double>::infinity();
    for (const auto& f : single) expected = std::max(expected, f.best_snr_db(p));
    ASSERT_EQ(field.best_snr_db(p), expected) << p.transpose();
    covered += field.covered(p) ? 1 : 0;
  }
  EXPECT_GT(covered, 30);
  EXPECT_LT(covered, 2970);
}

TEST(CoverageField, MemoryPerStationIsBounded) {
  // 20 000 stations over 400 km: a station is listed in at most 16 buckets (a bucket is as wide
  // as the largest reach), and the field holds a few hundred bytes per station.
  RadioParams radio;
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> xy(0.0, 400000.0);
  std::vector<BaseStation> st;
  for (int i = 0; i < 20000; ++i) {
    st.push_back({"LTE-262-1-4711-" + std::to_string(100000 + i),
                  StationType::ground,
                  {xy(rng), xy(rng), 25.0},
                  20.0});
  }
  const CoverageField field(st, radio);
  ASSERT_TRUE(field.prunes());
  EXPECT_LE(field.bucket_entries(), 16u * st.size());
  EXPECT_GE(field.bucket_entries(), st.size());
  EXPECT_LT(field.memory_bytes(), 400u * st.size());
  EXPECT_GT(field.memory_bytes(), sizeof(BaseStation) * st.size());
}

TEST(CoverageField, SegmentInOneBallAgreesWithBruteForce) {
  RadioParams radio;
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> xy(0.0, 12000.0);
  std::vector<BaseStation> st;
  for (int i = 0; i < 40; ++i)
    st.push_back({std::to_string(i), StationType::ground, {xy(rng), xy(rng), 25.0}, 15.0});
  const CoverageField field(st, radio);
  const CoverageField few(std::vector<BaseStation>(st.begin(), st.begin() + 3), radio);
  std::uniform_real_distribution<double> step(-600.0, 600.0), z(20.0, 150.0);
  int yes = 0;
  for (int i = 0; i < 5000; ++i) {
    const Eigen::Vector3d a(xy(rng), xy(rng), z(rng));
    const Eigen::Vector3d b = a + Eigen::Vector3d(step(rng), step(rng), 0.0);
    for (const CoverageField* f : {&field, &few}) {
      bool expected = false;
      for (const auto& s : f->stations()) {
        const double r2 =
            reference_snr_linear(s, radio) / std::pow(10.0, radio.min_snr_db / 10.0) * (1 - 1e-9);
        expected |=
            (a - s.position_m).squaredNorm() <= r2 && (b - s.position_m).squaredNorm() <= r2;
      }
      ASSERT_EQ(f->segment_in_one_ball(a, b), expected);
      yes += expected;
      if (expected) {  // convexity: then every point between is covered
        EXPECT_TRUE(f->covered(0.5 * (a + b)));
      }
    }
  }
  EXPECT_GT(yes, 200);
  radio.min_sinr_db = 0.0;
  EXPECT_FALSE(CoverageField(st, radio).segment_in_one_ball(st[0].position_m, st[0].position_m));
}
