#include "planner/refine.hpp"

#include <algorithm>
#include <optional>

#include "util/seed.hpp"

namespace uavplan::planner {

using geometry::GridSpec;
using geometry::MacroCell;
using geometry::Move;
using geometry::Voxel;

Refinement RouteRefiner::refine(const RouteCells& route) {
  Refinement out;
  Targets targets;
  if (!backward_pass(route, targets, out)) return out;
  forward_pass(route, targets, out);
  if (out.failure == RefineFailure::none && fw_.air) {
    // The straight segment from the UAV's position to its entry voxel (never smoothed).
    const Eigen::Vector3d e = geometry::voxel_center_W(fw_.grid, fw_.air->cell, fw_.air->voxel);
    out.pieces.insert(out.pieces.begin(), Piece{fw_.air->cell, 0, {fw_.air->position_m, e}, false});
  }
  return out;
}

bool RouteRefiner::backward_pass(const RouteCells& route, Targets& t, Refinement& out) const {
  const GridSpec& g = fw_.grid;
  const std::vector<MacroCell>& cells = route.cells;
  const std::size_t k = cells.size() - 1;
  // Per route position the voxels from which the rest of the route refines (entry sets).
  std::vector<std::vector<std::uint8_t>> valid_entry(cells.size());
  t.exits.assign(cells.size(), {});
  t.pads.assign(cells.size(), {});
  for (std::size_t i = k + 1; i-- > 0;) {
    const fine::FineVoxelMap& map = fw_.map(cells[i]);
    std::vector<std::uint8_t> reach;
    if (i == k) {
      reach = fine::can_reach_goal(map, {}, true);
    } else {
      const Move face = move_between(cells[i], cells[i + 1]);
      for (const fine::Entrance& e : fine::entrances(map, fw_.map(cells[i + 1]), face)) {
        if (valid_entry[i + 1][geometry::voxel_index(g, e.to)]) t.exits[i].push_back(e.from);
      }
      if (t.exits[i].empty()) {
        out.failure = RefineFailure::move_blocked;
        out.failed_index = static_cast<int>(i);
        out.reason = "no fine crossing from " + geometry::to_string(cells[i]) + " into " +
                     geometry::to_string(cells[i + 1]) + " connects to the rest of the route";
        return false;
      }
      reach = fine::can_reach_goal(map, t.exits[i], false);
    }
    if (route.recharge[i]) {
      for (const Voxel& v : fw_.fields_of(cells[i]).pad_free) {
        if (reach[geometry::voxel_index(g, v)]) t.pads[i].push_back(v);
      }
      if (t.pads[i].empty()) {
        out.failure = i == k ? RefineFailure::landing : RefineFailure::move_blocked;
        out.failed_index = static_cast<int>(i);
        out.reason = "the pad of power station " + geometry::to_string(cells[i]) +
                     " does not connect to the way on";
        return false;
      }
      reach = fine::can_reach_goal(map, t.pads[i], false);
    }
    valid_entry[i] = std::move(reach);
    if (i == k && std::none_of(valid_entry[i].begin(), valid_entry[i].end(),
                               [](std::uint8_t r) { return r != 0; })) {
      out.failure = RefineFailure::landing;
      out.reason = "no landing is possible at the destination pad " + geometry::to_string(cells[i]);
      return false;
    }
  }
  return true;
}

void RouteRefiner::forward_pass(const RouteCells& route, const Targets& t, Refinement& out) {
  const std::vector<MacroCell>& cells = route.cells;
  const std::size_t k = cells.size() - 1;
  std::optional<Voxel> entry;
  if (fw_.air) entry = fw_.air->voxel;
  for (std::size_t i = 0; i <= k; ++i) {
    const fine::FineVoxelMap& map = fw_.map(cells[i]);
    fine::FineQuery q;
    if (entry) {
      q.start = {*entry};
    } else {
      q.takeoff = true;
    }
    std::uint64_t part = 0;
    std::optional<Eigen::Vector3d> ground;  // the pad's ground point after a landing recharge
    if (route.recharge[i]) {
      q.goal = t.pads[i];
      const fine::FinePath to_pad = solve(map, q, i, part++);
      if (to_pad.status != fine::FineStatus::found) {
        out.failure = entry ? RefineFailure::move_blocked : RefineFailure::takeoff;
        out.failed_index = static_cast<int>(i) - 1;
        out.reason = "cannot reach the pad of " + geometry::to_string(cells[i]);
        return;
      }
      std::vector<Eigen::Vector3d> points = to_pad.waypoints_W;
      if (uav_.land_to_recharge) {
        // Down to the ground below the pad voxel (t.pads holds only first-level voxels with a
        // free ground segment), recharge there, and climb back to the same voxel: the vertical
        // segments are paid by the energy model when the pieces are stitched.
        ground = geometry::voxel_center_W(fw_.grid, cells[i], to_pad.voxels.back());
        ground->z() = 0.0;
        points.push_back(*ground);
      }
      out.pieces.push_back({cells[i], static_cast<int>(i), std::move(points), true});
      q = fine::FineQuery{};
      q.start = {to_pad.voxels.back()};
    }
    if (i == k) {
      q.land = true;
      q.goal.clear();
    } else {
      q.goal = t.exits[i];
    }
    const fine::FinePath path = solve(map, q, i, part);
    if (path.status != fine::FineStatus::found) {
      out.failure =
          !entry && !route.recharge[i] ? RefineFailure::takeoff : RefineFailure::move_blocked;
      out.failed_index = static_cast<int>(i) - 1;
      out.reason = "the fine level finds no way through " + geometry::to_string(cells[i]);
      if (out.failed_index < 0) {
        out.reason =
            fw_.air
                ? "no way on from the UAV's position in " + geometry::to_string(cells[i])
                : "no take-off from the start pad " + geometry::to_string(cells[i]) + " leads on";
      }
      return;
    }
    std::vector<Eigen::Vector3d> points;
    if (ground) points.push_back(*ground);
    points.insert(points.end(), path.waypoints_W.begin(), path.waypoints_W.end());
    out.pieces.push_back({cells[i], static_cast<int>(i), std::move(points), false});
    if (i < k) {
      entry = fine::across(fw_.grid, path.voxels.back(), move_between(cells[i], cells[i + 1]));
    }
  }
}

fine::FinePath RouteRefiner::solve(const fine::FineVoxelMap& map, const fine::FineQuery& q,
                                   std::size_t i, std::uint64_t part) {
  fine::FinePath p =
      fine::solve_fine(map, q, uav_, method_, fine::FineQParams{}, util::mix_seed(seed_, i, part));
  if (method_ == mission::FineMethod::q && !p.converged) {
    // The learner ran out of budget: take the reference answer and count it (reported).
    ++fallbacks_;
    p = fine::solve_exact(map, q, uav_);
  }
  return p;
}

}  // namespace uavplan::planner
