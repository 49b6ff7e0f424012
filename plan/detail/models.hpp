// plan/detail/models — the verifier's own, deliberately small re-implementations of SPEC's models
// ("Models the plan must honour"), written from the SPEC text and not shared with the planner, so
// that a bug in channel/ or geometry/ cannot hide itself in both the plan and its check. The
// tests cross-check these against channel/ and geometry/.
// Units: metres, seconds, dB/dBm; world frame.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <span>

#include "channel/channel.hpp"
#include "geometry/grid.hpp"
#include "geometry/shapes.hpp"
#include "mission/uav_model.hpp"

namespace uavplan::plan::detail {

/// What the verifier computes for a point's radio link (SPEC coverage rule).
struct Link {
  int best{-1};         ///< best server by SNR, ties to the lowest index; −1: no stations
  double snr_db{0.0};   ///< of the best server
  double sinr_db{0.0};  ///< of the best server, every other station interfering
  bool covered{true};   ///< SNR ≥ min_snr_db (and SINR ≥ min_sinr_db when set)
};

/// Paper eq. 2 with the 3D distance clamped to ≥ 1 m (the model's reference distance).
double path_loss_db(double distance_m, double carrier_hz);

/// SPEC coverage at p_W. With no stations, covered is true (coverage is then no constraint).
/// tol_db relaxes both thresholds (a point within tol_db of the disc edge counts as covered).
Link link_at(std::span<const channel::BaseStation> stations, const channel::RadioParams& radio,
             const Eigen::Vector3d& p_W, double tol_db = 0.0);

/// Euclidean distance from p to the axis-aligned box [lo, hi] (0 inside or on it).
double box_distance_m(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                      const Eigen::Vector3d& p);

/// Closest approach of the straight segment [a, b] to the axis-aligned box [lo, hi].
struct Approach {
  double distance_m{0.0};  ///< exact minimum over the whole segment (0 when it meets the box)
  double t{0.0};           ///< where: the closest point is a + t·(b − a), t ∈ [0, 1]
};

/// Exact, not sampled, and written independently of geometry::segment_box_distance_m: 0 when
/// the segment meets the box (slab clipping), otherwise the least of its two ends' box
/// distances and its distances to the box's 12 edges. (A closest pair off every edge and end
/// would put the segment parallel to a face, where an end or an edge crossing is as close.)
Approach segment_box_approach(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                              const Eigen::Vector3d& a, const Eigen::Vector3d& b);

/// True when p is inside the zone's cylinder: 0 ≤ z ≤ top_m and horizontal distance ≤ radius_m.
bool in_zone(const geometry::NoFlyZone& z, const Eigen::Vector3d& p);

/// The macro cell [row, col] holding (x, y), std::nullopt outside the area.
std::optional<geometry::MacroCell> macro_cell_at(const geometry::GridSpec& g, double x_m,
                                                 double y_m);

/// True when (x, y) lies in the pad of macro cell m: the fine cell holding m's centre, or, with an
/// even fine count along an axis, either of the two fine cells meeting at the centre (SPEC).
/// Computed from the metric half-open fine-cell intervals, independently of geometry::is_pad.
bool over_pad(const geometry::GridSpec& g, const geometry::MacroCell& m, double x_m, double y_m);

/// SPEC energy of a straight segment a → b, in full batteries:
/// (length/speed + max(0, b.z − a.z)·climb_s_per_m) / endurance.
double segment_energy(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double speed_mps,
                      double climb_s_per_m, double endurance_s);

/// Zeng, Xu & Zhang 2019 eq. (12): rotary-wing propulsion power at level speed v, in W.
double rotary_wing_power_w(const mission::RotaryWingParams& r, double v);

/// The segment's energy under the UAV's energy model, in full batteries: segment_energy for
/// linear; (P(speed)·length/speed + m·g·climb) / battery for rotary-wing.
double uav_segment_energy(const mission::UavParams& uav, const Eigen::Vector3d& a,
                          const Eigen::Vector3d& b);

/// SPEC --coarse-only accounting of one macro move under the UAV's energy model.
double uav_macro_move_energy(const mission::UavParams& uav, double cell_m);

}  // namespace uavplan::plan::detail
