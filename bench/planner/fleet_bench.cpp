// bench_fleet — issue 13 §3: the coarse fleet planner (coarse/fleet.hpp) on random fleets.
// 20 × 20 and 40 × 40 maps with the paper's move costs (0.1 of a battery, 60 s), 4 % of the
// cells 1-pad power stations, 8 % no-fly, every UAV's start a station; 2–16 UAVs with random
// start and destination (each feasible alone) crossing at least half the grid; recharges drawn
// from {60, 120, …, 300} s per trial; ticks of 60 s. Per row (TRIALS fleets): median plan time,
// sum of arrivals over the lower bound (sum of single-UAV optima, pads ignored), waits per
// UAV, pad conflicts resolved on the way to the answer, CBS nodes, how many answers CBS proved
// optimal and how many fell back to prioritized planning (node limit).
// Usage: bench_fleet [TRIALS=5] [MAX_NODES=2000]. Output: a Markdown table (README "Fleets").
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "coarse/exact.hpp"
#include "coarse/fleet.hpp"

using namespace uavplan::coarse;

namespace {

struct Row {
  double time_s, ratio, wait_s, conflicts, nodes;
  bool optimal, fallback, feasible;
};

Row one_trial(int n, int agents, std::uint32_t seed, std::int64_t max_nodes) {
  std::mt19937 rng(seed);
  MacroMap base(n, n);
  // The map's own start (0, 0) and destination (n−1, n−1) keep their kinds until set_endpoints.
  std::vector<int> cells;
  for (int i = 1; i + 1 < n * n; ++i) cells.push_back(i);
  std::shuffle(cells.begin(), cells.end(), rng);
  const int stations = n * n * 4 / 100, no_fly = n * n * 8 / 100;
  std::vector<int> pads(static_cast<std::size_t>(n * n), 0);
  std::size_t next = 0;
  for (int i = 0; i < stations; ++i, ++next) {
    base.set_kind(base.cell(cells[next]), CellKind::power_station);
    pads[static_cast<std::size_t>(cells[next])] = 1;
  }
  for (int i = 0; i < no_fly; ++i, ++next) base.set_kind(base.cell(cells[next]), CellKind::no_fly);
  const double recharge_s = 60.0 * static_cast<double>(1 + rng() % 5);
  base.set_recharge_s(recharge_s);
  FleetProblem p;
  p.tick_s = 60.0;
  p.hover_energy_per_s = 1.0 / 600.0;
  p.max_nodes = max_nodes;
  std::vector<int> used;
  std::uniform_int_distribution<int> any(0, n * n - 1);
  std::vector<Cell> starts;
  while (static_cast<int>(p.agents.size()) < agents) {
    const int s = any(rng), d = any(rng);
    const Cell cs = base.cell(s), cd = base.cell(d);
    if (std::abs(cs.row - cd.row) + std::abs(cs.col - cd.col) < n / 2) continue;
    if (base.is_no_fly(cs) || base.is_no_fly(cd)) continue;
    if (std::find(used.begin(), used.end(), s) != used.end() ||
        std::find(used.begin(), used.end(), d) != used.end())
      continue;
    MacroMap m = base;
    m.set_endpoints(cs, cd);
    if (!solve_exact(m).feasible) continue;
    used.push_back(s);
    used.push_back(d);
    starts.push_back(cs);
    p.agents.push_back({m, 0.0});
    pads[static_cast<std::size_t>(s)] = std::max(1, pads[static_cast<std::size_t>(s)]);
    pads[static_cast<std::size_t>(d)] = std::max(1, pads[static_cast<std::size_t>(d)]);
  }
  // Every start is a station of every map (SPEC).
  for (auto& a : p.agents)
    for (Cell c : starts)
      if (c != a.map.start() && c != a.map.destination())
        a.map.set_kind(c, CellKind::power_station);
  p.pads = pads;
  const auto t0 = std::chrono::steady_clock::now();
  const FleetResult r = solve_fleet(p);
  Row row{};
  row.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  row.feasible = r.feasible;
  if (!r.feasible) return row;
  int lb = 0, waits = 0;
  for (int t : r.lower_bound_ticks) lb += t;
  for (const FleetPath& f : r.paths) waits += f.wait_ticks(to_ticks(recharge_s, 60.0));
  row.ratio = static_cast<double>(r.sum_ticks) / lb;
  row.wait_s = 60.0 * waits / agents;
  row.conflicts = r.stats.conflicts_resolved;
  row.nodes = static_cast<double>(r.stats.cbs_nodes);
  row.optimal = r.stats.optimal;
  row.fallback = r.stats.fallback;
  return row;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const int trials = argc > 1 ? std::atoi(argv[1]) : 5;
  const std::int64_t max_nodes = argc > 2 ? std::atoll(argv[2]) : 2000;
  std::printf(
      "| grid | UAVs | plan time (median) | sum / lower bound (mean, max) | wait per UAV "
      "| conflicts resolved | CBS nodes (median) | optimal | fallback |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  for (int n : {20, 40}) {
    for (int agents : {2, 4, 8, 16}) {
      std::vector<double> t, ratio, wait, conf, nodes;
      int optimal = 0, fallback = 0, feasible = 0;
      for (int k = 0; k < trials; ++k) {
        const Row r =
            one_trial(n, agents, static_cast<std::uint32_t>(1000 * n + 37 * agents + k), max_nodes);
        t.push_back(r.time_s);
        if (!r.feasible) continue;
        ++feasible;
        ratio.push_back(r.ratio);
        wait.push_back(r.wait_s);
        conf.push_back(r.conflicts);
        nodes.push_back(r.nodes);
        optimal += r.optimal ? 1 : 0;
        fallback += r.fallback ? 1 : 0;
      }
      double mean_ratio = 0.0, max_ratio = 0.0, mean_wait = 0.0, mean_conf = 0.0;
      for (std::size_t i = 0; i < ratio.size(); ++i) {
        mean_ratio += ratio[i] / static_cast<double>(ratio.size());
        max_ratio = std::max(max_ratio, ratio[i]);
        mean_wait += wait[i] / static_cast<double>(wait.size());
        mean_conf += conf[i] / static_cast<double>(conf.size());
      }
      std::printf("| %d × %d | %d | %.3f s | %.4f, %.4f | %.0f s | %.1f | %.0f | %d/%d | %d/%d |\n",
                  n, n, agents, median(t), mean_ratio, max_ratio, mean_wait, mean_conf,
                  median(nodes), optimal, feasible, fallback, feasible);
      std::fflush(stdout);
    }
  }
  return 0;
}
