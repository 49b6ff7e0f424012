// bench_coarse_sweep — the paper's Fig. 4 experiment: 20 × 20, start (1, 1), destination
// (14, 14), 0.1 battery a move, no no-fly cells, n = 0 … 60 extra random PSs, --trials trials
// each with the exact solver and the energy learner; the paper learner on n = 0, 10, … 60 with
// --paper-trials trials (100 000 episodes each is ~0.5 s a trial). Writes CSVs; prints wall time.
//
//   bench_coarse_sweep [--trials 1000] [--paper-trials 20] [--threads 0] [--csv fig4.csv]
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>

#include "bench/coarse/bench_util.hpp"
#include "coarse/sweep.hpp"

using namespace uavplan::coarse;

int main(int argc, char** argv) {
  int trials = 1000, paper_trials = 20;
  unsigned threads = 0;
  std::string csv = "fig4.csv";
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--trials") && i + 1 < argc)
      trials = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--paper-trials") && i + 1 < argc)
      paper_trials = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--threads") && i + 1 < argc)
      threads = static_cast<unsigned>(std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--csv") && i + 1 < argc)
      csv = argv[++i];
  }
  MacroMap base(20, 20);
  base.set_endpoints({1, 1}, {14, 14});
  SweepParams p;
  p.ps_min = 0;
  p.ps_max = 60;
  p.trials = trials;
  p.threads = threads;
  p.run_energy = true;
  p.run_paper = false;
  double t0 = bench::now_s();
  const auto rows = run_sweep(base, p, [](std::int64_t done, std::int64_t total) {
    if (done % 2000 == 0 || done == total)
      std::fprintf(stderr, "\r%lld/%lld", static_cast<long long>(done),
                   static_cast<long long>(total));
  });
  const double wall = bench::now_s() - t0;
  std::fprintf(stderr, "\n");
  {
    std::ofstream out(csv);
    write_sweep_csv(out, rows);
  }
  std::printf(
      "exact + energy: 61 × %d trials in %.1f s (%.2f ms a trial incl. energy learner); CSV %s\n",
      trials, wall, 1e3 * wall / (61.0 * trials), csv.c_str());
  std::printf("  n  exact_feasible [95%% CI]   energy   all_reachable  mean_reachable\n");
  for (const auto& r : rows) {
    if (r.extra_ps % 5 != 0) continue;
    std::printf(" %2d  %.3f [%.3f, %.3f]   %.3f    %.3f          %.3f\n", r.extra_ps,
                r.exact_feasible.value, r.exact_feasible.lo, r.exact_feasible.hi,
                r.energy_success.value, r.all_reachable.value, r.mean_reachable_fraction);
  }
  if (paper_trials > 0) {
    std::vector<SweepRow> paper_rows;
    t0 = bench::now_s();
    for (int n = 0; n <= 60; n += 10) {
      SweepParams q = p;
      q.ps_min = q.ps_max = n;
      q.trials = paper_trials;
      q.run_energy = false;
      q.run_paper = true;
      const auto r = run_sweep(base, q);
      paper_rows.push_back(r.front());
    }
    const double pw = bench::now_s() - t0;
    const std::string pcsv = csv.substr(0, csv.rfind('.')) + "_paper.csv";
    std::ofstream out(pcsv);
    write_sweep_csv(out, paper_rows);
    std::printf(
        "paper learner: 7 × %d trials in %.1f s (%.2f s a trial); a full 61 × 1000 sweep would "
        "take "
        "≈ %.1f h at this rate; CSV %s\n",
        paper_trials, pw, pw / (7.0 * paper_trials), pw / (7.0 * paper_trials) * 61000 / 3600,
        pcsv.c_str());
    for (const auto& r : paper_rows) {
      std::printf(" %2d  exact %.3f  paper %.3f [%.3f, %.3f]  mean gap %.3f\n", r.extra_ps,
                  r.exact_feasible.value, r.paper_success.value, r.paper_success.lo,
                  r.paper_success.hi, r.paper_mean_gap);
    }
  }
  return 0;
}
