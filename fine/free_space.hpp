// fine/free_space — the validity checker of the fine level: is a point / a straight segment in
// free, covered space (SPEC "Models the plan must honour")? Shared by the voxel maps, the fine
// solvers, the smoother, the two-level planner and the OMPL peer, so that all of them use the
// same rule.
//
// A point is free when it lies inside the area, its SNR (and SINR when set) is enough (paper
// eqs. 1–2 via channel::CoverageField), it is outside every no-fly zone and no-fly cell, and no
// obstacle is closer than safety_radius_m (geometry::World, FCL). A segment is free when no point
// of it is closer than safety_radius_m to an obstacle — exact, geometry::World::segment_collides
// (analytic distance to boxes, an FCL capsule against the OctoMap) — and every sample at spacing
// ≤ max_step_m (endpoints included) passes the other tests. Sampling leaves a gap only between
// samples, at most max_step_m / 2 (1 m) from the nearest one: a coverage hole, a zone or a no-fly
// cell met only there is missed (docs/fine.md). An exact shortcut keeps coverage fast without
// changing the answer: the SNR-only covered region of one station is a ball (convex), so a
// segment whose ends are inside the same ball is covered throughout.
// Units: metres, world frame.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "channel/channel.hpp"
#include "geometry/grid.hpp"
#include "geometry/world.hpp"
#include "mission/mission.hpp"

namespace uavplan::fine {

/// Why a point (voxel centre) is no-fly; a bitmask, 0 = free.
enum BlockReason : std::uint8_t {
  kFree = 0,
  kUncovered = 1,  ///< best SNR < min_snr_db (or SINR < min_sinr_db when set)
  kZone = 2,       ///< inside a no-fly zone cylinder
  kNoFlyCell = 4,  ///< inside a macro cell listed in no_fly_cells
  kObstacle = 8,   ///< closer than safety_radius_m to a box or an occupied OctoMap voxel
  kOutside = 16,   ///< outside the area (x, y) or below the ground (z < 0)
};

/// Default sampling step of segment checks: SPEC/issue "sampled at ≤ 2 m".
inline constexpr double kDefaultMaxStepM = 2.0;

/// The validity checker; copies the little it needs (World and CoverageField are cheap to copy),
/// so it does not depend on the lifetime of its arguments. Thread-safe queries.
class FreeSpace {
 public:
  /// max_step_m in (0, 2] (std::invalid_argument otherwise).
  FreeSpace(const mission::Mission& mission, geometry::World world, channel::CoverageField coverage,
            double max_step_m = kDefaultMaxStepM);

  /// Bitmask of BlockReason for one point; 0 when free.
  std::uint8_t point_reasons(const Eigen::Vector3d& p_W) const;
  bool point_free(const Eigen::Vector3d& p_W) const { return point_reasons(p_W) == 0; }

  /// True when [a_W, b_W] keeps clear of every obstacle (exact) and every sample at spacing
  /// ≤ max_step_m (ends included) is free.
  bool segment_free(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W) const;
  /// kObstacle when the segment comes too close to an obstacle, OR'ed with point_reasons of the
  /// samples for the other reasons (0 = free); stops at the first blocked test unless
  /// all_reasons is true.
  std::uint8_t segment_reasons(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W,
                               bool all_reasons = false) const;

  double max_step_m() const { return max_step_m_; }
  double safety_radius_m() const { return safety_radius_m_; }
  const geometry::GridSpec& grid() const { return world_.grid(); }
  const geometry::World& world() const { return world_; }
  const channel::CoverageField& coverage() const { return coverage_; }

 private:
  bool covered_segment_fast(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W) const;
  /// True when every sample of [a_W, b_W] is provably inside the area, above the ground and
  /// outside the no-fly cells (false: sample them).
  bool samples_inside_open_cells(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W) const;

  geometry::World world_;
  channel::CoverageField coverage_;
  double max_step_m_;
  double safety_radius_m_;
  std::vector<std::uint8_t> no_fly_cell_;  ///< per macro_index
};

/// The world of a mission: its boxes, zones and OctoMap file. Throws like geometry::World.
geometry::World make_world(const mission::Mission& mission);
/// The coverage field of a mission's base stations and radio.
channel::CoverageField make_coverage(const mission::Mission& mission);

}  // namespace uavplan::fine
