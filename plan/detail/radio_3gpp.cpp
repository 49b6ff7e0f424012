#include "plan/detail/radio_3gpp.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <vector>

namespace uavplan::plan::detail {
namespace {

using channel::RadioModel;

constexpr double kPi = std::numbers::pi;

// The UAV height every h-dependent term of the AV rows uses (SPEC: below the rows, the lowest
// height; above 300 m, 300 m).
double row_height_m(RadioModel model, double h_m) {
  switch (model) {
    case RadioModel::uma_av:
    case RadioModel::umi_av:
      return std::clamp(h_m, 22.5, 300.0);
    case RadioModel::rma_av:
      return std::clamp(h_m, 10.0, 300.0);
    case RadioModel::free_space:
      break;
  }
  return h_m;
}

// Paper eq. 2 with f in Hz, d clamped at 1 m.
double eq2_db(double d_m, double carrier_hz) {
  return 20.0 * std::log10(std::max(d_m, 1.0)) + 20.0 * std::log10(carrier_hz) - 147.55;
}

// P(X > x) for X ~ N(0, 1).
double gaussian_tail(double x) { return 0.5 * (1.0 - std::erf(x / std::sqrt(2.0))); }

// P(loss + shadowing ≤ budget); without shadowing a step.
double within(double loss_db, double sigma_db, double budget_db) {
  if (sigma_db == 0.0) return loss_db <= budget_db ? 1.0 : 0.0;
  return gaussian_tail((loss_db - budget_db) / sigma_db);
}

}  // namespace

double aerial_los_probability(RadioModel model, double d2d_m, double h_m) {
  const double h = row_height_m(model, h_m);
  double d1_m = 0.0, p1_m = 0.0;
  switch (model) {
    case RadioModel::free_space:
      return 1.0;
    case RadioModel::uma_av:  // Table B-1, UMa-AV
      if (h > 100.0) return 1.0;
      d1_m = std::max(460.0 * std::log10(h) - 700.0, 18.0);
      p1_m = 4300.0 * std::log10(h) - 3800.0;
      break;
    case RadioModel::umi_av:  // Table B-1, UMi-AV
      d1_m = std::max(294.05 * std::log10(h) - 432.94, 18.0);
      p1_m = 233.98 * std::log10(h) - 0.95;
      break;
    case RadioModel::rma_av:  // Table B-1, RMa-AV
      if (h > 40.0) return 1.0;
      d1_m = std::max(1350.8 * std::log10(h) - 1602.0, 18.0);
      p1_m = std::max(15021.0 * std::log10(h) - 16053.0, 1000.0);
      break;
  }
  if (d2d_m <= d1_m) return 1.0;
  // d1/d + e^(−d/p1)·(1 − d1/d), rearranged: the NLoS share is (1 − d1/d)·(1 − e^(−d/p1)).
  return 1.0 - (1.0 - d1_m / d2d_m) * (1.0 - std::exp(-d2d_m / p1_m));
}

double aerial_path_loss_db(RadioModel model, bool los, double d3d_m, double h_m,
                           double carrier_hz) {
  if (model == RadioModel::free_space) return eq2_db(d3d_m, carrier_hz);
  const double h = row_height_m(model, h_m);
  const double f = carrier_hz * 1e-9;  // GHz inside the TR's formulas
  const double ld = std::log10(std::max(d3d_m, 1.0));
  switch (model) {
    case RadioModel::uma_av: {  // Table B-2, UMa-AV
      if (los) return 28.0 + 22.0 * ld + 20.0 * std::log10(f);
      return -17.5 + (46.0 - 7.0 * std::log10(h)) * ld + 20.0 * std::log10(40.0 * kPi * f / 3.0);
    }
    case RadioModel::umi_av: {  // Table B-2, UMi-AV; PL_FS is free space, i.e. eq. 2
      const double los_db =
          std::max(eq2_db(d3d_m, carrier_hz),
                   30.9 + (22.25 - 0.5 * std::log10(h)) * ld + 20.0 * std::log10(f));
      if (los) return los_db;
      return std::max(los_db, 32.4 + (43.2 - 7.6 * std::log10(h)) * ld + 20.0 * std::log10(f));
    }
    case RadioModel::rma_av: {  // Table B-2, RMa-AV
      const double los_db =
          std::max(23.9 - 1.8 * std::log10(h), 20.0) * ld + 20.0 * std::log10(40.0 * kPi * f / 3.0);
      if (los) return los_db;
      return std::max(los_db, -12.0 + (35.0 - 5.3 * std::log10(h)) * ld +
                                  20.0 * std::log10(40.0 * kPi * f / 3.0));
    }
    case RadioModel::free_space:
      break;
  }
  return eq2_db(d3d_m, carrier_hz);
}

double aerial_shadow_sigma_db(RadioModel model, bool los, double h_m) {
  const double h = row_height_m(model, h_m);
  switch (model) {  // Table B-3
    case RadioModel::uma_av:
      return los ? 4.64 * std::exp(-0.0066 * h) : 6.0;
    case RadioModel::umi_av:
      return los ? std::max(5.0 * std::exp(-0.01 * h), 2.0) : 8.0;
    case RadioModel::rma_av:
      return los ? 4.2 * std::exp(-0.0046 * h) : 6.0;
    case RadioModel::free_space:
      break;
  }
  return 0.0;
}

double sector_gain_dbi(const channel::SectorAntenna& antenna, const Eigen::Vector3d& station_m,
                       const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d v = p_W - station_m;
  const double range_m = v.norm();
  // cos θ of the zenith angle; level when the point sits on the antenna.
  const double cos_theta = range_m > 0.0 ? std::clamp(v.z() / range_m, -1.0, 1.0) : 0.0;
  const double theta_deg = std::acos(cos_theta) * 180.0 / kPi;
  // Signed angle from the boresight's horizontal direction to the point's, clockwise positive
  // (x east, y north): φ = atan2(b × v with the clockwise sign, b · v).
  const double az = antenna.azimuth_deg * kPi / 180.0;
  const Eigen::Vector2d b(std::sin(az), std::cos(az));
  double phi_deg = 0.0;
  if (v.x() != 0.0 || v.y() != 0.0) {
    phi_deg =
        std::atan2(b.y() * v.x() - b.x() * v.y(), b.x() * v.x() + b.y() * v.y()) * 180.0 / kPi;
  }
  const double a_v = -std::min(12.0 * std::pow((theta_deg - 90.0) / 65.0, 2), 30.0);
  const double a_h = -std::min(12.0 * std::pow(phi_deg / 65.0, 2), 30.0);
  double gain_db = 8.0 - std::min(-(a_v + a_h), 30.0);
  if (antenna.elements > 1) {
    const double steer = std::cos((90.0 + antenna.downtilt_deg) * kPi / 180.0);
    std::complex<double> sum = 0.0;
    for (int n = 0; n < antenna.elements; ++n)
      sum += std::polar(1.0, kPi * n * (cos_theta - steer));
    const double power = std::norm(sum) / antenna.elements;
    gain_db += power > 0.0 ? 10.0 * std::log10(power) : -std::numeric_limits<double>::infinity();
  }
  return gain_db;
}

RadioLink radio_link_at(std::span<const channel::BaseStation> stations,
                        const channel::RadioParams& radio, const Eigen::Vector3d& p_W,
                        double tol_db) {
  RadioLink out;
  if (stations.empty()) return out;
  struct Eval {
    double p_los, pl_los_db, pl_nlos_db, gain_db, mean_mw;
  };
  std::vector<Eval> ev;
  ev.reserve(stations.size());
  const double h = p_W.z();
  for (const channel::BaseStation& s : stations) {
    const Eigen::Vector3d v = p_W - s.position_m;
    Eval e{};
    e.p_los = aerial_los_probability(radio.model, std::sqrt(v.x() * v.x() + v.y() * v.y()), h);
    e.pl_los_db = aerial_path_loss_db(radio.model, true, v.norm(), h, radio.carrier_hz);
    e.pl_nlos_db = aerial_path_loss_db(radio.model, false, v.norm(), h, radio.carrier_hz);
    e.gain_db = s.antenna ? sector_gain_dbi(*s.antenna, s.position_m, p_W) : 0.0;
    const double eirp = s.tx_power_dbm + e.gain_db;
    e.mean_mw = e.p_los * std::pow(10.0, (eirp - e.pl_los_db) / 10.0) +
                (1.0 - e.p_los) * std::pow(10.0, (eirp - e.pl_nlos_db) / 10.0);
    ev.push_back(e);
  }
  // Interference of station i: the others' mean powers, as prefix + suffix sums.
  const std::size_t n = stations.size();
  std::vector<double> before(n + 1, 0.0), after(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) before[i + 1] = before[i] + ev[i].mean_mw;
  for (std::size_t i = n; i-- > 0;) after[i] = after[i + 1] + ev[i].mean_mw;
  const double noise_mw = std::pow(10.0, radio.noise_dbm / 10.0);
  const double sigma_los = aerial_shadow_sigma_db(radio.model, true, h);
  const double sigma_nlos = aerial_shadow_sigma_db(radio.model, false, h);
  double best_p = -1.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eval& e = ev[i];
    const double eirp = stations[i].tx_power_dbm + e.gain_db;
    double budget_db = eirp - radio.noise_dbm - radio.min_snr_db;
    if (radio.min_sinr_db) {
      const double interference_mw = before[i] + after[i + 1];
      budget_db = std::min(
          budget_db, eirp - 10.0 * std::log10(noise_mw + interference_mw) - *radio.min_sinr_db);
    }
    budget_db += tol_db;
    const double p =
        e.p_los * within(e.pl_los_db, sigma_los, budget_db) +
        (e.p_los < 1.0 ? (1.0 - e.p_los) * within(e.pl_nlos_db, sigma_nlos, budget_db) : 0.0);
    const bool better =
        p > best_p ||
        (p == best_p && stations[i].id < stations[static_cast<std::size_t>(out.best)].id);
    if (better) {
      best_p = p;
      out.best = static_cast<int>(i);
    }
  }
  const Eval& b = ev[static_cast<std::size_t>(out.best)];
  out.p_covered = best_p;
  out.covered = radio.model == RadioModel::free_space ? best_p == 1.0
                                                      : best_p >= radio.min_coverage_probability;
  out.p_los = b.p_los;
  out.pl_los_db = b.pl_los_db;
  out.pl_nlos_db = b.pl_nlos_db;
  out.gain_db = b.gain_db;
  return out;
}

}  // namespace uavplan::plan::detail
