// channel — the paper's radio model: free-space path loss (eq. 2), SNR and SINR at a point, the
// coverage radius of a station at an altitude (eq. 1), the best server of a point and batched
// coverage queries.
//
// External documentation: paper §I-A (eqs. 1–2); SPEC.md "Models the plan must honour".
// Units: metres, hertz, dB / dBm where the name says so. Unit antenna gains, LoS only.
// Leaf module: depends on Eigen only.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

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
};

/// Link-budget parameters shared by every station (SPEC mission `radio`).
struct RadioParams {
  double carrier_hz{2.0e9};    ///< paper §I-A: 2 GHz
  double bandwidth_hz{2.0e7};  ///< paper §I-A: 20 MHz (kept for rate figures; SNR uses noise_dbm)
  double noise_dbm{-94.0};     ///< receiver noise power σ²
  double min_snr_db{10.0};     ///< S_min of eq. 1
  std::optional<double> min_sinr_db;  ///< when set, all other stations interfere (co-channel)
};

/// Paper eq. 2: ξ(dB) = 20·log10(d) + 20·log10(f) − 147.55, d the 3D distance.
/// Distances below 1 m are clamped to 1 m (the model's reference distance) so that a point on
/// top of an antenna has a finite loss.
double path_loss_db(double distance_m, double carrier_hz);

/// Channel power gain at the reference distance of 1 m, β0 = 10^(−ξ(1 m)/10) (linear).
double reference_gain_linear(double carrier_hz);

/// Received power at p_W in dBm: tx_power_dbm − ξ(|p_W − station|).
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
/// γ0/S_min).
std::optional<double> coverage_radius_m(const BaseStation& station, double altitude_m,
                                        const RadioParams& radio);

/// What the best server of a point offers.
struct LinkQuality {
  int best_station{-1};  ///< index into the station list; −1 when there are none
  double snr_db{-std::numeric_limits<double>::infinity()};
  double sinr_db{-std::numeric_limits<double>::infinity()};  ///< of the best station
  bool covered{false};  ///< SPEC: best SNR ≥ min_snr_db (and its SINR ≥ min_sinr_db when set)
};

/// Best server by SNR (ties: lowest index). With no stations, covered is true: SPEC says coverage
/// is then no constraint.
LinkQuality best_server(std::span<const BaseStation> stations, const Eigen::Vector3d& p_W,
                        const RadioParams& radio);

/// Precomputed linear link budgets of a station list for fast repeated queries: covered(p) needs
/// no logarithm, only max_i K_i/d_i² against S_min (and the SINR ratio when required).
class CoverageField {
 public:
  CoverageField(std::vector<BaseStation> stations, RadioParams radio);

  /// Same answer as best_server(...).covered, up to floating-point rounding at the disc edge.
  bool covered(const Eigen::Vector3d& p_W) const;

  /// Best SNR in dB over all stations (−inf with none).
  double best_snr_db(const Eigen::Vector3d& p_W) const;

  /// covered() for every point; out[i] = 1 when points[i] is covered. Sizes must match.
  void covered_batch(std::span<const Eigen::Vector3d> points, std::span<std::uint8_t> out) const;

  /// True when, without an SINR constraint, one station's coverage ball (eq. 1: d² ≤ γ0/S_min,
  /// shrunk by 1e-9 relative so that rounding never accepts an uncovered point) holds both a_W
  /// and b_W: a ball is convex, so the whole segment is covered. False with min_sinr_db set or
  /// no stations (the caller then samples).
  bool segment_in_one_ball(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W) const;

  const std::vector<BaseStation>& stations() const { return stations_; }
  const RadioParams& radio() const { return radio_; }

 private:
  std::vector<BaseStation> stations_;
  RadioParams radio_;
  std::vector<Eigen::Vector3d> positions_m_;
  std::vector<double> snr_gain_m2_;  ///< K_i = P_i·β0/σ² (linear): SNR_i = K_i / d_i²
  double min_snr_linear_{10.0};
  std::optional<double> min_sinr_linear_;
  std::vector<double> reach2_m2_;  ///< K_i/S_min: squared radius of station i's coverage ball

  // Without SINR, a point is covered iff it lies in some station's ball, so only stations whose
  // ball reaches the point's column matter: a uniform 2D bucket grid lists, per bucket, the
  // stations whose ball overlaps it. Exact (the lists are conservative), and it makes a query
  // cost the few stations nearby instead of all of them (1 156 stations on an 80 km grid).
  const std::vector<int>* bucket_of(const Eigen::Vector3d& p_W) const;
  bool use_buckets_{false};
  double bucket_m_{1.0};
  Eigen::Vector2d bucket_origin_m_{0.0, 0.0};
  int buckets_x_{0}, buckets_y_{0};
  std::vector<std::vector<int>> buckets_;
};

}  // namespace uavplan::channel
