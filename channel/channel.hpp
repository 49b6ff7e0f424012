// channel — radio coverage of a point: the paper's free-space model (eq. 2: path loss, SNR and
// SINR, the coverage radius of eq. 1) and the 3GPP aerial models of TR 36.777 (channel/aerial.hpp:
// coverage probability under LoS/NLoS and shadowing), optional sector antennas
// (channel/antenna.hpp), the best server of a point and batched coverage queries.
//
// External documentation: paper §I-A (eqs. 1–2); SPEC.md "Models the plan must honour" and
// "Radio models"; docs/radio.md.
// Units: metres, hertz, dB / dBm where the name says so. Without an antenna a station is
// isotropic (the paper's unit gain); with `free_space` (the default) coverage is eq. 2's.
// Leaf module: depends on Eigen only.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "channel/aerial.hpp"
#include "channel/antenna.hpp"

namespace uavplan::channel {

/// Ground stations sit on masts (paper: H_G); aerial ones fly at a constant altitude (H_A).
/// Both use the same LoS model; the type matters for rendering and reporting only.
enum class StationType { ground, aerial };

/// "ground" / "aerial".
const char* to_string(StationType type);

/// One base station: where it radiates from and with what power.
struct BaseStation {
  std::string id;
  StationType type{StationType::ground};
  Eigen::Vector3d position_m{0.0, 0.0, 0.0};
  double tx_power_dbm{20.0};
  std::optional<SectorAntenna> antenna{};  ///< none: isotropic, 0 dBi
};

/// Link-budget parameters shared by every station (SPEC mission `radio`).
struct RadioParams {
  double carrier_hz{2.0e9};    ///< paper §I-A: 2 GHz
  double bandwidth_hz{2.0e7};  ///< paper §I-A: 20 MHz (kept for rate figures; SNR uses noise_dbm)
  double noise_dbm{-94.0};     ///< receiver noise power σ²
  double min_snr_db{10.0};     ///< S_min of eq. 1
  std::optional<double> min_sinr_db;  ///< when set, all other stations interfere (co-channel)
  RadioModel model{RadioModel::free_space};  ///< SPEC "Radio models"
  /// Coverage threshold on p for the 3GPP models, in (0, 1]; free space's p is 0 or 1.
  double min_coverage_probability{0.9};
};

/// Paper eq. 2: ξ(dB) = 20·log10(d) + 20·log10(f) − 147.55, d the 3D distance.
/// Distances below 1 m are clamped to 1 m (the model's reference distance) so that a point on
/// top of an antenna has a finite loss.
double path_loss_db(double distance_m, double carrier_hz);

/// Channel power gain at the reference distance of 1 m, β0 = 10^(−ξ(1 m)/10) (linear).
double reference_gain_linear(double carrier_hz);

/// Antenna gain of the station towards p_W in dBi: 0 without an antenna (antenna_gain_dbi).
double antenna_gain_dbi(const BaseStation& station, const Eigen::Vector3d& p_W);

/// Free-space received power at p_W in dBm: tx_power_dbm − ξ(|p_W − station|), plus the antenna
/// gain towards p_W when the station has one.
double received_power_dbm(const BaseStation& station, const Eigen::Vector3d& p_W,
                          double carrier_hz);

/// SNR in dB of the link to one station: received power − noise.
double snr_db(const BaseStation& station, const Eigen::Vector3d& p_W, const RadioParams& radio);

/// SINR in dB of the link to stations[serving], every other station a co-channel interferer,
/// interference summed in mW. Throws std::out_of_range for a bad index.
double sinr_db(std::span<const BaseStation> stations, std::size_t serving,
               const Eigen::Vector3d& p_W, const RadioParams& radio);

/// Reference SNR of eq. 1, γ0 = P·β0/σ² (linear).
double reference_snr_linear(const BaseStation& station, const RadioParams& radio);

/// Paper eq. 1: at altitude H the station covers the horizontal disc of radius
/// R = sqrt(γ0/S_min − (H − H_station)²). std::nullopt when γ0/S_min < (H − H_station)²: the
/// altitude is out of reach everywhere. The same disc as the SNR test (SNR ≥ S_min ⇔ d² ≤
/// γ0/S_min). The paper's model only: free space and an isotropic antenna, whatever radio.model
/// and station.antenna say (reach_bound_m bounds the other cases).
std::optional<double> coverage_radius_m(const BaseStation& station, double altitude_m,
                                        const RadioParams& radio);

/// The link statistics of one station at p_W under radio.model: distances, P_LoS, both losses and
/// σ at the UAV height p_W.z() (clamped as channel/aerial.hpp says), and the antenna gain. Free
/// space: P_LoS = 1, both losses eq. 2, σ = 0.
LinkStats link_stats(const BaseStation& station, const Eigen::Vector3d& p_W,
                     const RadioParams& radio);
/// The same with the height-dependent terms already evaluated (channel.height_m() from p_W.z()).
LinkStats link_stats(const BaseStation& station, const Eigen::Vector3d& p_W,
                     const AerialChannel& channel);

/// The largest loss the SNR requirement allows: tx_power_dbm + gain_db − noise_dbm − min_snr_db.
double max_path_loss_db(const BaseStation& station, double gain_db, const RadioParams& radio);

/// SPEC's p of one station at p_W, SNR requirement only (coverage_probability with
/// max_path_loss_db); 0 or 1 under free space.
double coverage_probability(const BaseStation& station, const Eigen::Vector3d& p_W,
                            const RadioParams& radio);

/// What the best server of a point offers.
struct LinkQuality {
  int best_station{-1};  ///< index into the station list; −1 when there are none
  /// Of the best station. Free space: its SNR. 3GPP: its mean SNR (mean_received_power_mw over
  /// the noise), for reporting only: coverage is decided by p_covered.
  double snr_db{-std::numeric_limits<double>::infinity()};
  /// Of the best station, every other station interfering with its (mean) received power.
  double sinr_db{-std::numeric_limits<double>::infinity()};
  bool covered{false};    ///< SPEC: the best station meets the requirement (see best_server)
  double p_covered{0.0};  ///< the best station's p (0 or 1 under free space)
};

/// The best server of p_W and whether p_W is covered. With no stations, covered is true (and
/// p_covered 1): SPEC says coverage is then no constraint.
/// - free_space: best by SNR (antenna gain included), ties to the lowest index; covered when its
///   SNR ≥ min_snr_db and, when set, its SINR ≥ min_sinr_db (interference in mW).
/// - 3GPP: best by p, ties to the lowest id (then index), covered when p ≥
///   min_coverage_probability. With min_sinr_db, station i's p uses
///   PL_max = min(tx + g − noise − min_snr, tx + g − 10·log10(N + I_i) − min_sinr), I_i the sum of
///   the other stations' mean_received_power_mw (mW): both requirements on the serving link's one
///   shadowing draw, interference at its mean.
/// Throws std::invalid_argument for a 3GPP model with min_coverage_probability outside (0, 1].
LinkQuality best_server(std::span<const BaseStation> stations, const Eigen::Vector3d& p_W,
                        const RadioParams& radio);

/// A horizontal distance beyond which the station's p (SNR requirement) is below
/// min_coverage_probability at every UAV height (free space: beyond which SNR < min_snr_db).
/// Sound, not tight: d_3D ≥ d_2D, the antenna gain ≤ max_gain_dbi, every Table B-2 loss is
/// non-increasing in h (each log10(d_3D) coefficient falls with h, nothing else depends on it), so
/// the losses at the top height bound all heights from below, and σ ranges over its values at the
/// two ends of the height range (σ_LoS falls with h). With z the point where Q(z) =
/// min_coverage_probability (less 1e-9 relative), each state's term is below the threshold once
/// PL > PL_max + σ·z for the worst σ, hence p (a convex combination) is too. +inf when no finite
/// distance is found (an absurd link budget).
double reach_bound_m(const BaseStation& station, const RadioParams& radio);

/// Precomputed link budgets of a station list for fast repeated queries. Free space with isotropic
/// stations (the paper's model) keeps eq. 1 in the linear domain: covered(p) needs no logarithm,
/// only max_i K_i/d_i² against S_min (and the SINR ratio when required). Otherwise (a 3GPP model
/// or a station with an antenna) each query evaluates the model's height terms once and p (or,
/// under free space, the link budget) per station, stopping at the first station that covers.
class CoverageField {
 public:
  CoverageField(std::vector<BaseStation> stations, RadioParams radio);

  /// Same answer as best_server(...).covered, up to floating-point rounding at the threshold.
  bool covered(const Eigen::Vector3d& p_W) const;

  /// Best SNR in dB over all stations (−inf with none); 3GPP: the best mean SNR.
  double best_snr_db(const Eigen::Vector3d& p_W) const;

  /// The best station's p at p_W (1 with no stations); free space: 1 when covered, else 0.
  double best_coverage_probability(const Eigen::Vector3d& p_W) const;

  /// covered() for every point; out[i] = 1 when points[i] is covered. Sizes must match.
  void covered_batch(std::span<const Eigen::Vector3d> points, std::span<std::uint8_t> out) const;

  /// True when, without an SINR constraint, one station's coverage ball (eq. 1: d² ≤ γ0/S_min,
  /// shrunk by 1e-9 relative so that rounding never accepts an uncovered point) holds both a_W
  /// and b_W: a ball is convex, so the whole segment is covered. False with min_sinr_db set, no
  /// stations, a 3GPP model or an antenna (no convex region: the caller then samples).
  bool segment_in_one_ball(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W) const;

  const std::vector<BaseStation>& stations() const { return stations_; }
  const RadioParams& radio() const { return radio_; }
  /// The horizontal reach the bucket grid prunes with, per station: eq. 1's radius for the
  /// paper's model, reach_bound_m otherwise.
  const std::vector<double>& reach_m() const { return reach_m_; }
  /// True when the bucket grid is in use (no SINR requirement, at least 16 stations, finite reach).
  bool prunes() const { return use_buckets_; }
  /// Bytes the field holds (its copy of the stations with their ids, the per-station link
  /// budgets, the bucket grid): about 250 bytes per station plus 4 bytes per bucket, for reports.
  std::size_t memory_bytes() const;
  /// Entries of the bucket grid (a station is listed in every bucket its reach overlaps: at most
  /// 16, since a bucket is at least as wide as the largest reach); 0 without buckets.
  std::size_t bucket_entries() const { return bucket_items_.size(); }
  int buckets_x() const { return buckets_x_; }
  int buckets_y() const { return buckets_y_; }

 private:
  std::vector<BaseStation> stations_;
  RadioParams radio_;
  std::vector<Eigen::Vector3d> positions_m_;
  std::vector<double> snr_gain_m2_;  ///< K_i = P_i·β0/σ² (linear): SNR_i = K_i / d_i²
  double min_snr_linear_{10.0};
  std::optional<double> min_sinr_linear_;
  std::vector<double> reach2_m2_;  ///< K_i/S_min: squared radius of station i's coverage ball

  // Everything but the paper's model: p per station, with the same arithmetic as
  // coverage_probability(station, p_W, radio), so that pruning can be checked exactly.
  bool paper_{true};  ///< free space and no antennas: the linear-domain eq. 1 path above
  double noise_mw_{0.0};
  double z_threshold_{0.0};            ///< Q(z) < min_coverage_probability beyond z
  std::vector<double> max_budget_db_;  ///< max_path_loss_db with the antenna's max_gain_dbi
  std::vector<double> reach_m_;
  bool generic_covered(const Eigen::Vector3d& p_W) const;
  double generic_best_probability(const Eigen::Vector3d& p_W) const;

  // Without SINR, a point is covered iff it lies in some station's ball, so only stations whose
  // ball reaches the point's column matter: a uniform 2D bucket grid lists, per bucket, the
  // stations whose ball overlaps it. Exact (the lists are conservative), and it makes a query
  // cost the few stations nearby instead of all of them (1 156 stations on an 80 km grid).
  // The lists are stored back to back (bucket b holds bucket_items_[bucket_first_[b] ..
  // bucket_first_[b + 1]), stations ascending): 4 bytes per entry and per bucket, no allocation
  // per bucket (10^6 stations on a 1025 × 1025 grid).
  std::span<const int> bucket_of(const Eigen::Vector3d& p_W) const;
  bool use_buckets_{false};
  double bucket_m_{1.0};
  Eigen::Vector2d bucket_origin_m_{0.0, 0.0};
  int buckets_x_{0}, buckets_y_{0};
  std::vector<std::uint32_t> bucket_first_;
  std::vector<int> bucket_items_;

  // best_snr_db of the paper's model at an uncovered point needs the best of all stations, not
  // only those in reach: a second uniform grid, by station position (about one per cell, same
  // back-to-back storage), searched in rings of growing distance until no farther station can
  // beat the best found. The maximum is exact (the same value as the scan's, whatever the order).
  void build_position_grid();
  double best_snr_linear_near(const Eigen::Vector3d& p_W) const;
  bool use_positions_{false};
  double position_cell_m_{1.0};
  Eigen::Vector2d position_origin_m_{0.0, 0.0};
  int positions_x_{0}, positions_y_{0};
  double max_snr_gain_m2_{0.0};
  std::vector<std::uint32_t> position_first_;
  std::vector<int> position_items_;
};

}  // namespace uavplan::channel
