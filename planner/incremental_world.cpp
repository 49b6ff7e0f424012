#include "planner/incremental_world.hpp"

#include <algorithm>
#include <stdexcept>

#include "util/parallel.hpp"

namespace uavplan::planner {
namespace {

bool same_grid(const geometry::GridSpec& a, const geometry::GridSpec& b) {
  return a.rows == b.rows && a.cols == b.cols && a.cell_m == b.cell_m &&
         a.fine_rows == b.fine_rows && a.fine_cols == b.fine_cols && a.altitudes_m == b.altitudes_m;
}

void check(const ReusedWorld& reuse, const geometry::GridSpec& g, const char* who) {
  if (!reuse.world || !same_grid(reuse.world->grid, g) ||
      reuse.world->maps.size() != g.macro_count() ||
      reuse.world->fields.size() != g.macro_count() || reuse.rebuild.size() != g.macro_count()) {
    throw std::invalid_argument(std::string(who) +
                                ": the reused fine world does not fit the mission's grid");
  }
}

}  // namespace

std::size_t rebuilt_count(const ReusedWorld& reuse) {
  return static_cast<std::size_t>(
      std::count_if(reuse.rebuild.begin(), reuse.rebuild.end(), [](std::uint8_t r) { return r; }));
}

std::vector<fine::FineVoxelMap> reuse_voxel_maps(const ReusedWorld& reuse,
                                                 const fine::FreeSpace& space, unsigned threads) {
  const geometry::GridSpec& g = space.grid();
  check(reuse, g, "reuse_voxel_maps");
  std::vector<geometry::MacroCell> cells;
  for (std::size_t i = 0; i < g.macro_count(); ++i) {
    if (reuse.rebuild[i]) cells.push_back(geometry::macro_from_index(g, i));
  }
  std::vector<fine::FineVoxelMap> built = fine::build_voxel_maps(space, cells, threads);
  std::vector<fine::FineVoxelMap> maps = reuse.world->maps;
  for (std::size_t k = 0; k < cells.size(); ++k) {
    maps[geometry::macro_index(g, cells[k])] = std::move(built[k]);
  }
  return maps;
}

void reuse_hub_fields(FineWorld& fw, const mission::Mission& m, const ReusedWorld& reuse,
                      unsigned threads) {
  const geometry::GridSpec& g = fw.grid;
  check(reuse, g, "reuse_hub_fields");
  if (fw.maps.size() != g.macro_count()) {
    throw std::invalid_argument("reuse_hub_fields: fw.maps must hold every cell's map");
  }
  // 1. Which fields may differ: a rebuilt map, the start, a mid-air cell of either world.
  std::vector<std::uint8_t> compute = reuse.rebuild;
  compute[geometry::macro_index(g, m.start)] = 1;
  if (fw.air) compute[geometry::macro_index(g, fw.air->cell)] = 1;
  if (reuse.world->air) compute[geometry::macro_index(g, reuse.world->air->cell)] = 1;
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < compute.size(); ++i) {
    if (compute[i]) todo.push_back(i);
  }
  // 2. The others are copies; these are computed exactly as compute_hub_fields does.
  fw.fields = reuse.world->fields;
  const bool airborne = fw.air.has_value();
  util::parallel_for(todo.size(), threads, [&](std::size_t k) {
    const std::size_t i = todo[k];
    const bool here = airborne && fw.maps[i].cell == fw.air->cell;
    fw.fields[i] = compute_fields(fw.maps[i], m, airborne, here ? fw.air : std::nullopt);
  });
}

}  // namespace uavplan::planner
