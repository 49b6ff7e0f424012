#include "channel/antenna.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace uavplan::channel {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kRadToDeg = 180.0 / std::numbers::pi;

// TR 38.901 Table 7.3-1.
constexpr double kBeamwidthDeg = 65.0;  // θ_3dB = φ_3dB
constexpr double kSideLobeDb = 30.0;    // SLA_V = A_max
constexpr double kMaxElementDbi = 8.0;  // G_E,max

// The array gain from cos θ and sin(tilt): ψ = π·(cos θ − cos(90° + tilt)) = π·(cos θ + sin tilt)
// is the phase step between neighbouring elements λ/2 apart, steered to θ = 90° + tilt.
double array_gain_from_cos_db(int elements, double cos_theta, double sin_tilt) {
  if (elements < 1) throw std::invalid_argument("array_gain_db: elements must be at least 1");
  if (elements == 1) return 0.0;
  const double n = elements;
  const double psi = std::numbers::pi * (cos_theta + sin_tilt);
  const double den = std::sin(0.5 * psi);
  // |Σ_{n<N} e^{jnψ}|² = sin²(Nψ/2) / sin²(ψ/2); N² in the limit ψ → 2πk (the main lobe).
  double power = n * n;
  if (std::abs(den) >= 1e-9) {
    const double ratio = std::sin(0.5 * n * psi) / den;
    power = ratio * ratio;
  }
  if (power <= 0.0) return -std::numeric_limits<double>::infinity();
  return 10.0 * std::log10(power / n);
}

}  // namespace

double element_gain_dbi(double zenith_deg, double relative_azimuth_deg) {
  const double v = (zenith_deg - 90.0) / kBeamwidthDeg;
  const double h = relative_azimuth_deg / kBeamwidthDeg;
  const double a_v = -std::min(12.0 * v * v, kSideLobeDb);
  const double a_h = -std::min(12.0 * h * h, kSideLobeDb);
  return kMaxElementDbi - std::min(-(a_v + a_h), kSideLobeDb);
}

double array_gain_db(int elements, double zenith_deg, double downtilt_deg) {
  return array_gain_from_cos_db(elements, std::cos(zenith_deg * kDegToRad),
                                std::sin(downtilt_deg * kDegToRad));
}

double zenith_angle_deg(const Eigen::Vector3d& from_m, const Eigen::Vector3d& to_m) {
  const Eigen::Vector3d d = to_m - from_m;
  const double horizontal_m = std::sqrt(d.x() * d.x() + d.y() * d.y());
  if (horizontal_m == 0.0 && d.z() == 0.0) return 90.0;
  return std::atan2(horizontal_m, d.z()) * kRadToDeg;
}

double relative_azimuth_deg(const Eigen::Vector3d& from_m, const Eigen::Vector3d& to_m,
                            double azimuth_deg) {
  const double dx = to_m.x() - from_m.x();
  const double dy = to_m.y() - from_m.y();
  if (dx == 0.0 && dy == 0.0) return 0.0;
  // Bearing clockwise from north (+y) towards east (+x).
  double phi = std::fmod(std::atan2(dx, dy) * kRadToDeg - azimuth_deg, 360.0);
  if (phi <= -180.0) phi += 360.0;
  if (phi > 180.0) phi -= 360.0;
  return phi;
}

double antenna_gain_dbi(const SectorAntenna& antenna, const Eigen::Vector3d& station_m,
                        const Eigen::Vector3d& p_W) {
  const double theta = zenith_angle_deg(station_m, p_W);
  const double phi = relative_azimuth_deg(station_m, p_W, antenna.azimuth_deg);
  // cos θ straight from the direction (level when the point is on the antenna).
  const double range_m = (p_W - station_m).norm();
  const double cos_theta = range_m > 0.0 ? (p_W.z() - station_m.z()) / range_m : 0.0;
  return element_gain_dbi(theta, phi) +
         array_gain_from_cos_db(antenna.elements, cos_theta,
                                std::sin(antenna.downtilt_deg * kDegToRad));
}

double max_gain_dbi(const SectorAntenna& antenna) {
  if (antenna.elements < 1)
    throw std::invalid_argument("max_gain_dbi: elements must be at least 1");
  return kMaxElementDbi + 10.0 * std::log10(static_cast<double>(antenna.elements));
}

}  // namespace uavplan::channel
