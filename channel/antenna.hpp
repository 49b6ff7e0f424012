// channel/antenna — base-station antenna gain towards a point: the 3GPP sector antenna of TR 38.901
// §7.3 (Table 7.3-1 element pattern) times a vertical uniform linear array of half-wavelength
// spaced elements with electrical downtilt. Without an antenna a station is isotropic (0 dBi, the
// paper's unit gain).
//
// External documentation: 3GPP TR 38.901 V16 Table 7.3-1; SPEC.md "Radio models"; docs/radio.md.
// Angles in degrees. θ is the zenith angle of the direction from the station to the point (0° =
// straight up, 90° = horizontal, 180° = straight down); φ is its bearing (clockwise from north,
// i.e. from +y towards +x) minus the antenna's azimuth, wrapped to (−180°, 180°].
// Leaf module: depends on Eigen only.
#pragma once

#include <Eigen/Core>

namespace uavplan::channel {

/// `"antenna": {"type": "3gpp-sector", "azimuth_deg", "downtilt_deg", "elements"}` (SPEC): the only
/// antenna type there is, so the struct carries no type tag.
struct SectorAntenna {
  double azimuth_deg{0.0};    ///< boresight bearing, clockwise from north
  double downtilt_deg{10.0};  ///< electrical downtilt of the array (positive = below the horizon)
  int elements{8};            ///< N ≥ 1 vertical elements, λ/2 apart (N = 1: the element alone)
};

/// TR 38.901 Table 7.3-1 element gain in dBi, boresight horizontal (no mechanical tilt):
/// A_V = −min(12·((θ − 90°)/65°)², 30), A_H = −min(12·(φ/65°)², 30),
/// G = 8 − min(−(A_V + A_H), 30). Maximum 8 dBi at θ = 90°, φ = 0; floor −22 dBi.
double element_gain_dbi(double zenith_deg, double relative_azimuth_deg);

/// Gain in dB of the vertical array of `elements` half-wavelength spaced elements steered to the
/// zenith angle 90° + downtilt: 10·log10(|Σ_{n=0}^{N−1} exp(j·π·n·(cos θ − cos(90° + tilt)))|² /
/// N). Evaluated in closed form, |Σ|² = sin²(N·ψ/2)/sin²(ψ/2) with ψ = π·(cos θ + sin tilt), and
/// its limit N² where ψ is a multiple of 2π. Maximum 10·log10(N) at θ = 90° + tilt; −∞ in the nulls
/// ψ = 2πk/N (k not a multiple of N). Throws std::invalid_argument for elements < 1.
double array_gain_db(int elements, double zenith_deg, double downtilt_deg);

/// Zenith angle (degrees) of the direction from `from_m` to `to_m`: 90° when level, 0° straight up.
/// Coincident points give 90°.
double zenith_angle_deg(const Eigen::Vector3d& from_m, const Eigen::Vector3d& to_m);

/// Bearing of `to_m` seen from `from_m` minus `azimuth_deg`, wrapped to (−180°, 180°]. Directly
/// above or below the station (no horizontal offset) the relative azimuth is defined as 0.
double relative_azimuth_deg(const Eigen::Vector3d& from_m, const Eigen::Vector3d& to_m,
                            double azimuth_deg);

/// Gain in dBi of the antenna at `station_m` towards `p_W`: element_gain_dbi + array_gain_db.
double antenna_gain_dbi(const SectorAntenna& antenna, const Eigen::Vector3d& station_m,
                        const Eigen::Vector3d& p_W);

/// An upper bound of antenna_gain_dbi over every direction: 8 + 10·log10(N) dBi (the element's
/// and the array's maxima, which no single direction reaches both of unless the tilt is 0).
double max_gain_dbi(const SectorAntenna& antenna);

}  // namespace uavplan::channel
