// Coverage under the 3GPP models and with antennas: the reach bound (hand values and soundness on
// random links), the bucket grid's pruning against brute force, CoverageField against
// best_server, the SINR rule, and free space staying on the paper's path.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "channel/channel.hpp"

using namespace uavplan::channel;

namespace {

RadioParams radio_of(RadioModel model, double tau = 0.9) {
  RadioParams r;
  r.model = model;
  r.min_coverage_probability = tau;
  return r;
}

std::vector<BaseStation> random_stations(std::mt19937_64& rng, int n, double area_m,
                                         bool antennas) {
  std::uniform_real_distribution<double> xy(0.0, area_m), power(10.0, 30.0), az(0.0, 360.0),
      tilt(0.0, 12.0);
  std::uniform_int_distribution<int> elements(1, 10), coin(0, 3);
  std::vector<BaseStation> out;
  for (int i = 0; i < n; ++i) {
    BaseStation s{std::string("s").append(std::to_string(i)), StationType::ground,
                  Eigen::Vector3d(xy(rng), xy(rng), 25.0), power(rng)};
    if (antennas && coin(rng) != 0) s.antenna = SectorAntenna{az(rng), tilt(rng), elements(rng)};
    out.push_back(s);
  }
  return out;
}

// Covered by brute force: some station's p (SNR requirement) reaches the threshold.
bool brute_covered(const std::vector<BaseStation>& stations, const Eigen::Vector3d& p,
                   const RadioParams& radio) {
  const double tau = radio.model == RadioModel::free_space ? 0.5 : radio.min_coverage_probability;
  for (const BaseStation& s : stations) {
    if (coverage_probability(s, p, radio) >= tau) return true;
  }
  return false;
}

}  // namespace

TEST(ReachBound, HandValues) {
  const BaseStation s{"s", StationType::ground, {0.0, 0.0, 25.0}, 20.0};
  // Free space: eq. 1's slant reach 10^((104 − 38.4706)/20) = 1890.036 m.
  EXPECT_NEAR(reach_bound_m(s, RadioParams{}), 1890.036, 1e-2);
  // UMa-AV, τ = 0.9: z = Q⁻¹(0.9) = −1.28155, the smallest σ is the 300 m LoS σ 0.64062, so the
  // LoS loss (the smaller one there) must exceed 104 − 0.82099 dB:
  // 28 + 22·log10(d) + 6.0206 = 103.1790 → d = 1391.76 m.
  EXPECT_NEAR(reach_bound_m(s, radio_of(RadioModel::uma_av)), 1391.756, 1e-2);
  EXPECT_NEAR(reach_bound_m(s, radio_of(RadioModel::umi_av)), 1176.338, 1e-2);
  EXPECT_NEAR(reach_bound_m(s, radio_of(RadioModel::rma_av)), 1618.733, 1e-2);
  // With an 8-element sector antenna the budget grows by its bound 17.0309 dB.
  BaseStation sector = s;
  sector.antenna = SectorAntenna{0.0, 10.0, 8};
  EXPECT_NEAR(reach_bound_m(sector, radio_of(RadioModel::uma_av)), 8273.60, 0.05);
  // A hopeless budget never covers.
  BaseStation weak = s;
  weak.tx_power_dbm = -80.0;
  EXPECT_EQ(reach_bound_m(weak, radio_of(RadioModel::uma_av)), 0.0);
  EXPECT_THROW(reach_bound_m(s, radio_of(RadioModel::uma_av, 0.0)), std::invalid_argument);
  EXPECT_THROW(reach_bound_m(s, radio_of(RadioModel::uma_av, 1.5)), std::invalid_argument);
}

TEST(ReachBound, SoundOnRandomLinks) {
  // Beyond the bound p < τ at every height, direction, power and threshold.
  std::mt19937_64 rng(1777);
  std::uniform_real_distribution<double> unit(0.0, 1.0), h(0.0, 500.0), power(0.0, 46.0),
      ang(0.0, 6.283185307179586), az(0.0, 360.0), tilt(-5.0, 15.0), hb(5.0, 60.0);
  std::uniform_int_distribution<int> elements(1, 16);
  const std::vector<RadioModel> models = {RadioModel::free_space, RadioModel::uma_av,
                                          RadioModel::umi_av, RadioModel::rma_av};
  const std::vector<double> taus = {0.3, 0.5, 0.9, 0.99, 1.0};
  int checked = 0;
  for (int trial = 0; trial < 400; ++trial) {
    BaseStation s{"s", StationType::ground, {0.0, 0.0, hb(rng)}, power(rng)};
    if (trial % 2 == 0) s.antenna = SectorAntenna{az(rng), tilt(rng), elements(rng)};
    RadioParams radio = radio_of(models[trial % 4], taus[(trial / 4) % taus.size()]);
    const double reach = reach_bound_m(s, radio);
    ASSERT_TRUE(std::isfinite(reach));
    const double tau = radio.model == RadioModel::free_space ? 0.5 : radio.min_coverage_probability;
    for (int k = 0; k < 100; ++k) {
      const double d = reach * (1.0 + 0.05 * unit(rng) * unit(rng)) + 1e-6;
      const double a = ang(rng);
      const Eigen::Vector3d p(d * std::cos(a), d * std::sin(a), h(rng));
      ASSERT_LT(coverage_probability(s, p, radio), tau)
          << to_string(radio.model) << " tau " << tau << " reach " << reach << " d " << d;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 40000);
}

TEST(CoverageFieldModels, PruningNeverChangesAnAnswer) {
  std::mt19937_64 rng(20250601);
  std::uniform_real_distribution<double> xy(-2000.0, 18000.0), z(0.0, 400.0);
  int covered = 0, total = 0;
  for (RadioModel m :
       {RadioModel::uma_av, RadioModel::umi_av, RadioModel::rma_av, RadioModel::free_space}) {
    for (bool antennas : {false, true}) {
      if (m == RadioModel::free_space && !antennas) continue;  // the paper's path: channel_test
      const auto stations = random_stations(rng, 40, 16000.0, antennas);
      const RadioParams radio = radio_of(m);
      const CoverageField field(stations, radio);
      ASSERT_TRUE(field.prunes()) << to_string(m);
      for (int k = 0; k < 4000; ++k) {
        const Eigen::Vector3d p(xy(rng), xy(rng), z(rng));
        const bool brute = brute_covered(stations, p, radio);
        ASSERT_EQ(field.covered(p), brute)
            << to_string(m) << " antennas " << antennas << " at " << p.transpose();
        covered += brute ? 1 : 0;
        ++total;
      }
    }
  }
  EXPECT_GT(covered, total / 10);  // both verdicts are exercised
  EXPECT_LT(covered, total - total / 10);
}

TEST(CoverageFieldModels, AgreesWithBestServer) {
  std::mt19937_64 rng(4242);
  std::uniform_real_distribution<double> xy(0.0, 6000.0), z(0.0, 320.0), sinr(-6.0, 6.0);
  std::uniform_int_distribution<int> count(1, 20), coin(0, 1);
  int checked = 0, covered = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const auto stations = random_stations(rng, count(rng), 6000.0, coin(rng) != 0);
    RadioParams radio =
        radio_of(static_cast<RadioModel>(1 + trial % 3), trial % 5 == 0 ? 0.5 : 0.9);
    if (coin(rng)) radio.min_sinr_db = sinr(rng);
    const CoverageField field(stations, radio);
    for (int k = 0; k < 60; ++k) {
      const Eigen::Vector3d p(xy(rng), xy(rng), z(rng));
      const LinkQuality q = best_server(stations, p, radio);
      // The same arithmetic per station: identical p and verdicts, pruned or not.
      ASSERT_EQ(field.best_coverage_probability(p), q.p_covered);
      ASSERT_EQ(field.covered(p), q.covered) << "p " << q.p_covered;
      ASSERT_EQ(q.covered, q.p_covered >= radio.min_coverage_probability);
      // The best mean SNR bounds the best-p station's.
      ASSERT_GE(field.best_snr_db(p), q.snr_db - 1e-12);
      ++checked;
      covered += q.covered ? 1 : 0;
    }
  }
  EXPECT_GT(covered, checked / 10);
  EXPECT_LT(covered, checked - checked / 10);
}

TEST(CoverageFieldModels, SinrUsesMeanInterference) {
  // Two equal UMa-AV stations 2 km apart, the UAV at 120 m (P_LoS = 1) in the middle: equal mean
  // powers S = I, so the SINR budget is tx − 10·log10(N + S) − min_sinr and p follows it.
  RadioParams radio = radio_of(RadioModel::uma_av);
  const std::vector<BaseStation> st{{"a", StationType::ground, {-1000.0, 0.0, 25.0}, 20.0},
                                    {"b", StationType::ground, {1000.0, 0.0, 25.0}, 20.0}};
  const Eigen::Vector3d p(0.0, 0.0, 120.0);
  const LinkStats link = link_stats(st[0], p, radio);
  EXPECT_EQ(link.p_los, 1.0);
  const double s_mw = std::pow(10.0, (20.0 - link.pl_los_db) / 10.0);
  const double n_mw = std::pow(10.0, -9.4);
  EXPECT_NEAR(mean_received_power_mw(link, 20.0), s_mw, 1e-18);
  // SNR only: p with PL_max = 104.
  const LinkQuality snr_only = best_server(st, p, radio);
  EXPECT_NEAR(snr_only.p_covered, q_function((link.pl_los_db - 104.0) / link.sigma_los_db), 1e-12);
  EXPECT_EQ(snr_only.best_station, 0);  // tie: the lowest id
  EXPECT_NEAR(snr_only.sinr_db, 10.0 * std::log10(s_mw / (n_mw + s_mw)), 1e-9);
  // SINR ≥ −3 dB: PL_max = 20 − 10·log10(N + S) + 3, the binding one of the two budgets.
  radio.min_sinr_db = -3.0;
  const double pl_max = std::min(104.0, 20.0 - 10.0 * std::log10(n_mw + s_mw) + 3.0);
  EXPECT_LT(pl_max, 104.0);
  const LinkQuality q = best_server(st, p, radio);
  EXPECT_NEAR(q.p_covered, q_function((link.pl_los_db - pl_max) / link.sigma_los_db), 1e-12);
  const CoverageField field(st, radio);
  EXPECT_NEAR(field.best_coverage_probability(p), q.p_covered, 1e-12);
  EXPECT_EQ(field.covered(p), q.covered);
}

TEST(CoverageFieldModels, TiesGoToTheLowestId) {
  RadioParams radio = radio_of(RadioModel::uma_av);
  // Mirror-image stations, ids out of index order.
  const std::vector<BaseStation> st{{"z9", StationType::ground, {-500.0, 0.0, 25.0}, 20.0},
                                    {"a1", StationType::ground, {500.0, 0.0, 25.0}, 20.0}};
  EXPECT_EQ(best_server(st, {0.0, 0.0, 80.0}, radio).best_station, 1);
  EXPECT_EQ(best_server(st, {-100.0, 0.0, 80.0}, radio).best_station, 0);  // nearer wins
}

TEST(CoverageFieldModels, FreeSpaceWithAntennaUsesTheGain) {
  // Free space keeps deterministic coverage; an antenna adds its gain to the budget.
  RadioParams radio;  // free_space
  BaseStation s{"s", StationType::ground, {0.0, 0.0, 25.0}, 20.0};
  s.antenna = SectorAntenna{0.0, 10.0, 8};
  const std::vector<BaseStation> st{s};
  const CoverageField field(st, radio);
  EXPECT_FALSE(field.segment_in_one_ball({0, 100, 80}, {0, 200, 80}));  // no ball: sample
  for (double d = 100.0; d < 12000.0; d *= 1.1) {
    const Eigen::Vector3d p(0.0, d, 80.0);
    const double snr =
        20.0 + antenna_gain_dbi(s, p) - path_loss_db((p - s.position_m).norm(), 2e9) + 94.0;
    const LinkQuality q = best_server(st, p, radio);
    EXPECT_NEAR(q.snr_db, snr, 1e-9);
    if (std::abs(snr - 10.0) > 1e-9) {
      EXPECT_EQ(q.covered, snr >= 10.0);
      EXPECT_EQ(field.covered(p), snr >= 10.0) << d;
    }
    EXPECT_EQ(q.p_covered, q.covered ? 1.0 : 0.0);
  }
  // Behind the sector (φ = 180°) the element is 30 dB down: 20 − 22 − PL + 94 ≥ 10 only within
  // 10^((82 − 38.4706)/20) = 150 m slant (plus the array's gain there).
  EXPECT_FALSE(field.covered({0.0, -1500.0, 80.0}));
  EXPECT_TRUE(field.covered({0.0, 1500.0, 80.0}));
}

TEST(CoverageFieldModels, PaperPathUnchangedForFreeSpace) {
  // Isotropic free space: the eq. 1 balls, segment shortcut available, p 0/1.
  std::mt19937_64 rng(7);
  const auto stations = random_stations(rng, 20, 16000.0, false);
  const CoverageField field(stations, RadioParams{});
  EXPECT_TRUE(field.prunes());
  for (std::size_t i = 0; i < stations.size(); ++i) {
    EXPECT_NEAR(field.reach_m()[i], reach_bound_m(stations[i], RadioParams{}), 1e-3);
  }
  std::uniform_real_distribution<double> xy(0.0, 16000.0), z(0.0, 300.0);
  for (int k = 0; k < 2000; ++k) {
    const Eigen::Vector3d p(xy(rng), xy(rng), z(rng));
    const LinkQuality q = best_server(stations, p, RadioParams{});
    EXPECT_EQ(field.best_coverage_probability(p), q.covered ? 1.0 : 0.0);
    EXPECT_EQ(q.p_covered, q.covered ? 1.0 : 0.0);
  }
}

TEST(CoverageFieldModels, ThresholdValidated) {
  const std::vector<BaseStation> st{{"a", StationType::ground, {0.0, 0.0, 25.0}, 20.0}};
  EXPECT_THROW(CoverageField(st, radio_of(RadioModel::uma_av, 0.0)), std::invalid_argument);
  EXPECT_THROW(best_server(st, {1, 2, 3}, radio_of(RadioModel::umi_av, 1.01)),
               std::invalid_argument);
  // Free space ignores the threshold.
  EXPECT_NO_THROW(CoverageField(st, radio_of(RadioModel::free_space, 0.0)));
}
