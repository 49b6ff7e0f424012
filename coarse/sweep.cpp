// coarse/sweep — Fig. 4 trials over threads, random missions, Wilson intervals, CSV.
#include "coarse/sweep.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <ostream>
#include <stdexcept>
#include <string>

#include "coarse/exact.hpp"
#include "util/parallel.hpp"
#include "util/seed.hpp"

namespace uavplan::coarse {

Proportion wilson_interval(int successes, int trials, double z) {
  if (trials < 0 || successes < 0 || successes > trials) {
    throw std::invalid_argument("coarse::wilson_interval: need 0 ≤ successes ≤ trials");
  }
  Proportion p;
  p.successes = successes;
  p.trials = trials;
  if (trials == 0) return p;
  const double nn = trials;
  const double ph = successes / nn;
  const double z2 = z * z;
  const double centre = (ph + z2 / (2.0 * nn)) / (1.0 + z2 / nn);
  const double half = z * std::sqrt(ph * (1.0 - ph) / nn + z2 / (4.0 * nn * nn)) / (1.0 + z2 / nn);
  p.value = ph;
  p.lo = std::max(0.0, centre - half);
  p.hi = std::min(1.0, centre + half);
  return p;
}

namespace {
/// k distinct elements of `pool` (partial Fisher–Yates), in the order drawn.
std::vector<int> draw(std::vector<int> pool, int k, std::mt19937_64& rng) {
  for (int i = 0; i < k; ++i) {
    const auto j = std::uniform_int_distribution<std::size_t>(static_cast<std::size_t>(i),
                                                              pool.size() - 1)(rng);
    std::swap(pool[static_cast<std::size_t>(i)], pool[j]);
  }
  pool.resize(static_cast<std::size_t>(k));
  return pool;
}
}  // namespace

std::uint64_t trial_seed(std::uint64_t seed, int extra_ps, int trial) {
  using util::splitmix64;
  return splitmix64(splitmix64(splitmix64(seed) ^ static_cast<std::uint64_t>(extra_ps)) ^
                    static_cast<std::uint64_t>(trial));
}

MacroMap with_random_power_stations(const MacroMap& base, int extra_ps, std::uint64_t seed) {
  if (extra_ps < 0)
    throw std::invalid_argument("coarse::with_random_power_stations: extra_ps must be ≥ 0");
  MacroMap map = base;
  std::vector<int> pool;
  for (int i = 0; i < map.num_cells(); ++i) {
    const Cell c = map.cell(i);
    if (c == map.start()) continue;
    if (map.is_power_station(c)) map.set_kind(c, CellKind::regular);
    if (map.kind(c) == CellKind::regular) pool.push_back(i);
  }
  if (static_cast<int>(pool.size()) < extra_ps) {
    throw std::invalid_argument("coarse::with_random_power_stations: only " +
                                std::to_string(pool.size()) + " regular cells for " +
                                std::to_string(extra_ps) + " power stations");
  }
  std::mt19937_64 rng(seed);
  for (int i : draw(pool, extra_ps, rng)) map.set_kind(map.cell(i), CellKind::power_station);
  return map;
}

MacroMap random_mission(const RandomMissionParams& p, std::uint64_t seed) {
  MacroMap map(p.rows, p.cols, p.costs);
  map.set_recharge_s(p.recharge_s);
  const int n = map.num_cells();
  const int no_fly = static_cast<int>(std::lround(p.no_fly_fraction * n));
  if (p.power_stations < 0 || p.no_fly_fraction < 0.0 || 2 + no_fly + p.power_stations > n) {
    throw std::invalid_argument(
        "coarse::random_mission: too many power stations / no-fly cells for the grid");
  }
  std::mt19937_64 rng(seed);
  std::vector<int> all(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) all[static_cast<std::size_t>(i)] = i;
  const std::vector<int> pick = draw(all, 2 + no_fly + p.power_stations, rng);
  map.set_endpoints(map.cell(pick[0]), map.cell(pick[1]));
  for (int i = 0; i < no_fly; ++i)
    map.set_kind(map.cell(pick[static_cast<std::size_t>(2 + i)]), CellKind::no_fly);
  for (int i = 0; i < p.power_stations; ++i) {
    map.set_kind(map.cell(pick[static_cast<std::size_t>(2 + no_fly + i)]), CellKind::power_station);
  }
  return map;
}

namespace {
struct TrialOutcome {
  bool exact_feasible{false};
  bool energy_feasible{false};
  bool energy_optimal{false};
  bool paper_feasible{false};
  double paper_gap{0.0};
  double reachable{0.0};
  bool all_reachable{false};
};
}  // namespace

std::vector<SweepRow> run_sweep(const MacroMap& base, const SweepParams& params,
                                const SweepProgress& progress) {
  if (params.ps_min < 0 || params.ps_max < params.ps_min || params.trials < 1) {
    throw std::invalid_argument("coarse::run_sweep: need 0 ≤ ps_min ≤ ps_max and trials ≥ 1");
  }
  const int span = params.ps_max - params.ps_min + 1;
  const std::int64_t total = static_cast<std::int64_t>(span) * params.trials;
  // Fail early (on the calling thread) when the grid cannot hold ps_max stations.
  (void)with_random_power_stations(base, params.ps_max, 0);
  std::vector<TrialOutcome> out(static_cast<std::size_t>(total));
  std::int64_t done = 0;
  std::mutex progress_mutex;
  util::parallel_for(static_cast<std::size_t>(total), params.threads, [&](std::size_t job_index) {
    const auto job = static_cast<std::int64_t>(job_index);
    const int n = params.ps_min + static_cast<int>(job / params.trials);
    const int trial = static_cast<int>(job % params.trials);
    const std::uint64_t seed = trial_seed(params.seed, n, trial);
    const MacroMap map = with_random_power_stations(base, n, seed);
    TrialOutcome& o = out[job_index];
    const Route exact = solve_exact(map);
    o.exact_feasible = exact.feasible;
    const auto reach = reachable_from_full(map);
    o.reachable = reachable_fraction(map, reach);
    o.all_reachable = o.reachable >= 1.0;
    if (params.run_energy) {
      EnergyParams ep = params.energy;
      ep.learning.seed = util::splitmix64(seed ^ 0xe4e5ULL);
      const EnergyResult er = plan_energy(map, ep);
      o.energy_feasible = er.route.feasible;
      o.energy_optimal =
          exact.feasible && er.route.feasible &&
          std::abs(er.route.time_s - exact.time_s) <= 1e-6 * std::max(1.0, exact.time_s);
    }
    if (params.run_paper) {
      PaperParams pp = params.paper;
      pp.learning.seed = util::splitmix64(seed ^ 0x9a9eULL);
      const PaperResult pr = plan_paper(map, pp);
      o.paper_feasible = pr.route.feasible;
      if (pr.route.feasible && exact.feasible) o.paper_gap = pr.route.time_s / exact.time_s - 1.0;
    }
    if (progress) {
      const std::lock_guard<std::mutex> lock(progress_mutex);
      ++done;
      progress(done, total);
    }
  });

  // Aggregate in (n, trial) order: independent of the thread count.
  std::vector<SweepRow> rows;
  for (int k = 0; k < span; ++k) {
    SweepRow row;
    row.extra_ps = params.ps_min + k;
    row.trials = params.trials;
    int ex = 0, en = 0, enopt = 0, pa = 0, all = 0, pa_gap_n = 0;
    double sum = 0.0, sum2 = 0.0, gap = 0.0;
    for (int t = 0; t < params.trials; ++t) {
      const TrialOutcome& o = out[static_cast<std::size_t>(k) * params.trials + t];
      ex += o.exact_feasible;
      en += o.energy_feasible;
      enopt += o.energy_optimal;
      pa += o.paper_feasible;
      all += o.all_reachable;
      sum += o.reachable;
      sum2 += o.reachable * o.reachable;
      if (o.paper_feasible && o.exact_feasible) {
        gap += o.paper_gap;
        ++pa_gap_n;
      }
    }
    const double T = params.trials;
    row.exact_feasible = wilson_interval(ex, params.trials);
    row.energy_success =
        wilson_interval(params.run_energy ? en : 0, params.run_energy ? params.trials : 0);
    row.paper_success =
        wilson_interval(params.run_paper ? pa : 0, params.run_paper ? params.trials : 0);
    row.all_reachable = wilson_interval(all, params.trials);
    row.mean_reachable_fraction = sum / T;
    const double var = params.trials > 1 ? std::max(0.0, (sum2 - sum * sum / T) / (T - 1.0)) : 0.0;
    row.reachable_fraction_ci = 1.96 * std::sqrt(var / T);
    row.energy_optimal_fraction = ex > 0 ? static_cast<double>(enopt) / ex : 0.0;
    row.paper_mean_gap = pa_gap_n > 0 ? gap / pa_gap_n : 0.0;
    rows.push_back(row);
  }
  return rows;
}

void write_sweep_csv(std::ostream& out, const std::vector<SweepRow>& rows) {
  out << "extra_ps,trials,exact_feasible,exact_lo,exact_hi,energy_success,energy_lo,energy_hi,"
         "paper_success,paper_lo,paper_hi,all_reachable,all_reachable_lo,all_reachable_hi,"
         "mean_reachable_fraction,reachable_fraction_ci95,energy_optimal_fraction,paper_mean_gap\n";
  auto prop = [&](const Proportion& p) {
    if (p.trials == 0) {
      out << ",,";
    } else {
      out << p.value << ',' << p.lo << ',' << p.hi;
    }
  };
  for (const SweepRow& r : rows) {
    out << r.extra_ps << ',' << r.trials << ',';
    prop(r.exact_feasible);
    out << ',';
    prop(r.energy_success);
    out << ',';
    prop(r.paper_success);
    out << ',';
    prop(r.all_reachable);
    out << ',' << r.mean_reachable_fraction << ',' << r.reachable_fraction_ci << ',';
    if (r.energy_success.trials > 0) out << r.energy_optimal_fraction;
    out << ',';
    if (r.paper_success.trials > 0) out << r.paper_mean_gap;
    out << '\n';
  }
}

}  // namespace uavplan::coarse
