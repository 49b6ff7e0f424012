// fine/smoothing — turn a voxel path into a shorter piecewise-linear trajectory: greedy
// shortcutting (drop waypoints while the straight segment stays free), then NLopt (derivative-free
// LN_SBPLX) over the interior waypoint positions minimising SPEC energy, every candidate segment
// checked with FreeSpace::segment_free (clearance exact; coverage, zones, no-fly cells sampled
// at ≤ 2 m): an infeasible candidate scores +inf, so the optimum kept is always a free trajectory.
// Endpoints are fixed; interior points stay inside `bounds_W` (a box: convex, so the segments do
// too). NLopt's C++ API throws nlopt::roundoff_limited for results that are often usable: it is
// caught, the best point kept and the fact reported.
// Units: energy in batteries, metres, seconds.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "fine/free_space.hpp"
#include "geometry/grid.hpp"
#include "geometry/shapes.hpp"
#include "mission/mission.hpp"

namespace uavplan::fine {

struct SmoothParams {
  bool shortcut{true};
  bool use_nlopt{true};
  int max_evaluations{400};  ///< NLopt budget (objective evaluations)
  double xtol_m{0.05};       ///< NLopt absolute tolerance on waypoint coordinates
  double initial_step_m{5.0};
};

struct SmoothResult {
  std::vector<Eigen::Vector3d> waypoints_W;
  double energy_before{0.0};  ///< of the input path
  double energy_after{0.0};
  double length_m{0.0};
  double time_s{0.0};
  std::string nlopt_result;  ///< NLopt's result code name, "skipped" or an exception text
  bool roundoff_limited{false};
  int evaluations{0};
  double energy_saved() const { return energy_before - energy_after; }
};

/// Energy, length and time of a polyline (SPEC model, fraction of a battery / m / s).
double path_energy(std::span<const Eigen::Vector3d> pts, const mission::UavParams& uav);
double path_length_m(std::span<const Eigen::Vector3d> pts);
double path_time_s(std::span<const Eigen::Vector3d> pts, const mission::UavParams& uav);

/// The column of a macro cell as a box: x, y its bounds, z from 0 to top_m.
geometry::Box macro_bounds_W(const geometry::GridSpec& grid, const geometry::MacroCell& cell,
                             double top_m);

/// Smooth a free polyline (every segment of the input must be free: std::invalid_argument
/// otherwise, as must ≥ 2 points). The output is free, has the same endpoints and never more
/// energy than the input.
SmoothResult smooth_path(std::span<const Eigen::Vector3d> waypoints_W, const FreeSpace& space,
                         const mission::UavParams& uav, const SmoothParams& params = {},
                         const std::optional<geometry::Box>& bounds_W = std::nullopt);

}  // namespace uavplan::fine
