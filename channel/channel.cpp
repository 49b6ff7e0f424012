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
  const double signal_mw =
      db_to_linear(received_power_dbm(stations[serving], p_W, radio.carrier_hz));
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
  q.covered =
      q.snr_db >= radio.min_snr_db && (!radio.min_sinr_db || q.sinr_db >= *radio.min_sinr_db);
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
  double max_reach_m = 0.0;
  for (double k : snr_gain_m2_) {
    reach2_m2_.push_back(k / min_snr_linear_);
    max_reach_m = std::max(max_reach_m, std::sqrt(reach2_m2_.back()));
  }
  // Buckets pay off from a few dozen stations; with SINR every station interferes: no pruning.
  constexpr std::size_t kBucketFrom = 16;
  constexpr int kMaxBucketsPerAxis = 1024;
  if (min_sinr_linear_ || stations_.size() < kBucketFrom || !std::isfinite(max_reach_m)) return;
  Eigen::Vector2d lo = positions_m_.front().head<2>(), hi = lo;
  for (const auto& p : positions_m_) {
    lo = lo.cwiseMin(p.head<2>());
    hi = hi.cwiseMax(p.head<2>());
  }
  const double pad_m = max_reach_m + 1.0;  // every ball lies inside [lo − pad, hi + pad]
  lo.array() -= pad_m;
  hi.array() += pad_m;
  const Eigen::Vector2d extent = hi - lo;
  bucket_m_ = std::max({max_reach_m, extent.maxCoeff() / kMaxBucketsPerAxis, 1.0});
  bucket_origin_m_ = lo;
  buckets_x_ = static_cast<int>(std::ceil(extent.x() / bucket_m_)) + 1;
  buckets_y_ = static_cast<int>(std::ceil(extent.y() / bucket_m_)) + 1;
  buckets_.assign(static_cast<std::size_t>(buckets_x_) * buckets_y_, {});
  for (std::size_t i = 0; i < positions_m_.size(); ++i) {
    // Conservative: the ball's horizontal extent, inflated by a metre (d is clamped at 1 m).
    const double r = std::sqrt(reach2_m2_[i]) * (1.0 + 1e-9) + 1.0;
    const Eigen::Vector2d c = positions_m_[i].head<2>() - bucket_origin_m_;
    const int x0 = std::max(0, static_cast<int>(std::floor((c.x() - r) / bucket_m_)));
    const int x1 = std::min(buckets_x_ - 1, static_cast<int>(std::floor((c.x() + r) / bucket_m_)));
    const int y0 = std::max(0, static_cast<int>(std::floor((c.y() - r) / bucket_m_)));
    const int y1 = std::min(buckets_y_ - 1, static_cast<int>(std::floor((c.y() + r) / bucket_m_)));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x)
        buckets_[static_cast<std::size_t>(y) * buckets_x_ + x].push_back(static_cast<int>(i));
  }
  use_buckets_ = true;
}

const std::vector<int>* CoverageField::bucket_of(const Eigen::Vector3d& p_W) const {
  const Eigen::Vector2d q = (p_W.head<2>() - bucket_origin_m_) / bucket_m_;
  if (!(q.x() >= 0.0) || !(q.y() >= 0.0) || q.x() >= buckets_x_ || q.y() >= buckets_y_) {
    return nullptr;  // outside every ball (or not finite)
  }
  return &buckets_[static_cast<std::size_t>(q.y()) * buckets_x_ + static_cast<std::size_t>(q.x())];
}

bool CoverageField::segment_in_one_ball(const Eigen::Vector3d& a_W,
                                        const Eigen::Vector3d& b_W) const {
  if (min_sinr_linear_ || stations_.empty()) return false;
  const auto inside_both = [&](std::size_t i) {
    const double r2 = reach2_m2_[i] * (1.0 - 1e-9);
    return (a_W - positions_m_[i]).squaredNorm() <= r2 &&
           (b_W - positions_m_[i]).squaredNorm() <= r2;
  };
  if (use_buckets_) {
    const std::vector<int>* bucket = bucket_of(a_W);
    if (!bucket) return false;
    for (int i : *bucket) {
      if (inside_both(static_cast<std::size_t>(i))) return true;
    }
    return false;
  }
  for (std::size_t i = 0; i < positions_m_.size(); ++i) {
    if (inside_both(i)) return true;
  }
  return false;
}

bool CoverageField::covered(const Eigen::Vector3d& p_W) const {
  if (stations_.empty()) return true;
  if (use_buckets_) {
    // SNR only: covered ⇔ max_i SNR_i ≥ S_min ⇔ some station's SNR ≥ S_min.
    const std::vector<int>* bucket = bucket_of(p_W);
    if (!bucket) return false;
    for (int i : *bucket) {
      const auto k = static_cast<std::size_t>(i);
      if (snr_gain_m2_[k] / std::max((p_W - positions_m_[k]).squaredNorm(), 1.0) >=
          min_snr_linear_) {
        return true;
      }
    }
    return false;
  }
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
