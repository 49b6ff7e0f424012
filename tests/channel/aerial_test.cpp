// TR 36.777 Annex B aerial models against values computed by hand from the TR's tables (a
// separate script evaluating Tables B-1..B-3 literally, see docs/radio.md), the known pitfalls of
// public implementations, height clamping, monotonicity, and the coverage probability against a
// seeded Monte-Carlo draw of LoS state and shadowing.
#include "channel/aerial.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "channel/channel.hpp"

using namespace uavplan::channel;

namespace {

constexpr double kF = 2.0e9;  // 2 GHz throughout

BaseStation station_at(double h_bs_m, double tx_dbm = 20.0) {
  return {"s", StationType::ground, {0.0, 0.0, h_bs_m}, tx_dbm};
}

RadioParams radio_of(RadioModel model) {
  RadioParams r;
  r.model = model;  // 20 dBm − (−94) − 10: PL_max = 104 dB for a 20 dBm isotropic station
  return r;
}

struct Row {
  RadioModel model;
  double h_bs_m, h_m, d2d_m;
  double p_los, pl_los_db, pl_nlos_db, sigma_los_db, sigma_nlos_db, p_covered;
};

// P_LoS, PL_LoS, PL_NLoS, σ_LoS, σ_NLoS and p (PL_max = 104 dB) at f = 2 GHz, the station at its
// scenario's height (UMa 25 m, UMi 10 m, RMa 35 m), d_3D = sqrt(d_2D² + (h − h_BS)²). Rows below
// and above the height range check the clamping (10 m UMa/UMi and 5 m RMa use 22.5 m / 10 m, 400 m
// uses 300 m; the distances stay true). RMa at 40 m and UMa at 100 m sit on their row boundaries.
const std::vector<Row> kTable = {
    {RadioModel::uma_av, 25, 10, 200, 0.913990, 84.6701, 105.0744, 3.9997, 6.0, 0.950883},
    {RadioModel::uma_av, 25, 22.5, 1000, 0.615744, 100.0206, 130.5666, 3.9997, 6.0, 0.517296},
    {RadioModel::uma_av, 25, 50, 50, 1.000000, 72.4640, 80.5622, 3.3358, 6.0, 1.000000},
    {RadioModel::uma_av, 25, 80, 1000, 0.831797, 100.0350, 119.0189, 2.7366, 6.0, 0.771540},
    {RadioModel::uma_av, 25, 100, 3000, 0.569342, 110.5203, 132.2346, 2.3982, 6.0, 0.001866},
    {RadioModel::uma_av, 25, 150, 1000, 1.000000, 100.0947, 113.3680, 1.7241, 6.0, 0.988247},
    {RadioModel::uma_av, 25, 300, 200, 1.000000, 89.7142, 93.5163, 0.6406, 6.0, 1.000000},
    {RadioModel::uma_av, 25, 400, 1000, 1.000000, 100.6492, 107.7617, 0.6406, 6.0, 1.000000},
    {RadioModel::umi_av, 10, 10, 200, 0.572701, 86.5628, 114.1784, 3.9926, 8.0, 0.616125},
    {RadioModel::umi_av, 10, 22.5, 1000, 0.059238, 101.6431, 137.1920, 3.9926, 8.0, 0.042816},
    {RadioModel::umi_av, 10, 50, 200, 0.735896, 86.3461, 108.3718, 3.0327, 8.0, 0.813113},
    {RadioModel::umi_av, 10, 80, 1000, 0.218662, 100.8386, 124.6606, 2.2466, 8.0, 0.205068},
    {RadioModel::umi_av, 10, 150, 3000, 0.071523, 110.5133, 131.1392, 2.0000, 8.0, 0.000362},
    {RadioModel::umi_av, 10, 300, 1000, 0.420591, 100.3233, 111.9696, 2.0000, 8.0, 0.499168},
    {RadioModel::umi_av, 10, 400, 1000, 0.420591, 100.6009, 112.2916, 2.0000, 8.0, 0.488738},
    {RadioModel::rma_av, 35, 5, 200, 0.835045, 89.4219, 94.9465, 4.0112, 6.0, 0.989053},
    {RadioModel::rma_av, 35, 10, 1000, 0.379258, 104.7654, 115.5664, 4.0112, 6.0, 0.177659},
    {RadioModel::rma_av, 35, 30, 1000, 0.908744, 102.1860, 107.9763, 3.6586, 6.0, 0.650177},
    {RadioModel::rma_av, 35, 40, 3000, 0.746179, 111.5386, 118.6377, 3.4941, 6.0, 0.013419},
    {RadioModel::rma_av, 35, 80, 1000, 1.000000, 99.8947, 101.2142, 2.9069, 6.0, 0.921065},
    {RadioModel::rma_av, 35, 300, 3000, 1.000000, 108.0386, 108.0386, 1.0566, 6.0, 0.000066},
    {RadioModel::rma_av, 35, 400, 1000, 1.000000, 99.0055, 99.0055, 1.0566, 6.0, 0.999999},
};

}  // namespace

TEST(Aerial, IssueExampleUmaAt80m) {
  // UMa-AV, h = 80 m, d_2D = 1000 m, BS 25 m, 2 GHz. By hand (u = log10 80 = 1.90309):
  // p1 = 4300u − 3800 = 4383.29, d1 = 460u − 700 = 175.42; P = 0.17542 + e^(−0.22814)·0.82458
  // = 0.83180. d_3D = sqrt(1000² + 55²) = 1001.511; PL_LoS = 28 + 22·3.000656 + 6.0206 = 100.035;
  // PL_NLoS = −17.5 + (46 − 13.3216)·3.000656 + 20·log10(83.776) = 119.019; σ = 4.64·e^(−0.528).
  const LinkStats link =
      link_stats(station_at(25.0), {1000.0, 0.0, 80.0}, radio_of(RadioModel::uma_av));
  EXPECT_NEAR(link.p_los, 0.832, 5e-4);
  EXPECT_NEAR(link.pl_los_db, 100.0, 0.05);
  EXPECT_NEAR(link.pl_nlos_db, 119.0, 0.05);
  EXPECT_NEAR(link.sigma_los_db, 2.74, 5e-3);
  EXPECT_DOUBLE_EQ(link.sigma_nlos_db, 6.0);
  EXPECT_NEAR(link.d3d_m, 1001.5114, 1e-4);
  // 1.5 km away a 20 dBm station leaves the point uncovered 62 % of the time (p = 0.3828).
  EXPECT_NEAR(
      coverage_probability(station_at(25.0), {0.0, 1500.0, 80.0}, radio_of(RadioModel::uma_av)),
      0.382848, 1e-6);
}

TEST(Aerial, HandComputedTable) {
  for (const Row& row : kTable) {
    SCOPED_TRACE(testing::Message()
                 << to_string(row.model) << " h=" << row.h_m << " d2d=" << row.d2d_m);
    const BaseStation s = station_at(row.h_bs_m);
    const Eigen::Vector3d p(0.6 * row.d2d_m, 0.8 * row.d2d_m, row.h_m);
    const RadioParams radio = radio_of(row.model);
    const LinkStats link = link_stats(s, p, radio);
    EXPECT_NEAR(link.d2d_m, row.d2d_m, 1e-9);
    EXPECT_NEAR(link.p_los, row.p_los, 1e-6);
    EXPECT_NEAR(link.pl_los_db, row.pl_los_db, 1e-4);
    EXPECT_NEAR(link.pl_nlos_db, row.pl_nlos_db, 1e-4);
    EXPECT_NEAR(link.sigma_los_db, row.sigma_los_db, 1e-4);
    EXPECT_NEAR(link.sigma_nlos_db, row.sigma_nlos_db, 1e-12);
    EXPECT_EQ(link.gain_db, 0.0);
    EXPECT_NEAR(coverage_probability(s, p, radio), row.p_covered, 2e-6);
    // The free functions give the same numbers.
    EXPECT_DOUBLE_EQ(los_probability(row.model, row.d2d_m, row.h_m), link.p_los);
    EXPECT_DOUBLE_EQ(path_loss_los_db(row.model, link.d3d_m, row.h_m, kF), link.pl_los_db);
    EXPECT_DOUBLE_EQ(path_loss_nlos_db(row.model, link.d3d_m, row.h_m, kF), link.pl_nlos_db);
    EXPECT_DOUBLE_EQ(shadow_fading_los_db(row.model, row.h_m), link.sigma_los_db);
    EXPECT_DOUBLE_EQ(shadow_fading_nlos_db(row.model, row.h_m), link.sigma_nlos_db);
  }
}

TEST(Aerial, UmiLosFreeSpaceFloorUsesTheGHzConstant) {
  // At 300 m the UMi-AV LoS fit 30.9 + 21.01·log10(d) + 6.02 is below free space for d < 34 m, so
  // the row's max() returns free space: 20·log10(10) + 20·log10(2) + 32.45 = 58.4706 dB — paper
  // eq. 2 exactly; the MHz constant −27.55 would give −1.5 dB.
  EXPECT_NEAR(path_loss_los_db(RadioModel::umi_av, 10.0, 300.0, kF), 58.4706, 1e-4);
  EXPECT_NEAR(path_loss_los_db(RadioModel::umi_av, 10.0, 300.0, kF), path_loss_db(10.0, kF), 1e-9);
  // Far away the fit wins: 30.9 + (22.25 − 0.5·log10 300)·3 + 6.0206 = 99.9549.
  EXPECT_NEAR(path_loss_los_db(RadioModel::umi_av, 1000.0, 300.0, kF), 99.9549, 1e-4);
}

TEST(Aerial, UmiNlosKeepsItsDistanceTerm) {
  // h = 50 m: slope 43.2 − 7.6·log10(50) = 30.288 dB/decade. A decade of d_3D (NLoS fit above the
  // LoS floor there) adds exactly that; dropping log10(d_3D) would add nothing.
  const double slope = 43.2 - 7.6 * std::log10(50.0);
  EXPECT_NEAR(path_loss_nlos_db(RadioModel::umi_av, 3000.0, 50.0, kF) -
                  path_loss_nlos_db(RadioModel::umi_av, 300.0, 50.0, kF),
              slope, 1e-9);
  EXPECT_NEAR(path_loss_nlos_db(RadioModel::umi_av, 1000.0, 50.0, kF),
              32.4 + slope * 3.0 + 20.0 * std::log10(2.0), 1e-9);
}

TEST(Aerial, UmaLosIsUmaNotUmi) {
  // UMa-AV LoS is 28 + 22·log10(d_3D) + 20·log10(f), independent of h; UMi-AV's LoS
  // coefficients (30.9, 22.25 − 0.5·log10 h) would give another number and an h dependence.
  for (double h : {30.0, 80.0, 200.0, 300.0}) {
    EXPECT_NEAR(path_loss_los_db(RadioModel::uma_av, 1000.0, h, kF), 28.0 + 66.0 + 6.0206, 1e-4);
  }
  EXPECT_GT(std::abs(path_loss_los_db(RadioModel::uma_av, 1000.0, 80.0, kF) -
                     path_loss_los_db(RadioModel::umi_av, 1000.0, 80.0, kF)),
            0.5);
  // And UMa's LoS probability is UMa's: at 80 m, 1 km it is 0.8318, UMi's is 0.2187.
  EXPECT_NEAR(los_probability(RadioModel::uma_av, 1000.0, 80.0), 0.831797, 1e-6);
  EXPECT_NEAR(los_probability(RadioModel::umi_av, 1000.0, 80.0), 0.218662, 1e-6);
}

TEST(Aerial, HeightClamping) {
  for (RadioModel m : {RadioModel::uma_av, RadioModel::umi_av, RadioModel::rma_av}) {
    const HeightRange r = height_range(m);
    EXPECT_DOUBLE_EQ(r.hi_m, 300.0);
    EXPECT_DOUBLE_EQ(model_height_m(m, 0.0), r.lo_m);
    EXPECT_DOUBLE_EQ(model_height_m(m, 1e4), 300.0);
    for (double d : {150.0, 900.0, 2500.0}) {
      // Below the range: the lowest row's values; above: the 300 m row's (same d_3D).
      EXPECT_DOUBLE_EQ(los_probability(m, d, r.lo_m / 2), los_probability(m, d, r.lo_m));
      EXPECT_DOUBLE_EQ(path_loss_nlos_db(m, d, 1.0, kF), path_loss_nlos_db(m, d, r.lo_m, kF));
      EXPECT_DOUBLE_EQ(path_loss_los_db(m, d, 500.0, kF), path_loss_los_db(m, d, 300.0, kF));
      EXPECT_DOUBLE_EQ(shadow_fading_los_db(m, 500.0), shadow_fading_los_db(m, 300.0));
    }
  }
  EXPECT_DOUBLE_EQ(height_range(RadioModel::uma_av).lo_m, 22.5);
  EXPECT_DOUBLE_EQ(height_range(RadioModel::umi_av).lo_m, 22.5);
  EXPECT_DOUBLE_EQ(height_range(RadioModel::rma_av).lo_m, 10.0);
  // Certain LoS above 100 m (UMa-AV) and 40 m (RMa-AV); never for UMi-AV.
  EXPECT_DOUBLE_EQ(los_probability(RadioModel::uma_av, 4000.0, 100.5), 1.0);
  EXPECT_LT(los_probability(RadioModel::uma_av, 4000.0, 100.0), 0.6);
  EXPECT_DOUBLE_EQ(los_probability(RadioModel::rma_av, 9000.0, 40.5), 1.0);
  EXPECT_LT(los_probability(RadioModel::umi_av, 4000.0, 300.0), 0.1);
  // d1: within it LoS is certain (UMa-AV 80 m: d1 = 175.42 m).
  EXPECT_DOUBLE_EQ(los_probability(RadioModel::uma_av, 175.0, 80.0), 1.0);
  EXPECT_LT(los_probability(RadioModel::uma_av, 176.0, 80.0), 1.0);
}

TEST(Aerial, MonotoneInDistanceAndHeight) {
  const std::vector<double> heights = {22.5, 40.0, 60.0, 80.0, 100.0, 120.0, 200.0, 300.0};
  for (RadioModel m : {RadioModel::uma_av, RadioModel::umi_av, RadioModel::rma_av}) {
    const RadioParams radio = radio_of(m);
    const BaseStation s = station_at(25.0);
    for (double h : heights) {
      double last_plos = 2.0, last_p = 2.0, last_los = -1e9, last_nlos = -1e9;
      for (double d = 10.0; d <= 6000.0; d *= 1.05) {
        SCOPED_TRACE(testing::Message() << to_string(m) << " h=" << h << " d=" << d);
        const LinkStats link = link_stats(s, {d, 0.0, h}, radio);
        ASSERT_LE(link.p_los, last_plos);
        ASSERT_GE(link.p_los, 0.0);
        ASSERT_GE(link.pl_los_db, last_los);
        ASSERT_GE(link.pl_nlos_db, last_nlos);
        ASSERT_GE(link.pl_nlos_db, link.pl_los_db - 1e-9);  // NLoS never beats LoS here
        const double p = coverage_probability(s, {d, 0.0, h}, radio);
        ASSERT_LE(p, last_p + 1e-15);  // p falls with distance
        last_plos = link.p_los;
        last_p = p;
        last_los = link.pl_los_db;
        last_nlos = link.pl_nlos_db;
        // The reach bound's premise: every loss is non-increasing in h (at equal d_3D).
        for (double h2 : heights) {
          if (h2 <= h) continue;
          ASSERT_LE(path_loss_los_db(m, d, h2, kF), path_loss_los_db(m, d, h, kF) + 1e-12);
          ASSERT_LE(path_loss_nlos_db(m, d, h2, kF), path_loss_nlos_db(m, d, h, kF) + 1e-12);
          ASSERT_LE(shadow_fading_los_db(m, h2), shadow_fading_los_db(m, h));
        }
      }
    }
  }
}

TEST(Aerial, SymmetricAroundTheStation) {
  // Only d_2D, d_3D and h enter: rotating the point about the mast changes nothing.
  const BaseStation s{"s", StationType::ground, {500.0, -200.0, 25.0}, 23.0};
  const RadioParams radio = radio_of(RadioModel::uma_av);
  const double p0 = coverage_probability(s, {500.0 + 900.0, -200.0, 70.0}, radio);
  for (double a = 0.1; a < 6.3; a += 0.7) {
    const Eigen::Vector3d q(500.0 + 900.0 * std::cos(a), -200.0 + 900.0 * std::sin(a), 70.0);
    EXPECT_NEAR(coverage_probability(s, q, radio), p0, 1e-12);
  }
}

TEST(Aerial, QFunction) {
  EXPECT_DOUBLE_EQ(q_function(0.0), 0.5);
  EXPECT_NEAR(q_function(1.0), 0.158655254, 1e-9);
  EXPECT_NEAR(q_function(-1.2815515655), 0.9, 1e-9);
  EXPECT_NEAR(q_function(3.0) + q_function(-3.0), 1.0, 1e-15);
}

TEST(Aerial, CoverageProbabilityFormula) {
  // p = P·Q((PL_LoS − PL_max)/σ_LoS) + (1 − P)·Q((PL_NLoS − PL_max)/σ_NLoS), by hand:
  // P = 0.6, LoS 2 dB under budget with σ 2 (Q(−1) = 0.841345), NLoS 3 dB over with σ 6
  // (Q(0.5) = 0.308538): 0.6·0.841345 + 0.4·0.308538 = 0.628222.
  LinkStats link;
  link.p_los = 0.6;
  link.pl_los_db = 98.0;
  link.pl_nlos_db = 103.0;
  link.sigma_los_db = 2.0;
  link.sigma_nlos_db = 6.0;
  EXPECT_NEAR(coverage_probability(link, 100.0), 0.628222, 1e-6);
  // No shadowing (free space): a step at PL_max.
  LinkStats fs;
  fs.pl_los_db = fs.pl_nlos_db = 100.0;
  EXPECT_EQ(coverage_probability(fs, 100.0), 1.0);
  EXPECT_EQ(coverage_probability(fs, 99.999), 0.0);
  // Mean power: 0.6·10^((20 + 3 − 98)/10) + 0.4·10^((20 + 3 − 103)/10) mW.
  link.gain_db = 3.0;
  EXPECT_NEAR(mean_received_power_mw(link, 20.0), 0.6 * 3.16227766e-8 + 0.4 * 1e-8, 1e-15);
}

TEST(Aerial, FreeSpaceIsEquationTwo) {
  const RadioParams radio;  // free_space
  const BaseStation s = station_at(25.0);
  for (double d : {100.0, 1000.0, 1889.0, 1891.0, 2500.0}) {
    const Eigen::Vector3d p(d, 0.0, 25.0);
    const LinkStats link = link_stats(s, p, radio);
    EXPECT_EQ(link.p_los, 1.0);
    EXPECT_EQ(link.pl_los_db, path_loss_db(d, kF));
    EXPECT_EQ(link.pl_nlos_db, path_loss_db(d, kF));
    EXPECT_EQ(link.sigma_los_db, 0.0);
    // p is 0/1 and agrees with the SNR rule (reach 1890.04 m).
    const double p_cov = coverage_probability(s, p, radio);
    EXPECT_EQ(p_cov, best_server(std::vector<BaseStation>{s}, p, radio).covered ? 1.0 : 0.0);
    EXPECT_EQ(p_cov, d < 1890.0 ? 1.0 : 0.0);
  }
}

TEST(Aerial, ModelNames) {
  for (RadioModel m :
       {RadioModel::free_space, RadioModel::uma_av, RadioModel::umi_av, RadioModel::rma_av}) {
    EXPECT_EQ(parse_radio_model(to_string(m)), m);
  }
  EXPECT_STREQ(to_string(RadioModel::uma_av), "3gpp-uma-av");
  EXPECT_FALSE(parse_radio_model("3gpp-uma").has_value());
}

TEST(Aerial, CoverageProbabilityMatchesMonteCarlo) {
  // Draw LoS ~ Bernoulli(P_LoS), then PL + N(0, σ²) of that state; covered when within PL_max.
  std::mt19937_64 rng(36777);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  struct Case {
    RadioModel model;
    double d2d_m, h_m;
  };
  const std::vector<Case> cases = {{RadioModel::uma_av, 1000.0, 80.0},
                                   {RadioModel::uma_av, 1500.0, 60.0},
                                   {RadioModel::umi_av, 300.0, 100.0},
                                   {RadioModel::rma_av, 1200.0, 30.0},
                                   {RadioModel::rma_av, 2000.0, 120.0}};
  constexpr int kDraws = 200000;
  for (const Case& c : cases) {
    const RadioParams radio = radio_of(c.model);
    const BaseStation s = station_at(25.0);
    const Eigen::Vector3d p(c.d2d_m, 0.0, c.h_m);
    const LinkStats link = link_stats(s, p, radio);
    const double pl_max = max_path_loss_db(s, link.gain_db, radio);
    int hits = 0;
    for (int k = 0; k < kDraws; ++k) {
      const bool los = unit(rng) < link.p_los;
      const double pl = los ? link.pl_los_db + link.sigma_los_db * normal(rng)
                            : link.pl_nlos_db + link.sigma_nlos_db * normal(rng);
      hits += pl <= pl_max ? 1 : 0;
    }
    const double expected = coverage_probability(s, p, radio);
    const double estimate = static_cast<double>(hits) / kDraws;
    const double sd = std::sqrt(expected * (1.0 - expected) / kDraws);
    SCOPED_TRACE(testing::Message() << to_string(c.model) << " p=" << expected);
    EXPECT_GT(expected, 0.05);  // the cases sit in the interesting middle
    EXPECT_LT(expected, 0.999);
    EXPECT_NEAR(estimate, expected, 4.5 * sd);
  }
}
