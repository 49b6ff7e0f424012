// The 3GPP sector antenna (TR 38.901 Table 7.3-1 element times a vertical λ/2 array with
// electrical downtilt) against hand-computed gains, its nulls, an explicit complex sum of the
// array factor, its symmetry and its geometry conventions (azimuth clockwise from north).
#include "channel/antenna.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <random>

#include "channel/channel.hpp"

using namespace uavplan::channel;

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

// |Σ_{n<N} exp(j·π·n·(cos θ − cos(90° + tilt)))|² / N in dB, summed term by term.
double array_gain_by_sum_db(int n, double theta_deg, double tilt_deg) {
  std::complex<double> sum = 0.0;
  const double step =
      std::numbers::pi * (std::cos(theta_deg * kDeg) - std::cos((90.0 + tilt_deg) * kDeg));
  for (int k = 0; k < n; ++k) sum += std::polar(1.0, step * k);
  return 10.0 * std::log10(std::norm(sum) / n);
}
}  // namespace

TEST(Antenna, ElementPatternHandValues) {
  EXPECT_DOUBLE_EQ(element_gain_dbi(90.0, 0.0), 8.0);            // boresight
  EXPECT_NEAR(element_gain_dbi(90.0, 65.0), 8.0 - 12.0, 1e-12);  // one beamwidth off: −12 dB
  EXPECT_NEAR(element_gain_dbi(155.0, 0.0), -4.0, 1e-12);
  EXPECT_NEAR(element_gain_dbi(90.0, 32.5), 8.0 - 3.0, 1e-12);  // half beamwidth: −3 dB
  EXPECT_NEAR(element_gain_dbi(155.0, 65.0), 8.0 - 24.0, 1e-12);
  EXPECT_NEAR(element_gain_dbi(90.0, 180.0), 8.0 - 30.0, 1e-12);   // A_H floored at 30 dB
  EXPECT_NEAR(element_gain_dbi(155.0, 100.0), 8.0 - 30.0, 1e-12);  // sum floored at 30 dB
  EXPECT_NEAR(element_gain_dbi(0.0, 0.0), 8.0 - 12.0 * std::pow(90.0 / 65.0, 2), 1e-12);
}

TEST(Antenna, ArrayGainAtTiltEqualsTenLogN) {
  for (int n : {2, 4, 8, 16}) {
    for (double tilt : {0.0, 6.0, 10.0}) {
      EXPECT_NEAR(array_gain_db(n, 90.0 + tilt, tilt), 10.0 * std::log10(n), 1e-12);
    }
  }
  EXPECT_EQ(array_gain_db(1, 37.0, 10.0), 0.0);
  EXPECT_THROW(array_gain_db(0, 90.0, 10.0), std::invalid_argument);
}

TEST(Antenna, BoresightGainOfTheSector) {
  // Steered 10° down, 8 elements, towards the azimuth: element 8 − 12·(10/65)² = 7.71598 dBi plus
  // 10·log10(8) = 9.03090 dB: 16.74688 dBi; the bound max_gain_dbi is 8 + 9.0309.
  const SectorAntenna a{30.0, 10.0, 8};
  const Eigen::Vector3d mast(0.0, 0.0, 25.0);
  const double r = 1000.0;
  const Eigen::Vector3d p(r * std::sin(30.0 * kDeg), r * std::cos(30.0 * kDeg),
                          25.0 - r * std::tan(10.0 * kDeg));
  EXPECT_NEAR(zenith_angle_deg(mast, p), 100.0, 1e-9);
  EXPECT_NEAR(relative_azimuth_deg(mast, p, 30.0), 0.0, 1e-9);
  EXPECT_NEAR(antenna_gain_dbi(a, mast, p), 16.74688, 1e-5);
  EXPECT_NEAR(max_gain_dbi(a), 17.03090, 1e-5);
}

TEST(Antenna, NullsOfTheArray) {
  // Nulls where ψ = π·(cos θ + sin tilt) = 2πk/N: with N = 8, tilt 10°, k = 1:
  // cos θ = 0.25 − sin 10° = 0.076352, θ = 85.621°: 10° above the main lobe's direction.
  const double theta = std::acos(0.25 - std::sin(10.0 * kDeg)) / kDeg;
  EXPECT_NEAR(theta, 85.6212, 1e-4);
  EXPECT_LT(array_gain_db(8, theta, 10.0), -60.0);
  // k = −1 lies below: cos θ = −0.25 − sin 10°.
  EXPECT_LT(array_gain_db(8, std::acos(-0.25 - std::sin(10.0 * kDeg)) / kDeg, 10.0), -60.0);
  // Two elements, no tilt: a null straight up (ψ = π).
  EXPECT_LT(array_gain_db(2, 0.0, 0.0), -200.0);
  // Total sector gain in the null is far below the isotropic 0 dBi even on the azimuth.
  const SectorAntenna a{0.0, 10.0, 8};
  const Eigen::Vector3d mast(0.0, 0.0, 25.0);
  const double d = 1000.0;
  const Eigen::Vector3d p(0.0, d, 25.0 + d / std::tan(theta * kDeg));
  EXPECT_NEAR(zenith_angle_deg(mast, p), theta, 1e-9);
  EXPECT_LT(antenna_gain_dbi(a, mast, p), -40.0);
  // Between the first null and the main lobe the gain is back up (first side lobe ≈ −13 dB
  // under the peak of the array for N = 8).
  const double side = array_gain_db(8, std::acos(0.375 - std::sin(10.0 * kDeg)) / kDeg, 10.0);
  EXPECT_NEAR(side, 10.0 * std::log10(8.0) - 12.8, 0.5);
}

TEST(Antenna, ClosedFormMatchesExplicitSum) {
  std::mt19937_64 rng(3890);
  std::uniform_real_distribution<double> theta(0.0, 180.0), tilt(-5.0, 20.0);
  std::uniform_int_distribution<int> count(1, 16);
  for (int k = 0; k < 5000; ++k) {
    const int n = count(rng);
    const double t = theta(rng), tl = tilt(rng);
    const double sum_db = array_gain_by_sum_db(n, t, tl);
    if (sum_db < -60.0) continue;  // next to a null both are rounding noise
    ASSERT_NEAR(array_gain_db(n, t, tl), sum_db, 1e-7) << "n=" << n << " θ=" << t << " tilt=" << tl;
  }
}

TEST(Antenna, GeometryConventions) {
  const Eigen::Vector3d mast(100.0, 200.0, 25.0);
  // Bearing clockwise from north: east is 90°, south 180°, west −90°.
  EXPECT_NEAR(relative_azimuth_deg(mast, {100.0, 300.0, 25.0}, 0.0), 0.0, 1e-12);
  EXPECT_NEAR(relative_azimuth_deg(mast, {200.0, 200.0, 25.0}, 0.0), 90.0, 1e-12);
  EXPECT_NEAR(relative_azimuth_deg(mast, {0.0, 200.0, 25.0}, 0.0), -90.0, 1e-12);
  EXPECT_NEAR(relative_azimuth_deg(mast, {100.0, 100.0, 25.0}, 0.0), 180.0, 1e-12);
  // Relative to the azimuth, wrapped to (−180°, 180°].
  EXPECT_NEAR(relative_azimuth_deg(mast, {200.0, 200.0, 25.0}, 90.0), 0.0, 1e-12);
  EXPECT_NEAR(relative_azimuth_deg(mast, {100.0, 300.0, 25.0}, 350.0), 10.0, 1e-9);
  EXPECT_NEAR(relative_azimuth_deg(mast, {100.0, 300.0, 25.0}, -170.0), 170.0, 1e-9);
  EXPECT_NEAR(relative_azimuth_deg(mast, {100.0, 100.0, 25.0}, 0.0), 180.0, 1e-12);
  EXPECT_NEAR(relative_azimuth_deg(mast, {100.0, 200.0, 90.0}, 45.0), 0.0, 1e-12);  // overhead
  // Zenith: level 90°, up 0°, down 180°, 45° up.
  EXPECT_NEAR(zenith_angle_deg(mast, {500.0, 200.0, 25.0}), 90.0, 1e-12);
  EXPECT_NEAR(zenith_angle_deg(mast, {100.0, 200.0, 80.0}), 0.0, 1e-12);
  EXPECT_NEAR(zenith_angle_deg(mast, {100.0, 200.0, 0.0}), 180.0, 1e-12);
  EXPECT_NEAR(zenith_angle_deg(mast, {150.0, 200.0, 75.0}), 45.0, 1e-12);
  EXPECT_DOUBLE_EQ(zenith_angle_deg(mast, mast), 90.0);
}

TEST(Antenna, SymmetricAboutBoresightAndBounded) {
  std::mt19937_64 rng(38901);
  std::uniform_real_distribution<double> az(0.0, 360.0), off(-180.0, 180.0), h(0.0, 400.0),
      range(10.0, 5000.0), tilt(0.0, 15.0);
  std::uniform_int_distribution<int> count(1, 12);
  const Eigen::Vector3d mast(0.0, 0.0, 25.0);
  for (int k = 0; k < 2000; ++k) {
    const SectorAntenna a{az(rng), tilt(rng), count(rng)};
    const double o = off(rng), r = range(rng), z = h(rng);
    const auto at = [&](double bearing_deg) {
      return Eigen::Vector3d(r * std::sin(bearing_deg * kDeg), r * std::cos(bearing_deg * kDeg), z);
    };
    const double g_plus = antenna_gain_dbi(a, mast, at(a.azimuth_deg + o));
    const double g_minus = antenna_gain_dbi(a, mast, at(a.azimuth_deg - o));
    ASSERT_NEAR(g_plus, g_minus, 1e-6);  // mirror image across the boresight plane
    ASSERT_LE(g_plus, max_gain_dbi(a) + 1e-9);
    // Off the azimuth the element pattern only loses.
    ASSERT_LE(g_plus, antenna_gain_dbi(a, mast, at(a.azimuth_deg)) + 1e-9);
  }
}

TEST(Antenna, StationGainAndIsotropicDefault) {
  BaseStation s{"s", StationType::ground, {0.0, 0.0, 25.0}, 20.0};
  EXPECT_EQ(antenna_gain_dbi(s, {300.0, 400.0, 80.0}), 0.0);
  s.antenna = SectorAntenna{0.0, 10.0, 8};
  const Eigen::Vector3d p(0.0, 1000.0, 80.0);
  // θ = atan2(1000, 55) = 86.8520°: element 8 − 12·(3.148/65)² = 7.97186; array:
  // ψ = π·(cos 86.852° + sin 10°) = π·0.228568; sin²(4ψ)/sin²(ψ/2) / 8.
  const double theta = std::atan2(1000.0, 55.0) / kDeg;
  const double psi = std::numbers::pi * (std::cos(theta * kDeg) + std::sin(10.0 * kDeg));
  const double af = std::pow(std::sin(4.0 * psi) / std::sin(psi / 2.0), 2) / 8.0;
  const double expected = 8.0 - 12.0 * std::pow((theta - 90.0) / 65.0, 2) + 10.0 * std::log10(af);
  EXPECT_NEAR(antenna_gain_dbi(s, p), expected, 1e-9);
  // The free-space received power includes it.
  EXPECT_NEAR(received_power_dbm(s, p, 2e9),
              20.0 - path_loss_db((p - s.position_m).norm(), 2e9) + expected, 1e-9);
}
