#include "plan/detail/models.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace uavplan::plan::detail {

double path_loss_db(double distance_m, double carrier_hz) {
  const double d = std::max(distance_m, 1.0);
  return 20.0 * std::log10(d) + 20.0 * std::log10(carrier_hz) - 147.55;
}

Link link_at(std::span<const channel::BaseStation> stations, const channel::RadioParams& radio,
             const Eigen::Vector3d& p_W, double tol_db) {
  Link link;
  if (stations.empty()) return link;
  // Received power of every station in dBm (SNR = rx − noise); best server by SNR.
  double best_rx = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < stations.size(); ++i) {
    const double rx = stations[i].tx_power_dbm -
                      path_loss_db((p_W - stations[i].position_m).norm(), radio.carrier_hz);
    if (rx > best_rx) {
      best_rx = rx;
      link.best = static_cast<int>(i);
    }
  }
  link.snr_db = best_rx - radio.noise_dbm;
  // SINR: signal / (noise + Σ other received powers), all in mW.
  double interference_mw = 0.0;
  for (std::size_t i = 0; i < stations.size(); ++i) {
    if (static_cast<int>(i) == link.best) continue;
    const double rx = stations[i].tx_power_dbm -
                      path_loss_db((p_W - stations[i].position_m).norm(), radio.carrier_hz);
    interference_mw += std::pow(10.0, rx / 10.0);
  }
  const double noise_mw = std::pow(10.0, radio.noise_dbm / 10.0);
  link.sinr_db = best_rx - 10.0 * std::log10(noise_mw + interference_mw);
  link.covered = link.snr_db >= radio.min_snr_db - tol_db &&
                 (!radio.min_sinr_db || link.sinr_db >= *radio.min_sinr_db - tol_db);
  return link;
}

double box_distance_m(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                      const Eigen::Vector3d& p) {
  double d2 = 0.0;
  for (Eigen::Index k = 0; k < 3; ++k) {
    const double below = lo[k] - p[k];
    const double above = p[k] - hi[k];
    const double gap = std::max({below, above, 0.0});
    d2 += gap * gap;
  }
  return std::sqrt(d2);
}

namespace {

/// Closest points of the segments p1 + s·(q1 − p1) and p2 + u·(q2 − p2), s, u ∈ [0, 1]: returns
/// s and the distance. Either segment may be a point. (Clamped solution of the 2×2 normal
/// equations, re-clamping the other parameter when one leaves [0, 1].)
std::pair<double, double> closest_segment_segment(const Eigen::Vector3d& p1,
                                                  const Eigen::Vector3d& q1,
                                                  const Eigen::Vector3d& p2,
                                                  const Eigen::Vector3d& q2) {
  const Eigen::Vector3d d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  const auto clamp01 = [](double v) { return std::clamp(v, 0.0, 1.0); };
  double s = 0.0, u = 0.0;
  if (a == 0.0 && e == 0.0) {
    // two points
  } else if (a == 0.0) {
    u = clamp01(f / e);
  } else {
    const double c = d1.dot(r);
    if (e == 0.0) {
      s = clamp01(-c / a);
    } else {
      const double bb = d1.dot(d2);
      const double denom = a * e - bb * bb;  // ≥ 0; 0 when parallel (then any s: take 0)
      s = denom > 0.0 ? clamp01((bb * f - c * e) / denom) : 0.0;
      u = (bb * s + f) / e;
      if (u < 0.0) {
        u = 0.0;
        s = clamp01(-c / a);
      } else if (u > 1.0) {
        u = 1.0;
        s = clamp01((bb - c) / a);
      }
    }
  }
  return {s, ((p1 + s * d1) - (p2 + u * d2)).norm()};
}

}  // namespace

Approach segment_box_approach(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                              const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d d = b - a;
  // 1. Slab clipping: the parameter range inside all three slabs lo_k ≤ a_k + t·d_k ≤ hi_k.
  double t_in = 0.0, t_out = 1.0;
  bool meets = true;
  for (Eigen::Index k = 0; k < 3 && meets; ++k) {
    if (d[k] == 0.0) {
      meets = a[k] >= lo[k] && a[k] <= hi[k];
      continue;
    }
    double t0 = (lo[k] - a[k]) / d[k], t1 = (hi[k] - a[k]) / d[k];
    if (t0 > t1) std::swap(t0, t1);
    t_in = std::max(t_in, t0);
    t_out = std::min(t_out, t1);
    meets = t_in <= t_out;
  }
  if (meets) return {0.0, t_in};
  // 2. The ends, then the 12 edges (4 parallel to each axis k, at the other axes' lo/hi).
  Approach best{box_distance_m(lo, hi, a), 0.0};
  const double at_b = box_distance_m(lo, hi, b);
  if (at_b < best.distance_m) best = {at_b, 1.0};
  for (int k = 0; k < 3; ++k) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    for (int corner = 0; corner < 4; ++corner) {
      Eigen::Vector3d p = lo, q = hi;
      p[i] = q[i] = (corner & 1) != 0 ? hi[i] : lo[i];
      p[j] = q[j] = (corner & 2) != 0 ? hi[j] : lo[j];
      p[k] = lo[k];
      q[k] = hi[k];
      const auto [s, dist] = closest_segment_segment(a, b, p, q);
      if (dist < best.distance_m) best = {dist, s};
    }
  }
  return best;
}

bool in_zone(const geometry::NoFlyZone& z, const Eigen::Vector3d& p) {
  if (p.z() < 0.0 || p.z() > z.top_m) return false;
  const double dx = p.x() - z.center_m.x();
  const double dy = p.y() - z.center_m.y();
  return dx * dx + dy * dy <= z.radius_m * z.radius_m;
}

std::optional<geometry::MacroCell> macro_cell_at(const geometry::GridSpec& g, double x_m,
                                                 double y_m) {
  if (!(x_m >= 0.0 && y_m >= 0.0)) return std::nullopt;  // also rejects NaN
  const double c = std::floor(x_m / g.cell_m);
  const double r = std::floor(y_m / g.cell_m);
  if (c >= g.cols || r >= g.rows) return std::nullopt;
  return geometry::MacroCell{static_cast<int>(r), static_cast<int>(c)};
}

bool over_pad(const geometry::GridSpec& g, const geometry::MacroCell& m, double x_m, double y_m) {
  // Along one axis with n fine cells of size s inside [o, o + n·s): the pad is cell n/2 for odd
  // n, cells n/2 − 1 and n/2 for even n (they meet at the centre o + n·s/2).
  const auto on_axis = [](double v_m, double origin_m, double cell_m, int n) {
    const double s = cell_m / n;
    const double i = std::floor((v_m - origin_m) / s);
    if (n % 2 == 1) return i == n / 2;
    return i == n / 2 || i == n / 2 - 1;
  };
  return on_axis(x_m, m.col * g.cell_m, g.cell_m, g.fine_cols) &&
         on_axis(y_m, m.row * g.cell_m, g.cell_m, g.fine_rows);
}

double segment_energy(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double speed_mps,
                      double climb_s_per_m, double endurance_s) {
  const double length_m = (b - a).norm();
  const double climb_m = std::max(0.0, b.z() - a.z());
  return (length_m / speed_mps + climb_m * climb_s_per_m) / endurance_s;
}

double rotary_wing_power_w(const mission::RotaryWingParams& r, double v) {
  // Zeng, Xu & Zhang 2019 eq. (12), term by term as printed (the verifier's own spelling).
  const double blade = r.blade_profile_power_w * (1.0 + 3.0 * std::pow(v / r.tip_speed_mps, 2));
  const double ratio = std::pow(v / r.mean_induced_velocity_mps, 2);  // V²/v0²
  const double induced =
      r.induced_power_w * std::sqrt(std::sqrt(1.0 + ratio * ratio / 4.0) - ratio / 2.0);
  const double parasite = 0.5 * r.fuselage_drag_ratio * r.air_density_kg_m3 * r.rotor_solidity *
                          r.rotor_disc_area_m2 * std::pow(v, 3);
  return blade + induced + parasite;
}

double uav_segment_energy(const mission::UavParams& uav, const Eigen::Vector3d& a,
                          const Eigen::Vector3d& b) {
  if (uav.energy_model != mission::EnergyModel::rotary_wing) {
    return segment_energy(a, b, uav.speed_mps, uav.climb_s_per_m, uav.endurance_s);
  }
  const auto& r = uav.rotary_wing;
  const double seconds = (b - a).norm() / uav.speed_mps;
  const double lift_j = r.mass_kg * 9.80665 * std::max(0.0, b.z() - a.z());
  return (rotary_wing_power_w(r, uav.speed_mps) * seconds + lift_j) / (3600.0 * r.battery_wh);
}

double uav_macro_move_energy(const mission::UavParams& uav, double cell_m) {
  if (uav.energy_model != mission::EnergyModel::rotary_wing) {
    return cell_m / (uav.speed_mps * uav.endurance_s);
  }
  return uav_segment_energy(uav, Eigen::Vector3d::Zero(), Eigen::Vector3d(cell_m, 0.0, 0.0));
}

}  // namespace uavplan::plan::detail
