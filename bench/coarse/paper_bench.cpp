// bench_coarse_paper — the paper method (Algorithm 1, 100 000 episodes) on the coarse view of
// the default mission: wall time and Q-updates/s (median of --runs), convergence episode, the
// greedy route's minimum battery, the Fig. 2 policy; writes the Fig. 3 deltas as CSV. Each run
// also times the minimal flat-array kernel of the same rules (paper_kernel.hpp) and reports the
// learner's updates/s as a share of the kernel's, from the same runs, and checks that the
// reference implements the same rules: with its xorshift generator it must learn a route of the
// same quality, with the learner's generator exactly the learner's Q table (else exit 1).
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
/// Wall and CPU times of repeated runs of one kernel.
struct Timing {
  std::vector<double> wall, cpu;
  std::int64_t updates{0};
  template <class F>
  void time(F&& f) {
    const double w0 = bench::now_s(), c0 = bench::cpu_s();
    updates = f();
    cpu.push_back(bench::cpu_s() - c0);
    wall.push_back(bench::now_s() - w0);
  }
  double mups_wall() const { return static_cast<double>(updates) / bench::median(wall) / 1e6; }
  double mups_cpu() const { return static_cast<double>(updates) / bench::median(cpu) / 1e6; }
};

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

  // Learner and kernels alternate, so all see the same machine load; the ratio is taken from
  // the medians of the same run, in wall time and in CPU time (on a loaded machine the CPU time
  // leaves out the time the process waited for a core).
  Timing learner, minimal, minimal_mt;
  PaperResult last;
  bench::KernelResult kernel, kernel_mt;
  const std::int64_t episodes = PaperParams{}.learning.episodes;
  for (int k = 0; k < runs; ++k) {
    minimal.time([&] { return (kernel = bench::paper_kernel(map, episodes, 1)).updates; });
    minimal_mt.time([&] {
      return (kernel_mt = bench::paper_kernel<bench::LearnerRng>(map, episodes, 1)).updates;
    });
    learner.time([&] { return (last = plan_paper(map)).learning.updates; });
  }
  report("default (gridworld/stay_current/lowest)", last, bench::median(learner.wall));
  std::printf("median of %d runs, wall | CPU time (the Q table is %zu KiB: L1/L2):\n", runs,
              last.learning.q.size() * sizeof(double) / 1024);
  const auto line = [](const char* what, const Timing& t) {
    std::printf("  %-56s %6.3f | %6.3f s  %6.2f | %6.2f M updates/s  (%lld updates)\n", what,
                bench::median(t.wall), bench::median(t.cpu), t.mups_wall(), t.mups_cpu(),
                static_cast<long long>(t.updates));
  };
  line("learner (plan_paper, Algorithm 1)", learner);
  line("minimal kernel (bench/coarse/paper_kernel.hpp)", minimal);
  line("minimal kernel, learner's generator (mt19937_64 stream)", minimal_mt);
  std::printf("learner / minimal kernel: %.0f %% of its updates/s (wall), %.0f %% (CPU time)\n",
              100.0 * learner.mups_wall() / minimal.mups_wall(),
              100.0 * learner.mups_cpu() / minimal.mups_cpu());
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
  // With the learner's generator the kernel draws the learner's numbers in the learner's order
  // (with libstdc++, whose distributions it reproduces): then it is the same computation and must
  // give the same table, bit for bit.
  const bool same_q = kernel_mt.q == last.learning.q && kernel_mt.updates == last.learning.updates;
  std::printf("kernel with the learner's generator: Q table and updates %s the learner's\n",
              same_q ? "bit-identical to" : "DIFFERENT FROM");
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
  return same_route && same_q ? 0 : 1;
}
