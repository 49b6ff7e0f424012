// fine/fine_mdp — the fine level's question, apart from its solvers: inside one macro cell, get
// from a start (a voxel where the previous macro cell left off, or the pad on the ground) to a
// goal set (the free entrance voxels of the exit face, or a pad column; landing adds the descent
// to the ground) with the least energy.
//
// States are voxels; actions the six moves U D L R A W. Blocked voxels and moves whose segment
// is not free are FORBIDDEN (masked), not penalised: the map is known in advance, and a penalised
// move could still appear in a learned policy and produce an invalid trajectory.
// Reward of a move = −(its SPEC energy, mission/uav_model.hpp): (length_m/speed_mps +
// climb_m·climb_s_per_m)/endurance_s, length one fine cell horizontally, the altitude gap for A/W
// (gaps may differ), climb only on A. Take-off: from (pad centre, z = 0) to level 0; landing:
// level 0 to the ground (SPEC events).
// Units: energy as a fraction of a full battery, time in seconds, metres.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <random>
#include <span>
#include <vector>

#include "fine/voxel_map.hpp"
#include "geometry/grid.hpp"
#include "mission/mission.hpp"
#include "mission/uav_model.hpp"

namespace uavplan::fine {

/// A fine query. Either `takeoff` or a non-empty `start`; either `land` or a non-empty `goal`.
struct FineQuery {
  std::vector<geometry::Voxel> start;  ///< any of these (cost 0); ignored when takeoff
  bool takeoff{false};  ///< start on the ground at a pad cell whose ground link is free
  std::vector<geometry::Voxel> goal;  ///< reaching any ends the query; ignored when land
  bool land{false};  ///< end on the ground below a pad cell with a free ground link
};

/// The fine MDP of one map and query (a small model interface, as the coarse learners use).
/// States: voxel_index; actions: int(Move). The map must outlive the MDP.
class FineMdp {
 public:
  /// Throws std::invalid_argument for an inconsistent query (empty start/goal without
  /// takeoff/land, a voxel outside the grid).
  FineMdp(const FineVoxelMap& map, const FineQuery& query, const mission::UavParams& uav);

  std::size_t num_states() const { return map_->voxel_count(); }
  static constexpr int num_actions() { return 6; }
  /// True when the action is flyable from s and stays in the cell.
  bool allowed(std::size_t s, int a) const;
  /// Successor state of an allowed action (deterministic).
  std::size_t next(std::size_t s, int a) const;
  /// Energy of an allowed action (> 0).
  double cost(std::size_t s, int a) const { return cost_[s * 6 + static_cast<std::size_t>(a)]; }

  /// Start states with their initial energy (take-off energy, or 0).
  const std::vector<std::pair<std::size_t, double>>& sources() const { return sources_; }
  /// Terminal energy of ending in s (landing energy, or 0), std::nullopt when s is no goal.
  std::optional<double> terminal_cost(std::size_t s) const;
  bool is_goal(std::size_t s) const { return goal_cost_[s] >= 0.0; }

  /// The step interface of DESIGN.md for learners: reward = −energy; done at a goal.
  struct Step {
    std::size_t s1;
    double reward;
    bool done;
  };
  Step step(std::size_t s, int a) const;

  /// States from which some goal can be reached through allowed moves (backward flood fill),
  /// 1 per state: reachability, not values. The same as fine::can_reach_goal(map(),
  /// query().goal, query().land).
  std::vector<std::uint8_t> can_reach_goal() const;

  const FineVoxelMap& map() const { return *map_; }
  const mission::UavParams& uav() const { return uav_; }
  const FineQuery& query() const { return query_; }

 private:
  const FineVoxelMap* map_;
  FineQuery query_;
  mission::UavParams uav_;
  std::vector<double> cost_;       ///< per (s, a); +inf when not allowed or leaving the cell
  std::vector<double> goal_cost_;  ///< per s; −1 when not a goal
  std::vector<std::pair<std::size_t, double>> sources_;
};

/// Voxels of the map from which a goal can be reached through flyable moves (a backward flood
/// fill, 1 per voxel): reachability needs no start, hence no query. `land`: the goals are the
/// level-0 pad voxels whose ground link is free (`goal` is ignored); otherwise the voxels of
/// `goal` (none reach when it is empty). Throws std::invalid_argument for a goal voxel outside
/// the fine grid.
std::vector<std::uint8_t> can_reach_goal(const FineVoxelMap& map,
                                         std::span<const geometry::Voxel> goal, bool land);

}  // namespace uavplan::fine
