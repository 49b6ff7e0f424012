#include "plan/detail/station_index.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace uavplan::plan::detail {

namespace {
// At most this many cells per axis (and about one station per cell): 16 MiB of offsets at most.
constexpr int kMaxCellsPerAxis = 2048;
// Slack of the stopping bound: far above the rounding of a path loss (~1e-13 dB), far below any
// difference that matters. A station that could tie or win is always visited.
constexpr double kStopMargin_db = 1e-6;
}  // namespace

StationIndex::StationIndex(std::span<const channel::BaseStation> stations,
                           const channel::RadioParams& radio)
    : stations_(stations), radio_(radio) {
  if (stations.empty()) return;
  Eigen::Vector2d lo = stations[0].position_m.head<2>(), hi = lo;
  max_tx_dbm_ = -std::numeric_limits<double>::infinity();
  for (const auto& s : stations) {
    if (!s.position_m.allFinite() || !std::isfinite(s.tx_power_dbm)) {
      throw std::invalid_argument("StationIndex: station " + s.id +
                                  " has a position or power that is not finite");
    }
    lo = lo.cwiseMin(s.position_m.head<2>());
    hi = hi.cwiseMax(s.position_m.head<2>());
    max_tx_dbm_ = std::max(max_tx_dbm_, s.tx_power_dbm);
  }
  // 1. Cell size: about one station per cell over the bounding box, at least 1 m, and at most
  //    kMaxCellsPerAxis cells along either axis.
  const Eigen::Vector2d extent = (hi - lo).cwiseMax(1.0);
  const double n = static_cast<double>(stations.size());
  cell_m_ =
      std::max({std::sqrt(extent.x() * extent.y() / n), extent.maxCoeff() / kMaxCellsPerAxis, 1.0});
  origin_m_ = lo;
  nx_ = std::min(kMaxCellsPerAxis, static_cast<int>(std::floor(extent.x() / cell_m_)) + 1);
  ny_ = std::min(kMaxCellsPerAxis, static_cast<int>(std::floor(extent.y() / cell_m_)) + 1);
  // 2. Counting sort of the station indices by cell (stable: ascending within a cell).
  const auto cell_of = [&](const Eigen::Vector3d& p) {
    const int cx = std::clamp(static_cast<int>(std::floor((p.x() - lo.x()) / cell_m_)), 0, nx_ - 1);
    const int cy = std::clamp(static_cast<int>(std::floor((p.y() - lo.y()) / cell_m_)), 0, ny_ - 1);
    return static_cast<std::size_t>(cy) * static_cast<std::size_t>(nx_) +
           static_cast<std::size_t>(cx);
  };
  first_.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_) + 1, 0);
  for (const auto& s : stations) ++first_[cell_of(s.position_m) + 1];
  for (std::size_t c = 1; c < first_.size(); ++c) first_[c] += first_[c - 1];
  order_.resize(stations.size());
  std::vector<std::uint32_t> next(first_.begin(), first_.end() - 1);
  for (std::size_t i = 0; i < stations.size(); ++i) {
    order_[next[cell_of(stations[i].position_m)]++] = static_cast<std::uint32_t>(i);
  }
}

Link StationIndex::best_link(const Eigen::Vector3d& p_W, double tol_db) const {
  Link link;
  link.sinr_db = std::numeric_limits<double>::quiet_NaN();
  if (stations_.empty()) return link;
  double best_rx = -std::numeric_limits<double>::infinity();
  const auto visit = [&](int cx, int cy) {
    const std::size_t c =
        static_cast<std::size_t>(cy) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(cx);
    for (std::uint32_t k = first_[c]; k < first_[c + 1]; ++k) {
      const std::uint32_t i = order_[k];
      // The scan's expression, term for term (link_at): the same value for the same station.
      const double rx = stations_[i].tx_power_dbm -
                        path_loss_db((p_W - stations_[i].position_m).norm(), radio_.carrier_hz);
      if (rx > best_rx || (rx == best_rx && static_cast<int>(i) < link.best)) {
        best_rx = rx;
        link.best = static_cast<int>(i);
      }
    }
  };
  // The point's cell, possibly outside the grid (cells out there are empty); clamped far outside
  // so that the ring arithmetic stays in int.
  const auto cell_coord = [&](double v, double o) {
    const double c = std::floor((v - o) / cell_m_);
    return static_cast<int>(std::clamp(c, -4.0 * kMaxCellsPerAxis, 5.0 * kMaxCellsPerAxis));
  };
  const int px = cell_coord(p_W.x(), origin_m_.x());
  const int py = cell_coord(p_W.y(), origin_m_.y());
  // The last ring that still meets the grid.
  const int last_ring = std::max({px, nx_ - 1 - px, py, ny_ - 1 - py});
  for (int ring = 0; ring <= last_ring; ++ring) {
    if (ring >= 2 && link.best >= 0) {
      // Every station from this ring on is ≥ (ring − 1)·cell_m away.
      const double bound_dbm = max_tx_dbm_ - path_loss_db((ring - 1) * cell_m_, radio_.carrier_hz);
      if (bound_dbm < best_rx - kStopMargin_db) break;
    }
    const int x0 = px - ring, x1 = px + ring, y0 = py - ring, y1 = py + ring;
    // Rows y0 and y1 in full, then columns x0 and x1 between them, clipped to the grid.
    for (int y : {y0, y1}) {
      if (y < 0 || y >= ny_) continue;
      for (int x = std::max(x0, 0); x <= std::min(x1, nx_ - 1); ++x) visit(x, y);
      if (ring == 0) break;
    }
    for (int x : {x0, x1}) {
      if (ring == 0 || x < 0 || x >= nx_) continue;
      for (int y = std::max(y0 + 1, 0); y <= std::min(y1 - 1, ny_ - 1); ++y) visit(x, y);
    }
  }
  link.snr_db = best_rx - radio_.noise_dbm;
  link.covered = link.snr_db >= radio_.min_snr_db - tol_db;
  return link;
}

std::size_t StationIndex::memory_bytes() const {
  return (first_.capacity() + order_.capacity()) * sizeof(std::uint32_t);
}

}  // namespace uavplan::plan::detail
