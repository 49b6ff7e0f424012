// The verifier's own TR 36.777 / TR 38.901 implementation (plan/detail/radio_3gpp.hpp) against
// hand values and against channel/ on seeded random links, stations and points.
#include "plan/detail/radio_3gpp.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "channel/channel.hpp"
#include "plan/detail/models.hpp"

namespace uavplan::plan::detail {
namespace {

using channel::RadioModel;

const std::vector<RadioModel> kModels = {RadioModel::free_space, RadioModel::uma_av,
                                         RadioModel::umi_av, RadioModel::rma_av};

TEST(VerifyRadio3gpp, HandValues) {
  // UMa-AV, h = 80 m, d_2D = 1000 m, BS 25 m, 2 GHz (docs/radio.md): P_LoS 0.8318, PL_LoS
  // 100.035, PL_NLoS 119.019, σ_LoS 2.7366.
  const double d3 = std::sqrt(1000.0 * 1000.0 + 55.0 * 55.0);
  EXPECT_NEAR(aerial_los_probability(RadioModel::uma_av, 1000.0, 80.0), 0.831797, 1e-6);
  EXPECT_NEAR(aerial_path_loss_db(RadioModel::uma_av, true, d3, 80.0, 2e9), 100.0350, 1e-4);
  EXPECT_NEAR(aerial_path_loss_db(RadioModel::uma_av, false, d3, 80.0, 2e9), 119.0189, 1e-4);
  EXPECT_NEAR(aerial_shadow_sigma_db(RadioModel::uma_av, true, 80.0), 2.7366, 1e-4);
  // RMa-AV at 30 m, 1 km, BS 35 m: 0.908744, 102.1860, 107.9763; UMi-AV 300 m, 1 km, BS 10 m:
  // 0.420591, 100.3233, 111.9696, σ_NLoS 8.
  const double d_rma = std::sqrt(1000.0 * 1000.0 + 25.0);
  EXPECT_NEAR(aerial_los_probability(RadioModel::rma_av, 1000.0, 30.0), 0.908744, 1e-6);
  EXPECT_NEAR(aerial_path_loss_db(RadioModel::rma_av, true, d_rma, 30.0, 2e9), 102.1860, 1e-4);
  EXPECT_NEAR(aerial_path_loss_db(RadioModel::rma_av, false, d_rma, 30.0, 2e9), 107.9763, 1e-4);
  const double d_umi = std::sqrt(1000.0 * 1000.0 + 290.0 * 290.0);
  EXPECT_NEAR(aerial_los_probability(RadioModel::umi_av, 1000.0, 300.0), 0.420591, 1e-6);
  EXPECT_NEAR(aerial_path_loss_db(RadioModel::umi_av, true, d_umi, 300.0, 2e9), 100.3233, 1e-4);
  EXPECT_NEAR(aerial_path_loss_db(RadioModel::umi_av, false, d_umi, 300.0, 2e9), 111.9696, 1e-4);
  EXPECT_EQ(aerial_shadow_sigma_db(RadioModel::umi_av, false, 300.0), 8.0);
  // Sector at boresight: 8 − 12·(10/65)² + 10·log10(8) = 16.74688 dBi.
  const channel::SectorAntenna a{0.0, 10.0, 8};
  const Eigen::Vector3d mast(0, 0, 25);
  EXPECT_NEAR(sector_gain_dbi(
                  a, mast, {0.0, 1000.0, 25.0 - 1000.0 * std::tan(10.0 * std::numbers::pi / 180)}),
              16.74688, 1e-5);
  EXPECT_TRUE(radio_link_at({}, channel::RadioParams{}, {1, 2, 3}).covered);
}

TEST(VerifyRadio3gpp, ModelsMatchChannel) {
  std::mt19937_64 rng(777);
  std::uniform_real_distribution<double> d(0.0, 8000.0), h(-10.0, 500.0), f(0.7e9, 6e9);
  for (RadioModel m : kModels) {
    for (int k = 0; k < 5000; ++k) {
      const double d2 = d(rng), hh = h(rng), fc = f(rng), d3 = std::hypot(d2, hh - 25.0);
      SCOPED_TRACE(testing::Message()
                   << channel::to_string(m) << " d2=" << d2 << " h=" << hh << " f=" << fc);
      ASSERT_NEAR(aerial_los_probability(m, d2, hh), channel::los_probability(m, d2, hh), 1e-12);
      ASSERT_NEAR(aerial_path_loss_db(m, true, d3, hh, fc),
                  channel::path_loss_los_db(m, d3, hh, fc), 1e-9);
      ASSERT_NEAR(aerial_path_loss_db(m, false, d3, hh, fc),
                  channel::path_loss_nlos_db(m, d3, hh, fc), 1e-9);
      ASSERT_NEAR(aerial_shadow_sigma_db(m, true, hh), channel::shadow_fading_los_db(m, hh), 1e-12);
      ASSERT_NEAR(aerial_shadow_sigma_db(m, false, hh), channel::shadow_fading_nlos_db(m, hh),
                  1e-12);
    }
  }
}

TEST(VerifyRadio3gpp, AntennaMatchesChannel) {
  std::mt19937_64 rng(38901);
  std::uniform_real_distribution<double> xy(-3000.0, 3000.0), z(0.0, 400.0), az(-360.0, 720.0),
      tilt(-10.0, 20.0);
  std::uniform_int_distribution<int> n(1, 16);
  int deep = 0;
  for (int k = 0; k < 20000; ++k) {
    const channel::SectorAntenna a{az(rng), tilt(rng), n(rng)};
    const Eigen::Vector3d mast(xy(rng), xy(rng), 25.0);
    // Every 50th point right above the mast (relative azimuth 0 by convention in both).
    const Eigen::Vector3d p = k % 50 == 0 ? Eigen::Vector3d(mast.x(), mast.y(), z(rng))
                                          : Eigen::Vector3d(xy(rng), xy(rng), z(rng));
    const double mine = sector_gain_dbi(a, mast, p);
    const double ref = channel::antenna_gain_dbi(a, mast, p);
    if (ref < -60.0) {  // next to a null: both deep, the dB values are rounding noise
      ASSERT_LT(mine, -50.0);
      ++deep;
      continue;
    }
    ASSERT_NEAR(mine, ref, 1e-7) << "az " << a.azimuth_deg << " tilt " << a.downtilt_deg << " n "
                                 << a.elements << " p " << p.transpose();
  }
  EXPECT_LT(deep, 200);
}

TEST(VerifyRadio3gpp, CoverageMatchesChannelBestServer) {
  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> xy(0.0, 5000.0), z(0.0, 350.0), power(5.0, 35.0),
      snr(0.0, 15.0), sinr(-6.0, 6.0), az(0.0, 360.0), tilt(0.0, 12.0), tau(0.5, 0.99);
  std::uniform_int_distribution<int> count(1, 8), coin(0, 1), elements(1, 10);
  int checked = 0, covered = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<channel::BaseStation> stations;
    const int n = count(rng);
    for (int i = 0; i < n; ++i) {
      channel::BaseStation s{std::string("s").append(std::to_string(n - i)),
                             channel::StationType::ground,
                             {xy(rng), xy(rng), 25.0},
                             power(rng)};
      if (coin(rng)) s.antenna = channel::SectorAntenna{az(rng), tilt(rng), elements(rng)};
      stations.push_back(s);
    }
    channel::RadioParams radio;
    radio.model = kModels[static_cast<std::size_t>(trial) % kModels.size()];
    radio.min_snr_db = snr(rng);
    radio.min_coverage_probability = tau(rng);
    if (coin(rng)) radio.min_sinr_db = sinr(rng);
    for (int k = 0; k < 40; ++k) {
      const Eigen::Vector3d p(xy(rng), xy(rng), z(rng));
      const RadioLink mine = radio_link_at(stations, radio, p);
      const channel::LinkQuality ref = channel::best_server(stations, p, radio);
      SCOPED_TRACE(testing::Message() << "trial " << trial << " point " << k << " model "
                                      << channel::to_string(radio.model));
      if (radio.model == RadioModel::free_space) {
        // Free space: same verdict (p is 0/1; the verifier's best is by p, channel's by SNR).
        ASSERT_EQ(mine.covered, ref.covered);
        ASSERT_EQ(mine.p_covered, ref.p_covered);
      } else {
        ASSERT_NEAR(mine.p_covered, ref.p_covered, 1e-9);
        if (std::abs(ref.p_covered - radio.min_coverage_probability) > 1e-9) {
          ASSERT_EQ(mine.covered, ref.covered);
        }
        const channel::LinkStats link =
            channel::link_stats(stations[static_cast<std::size_t>(ref.best_station)], p, radio);
        if (mine.best == ref.best_station) {
          ASSERT_NEAR(mine.p_los, link.p_los, 1e-12);
          ASSERT_NEAR(mine.pl_los_db, link.pl_los_db, 1e-9);
          ASSERT_NEAR(mine.pl_nlos_db, link.pl_nlos_db, 1e-9);
        }
      }
      ++checked;
      covered += mine.covered ? 1 : 0;
    }
  }
  EXPECT_GT(covered, checked / 10);
  EXPECT_LT(covered, checked - checked / 10);
}

TEST(VerifyRadio3gpp, FreeSpaceIsotropicMatchesLinkAt) {
  // With the paper's model and no antennas the new rule is the old one, tolerance included.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> xy(0.0, 4000.0), z(0.0, 300.0), power(0.0, 40.0);
  for (int trial = 0; trial < 100; ++trial) {
    std::vector<channel::BaseStation> stations;
    for (int i = 0; i < 4; ++i) {
      stations.push_back({std::string("s").append(std::to_string(i)),
                          channel::StationType::ground,
                          {xy(rng), xy(rng), z(rng)},
                          power(rng)});
    }
    channel::RadioParams radio;
    if (trial % 2) radio.min_sinr_db = 0.0;
    for (int k = 0; k < 50; ++k) {
      const Eigen::Vector3d p(xy(rng), xy(rng), z(rng));
      for (double tol : {0.0, 0.5}) {
        const Link old_rule = link_at(stations, radio, p, tol);
        const RadioLink new_rule = radio_link_at(stations, radio, p, tol);
        const double margin = std::min(
            std::abs(old_rule.snr_db - radio.min_snr_db + tol),
            radio.min_sinr_db ? std::abs(old_rule.sinr_db - *radio.min_sinr_db + tol) : 1e9);
        if (margin > 1e-9) {
          ASSERT_EQ(new_rule.covered, old_rule.covered);
        }
      }
    }
  }
}

}  // namespace
}  // namespace uavplan::plan::detail
