#include "fine/free_space.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace uavplan::fine {

FreeSpace::FreeSpace(const mission::Mission& mission, geometry::World world,
                     channel::CoverageField coverage, double max_step_m)
    : world_(std::move(world)),
      coverage_(std::move(coverage)),
      max_step_m_(max_step_m),
      safety_radius_m_(mission.uav.safety_radius_m) {
  if (!(max_step_m > 0.0) || max_step_m > kDefaultMaxStepM) {
    throw std::invalid_argument("FreeSpace: max_step_m must be in (0, 2] m");
  }
  if (!(safety_radius_m_ >= 0.0) || !std::isfinite(safety_radius_m_)) {
    throw std::invalid_argument("FreeSpace: uav.safety_radius_m must be finite and >= 0");
  }
  const geometry::GridSpec& g = world_.grid();
  no_fly_cell_.assign(g.macro_count(), 0);
  for (const geometry::MacroCell& c : mission.no_fly_cells) {
    if (geometry::contains(g, c)) no_fly_cell_[geometry::macro_index(g, c)] = 1;
  }
}

std::uint8_t FreeSpace::point_reasons(const Eigen::Vector3d& p_W) const {
  const geometry::GridSpec& g = world_.grid();
  std::uint8_t r = kFree;
  const auto cell = geometry::macro_cell_of_checked(g, p_W.head<2>());
  if (!cell || !(p_W.z() >= 0.0) || !std::isfinite(p_W.z())) return kOutside;
  if (no_fly_cell_[geometry::macro_index(g, *cell)] != 0) r |= kNoFlyCell;
  if (world_.in_zone(p_W)) r |= kZone;
  if (!coverage_.covered(p_W)) r |= kUncovered;
  if (world_.sphere_collides(p_W, safety_radius_m_)) r |= kObstacle;
  return r;
}

bool FreeSpace::covered_segment_fast(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W) const {
  if (coverage_.stations().empty()) return true;  // SPEC: no stations, no constraint
  // SNR-only coverage of one station is the ball d² ≤ γ0/S_min (eq. 1 / SPEC): convex.
  return coverage_.segment_in_one_ball(a_W, b_W);
}

std::uint8_t FreeSpace::segment_reasons(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W,
                                        bool all_reasons) const {
  const geometry::GridSpec& g = world_.grid();
  const double length_m = (b_W - a_W).norm();
  if (!std::isfinite(length_m)) return kOutside;
  // n intervals of ≤ max_step_m; samples t = i/n, i = 0..n.
  const auto n = static_cast<long>(std::max(1.0, std::ceil(length_m / max_step_m_)));
  const bool skip_coverage = covered_segment_fast(a_W, b_W);
  const bool skip_zones = world_.zones().empty();
  // Clearance over the whole segment at once, exact (boxes and OctoMap voxels alike): a sample
  // lattice would miss a box corner passed between two samples.
  std::uint8_t out = world_.segment_collides(a_W, b_W, safety_radius_m_) ? kObstacle : kFree;
  if (out != kFree && !all_reasons) return out;
  for (long i = 0; i <= n; ++i) {
    const double t = static_cast<double>(i) / static_cast<double>(n);
    const Eigen::Vector3d p = a_W + t * (b_W - a_W);
    std::uint8_t r = kFree;
    const auto cell = geometry::macro_cell_of_checked(g, p.head<2>());
    if (!cell || !(p.z() >= 0.0)) {
      r = kOutside;
    } else {
      if (no_fly_cell_[geometry::macro_index(g, *cell)] != 0) r |= kNoFlyCell;
      if (!skip_zones && world_.in_zone(p)) r |= kZone;
      if (!skip_coverage && !coverage_.covered(p)) r |= kUncovered;
    }
    out |= r;
    if (out != kFree && !all_reasons) return out;
  }
  return out;
}

bool FreeSpace::segment_free(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W) const {
  return segment_reasons(a_W, b_W, false) == kFree;
}

geometry::World make_world(const mission::Mission& mission) {
  return geometry::World(mission.grid, mission.obstacles, mission.no_fly_zones,
                         mission.octomap_path);
}

channel::CoverageField make_coverage(const mission::Mission& mission) {
  return channel::CoverageField(mission.base_stations, mission.radio);
}

}  // namespace uavplan::fine
