// bench_coarse_energy — the energy learner on seeded random missions (20 × 20 with 30 and 15 PSs,
// 40 × 40 with 60 PSs; 10 % no-fly, the paper's 0.1 battery a move): episodes and wall time to the
// optimum (medians), and the same with the uninformed zero initialisation.
//
//   bench_coarse_energy [--missions 100]
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "bench/coarse/bench_util.hpp"
#include "coarse/exact.hpp"
#include "coarse/q_learning.hpp"
#include "coarse/sweep.hpp"

using namespace uavplan::coarse;

int main(int argc, char** argv) {
  int missions = 100;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--missions") && i + 1 < argc) missions = std::atoi(argv[++i]);
  }
  struct Config {
    int side, ps;
  };
  for (const Config cfg : {Config{20, 30}, Config{20, 15}, Config{40, 60}})
    for (EnergyInit init : {EnergyInit::heuristic, EnergyInit::zero}) {
      const int n = init == EnergyInit::zero ? std::min(missions, 20) : missions;
      std::printf("%d x %d, %d PSs, ", cfg.side, cfg.side, cfg.ps);
      std::vector<double> wall, episodes, updates;
      int feasible = 0, optimal = 0;
      for (int i = 0; i < n; ++i) {
        RandomMissionParams rp;
        rp.rows = rp.cols = cfg.side;
        rp.power_stations = cfg.ps;
        const MacroMap map = random_mission(rp, 100 + static_cast<std::uint64_t>(i));
        const Route exact = solve_exact(map);
        if (!exact.feasible) continue;
        ++feasible;
        EnergyParams ep;
        ep.model.init = init;
        const double t0 = bench::now_s();
        const EnergyResult r = plan_energy(map, ep);
        wall.push_back(bench::now_s() - t0);
        episodes.push_back(static_cast<double>(r.learning.episodes_run));
        updates.push_back(static_cast<double>(r.learning.updates));
        optimal += r.route.feasible && std::abs(r.route.time_s - exact.time_s) < 1e-6;
      }
      std::printf(
          "init %-9s: %d feasible missions of %d, optimal %d; median episodes %.0f, updates %.0f, "
          "wall %.4f s (max %.4f s)\n",
          to_string(init), feasible, n, optimal, bench::median(episodes), bench::median(updates),
          bench::median(wall), wall.empty() ? 0.0 : *std::max_element(wall.begin(), wall.end()));
    }
  return 0;
}
