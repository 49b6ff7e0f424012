// bench_coarse_exact — the exact solver on random missions of 20 × 20, 200 × 200 and
// 1000 × 1000 cells (8 % power stations, 10 % no-fly, 0.1 battery a move): median wall time and
// labels settled. The start and destination are drawn at random (mean distance ≈ 2/3 · side).
//
//   bench_coarse_exact [--runs 5]
#include <cstdio>
#include <cstring>

#include "bench/coarse/bench_util.hpp"
#include "coarse/exact.hpp"
#include "coarse/sweep.hpp"

using namespace uavplan::coarse;

int main(int argc, char** argv) {
  int runs = 5;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--runs") && i + 1 < argc) runs = std::atoi(argv[++i]);
  }
  for (int side : {20, 200, 1000}) {
    std::vector<double> wall, settled, reach_wall;
    int feasible = 0;
    for (int k = 0; k < runs; ++k) {
      RandomMissionParams rp;
      rp.rows = rp.cols = side;
      rp.power_stations = side * side * 8 / 100;
      rp.no_fly_fraction = 0.10;
      const MacroMap map = random_mission(rp, 42 + static_cast<std::uint64_t>(k));
      ExactStats st;
      const double t0 = bench::now_s();
      const Route r = solve_exact(map, &st);
      wall.push_back(bench::now_s() - t0);
      settled.push_back(static_cast<double>(st.labels_settled));
      feasible += r.feasible;
      const double t1 = bench::now_s();
      const auto reach = reachable_from_full(map);
      reach_wall.push_back(bench::now_s() - t1);
      (void)reach;
    }
    std::printf(
        "%4d x %-4d: solve_exact median %.5f s (labels settled %.0f, %d/%d feasible); "
        "reachable_from_full median %.5f s\n",
        side, side, bench::median(wall), bench::median(settled), feasible, runs,
        bench::median(reach_wall));
  }
  return 0;
}
