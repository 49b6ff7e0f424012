// plan/detail/radio_3gpp — the verifier's own implementation of SPEC's "Radio models": the TR
// 36.777 Annex B aerial channel models (LoS probability, LoS/NLoS path loss, shadow fading), the
// TR 38.901 sector antenna and the coverage probability rule. Written from the TR tables and the
// SPEC text, independently of channel/ (which it must not call: only channel's value types are
// shared), and in another formulation: each table row evaluated literally per call, the LoS
// probability as 1 − (1 − d1/d)·(1 − e^(−d/p1)), Q through erf, the antenna from unit vectors and
// an explicit complex sum over the array's elements. The tests cross-check it against channel/.
// Units: metres, hertz in the API (GHz inside the formulas), dB/dBm; world frame. h is the UAV's
// height above ground, clamped to the model's rows (22.5–300 m UMa-AV/UMi-AV, 10–300 m RMa-AV) in
// the h-dependent terms; distances are the true ones, d_3D at least 1 m.
#pragma once

#include <Eigen/Core>
#include <span>

#include "channel/channel.hpp"

namespace uavplan::plan::detail {

/// TR 36.777 Table B-1. Free space: 1.
double aerial_los_probability(channel::RadioModel model, double d2d_m, double h_m);

/// TR 36.777 Table B-2, the LoS (los = true) or NLoS row. Free space: paper eq. 2 for both.
double aerial_path_loss_db(channel::RadioModel model, bool los, double d3d_m, double h_m,
                           double carrier_hz);

/// TR 36.777 Table B-3 σ in dB. Free space: 0 (no shadowing).
double aerial_shadow_sigma_db(channel::RadioModel model, bool los, double h_m);

/// SPEC's sector antenna gain in dBi from station_m towards p_W (TR 38.901 element + vertical
/// array). Directly above or below the mast the relative azimuth is 0.
double sector_gain_dbi(const channel::SectorAntenna& antenna, const Eigen::Vector3d& station_m,
                       const Eigen::Vector3d& p_W);

/// What the verifier computes for a point under SPEC's radio rule, any model.
struct RadioLink {
  int best{-1};           ///< highest p, ties to the lowest id (then index); −1: no stations
  double p_covered{1.0};  ///< of the best station (1 with no stations)
  bool covered{true};     ///< p_covered ≥ min_coverage_probability (free space: p = 1)
  double p_los{1.0};      ///< of the best station
  double pl_los_db{0.0};
  double pl_nlos_db{0.0};
  double gain_db{0.0};
};

/// SPEC coverage at p_W. Station i's p uses PL_max = tx + g − noise − min_snr and, with
/// min_sinr_db, the smaller of that and tx + g − 10·log10(N + Σ_{j≠i} mean power_j) − min_sinr,
/// the mean powers LoS-probability weighted (mW). tol_db relaxes PL_max (a point within tol_db of
/// the threshold counts as covered). With no stations, covered is true.
RadioLink radio_link_at(std::span<const channel::BaseStation> stations,
                        const channel::RadioParams& radio, const Eigen::Vector3d& p_W,
                        double tol_db = 0.0);

}  // namespace uavplan::plan::detail
