// bench_coarse_paper — the paper method (Algorithm 1, 100 000 episodes) on the coarse view of
// the default mission: wall time and Q-updates/s (median of --runs), convergence episode, the
// greedy route's minimum battery, the Fig. 2 policy; writes the Fig. 3 deltas as CSV. Each run
// also times the minimal flat-array kernel of the same rules (paper_kernel.hpp) and reports the
// learner's updates/s as a share of the kernel's, from the same runs; exit 1 if the kernel does
// not learn a route of the same quality (a check that the reference implements the same rules).
// With --readings: every reading of what the paper leaves open (t schedule × off-grid rule ×
// tie-breaking), one run each.
//
//   bench_coarse_paper [--fixture default_mission.txt] [--runs 3] [--deltas deltas.csv]
//   [--readings]
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>

#include "bench/coarse/bench_util.hpp"
#include "bench/coarse/paper_kernel.hpp"
#include "coarse/exact.hpp"
#include "coarse/q_learning.hpp"

using namespace uavplan::coarse;

namespace {
void report(const char* label, const PaperResult& r, double wall_s) {
  std::printf(
      "%-44s %7.2f s %6.1f Mupd/s  conv %6lld  capped %6lld  reaches D %d  feasible %d  "
      "moves %3d  min battery %.2f  no-fly %d  loop %d\n",
      label, wall_s, static_cast<double>(r.learning.updates) / wall_s / 1e6,
      static_cast<long long>(r.learning.convergence_episode.value_or(-1)),
      static_cast<long long>(r.learning.capped_episodes), r.route.reached_destination,
      r.route.feasible, r.route.moves(), r.route.min_battery, r.route.no_fly_crossed, r.route.loop);
}
}  // namespace

int main(int argc, char** argv) {
  std::string fixture = "default_mission.txt", deltas_path;
  int runs = 3;
  bool readings = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--fixture") && i + 1 < argc)
      fixture = argv[++i];
    else if (!std::strcmp(argv[i], "--runs") && i + 1 < argc)
      runs = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--deltas") && i + 1 < argc)
      deltas_path = argv[++i];
    else if (!std::strcmp(argv[i], "--readings"))
      readings = true;
    else {
      std::fprintf(stderr, "usage: %s [--fixture F] [--runs N] [--deltas CSV] [--readings]\n",
                   argv[0]);
      return 2;
    }
  }
  const MacroMap map = bench::load_fixture(fixture, bench::default_mission_costs());
  const Route exact = solve_exact(map);
  std::printf("mission %s: exact %s, %d moves, %.0f s, min battery %.4f\n", fixture.c_str(),
              exact.feasible ? "feasible" : exact.reason.c_str(), exact.moves(), exact.time_s,
              exact.min_battery);

  if (readings) {
    for (EpsilonSchedule sched : {EpsilonSchedule::gridworld, EpsilonSchedule::per_episode}) {
      for (OffGridRule og : {OffGridRule::stay_current_reward, OffGridRule::stay_regular_reward,
                             OffGridRule::forbidden}) {
        for (TieBreak tie : {TieBreak::lowest_index, TieBreak::random}) {
          PaperParams p;
          p.off_grid = og;
          p.learning.epsilon_schedule = sched;
          p.learning.tie_break = tie;
          // The literal reading loops at the start: every episode hits the cap, so it is run
          // with 20 000 episodes × 1 000 moves to stay affordable.
          if (sched == EpsilonSchedule::per_episode) {
            p.learning.episodes = 20000;
            p.learning.max_steps_per_episode = 1000;
          }
          const double t0 = bench::now_s();
          const PaperResult r = plan_paper(map, p);
          const std::string label =
              std::string(to_string(sched)) + "/" + to_string(og) + "/" + to_string(tie);
          report(label.c_str(), r, bench::now_s() - t0);
        }
      }
    }
    return 0;
  }

  // Learner and kernel alternate, so both see the same machine load; the ratio is taken from
  // the medians of the same run.
  std::vector<double> wall, kernel_wall;
  PaperResult last;
  bench::KernelResult kernel;
  for (int k = 0; k < runs; ++k) {
    double t0 = bench::now_s();
    kernel = bench::paper_kernel(map, PaperParams{}.learning.episodes, 1);
    kernel_wall.push_back(bench::now_s() - t0);
    t0 = bench::now_s();
    last = plan_paper(map);
    wall.push_back(bench::now_s() - t0);
  }
  report("default (gridworld/stay_current/lowest)", last, bench::median(wall));
  const double learner_mups =
      static_cast<double>(last.learning.updates) / bench::median(wall) / 1e6;
  const double kernel_mups = static_cast<double>(kernel.updates) / bench::median(kernel_wall) / 1e6;
  std::printf(
      "median of %d runs: %.3f s, %lld updates, %.2f M updates/s (bounded by the dependent "
      "load of Q[s1] + rng per move; the table is %zu KiB and stays in L1/L2)\n",
      runs, bench::median(wall), static_cast<long long>(last.learning.updates), learner_mups,
      last.learning.q.size() * sizeof(double) / 1024);
  std::printf(
      "minimal kernel (bench/coarse/paper_kernel.hpp), same runs: %.3f s, %lld updates, "
      "%.2f M updates/s\n",
      bench::median(kernel_wall), static_cast<long long>(kernel.updates), kernel_mups);
  std::printf("learner / kernel: %.0f %% of the kernel's updates/s\n",
              100.0 * learner_mups / kernel_mups);
  // The kernel draws other random numbers, so its Q differs; what it learns must not. The cells
  // between two power stations vary with the seed for the learner too (equally long staircases),
  // so "the same route" is: feasible, as many moves, the same recharge stops, the same minimum
  // battery; and its policy letters agree with the learner's about as often as the learner's
  // agree with another seed's.
  const auto stops = [](const Route& r) {
    std::vector<Cell> out;
    for (const auto& st : r.steps)
      if (st.recharge) out.push_back(st.cell);
    return out;
  };
  const Route kernel_route = simulate_route(map, bench::kernel_route(map, kernel));
  const bool same_route = kernel_route.feasible == last.route.feasible &&
                          kernel_route.moves() == last.route.moves() &&
                          stops(kernel_route) == stops(last.route) &&
                          kernel_route.min_battery == last.route.min_battery;
  PaperParams other_seed;
  other_seed.learning.seed = PaperParams{}.learning.seed + 1;
  const PaperResult other = plan_paper(map, other_seed);
  const auto agree = [&](const std::vector<std::string>& x, const std::vector<std::string>& y) {
    int n = 0;
    for (std::size_t r = 0; r < x.size(); ++r)
      for (std::size_t c = 0; c < x[r].size(); ++c) n += x[r][c] == y[r][c];
    return n;
  };
  std::printf(
      "kernel's greedy route: %s, %d moves, %zu recharge stops, min battery %.2f — %s the "
      "learner's; policy letters agree with the learner's in %d of %d cells (learner with seed "
      "%llu: %d)\n",
      kernel_route.feasible ? "feasible" : "infeasible", kernel_route.moves(),
      stops(kernel_route).size(), kernel_route.min_battery, same_route ? "as" : "NOT AS",
      agree(bench::kernel_policy(map, kernel), last.policy), map.num_cells(),
      static_cast<unsigned long long>(other_seed.learning.seed), agree(other.policy, last.policy));
  std::printf("greedy route: %s\n", last.route.feasible ? "feasible" : last.route.reason.c_str());
  std::printf("route:");
  for (const auto& s : last.route.steps)
    std::printf(" (%d,%d)%.2f%s", s.cell.row, s.cell.col, s.battery, s.recharge ? "R" : "");
  std::printf("\npolicy (Fig. 2):\n");
  for (const auto& row : last.policy) std::printf("  %s\n", row.c_str());
  if (!deltas_path.empty()) {
    std::ofstream out(deltas_path);
    out << "episode,delta\n";
    for (std::size_t i = 0; i < last.learning.deltas.size(); ++i)
      out << i << ',' << last.learning.deltas[i] << '\n';
    std::printf("deltas written to %s\n", deltas_path.c_str());
  }
  return same_route ? 0 : 1;
}
