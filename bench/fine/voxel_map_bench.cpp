// Bench (docs/fine.md): time to build the voxel maps of all 400 macro cells of a paper-like mission
// (20×20 cells, 20×20×5 voxels), on 1 and 2 threads, median of 5 runs; plus the blocked
// fractions by reason. With a mission file argument (e.g. data/default.json) that mission is
// timed as well.
//   build-fine/bench/fine/bench_fine_voxel_maps [MISSION.json]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "bench/fine/paper_like.hpp"
#include "fine/voxel_map.hpp"
#include "mission/mission_io.hpp"

namespace {

using namespace uavplan;

void run(const mission::Mission& m, const char* label) {
  const fine::FreeSpace space(m, fine::make_world(m), fine::make_coverage(m));
  std::printf("%s: %dx%d cells, %zu voxels each, %zu stations, %zu boxes, %zu no-fly cells\n",
              label, m.grid.rows, m.grid.cols, m.grid.voxels_per_macro(), m.base_stations.size(),
              m.obstacles.size(), m.no_fly_cells.size());
  std::vector<fine::FineVoxelMap> maps;
  for (unsigned threads : {1U, 2U}) {
    std::vector<double> times_s;
    for (int run = 0; run < 5; ++run) {
      const auto t0 = std::chrono::steady_clock::now();
      maps = fine::build_all_voxel_maps(space, threads);
      times_s.push_back(
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    std::sort(times_s.begin(), times_s.end());
    std::printf("  %u thread(s): median %.3f s for %zu maps (min %.3f, max %.3f)\n", threads,
                times_s[2], maps.size(), times_s.front(), times_s.back());
  }
  std::size_t total = 0, free = 0, by[5] = {0, 0, 0, 0, 0}, ground = 0, pads = 0;
  for (const auto& map : maps) {
    total += map.voxel_count();
    free += map.free_count();
    for (std::uint8_t r : map.reasons) {
      for (int b = 0; b < 5; ++b) by[b] += (r >> b) & 1U;
    }
    for (std::uint8_t g : map.ground) ground += g;
    pads += 4;
  }
  // Stations whose pad cannot take off / land (every pad ground link blocked): the planner can
  // only recharge over them in the air.
  std::vector<geometry::MacroCell> ps = m.power_stations;
  ps.push_back(m.start);
  ps.push_back(m.destination);
  for (const geometry::MacroCell& c : ps) {
    const auto& map = maps[geometry::macro_index(m.grid, c)];
    int links = 0;
    for (std::uint8_t gl : map.ground) links += gl;
    if (links == 0) {
      std::printf("  pad of [%d, %d] has no free ground link (%s)\n", c.row, c.col,
                  c == m.start         ? "start"
                  : c == m.destination ? "destination"
                                       : "power station");
    }
  }
  const auto pc = [total](std::size_t x) {
    return 100.0 * static_cast<double>(x) / static_cast<double>(total);
  };
  std::printf(
      "  voxels %zu, free %.1f %%; blocked by coverage %.1f %%, zone %.1f %%, no-fly cell %.1f %%, "
      "obstacle %.2f %%; pad ground links free %zu/%zu\n",
      total, pc(free), pc(by[0]), pc(by[1]), pc(by[2]), pc(by[3]), ground, pads);
}

}  // namespace

int main(int argc, char** argv) {
  run(fine::bench::paper_like_mission(), "paper-like mission (in code)");
  if (argc > 1) {
    try {
      run(mission::read_mission(argv[1]), argv[1]);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s\n", e.what());
      return 2;
    }
  }
  return 0;
}
