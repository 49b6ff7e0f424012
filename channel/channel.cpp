#include "channel/channel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace uavplan::channel {
namespace {

double db_to_linear(double db) { return std::pow(10.0, db / 10.0); }
double linear_to_db(double linear) {
  return linear > 0.0 ? 10.0 * std::log10(linear) : -std::numeric_limits<double>::infinity();
}

}  // namespace

const char* to_string(StationType type) {
  return type == StationType::ground ? "ground" : "aerial";
}

double path_loss_db(double distance_m, double carrier_hz) {
  const double d = std::max(distance_m, 1.0);
  return 20.0 * std::log10(d) + 20.0 * std::log10(carrier_hz) - 147.55;
}

double reference_gain_linear(double carrier_hz) {
  return db_to_linear(-path_loss_db(1.0, carrier_hz));
}

double received_power_dbm(const BaseStation& station, const Eigen::Vector3d& p_W,
                          double carrier_hz) {
  return station.tx_power_dbm - path_loss_db((p_W - station.position_m).norm(), carrier_hz);
}

double snr_db(const BaseStation& station, const Eigen::Vector3d& p_W, const RadioParams& radio) {
  return received_power_dbm(station, p_W, radio.carrier_hz) - radio.noise_dbm;
}

double sinr_db(std::span<const BaseStation> stations, std::size_t serving,
               const Eigen::Vector3d& p_W, const RadioParams& radio) {
  if (serving >= stations.size()) throw std::out_of_range("sinr_db: serving station index");
  double interference_mw = 0.0;
  for (std::size_t j = 0; j < stations.size(); ++j) {
    if (j != serving) {
      interference_mw += db_to_linear(received_power_dbm(stations[j], p_W, radio.carrier_hz));
    }
  }
  const double signal_mw = db_to_linear(received_power_dbm(stations[serving], p_W, radio.carrier_hz));
  return linear_to_db(signal_mw / (db_to_linear(radio.noise_dbm) + interference_mw));
}

double reference_snr_linear(const BaseStation& station, const RadioParams& radio) {
  return db_to_linear(station.tx_power_dbm) * reference_gain_linear(radio.carrier_hz) /
         db_to_linear(radio.noise_dbm);
}

std::optional<double> coverage_radius_m(const BaseStation& station, double altitude_m,
                                        const RadioParams& radio) {
  // Eq. 1: SNR(d) = γ0/d² ≥ S_min ⇔ d² ≤ γ0/S_min; horizontally R² = γ0/S_min − (H − H_G)².
  const double reach2_m2 = reference_snr_linear(station, radio) / db_to_linear(radio.min_snr_db);
  const double dh_m = altitude_m - station.position_m.z();
  const double r2 = reach2_m2 - dh_m * dh_m;
  if (r2 < 0.0) return std::nullopt;
  return std::sqrt(r2);
}

LinkQuality best_server(std::span<const BaseStation> stations, const Eigen::Vector3d& p_W,
                        const RadioParams& radio) {
  LinkQuality q;
  if (stations.empty()) {
    q.covered = true;
    return q;
  }
  for (std::size_t i = 0; i < stations.size(); ++i) {
    const double s = snr_db(stations[i], p_W, radio);
    if (s > q.snr_db) {
      q.snr_db = s;
      q.best_station = static_cast<int>(i);
    }
  }
  q.sinr_db = sinr_db(stations, static_cast<std::size_t>(q.best_station), p_W, radio);
  q.covered = q.snr_db >= radio.min_snr_db &&
              (!radio.min_sinr_db || q.sinr_db >= *radio.min_sinr_db);
  return q;
}

CoverageField::CoverageField(std::vector<BaseStation> stations, RadioParams radio)
    : stations_(std::move(stations)), radio_(radio) {
  positions_m_.reserve(stations_.size());
  snr_gain_m2_.reserve(stations_.size());
  for (const auto& s : stations_) {
    positions_m_.push_back(s.position_m);
    snr_gain_m2_.push_back(reference_snr_linear(s, radio_));
  }
  min_snr_linear_ = db_to_linear(radio_.min_snr_db);
  if (radio_.min_sinr_db) min_sinr_linear_ = db_to_linear(*radio_.min_sinr_db);
}

bool CoverageField::covered(const Eigen::Vector3d& p_W) const {
  if (stations_.empty()) return true;
  // SNR_i = K_i/d_i² (noise-normalised received power). Best server = largest SNR.
  double best = 0.0;
  double total = 0.0;
  for (std::size_t i = 0; i < positions_m_.size(); ++i) {
    const double snr = snr_gain_m2_[i] / std::max((p_W - positions_m_[i]).squaredNorm(), 1.0);
    best = std::max(best, snr);
    total += snr;
  }
  if (best < min_snr_linear_) return false;
  if (!min_sinr_linear_) return true;
  // SINR = S/(N + I) = snr_best / (1 + Σ_{j≠best} snr_j), everything normalised by N.
  return best / (1.0 + (total - best)) >= *min_sinr_linear_;
}

double CoverageField::best_snr_db(const Eigen::Vector3d& p_W) const {
  double best = 0.0;
  for (std::size_t i = 0; i < positions_m_.size(); ++i) {
    best = std::max(best, snr_gain_m2_[i] / std::max((p_W - positions_m_[i]).squaredNorm(), 1.0));
  }
  return linear_to_db(best);
}

void CoverageField::covered_batch(std::span<const Eigen::Vector3d> points,
                                  std::span<std::uint8_t> out) const {
  if (points.size() != out.size()) {
    throw std::invalid_argument("CoverageField::covered_batch: points and out differ in size");
  }
  for (std::size_t i = 0; i < points.size(); ++i) out[i] = covered(points[i]) ? 1 : 0;
}

}  // namespace uavplan::channel
