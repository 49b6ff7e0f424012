#include "planner/refine.hpp"

#include "planner/coarse_adapter.hpp"

namespace uavplan::planner {

using geometry::GridSpec;
using geometry::MacroCell;
using geometry::Move;
using geometry::Voxel;

namespace {

// splitmix64: independent, well-mixed seeds for every fine query (deterministic).
std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t a, std::uint64_t b) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (a + 1) + 0xBF58476D1CE4E5B9ULL * (b + 7);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

std::vector<Voxel> voxels_where(const GridSpec& g, const std::vector<std::uint8_t>& flags) {
  std::vector<Voxel> out;
  for (std::size_t i = 0; i < flags.size(); ++i) {
    if (flags[i]) out.push_back(geometry::voxel_from_index(g, i));
  }
  return out;
}

}  // namespace

Refinement RouteRefiner::refine(const std::vector<MacroCell>& cells,
                                const std::vector<bool>& recharge,
                                const std::optional<Voxel>& first_entry) {
  Refinement out;
  const std::size_t k = cells.size() - 1;
  // 1. Backward pass: per route position the voxels from which the rest of the route refines
  //    (entry sets), so that the forward pass can never walk into a dead end.
  std::vector<std::vector<std::uint8_t>> valid_entry(cells.size());
  std::vector<std::vector<Voxel>> exits(cells.size()), valid_pad(cells.size());
  for (std::size_t i = k + 1; i-- > 0;) {
    const fine::FineVoxelMap& map = map_of(fw_, g_, cells[i]);
    std::vector<std::uint8_t> reach;
    if (i == k) {
      reach = fine::can_reach_goal(map, {}, true);
    } else {
      const Move face = move_between(cells[i], cells[i + 1]);
      for (const fine::Entrance& e : fine::entrances(map, map_of(fw_, g_, cells[i + 1]), face)) {
        if (valid_entry[i + 1][geometry::voxel_index(g_, e.to)]) exits[i].push_back(e.from);
      }
      if (exits[i].empty()) {
        out.failure = RefineFailure::move_blocked;
        out.failed_index = static_cast<int>(i);
        out.reason = "no fine crossing from " + geometry::to_string(cells[i]) + " into " +
                     geometry::to_string(cells[i + 1]) + " connects to the rest of the route";
        return out;
      }
      reach = fine::can_reach_goal(map, exits[i], false);
    }
    if (recharge[i]) {
      for (const Voxel& v : fw_.fields[geometry::macro_index(g_, cells[i])].pad_free) {
        if (reach[geometry::voxel_index(g_, v)]) valid_pad[i].push_back(v);
      }
      if (valid_pad[i].empty()) {
        out.failure = i == k ? RefineFailure::landing : RefineFailure::move_blocked;
        out.failed_index = static_cast<int>(i);
        out.reason = "the pad of power station " + geometry::to_string(cells[i]) +
                     " does not connect to the way on";
        return out;
      }
      reach = fine::can_reach_goal(map, valid_pad[i], false);
    }
    valid_entry[i] = std::move(reach);
    if (i == k && voxels_where(g_, valid_entry[i]).empty()) {
      out.failure = RefineFailure::landing;
      out.reason = "no landing is possible at the destination pad " + geometry::to_string(cells[i]);
      return out;
    }
  }
  // 2. Forward pass: fly each cell from where the previous one left off.
  std::optional<Voxel> entry = first_entry;
  for (std::size_t i = 0; i <= k; ++i) {
    const fine::FineVoxelMap& map = map_of(fw_, g_, cells[i]);
    fine::FineQuery q;
    if (entry) {
      q.start = {*entry};
    } else {
      q.takeoff = true;
    }
    std::uint64_t part = 0;
    if (recharge[i]) {
      q.goal = valid_pad[i];
      fine::FinePath to_pad = solve(map, q, i, part++);
      if (to_pad.status != fine::FineStatus::found) {
        out.failure = entry ? RefineFailure::move_blocked : RefineFailure::takeoff;
        out.failed_index = static_cast<int>(i) - 1;
        out.reason = "cannot reach the pad of " + geometry::to_string(cells[i]);
        return out;
      }
      out.pieces.push_back({cells[i], static_cast<int>(i), to_pad.waypoints_W, true});
      q = fine::FineQuery{};
      q.start = {to_pad.voxels.back()};
    }
    if (i == k) {
      q.land = true;
      q.goal.clear();
    } else {
      q.goal = exits[i];
    }
    fine::FinePath path = solve(map, q, i, part);
    if (path.status != fine::FineStatus::found) {
      out.failure = !entry && !recharge[i] ? RefineFailure::takeoff : RefineFailure::move_blocked;
      out.failed_index = static_cast<int>(i) - 1;
      out.reason = "the fine level finds no way through " + geometry::to_string(cells[i]);
      if (out.failed_index < 0) {
        out.reason =
            first_entry
                ? "no way on from the UAV's position in " + geometry::to_string(cells[i])
                : "no take-off from the start pad " + geometry::to_string(cells[i]) + " leads on";
      }
      return out;
    }
    out.pieces.push_back({cells[i], static_cast<int>(i), path.waypoints_W, false});
    if (i < k) entry = fine::across(g_, path.voxels.back(), move_between(cells[i], cells[i + 1]));
  }
  out.fallbacks = fallbacks_;
  return out;
}

fine::FinePath RouteRefiner::solve(const fine::FineVoxelMap& map, const fine::FineQuery& q,
                                   std::size_t i, std::uint64_t part) {
  fine::FinePath p = fine::solve_fine(map, q, m_.uav, opt_.fine_method, fine::FineQParams{},
                                      mix_seed(opt_.seed, i, part));
  if (opt_.fine_method == mission::FineMethod::q && !p.converged) {
    // The learner ran out of budget: take the reference answer and count it (reported).
    ++fallbacks_;
    p = fine::solve_exact(map, q, m_.uav);
  }
  return p;
}

}  // namespace uavplan::planner
