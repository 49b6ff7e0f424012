// plan/detail/station_index — the verifier's own spatial index of the base stations, so that a
// sample's best server is found among the stations nearby instead of all of them (10^6
// stations, plans across 10^6 macro cells). Written for the verifier alone: it shares no code with
// channel::CoverageField's bucket grid (only channel's BaseStation value type), and it answers with
// exactly the scan's result (link_at, plan/detail/models.hpp), not an approximation of it.
//
// How: a uniform 2D grid over the stations' bounding box, about one station per cell, stored as
// one sorted list of station indices with an offset per cell (4 bytes per station and per cell).
// A query visits the cells in rings of growing Chebyshev distance around the point and keeps the
// best received power (ties to the lowest index, like the scan). Every station of ring k is at
// least (k − 1)·cell_m away horizontally, hence in 3D, so none can beat the best found once
// max tx_power_dbm − path_loss_db((k − 1)·cell_m) is below it (with a 10^-6 dB margin against
// rounding): the search stops there. The received power of each visited station is computed with
// the scan's own expression, so the chosen station, its SNR and the verdict are the scan's.
//
// Scope: the paper's rule without an SINR requirement (free space, isotropic stations, no
// min_sinr_db). With min_sinr_db every station interferes, and with a 3GPP model or an antenna
// the best server is chosen by coverage probability: the verifier then keeps the scan
// (docs/plan.md). Units: metres, dB/dBm; world frame.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "channel/channel.hpp"
#include "plan/detail/models.hpp"

namespace uavplan::plan::detail {

class StationIndex {
 public:
  /// Indexes the stations (positions and powers are read here; the span must outlive the index).
  /// Throws std::invalid_argument when a position or power is not finite.
  StationIndex(std::span<const channel::BaseStation> stations, const channel::RadioParams& radio);

  /// link_at(stations, radio, p_W, tol_db) for a radio without min_sinr_db: the same best
  /// station, SNR and verdict. sinr_db is not computed (NaN): without an SINR requirement the
  /// verifier never reports it. With no stations: best −1, covered.
  Link best_link(const Eigen::Vector3d& p_W, double tol_db) const;

  /// Bytes held by the index (cell offsets and the station list), for reports.
  std::size_t memory_bytes() const;
  double cell_m() const { return cell_m_; }
  int cells_x() const { return nx_; }
  int cells_y() const { return ny_; }

 private:
  std::span<const channel::BaseStation> stations_;
  channel::RadioParams radio_;
  double max_tx_dbm_{0.0};
  Eigen::Vector2d origin_m_{0.0, 0.0};
  double cell_m_{1.0};
  int nx_{0}, ny_{0};
  std::vector<std::uint32_t> first_;  ///< cell c holds order_[first_[c] .. first_[c + 1])
  std::vector<std::uint32_t> order_;  ///< station indices, by cell, ascending within a cell
};

}  // namespace uavplan::plan::detail
