// The fine quality study (docs/fine.md) with timings: N seeded random macro cells
// (tests/fine/random_cells.hpp; the slow test test_fine_quality asserts the same figures for N =
// 500): agreement of the Q-learner with the exact solver, episodes to convergence, solve times, and
// NLopt smoothing savings.
//   build-fine/bench/fine/bench_fine_quality [N=500] [first_seed=1000]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "fine/fine_planner.hpp"
#include "fine/smoothing.hpp"
#include "tests/fine/random_cells.hpp"

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
double pct(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

}  // namespace

int main(int argc, char** argv) {
  using namespace uavplan;
  const long n = argc > 1 ? std::atol(argv[1]) : 500;
  const long first = argc > 2 ? std::atol(argv[2]) : 1000;
  int found = 0, none = 0, agree_status = 0, within1 = 0, exact_equal = 0, converged = 0,
      roundoff = 0;
  std::vector<double> t_exact_ms, t_q_ms, episodes, steps, t_smooth_ms, saved_pct, gap_pct;
  using clock = std::chrono::steady_clock;
  for (long i = 0; i < n; ++i) {
    const auto seed = static_cast<std::uint64_t>(first + i);
    const fine::testing::RandomCell rc = fine::testing::random_cell(seed);
    auto t0 = clock::now();
    const fine::FinePath e = fine::solve_exact(rc.map, rc.query, rc.mission.uav);
    auto t1 = clock::now();
    const fine::FinePath q =
        fine::solve_q(rc.map, rc.query, rc.mission.uav, fine::FineQParams{}, seed);
    auto t2 = clock::now();
    t_exact_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    t_q_ms.push_back(std::chrono::duration<double, std::milli>(t2 - t1).count());
    if (q.status == e.status) ++agree_status;
    if (fine::check_path(rc.map, rc.query, rc.mission.uav, q) != "") {
      std::printf("INVALID learner path: seed %llu (%s)\n", static_cast<unsigned long long>(seed),
                  rc.description.c_str());
    }
    if (e.status != fine::FineStatus::found) {
      ++none;
      continue;
    }
    ++found;
    episodes.push_back(static_cast<double>(q.episodes));
    steps.push_back(static_cast<double>(q.steps));
    if (q.converged) ++converged;
    if (q.status == fine::FineStatus::found) {
      // A start already on the goal costs 0 for both: gap 0.
      const double gap =
          e.energy > 0.0 ? (q.energy - e.energy) / e.energy : (q.energy > 0.0 ? 1.0 : 0.0);
      gap_pct.push_back(100.0 * gap);
      if (gap <= 0.01 + 1e-12) ++within1;
      if (gap <= 1e-12) ++exact_equal;
    }
    if (e.waypoints_W.size() >= 3) {
      const fine::FreeSpace space(rc.mission, fine::make_world(rc.mission),
                                  fine::make_coverage(rc.mission));
      const auto t3 = clock::now();
      const fine::SmoothResult s = fine::smooth_path(
          e.waypoints_W, space, rc.mission.uav, fine::SmoothParams{},
          fine::macro_bounds_W(rc.mission.grid, rc.cell, rc.mission.grid.altitudes_m.back()));
      t_smooth_ms.push_back(std::chrono::duration<double, std::milli>(clock::now() - t3).count());
      saved_pct.push_back(100.0 * s.energy_saved() / s.energy_before);
      if (s.roundoff_limited) ++roundoff;
    }
  }
  std::printf("fine quality study: %ld random cells (seeds %ld..%ld)\n", n, first, first + n - 1);
  std::printf("  crossings (exact found) %d, no crossing %d; status agreement %d/%ld\n", found,
              none, agree_status, n);
  std::printf("  learner within 1%% of exact: %d/%d (%.2f %%), identical energy %d, converged %d\n",
              within1, found, 100.0 * within1 / std::max(1, found), exact_equal, converged);
  std::printf("  energy gap learner vs exact: median %.4f %%, max %.4f %%\n", median(gap_pct),
              gap_pct.empty() ? 0.0 : *std::max_element(gap_pct.begin(), gap_pct.end()));
  std::printf("  episodes to convergence: median %.0f, p95 %.0f, max %.0f; steps median %.0f\n",
              median(episodes), pct(episodes, 0.95),
              episodes.empty() ? 0.0 : *std::max_element(episodes.begin(), episodes.end()),
              median(steps));
  std::printf("  solve time: exact median %.3f ms, Q-learner median %.3f ms (p95 %.3f ms)\n",
              median(t_exact_ms), median(t_q_ms), pct(t_q_ms, 0.95));
  std::printf(
      "  smoothing (shortcut + NLopt SBPLX) of the exact voxel path: %zu paths, energy saved "
      "median %.2f %% (p10 %.2f, p90 %.2f), time median %.3f ms, roundoff_limited %d\n",
      saved_pct.size(), median(saved_pct), pct(saved_pct, 0.1), pct(saved_pct, 0.9),
      median(t_smooth_ms), roundoff);
  return 0;
}
