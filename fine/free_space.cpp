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
  if (skip_zones && skip_coverage && samples_inside_open_cells(a_W, b_W)) return out;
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

// With zones and coverage settled for the whole segment, a sample can only fail by leaving the
// area, going below the ground or entering a no-fly cell. Every sample a + t·(b − a) lies in the
// segment's bounding box up to rounding (≪ the 1 µm pad), and floor(x / cell_m) is monotone in
// x, so when every macro cell the padded box meets is inside the grid and not no-fly, and both
// ends are above the ground, every sample passes: the loop would return the same answer. This
// is the fine level's hottest path (about 40 % of a lazy plan's time before it), since most
// segments are short moves inside one open cell.
bool FreeSpace::samples_inside_open_cells(const Eigen::Vector3d& a_W,
                                          const Eigen::Vector3d& b_W) const {
  constexpr double kPadM = 1e-6;
  constexpr long kMaxCells = 16;  // longer segments take the sampled path
  const geometry::GridSpec& g = world_.grid();
  if (!(std::min(a_W.z(), b_W.z()) >= kPadM)) return false;
  const double x0 = std::min(a_W.x(), b_W.x()) - kPadM, x1 = std::max(a_W.x(), b_W.x()) + kPadM;
  const double y0 = std::min(a_W.y(), b_W.y()) - kPadM, y1 = std::max(a_W.y(), b_W.y()) + kPadM;
  if (!(x0 >= 0.0 && y0 >= 0.0 && x1 < g.width_m() && y1 < g.height_m())) return false;
  const long c0 = static_cast<long>(std::floor(x0 / g.cell_m));
  const long c1 = static_cast<long>(std::floor(x1 / g.cell_m));
  const long r0 = static_cast<long>(std::floor(y0 / g.cell_m));
  const long r1 = static_cast<long>(std::floor(y1 / g.cell_m));
  if ((c1 - c0 + 1) * (r1 - r0 + 1) > kMaxCells) return false;
  for (long r = r0; r <= r1; ++r) {
    for (long c = c0; c <= c1; ++c) {
      const geometry::MacroCell cell{static_cast<int>(r), static_cast<int>(c)};
      if (!geometry::contains(g, cell)) return false;  // rounding at the far edge
      if (no_fly_cell_[geometry::macro_index(g, cell)] != 0) return false;
    }
  }
  return true;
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
