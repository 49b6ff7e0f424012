// planner/incremental_world — the fine world of a plan built from an earlier plan's one: a voxel
// map depends only on the world near its macro cell (its voxel centres, the segments between
// them, the crossings half a fine cell into each neighbour and the pads' ground segments), and a
// cell's hub fields only on its own voxel map (compute_fields; plus whether it is the start or a
// mid-air start's cell). So when an update changes the world in a few places (a station moved, a
// zone added; planner/replan.hpp: touched_cells says where), only those cells need building: the
// rest is copied, with the same bytes as a full build (tests/planner/incremental_test.cpp).
// Units: as planner/macro_costs.hpp.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "fine/free_space.hpp"
#include "fine/voxel_map.hpp"
#include "mission/mission.hpp"
#include "planner/macro_costs.hpp"

namespace uavplan::planner {

/// What PlannerOptions::reuse_world carries: an earlier plan's fine world (PlannerResult::world,
/// or a saved state, planner/replan_state.hpp) of a mission with the same grid and UAV, and the
/// cells to build anew.
struct ReusedWorld {
  std::shared_ptr<const FineWorld> world;
  std::vector<std::uint8_t> rebuild;  ///< per macro_index: 1 = build this cell's voxel map again
};

/// Number of cells marked for rebuilding.
std::size_t rebuilt_count(const ReusedWorld& reuse);

/// The voxel maps of every cell in macro_index order: those marked in reuse.rebuild built from
/// `space` (on `threads` worker threads), the others copied from reuse.world. Throws
/// std::invalid_argument when the world's grid is not space's or the sizes do not match.
std::vector<fine::FineVoxelMap> reuse_voxel_maps(const ReusedWorld& reuse,
                                                 const fine::FreeSpace& space, unsigned threads);

/// fw.fields (fw.maps and fw.air set) like compute_hub_fields(fw, m, threads), computing only the
/// cells whose fields may differ from reuse.world's — the rebuilt ones, the start (whose fields
/// begin with the take-off only when no UAV is airborne) and the mid-air start's cell of either
/// world — and copying the others. m must have the UAV, start and destination of the mission
/// reuse.world was made for (std::invalid_argument on a size mismatch).
void reuse_hub_fields(FineWorld& fw, const mission::Mission& m, const ReusedWorld& reuse,
                      unsigned threads);

}  // namespace uavplan::planner
