// Claim (README "Benchmarks"): the full two-level plan of the default mission (every route cell
// refined) takes seconds, and its cost grows with the route length. Prints wall time (median of
// runs), the share per layer, peak memory (VmHWM), and the same on a 100 × 100 macro grid (80 km).
//
// Usage: bench_two_level [MISSION.json] [runs]   (default: data/default.json, 3 runs)
// What bounds it: voxel-map construction is coverage + FCL clearance per voxel centre and per
// move segment (sampled at ≤ 2 m), i.e. memory-light, compute-bound; the planner itself is
// Dijkstra/flood fills over 2 000-voxel maps.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "mission/mission_io.hpp"
#include "plan/verify.hpp"
#include "planner/planner.hpp"

using namespace uavplan;

namespace {

long peak_rss_kib() {
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line)) {
    if (line.rfind("VmHWM:", 0) == 0) return std::stol(line.substr(6));
  }
  return -1;
}

void bench(const mission::Mission& m, int runs, const char* label) {
  std::vector<double> wall;
  planner::PlannerResult last;
  for (int i = 0; i < runs; ++i) {
    planner::PlannerOptions o = planner::options_from_mission(m);
    const auto t0 = std::chrono::steady_clock::now();
    last = planner::plan_mission(m, o);
    wall.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(wall.begin(), wall.end());
  const auto& s = last.stats;
  const double total = s.voxel_maps_s + s.coarse_map_s + s.coarse_s + s.refine_s + s.smooth_s;
  std::printf("%s: %dx%d macro cells, feasible=%d, %d coarse steps, %zu waypoints, %d re-plans\n",
              label, m.grid.rows, m.grid.cols, last.plan.feasible, last.plan.summary.coarse_steps,
              last.plan.trajectory.size(), s.replans);
  if (!last.plan.feasible) std::printf("  reason: %s\n", last.plan.reason.c_str());
  std::printf("  wall time: median %.2f s of %d runs (min %.2f, max %.2f)\n", wall[wall.size() / 2],
              runs, wall.front(), wall.back());
  const auto pct = [&](double x) { return total > 0 ? 100.0 * x / total : 0.0; };
  std::printf(
      "  share (last run): voxel maps %.2f s (%.0f %%), coarse map from fine %.2f s (%.0f %%), "
      "coarse %.2f s (%.0f %%), refine %.2f s (%.0f %%), smoothing %.2f s (%.0f %%)\n",
      s.voxel_maps_s, pct(s.voxel_maps_s), s.coarse_map_s, pct(s.coarse_map_s), s.coarse_s,
      pct(s.coarse_s), s.refine_s, pct(s.refine_s), s.smooth_s, pct(s.smooth_s));
  std::printf("  energy: voxel path %.4f -> smoothed %.4f batteries; fine fallbacks %d\n",
              s.energy_before_smoothing, s.energy_after_smoothing, s.fine_fallbacks);
  if (last.plan.feasible) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto rep = plan::verify_plan(m, last.plan);
    std::printf("  verify: %s in %.2f s (%zu samples)\n", rep.ok() ? "OK" : "VIOLATIONS",
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
                rep.samples);
  }
  std::printf("  peak memory so far (VmHWM): %.1f MiB\n",
              static_cast<double>(peak_rss_kib()) / 1024.0);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : UAVPLAN_SOURCE_DIR "/data/default.json";
  const int runs = argc > 2 ? std::stoi(argv[2]) : 3;
  const mission::Mission m = mission::read_mission(path);
  bench(m, runs, "default mission");

  // 100 × 100 macro cells (80 km): the default mission's radio and UAV, stations tiled, a power
  // station every 3rd cell on a diagonal band, start [1,1], destination [90,90].
  mission::Mission big = m;
  big.name = "grid-100";
  big.grid.rows = big.grid.cols = 100;
  big.start = {1, 1};
  big.destination = {90, 90};
  big.no_fly_cells.clear();
  big.no_fly_zones.clear();
  big.obstacles.clear();
  big.power_stations.clear();
  for (int r = 0; r < 100; r += 3)
    for (int c = 0; c < 100; c += 3) big.power_stations.push_back({r, c});
  big.base_stations.clear();
  // One ground station every 3 × 3 cells (1 156 stations): every coverage query scans them all,
  // which is what this bench shows next to the default mission's handful.
  for (int r = 0; r < 100; r += 3)
    for (int c = 0; c < 100; c += 3)
      big.base_stations.push_back(
          {std::to_string(r * 100 + c),
           channel::StationType::ground,
           {(c + 1.5) * big.grid.cell_m, (r + 1.5) * big.grid.cell_m, 25.0},
           m.base_stations.empty() ? 20.0 : m.base_stations[0].tx_power_dbm});
  bench(big, 1, "100x100 grid");
  return 0;
}
