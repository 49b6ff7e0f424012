#include "channel/channel.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>

namespace uavplan::channel {
namespace {

double db_to_linear(double db) { return std::pow(10.0, db / 10.0); }
double linear_to_db(double linear) {
  return linear > 0.0 ? 10.0 * std::log10(linear) : -std::numeric_limits<double>::infinity();
}

void check_threshold(const RadioParams& radio) {
  const double tau = radio.min_coverage_probability;
  if (radio.model != RadioModel::free_space && !(tau > 0.0 && tau <= 1.0)) {
    throw std::invalid_argument("radio: min_coverage_probability must be in (0, 1]");
  }
}

// The p a point needs: min_coverage_probability for the 3GPP models; free space's p is exactly 0
// or 1, so any threshold in (0, 1] gives the same verdict (½ keeps it independent of the field).
double threshold_of(const RadioParams& radio) {
  return radio.model == RadioModel::free_space ? 0.5 : radio.min_coverage_probability;
}

// A point z with Q(x) ≤ τ·(1 − 1e-9) for every x ≥ z (Q falls monotonically), by bisection on the
// same q_function the queries use. The 1e-9 keeps a convex combination of such terms, computed in
// floating point, strictly below τ.
double q_threshold(double tau) {
  const double target = tau * (1.0 - 1e-9);
  double lo = -40.0, hi = 40.0;  // Q(−40) = 1 > target, Q(40) = 0 ≤ target
  for (int k = 0; k < 200 && hi - lo > 1e-12; ++k) {
    const double mid = 0.5 * (lo + hi);
    (q_function(mid) <= target ? hi : lo) = mid;
  }
  return hi;
}

// Station i's p with the SINR requirement: PL_max = min(SNR budget, SINR budget), the SINR budget
// counting the other stations' mean powers (total_mw − own) as interference.
double sinr_probability(const BaseStation& station, const LinkStats& link, double own_mw,
                        double total_mw, double noise_mw, const RadioParams& radio) {
  double pl_max_db = max_path_loss_db(station, link.gain_db, radio);
  if (radio.min_sinr_db) {
    const double interference_mw = std::max(total_mw - own_mw, 0.0);
    pl_max_db =
        std::min(pl_max_db, station.tx_power_dbm + link.gain_db -
                                10.0 * std::log10(noise_mw + interference_mw) - *radio.min_sinr_db);
  }
  return coverage_probability(link, pl_max_db);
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

double antenna_gain_dbi(const BaseStation& station, const Eigen::Vector3d& p_W) {
  return station.antenna ? antenna_gain_dbi(*station.antenna, station.position_m, p_W) : 0.0;
}

double received_power_dbm(const BaseStation& station, const Eigen::Vector3d& p_W,
                          double carrier_hz) {
  const double rx_dbm =
      station.tx_power_dbm - path_loss_db((p_W - station.position_m).norm(), carrier_hz);
  return station.antenna ? rx_dbm + antenna_gain_dbi(station, p_W) : rx_dbm;
}

namespace {

// link_stats in two steps, so that a query can drop a station after the cheap one: distances,
// both losses (one logarithm) and σ ...
LinkStats link_losses(const BaseStation& station, const Eigen::Vector3d& p_W,
                      const AerialChannel& channel) {
  const Eigen::Vector3d d = p_W - station.position_m;
  LinkStats link;
  link.d2d_m = std::sqrt(d.x() * d.x() + d.y() * d.y());
  link.d3d_m = d.norm();
  const AerialChannel::PathLosses pl = channel.path_losses_db(link.d3d_m);
  link.pl_los_db = pl.los_db;
  link.pl_nlos_db = pl.nlos_db;
  link.sigma_los_db = channel.sigma_los_db();
  link.sigma_nlos_db = channel.sigma_nlos_db();
  return link;
}

// ... then the LoS probability and the antenna gain.
void finish_link(LinkStats& link, const BaseStation& station, const Eigen::Vector3d& p_W,
                 const AerialChannel& channel) {
  link.p_los = channel.los_probability(link.d2d_m);
  link.gain_db = antenna_gain_dbi(station, p_W);
}

// True when p < τ whatever P_LoS is: each state's loss exceeds budget_db + σ·z, z the point
// where Q falls below τ (q_threshold), so each term is below τ and so is their convex
// combination (the reach bound's argument at the actual distance and height). With σ = 0 (free
// space) the terms are steps and z does not matter.
bool out_of_reach(const LinkStats& link, double budget_db, double z) {
  return link.pl_los_db > budget_db + link.sigma_los_db * z &&
         link.pl_nlos_db > budget_db + link.sigma_nlos_db * z;
}

}  // namespace

LinkStats link_stats(const BaseStation& station, const Eigen::Vector3d& p_W,
                     const AerialChannel& channel) {
  LinkStats link = link_losses(station, p_W, channel);
  finish_link(link, station, p_W, channel);
  return link;
}

LinkStats link_stats(const BaseStation& station, const Eigen::Vector3d& p_W,
                     const RadioParams& radio) {
  return link_stats(station, p_W, AerialChannel(radio.model, p_W.z(), radio.carrier_hz));
}

double max_path_loss_db(const BaseStation& station, double gain_db, const RadioParams& radio) {
  return station.tx_power_dbm + gain_db - radio.noise_dbm - radio.min_snr_db;
}

double coverage_probability(const BaseStation& station, const Eigen::Vector3d& p_W,
                            const RadioParams& radio) {
  const LinkStats link = link_stats(station, p_W, radio);
  return coverage_probability(link, max_path_loss_db(station, link.gain_db, radio));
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
    q.p_covered = 1.0;
    return q;
  }
  if (radio.model != RadioModel::free_space) {
    check_threshold(radio);
    const AerialChannel channel(radio.model, p_W.z(), radio.carrier_hz);
    std::vector<LinkStats> links;
    std::vector<double> mean_mw;
    links.reserve(stations.size());
    mean_mw.reserve(stations.size());
    double total_mw = 0.0;
    for (const BaseStation& s : stations) {
      links.push_back(link_stats(s, p_W, channel));
      mean_mw.push_back(mean_received_power_mw(links.back(), s.tx_power_dbm));
      total_mw += mean_mw.back();
    }
    const double noise_mw = db_to_linear(radio.noise_dbm);
    double best_p = -1.0;
    std::size_t best = 0;
    for (std::size_t i = 0; i < stations.size(); ++i) {
      const double p =
          sinr_probability(stations[i], links[i], mean_mw[i], total_mw, noise_mw, radio);
      if (p > best_p || (p == best_p && stations[i].id < stations[best].id)) {
        best_p = p;
        best = i;
      }
    }
    q.best_station = static_cast<int>(best);
    q.p_covered = best_p;
    q.covered = best_p >= radio.min_coverage_probability;
    q.snr_db = linear_to_db(mean_mw[best] / noise_mw);
    q.sinr_db = linear_to_db(mean_mw[best] / (noise_mw + std::max(total_mw - mean_mw[best], 0.0)));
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
  q.p_covered = q.covered ? 1.0 : 0.0;
  return q;
}

double reach_bound_m(const BaseStation& station, const RadioParams& radio) {
  check_threshold(radio);
  // The largest loss any direction allows: antenna gain at its bound (plus rounding slack).
  const double gain_db = station.antenna ? max_gain_dbi(*station.antenna) + 1e-9 : 0.0;
  double target_db = max_path_loss_db(station, gain_db, radio);
  std::function<double(double)> min_loss_db;
  if (radio.model == RadioModel::free_space) {
    min_loss_db = [&](double d_m) { return path_loss_db(d_m, radio.carrier_hz); };
  } else {
    // σ over the height range: σ_LoS falls with h (exp(−c·h), floored), σ_NLoS is constant, so
    // the extremes sit at the two ends of the range.
    const HeightRange range = height_range(radio.model);
    const AerialChannel low(radio.model, range.lo_m, radio.carrier_hz);
    const AerialChannel top(radio.model, range.hi_m, radio.carrier_hz);
    const double sigma_lo = std::min(
        {low.sigma_los_db(), top.sigma_los_db(), low.sigma_nlos_db(), top.sigma_nlos_db()});
    const double sigma_hi = std::max(
        {low.sigma_los_db(), top.sigma_los_db(), low.sigma_nlos_db(), top.sigma_nlos_db()});
    // Q((PL − PL_max)/σ) < τ ⇔ PL > PL_max + σ·z; the worst σ is the smallest when z < 0.
    const double z = q_threshold(radio.min_coverage_probability);
    target_db += z < 0.0 ? sigma_lo * z : sigma_hi * z;
    min_loss_db = [top](double d_m) {
      const AerialChannel::PathLosses pl = top.path_losses_db(d_m);
      return std::min(pl.los_db, pl.nlos_db);
    };
  }
  target_db += 1e-9;  // rounding of the losses
  // min_loss_db is non-decreasing in d (positive slopes in log10 d, d clamped at 1 m) and d_3D ≥
  // d_2D: once it exceeds the target at R, it does for every d_2D ≥ R.
  const auto beyond = [&](double d_m) { return min_loss_db(d_m) > target_db; };
  if (beyond(1.0)) return 0.0;
  double hi = 2.0;
  while (!beyond(hi)) {
    hi *= 2.0;
    if (hi > 1e12) return std::numeric_limits<double>::infinity();
  }
  double lo = hi / 2.0;
  for (int k = 0; k < 200 && hi - lo > 1e-9 * hi; ++k) {
    const double mid = 0.5 * (lo + hi);
    (beyond(mid) ? hi : lo) = mid;
  }
  return hi;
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
    reach_m_.push_back(std::sqrt(reach2_m2_.back()));
  }
  paper_ = radio_.model == RadioModel::free_space &&
           std::none_of(stations_.begin(), stations_.end(),
                        [](const BaseStation& s) { return s.antenna.has_value(); });
  if (!paper_) {
    // A station's reach is where its p can still reach the threshold (reach_bound_m): outside
    // it p < threshold at every height, so the bucket lists below stay exact.
    check_threshold(radio_);
    noise_mw_ = db_to_linear(radio_.noise_dbm);
    z_threshold_ =
        radio_.model == RadioModel::free_space ? 0.0 : q_threshold(radio_.min_coverage_probability);
    max_reach_m = 0.0;
    for (std::size_t i = 0; i < stations_.size(); ++i) {
      const BaseStation& s = stations_[i];
      max_budget_db_.push_back(
          max_path_loss_db(s, s.antenna ? max_gain_dbi(*s.antenna) + 1e-9 : 0.0, radio_));
      reach_m_[i] = reach_bound_m(stations_[i], radio_);
      max_reach_m = std::max(max_reach_m, reach_m_[i]);
    }
  }
  build_position_grid();
  // Buckets pay off from a few dozen stations; with SINR every station interferes: no pruning.
  constexpr std::size_t kBucketFrom = 16;
  constexpr int kMaxBucketsPerAxis = 1024;
  if (min_sinr_linear_ || stations_.size() < kBucketFrom || !std::isfinite(max_reach_m)) return;
  Eigen::Vector2d lo = positions_m_.front().head<2>(), hi = lo;
  for (const auto& p : positions_m_) {
    lo = lo.cwiseMin(p.head<2>());
    hi = hi.cwiseMax(p.head<2>());
  }
  const double pad_m = max_reach_m + 1.0;  // every reach disc lies inside [lo − pad, hi + pad]
  lo.array() -= pad_m;
  hi.array() += pad_m;
  const Eigen::Vector2d extent = hi - lo;
  bucket_m_ = std::max({max_reach_m, extent.maxCoeff() / kMaxBucketsPerAxis, 1.0});
  bucket_origin_m_ = lo;
  buckets_x_ = static_cast<int>(std::ceil(extent.x() / bucket_m_)) + 1;
  buckets_y_ = static_cast<int>(std::ceil(extent.y() / bucket_m_)) + 1;
  const std::size_t buckets = static_cast<std::size_t>(buckets_x_) * buckets_y_;
  // Two passes over the stations (count per bucket, then fill), so that the lists sit back to
  // back: pass 0 counts into bucket_first_[b + 1], pass 1 writes at the running offsets.
  bucket_first_.assign(buckets + 1, 0);
  std::vector<std::uint32_t> next;
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t i = 0; i < positions_m_.size(); ++i) {
      // Conservative: the reach (the ball's horizontal extent), inflated by a metre (d is
      // clamped at 1 m).
      const double r = reach_m_[i] * (1.0 + 1e-9) + 1.0;
      const Eigen::Vector2d c = positions_m_[i].head<2>() - bucket_origin_m_;
      const int x0 = std::max(0, static_cast<int>(std::floor((c.x() - r) / bucket_m_)));
      const int x1 =
          std::min(buckets_x_ - 1, static_cast<int>(std::floor((c.x() + r) / bucket_m_)));
      const int y0 = std::max(0, static_cast<int>(std::floor((c.y() - r) / bucket_m_)));
      const int y1 =
          std::min(buckets_y_ - 1, static_cast<int>(std::floor((c.y() + r) / bucket_m_)));
      for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) {
          const std::size_t b = static_cast<std::size_t>(y) * buckets_x_ + x;
          if (pass == 0) {
            ++bucket_first_[b + 1];
          } else {
            bucket_items_[next[b]++] = static_cast<int>(i);
          }
        }
      }
    }
    if (pass == 0) {
      for (std::size_t b = 0; b < buckets; ++b) bucket_first_[b + 1] += bucket_first_[b];
      bucket_items_.resize(bucket_first_[buckets]);
      next.assign(bucket_first_.begin(), bucket_first_.end() - 1);
    }
  }
  use_buckets_ = true;
}

void CoverageField::build_position_grid() {
  // Paper's model only (best_snr_db's other branch scans), from a few dozen stations on.
  constexpr std::size_t kFrom = 16;
  constexpr int kMaxCellsPerAxis = 1024;
  if (!paper_ || positions_m_.size() < kFrom) return;
  Eigen::Vector2d lo = positions_m_.front().head<2>(), hi = lo;
  for (const auto& p : positions_m_) {
    if (!p.allFinite()) return;
    lo = lo.cwiseMin(p.head<2>());
    hi = hi.cwiseMax(p.head<2>());
  }
  for (double k : snr_gain_m2_) {
    if (!std::isfinite(k)) return;
    max_snr_gain_m2_ = std::max(max_snr_gain_m2_, k);
  }
  const Eigen::Vector2d extent = (hi - lo).cwiseMax(1.0);
  position_cell_m_ =
      std::max({std::sqrt(extent.x() * extent.y() / static_cast<double>(positions_m_.size())),
                extent.maxCoeff() / kMaxCellsPerAxis, 1.0});
  position_origin_m_ = lo;
  positions_x_ =
      std::min(kMaxCellsPerAxis, static_cast<int>(std::floor(extent.x() / position_cell_m_)) + 1);
  positions_y_ =
      std::min(kMaxCellsPerAxis, static_cast<int>(std::floor(extent.y() / position_cell_m_)) + 1);
  const auto cell_of = [&](const Eigen::Vector3d& p) {
    const int cx = std::clamp(static_cast<int>(std::floor((p.x() - lo.x()) / position_cell_m_)), 0,
                              positions_x_ - 1);
    const int cy = std::clamp(static_cast<int>(std::floor((p.y() - lo.y()) / position_cell_m_)), 0,
                              positions_y_ - 1);
    return static_cast<std::size_t>(cy) * positions_x_ + static_cast<std::size_t>(cx);
  };
  position_first_.assign(static_cast<std::size_t>(positions_x_) * positions_y_ + 1, 0);
  for (const auto& p : positions_m_) ++position_first_[cell_of(p) + 1];
  for (std::size_t c = 1; c < position_first_.size(); ++c)
    position_first_[c] += position_first_[c - 1];
  position_items_.resize(positions_m_.size());
  std::vector<std::uint32_t> next(position_first_.begin(), position_first_.end() - 1);
  for (std::size_t i = 0; i < positions_m_.size(); ++i) {
    position_items_[next[cell_of(positions_m_[i])]++] = static_cast<int>(i);
  }
  use_positions_ = true;
}

double CoverageField::best_snr_linear_near(const Eigen::Vector3d& p_W) const {
  double best = 0.0;
  const auto visit = [&](int cx, int cy) {
    const std::size_t c =
        static_cast<std::size_t>(cy) * positions_x_ + static_cast<std::size_t>(cx);
    for (std::uint32_t k = position_first_[c]; k < position_first_[c + 1]; ++k) {
      const auto i = static_cast<std::size_t>(position_items_[k]);
      best = std::max(best, snr_gain_m2_[i] / std::max((p_W - positions_m_[i]).squaredNorm(), 1.0));
    }
  };
  constexpr double kFar = 8.0 * 1024;  // cells; keeps the ring arithmetic in int
  const auto coord = [&](double v, double o) {
    return static_cast<int>(std::clamp(std::floor((v - o) / position_cell_m_), -kFar, kFar));
  };
  const int px = coord(p_W.x(), position_origin_m_.x());
  const int py = coord(p_W.y(), position_origin_m_.y());
  const int last_ring = std::max({px, positions_x_ - 1 - px, py, positions_y_ - 1 - py});
  for (int ring = 0; ring <= last_ring; ++ring) {
    if (ring >= 2 && best > 0.0) {
      // Every station from this ring on is ≥ (ring − 1)·cell away horizontally, hence in 3D;
      // the bound is inflated by 1e-9 against rounding in the squared distances.
      const double gap_m = (ring - 1) * position_cell_m_;
      if (max_snr_gain_m2_ / std::max(gap_m * gap_m, 1.0) * (1.0 + 1e-9) < best) break;
    }
    const int x0 = px - ring, x1 = px + ring, y0 = py - ring, y1 = py + ring;
    for (int y : {y0, y1}) {
      if (y >= 0 && y < positions_y_) {
        for (int x = std::max(x0, 0); x <= std::min(x1, positions_x_ - 1); ++x) visit(x, y);
      }
      if (ring == 0) break;
    }
    if (ring == 0) continue;
    for (int x : {x0, x1}) {
      if (x < 0 || x >= positions_x_) continue;
      for (int y = std::max(y0 + 1, 0); y <= std::min(y1 - 1, positions_y_ - 1); ++y) visit(x, y);
    }
  }
  return best;
}

std::span<const int> CoverageField::bucket_of(const Eigen::Vector3d& p_W) const {
  const Eigen::Vector2d q = (p_W.head<2>() - bucket_origin_m_) / bucket_m_;
  if (!(q.x() >= 0.0) || !(q.y() >= 0.0) || q.x() >= buckets_x_ || q.y() >= buckets_y_) {
    return {};  // outside every ball (or not finite)
  }
  const std::size_t b =
      static_cast<std::size_t>(q.y()) * buckets_x_ + static_cast<std::size_t>(q.x());
  return {bucket_items_.data() + bucket_first_[b], bucket_items_.data() + bucket_first_[b + 1]};
}

std::size_t CoverageField::memory_bytes() const {
  std::size_t bytes = stations_.capacity() * sizeof(BaseStation);
  for (const BaseStation& s : stations_) {
    // A string's text lives in the object up to its small-string capacity, on the heap beyond.
    if (s.id.capacity() > std::string().capacity()) bytes += s.id.capacity() + 1;
  }
  bytes += positions_m_.capacity() * sizeof(Eigen::Vector3d);
  bytes += (snr_gain_m2_.capacity() + reach2_m2_.capacity() + max_budget_db_.capacity() +
            reach_m_.capacity()) *
           sizeof(double);
  bytes +=
      bucket_first_.capacity() * sizeof(std::uint32_t) + bucket_items_.capacity() * sizeof(int);
  bytes +=
      position_first_.capacity() * sizeof(std::uint32_t) + position_items_.capacity() * sizeof(int);
  return bytes;
}

bool CoverageField::segment_in_one_ball(const Eigen::Vector3d& a_W,
                                        const Eigen::Vector3d& b_W) const {
  if (min_sinr_linear_ || stations_.empty() || !paper_) return false;
  const auto inside_both = [&](std::size_t i) {
    const double r2 = reach2_m2_[i] * (1.0 - 1e-9);
    return (a_W - positions_m_[i]).squaredNorm() <= r2 &&
           (b_W - positions_m_[i]).squaredNorm() <= r2;
  };
  if (use_buckets_) {
    for (int i : bucket_of(a_W)) {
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
  if (!paper_) return generic_covered(p_W);
  if (use_buckets_) {
    // SNR only: covered ⇔ max_i SNR_i ≥ S_min ⇔ some station's SNR ≥ S_min.
    for (int i : bucket_of(p_W)) {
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

bool CoverageField::generic_covered(const Eigen::Vector3d& p_W) const {
  const AerialChannel channel(radio_.model, p_W.z(), radio_.carrier_hz);
  const double threshold = threshold_of(radio_);
  if (radio_.min_sinr_db) {
    // Every station's mean power is interference for the others; then covered ⇔ some station's
    // p ≥ threshold, skipping those whose SNR budget alone already rules it out.
    thread_local std::vector<LinkStats> links;
    thread_local std::vector<double> mean_mw;
    links.clear();
    mean_mw.clear();
    double total_mw = 0.0;
    for (const BaseStation& s : stations_) {
      links.push_back(link_stats(s, p_W, channel));
      mean_mw.push_back(mean_received_power_mw(links.back(), s.tx_power_dbm));
      total_mw += mean_mw.back();
    }
    for (std::size_t i = 0; i < stations_.size(); ++i) {
      if (out_of_reach(links[i], max_path_loss_db(stations_[i], links[i].gain_db, radio_),
                       z_threshold_)) {
        continue;
      }
      if (sinr_probability(stations_[i], links[i], mean_mw[i], total_mw, noise_mw_, radio_) >=
          threshold) {
        return true;
      }
    }
    return false;
  }
  // SNR only: covered ⇔ some station's p ≥ threshold; stations outside their reach (the bucket
  // grid) or out of reach with their best antenna gain at this distance and height cannot be.
  const auto covers = [&](std::size_t i) {
    LinkStats link = link_losses(stations_[i], p_W, channel);
    if (out_of_reach(link, max_budget_db_[i], z_threshold_)) return false;
    finish_link(link, stations_[i], p_W, channel);
    return coverage_probability(link, max_path_loss_db(stations_[i], link.gain_db, radio_)) >=
           threshold;
  };
  if (use_buckets_) {
    for (int i : bucket_of(p_W)) {
      if (covers(static_cast<std::size_t>(i))) return true;
    }
    return false;
  }
  for (std::size_t i = 0; i < stations_.size(); ++i) {
    if (covers(i)) return true;
  }
  return false;
}

double CoverageField::generic_best_probability(const Eigen::Vector3d& p_W) const {
  const AerialChannel channel(radio_.model, p_W.z(), radio_.carrier_hz);
  double best = 0.0;
  if (!radio_.min_sinr_db) {
    for (std::size_t i = 0; i < stations_.size(); ++i) {
      const LinkStats link = link_stats(stations_[i], p_W, channel);
      best = std::max(
          best, coverage_probability(link, max_path_loss_db(stations_[i], link.gain_db, radio_)));
    }
    return best;
  }
  // Two passes: the mean powers (interference), then each station's p against the others.
  thread_local std::vector<LinkStats> links;
  thread_local std::vector<double> mean_mw;
  links.clear();
  mean_mw.clear();
  double total_mw = 0.0;
  for (const BaseStation& s : stations_) {
    links.push_back(link_stats(s, p_W, channel));
    mean_mw.push_back(mean_received_power_mw(links.back(), s.tx_power_dbm));
    total_mw += mean_mw.back();
  }
  for (std::size_t i = 0; i < stations_.size(); ++i) {
    best = std::max(
        best, sinr_probability(stations_[i], links[i], mean_mw[i], total_mw, noise_mw_, radio_));
  }
  return best;
}

double CoverageField::best_coverage_probability(const Eigen::Vector3d& p_W) const {
  if (stations_.empty()) return 1.0;
  if (paper_) return covered(p_W) ? 1.0 : 0.0;
  return generic_best_probability(p_W);
}

double CoverageField::best_snr_db(const Eigen::Vector3d& p_W) const {
  if (!paper_) {
    const AerialChannel channel(radio_.model, p_W.z(), radio_.carrier_hz);
    double best_mw = 0.0;
    for (const BaseStation& s : stations_) {
      best_mw =
          std::max(best_mw, mean_received_power_mw(link_stats(s, p_W, channel), s.tx_power_dbm));
    }
    return linear_to_db(best_mw / noise_mw_);
  }
  if (use_positions_ && p_W.allFinite()) return linear_to_db(best_snr_linear_near(p_W));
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
