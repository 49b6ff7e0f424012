// coarse/sweep — Fig. 4 trials over threads, aggregation, random missions, Wilson intervals, CSV.
#include "coarse/sweep.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <numeric>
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

std::int64_t sweep_job_count(const SweepParams& params) {
  return static_cast<std::int64_t>(params.ps_max - params.ps_min + 1) * params.trials;
}

void check_sweep(const MacroMap& base, const SweepParams& params) {
  if (params.ps_min < 0 || params.ps_max < params.ps_min || params.trials < 1) {
    throw std::invalid_argument("coarse::run_sweep: need 0 ≤ ps_min ≤ ps_max and trials ≥ 1");
  }
  // Fail early (on the calling thread) when the grid cannot hold ps_max stations.
  (void)with_random_power_stations(base, params.ps_max, 0);
}

TrialOutcome run_trial(const MacroMap& base, const SweepParams& params, std::int64_t job) {
  TrialOutcome o;
  o.extra_ps = params.ps_min + static_cast<int>(job / params.trials);
  o.trial = static_cast<int>(job % params.trials);
  const std::uint64_t seed = trial_seed(params.seed, o.extra_ps, o.trial);
  const MacroMap map = with_random_power_stations(base, o.extra_ps, seed);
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
  return o;
}

std::vector<TrialOutcome> run_trials(const MacroMap& base, const SweepParams& params,
                                     std::span<const std::int64_t> jobs,
                                     const SweepProgress& progress) {
  check_sweep(base, params);
  const std::int64_t count = sweep_job_count(params);
  for (const std::int64_t job : jobs) {
    if (job < 0 || job >= count) {
      throw std::invalid_argument("coarse::run_trials: trial " + std::to_string(job) +
                                  " outside [0, " + std::to_string(count) + ")");
    }
  }
  const auto total = static_cast<std::int64_t>(jobs.size());
  std::vector<TrialOutcome> out(jobs.size());
  std::int64_t done = 0;
  std::mutex progress_mutex;
  util::parallel_for(jobs.size(), params.threads, [&](std::size_t i) {
    out[i] = run_trial(base, params, jobs[i]);
    if (progress) {
      const std::lock_guard<std::mutex> lock(progress_mutex);
      ++done;
      progress(done, total);
    }
  });
  return out;
}

std::vector<SweepRow> aggregate_sweep(const SweepParams& params,
                                      std::vector<TrialOutcome> outcomes) {
  if (params.ps_min < 0 || params.ps_max < params.ps_min || params.trials < 1) {
    throw std::invalid_argument("coarse::aggregate_sweep: need 0 ≤ ps_min ≤ ps_max and trials ≥ 1");
  }
  const int span = params.ps_max - params.ps_min + 1;
  const auto key = [&](const TrialOutcome& o) {
    return static_cast<std::int64_t>(o.extra_ps - params.ps_min) * params.trials + o.trial;
  };
  for (const TrialOutcome& o : outcomes) {
    if (o.extra_ps < params.ps_min || o.extra_ps > params.ps_max || o.trial < 0 ||
        o.trial >= params.trials) {
      throw std::invalid_argument("coarse::aggregate_sweep: trial (" + std::to_string(o.extra_ps) +
                                  ", " + std::to_string(o.trial) + ") is not part of the sweep");
    }
  }
  std::sort(outcomes.begin(), outcomes.end(),
            [&](const TrialOutcome& a, const TrialOutcome& b) { return key(a) < key(b); });
  // Sorted, outcome i must be job i: a smaller key repeats a job, a larger one skips job i.
  const auto name = [&](std::int64_t job) {
    return "trial (" + std::to_string(params.ps_min + job / params.trials) + ", " +
           std::to_string(job % params.trials) + ")";
  };
  const std::int64_t count = sweep_job_count(params);
  for (std::int64_t i = 0; i < count; ++i) {
    if (i >= static_cast<std::int64_t>(outcomes.size())) {
      throw std::invalid_argument("coarse::aggregate_sweep: " + name(i) + " missing");
    }
    const std::int64_t k = key(outcomes[static_cast<std::size_t>(i)]);
    if (k < i) throw std::invalid_argument("coarse::aggregate_sweep: " + name(k) + " twice");
    if (k > i) throw std::invalid_argument("coarse::aggregate_sweep: " + name(i) + " missing");
  }
  if (static_cast<std::int64_t>(outcomes.size()) > count) {
    throw std::invalid_argument("coarse::aggregate_sweep: " +
                                name(key(outcomes[static_cast<std::size_t>(count)])) + " twice");
  }

  // Sums in (n, trial) order: the same doubles whatever split the trials ran in.
  std::vector<SweepRow> rows;
  for (int k = 0; k < span; ++k) {
    SweepRow row;
    row.extra_ps = params.ps_min + k;
    row.trials = params.trials;
    int ex = 0, en = 0, enopt = 0, pa = 0, all = 0, pa_gap_n = 0;
    double sum = 0.0, sum2 = 0.0, gap = 0.0;
    for (int t = 0; t < params.trials; ++t) {
      const TrialOutcome& o = outcomes[static_cast<std::size_t>(k) * params.trials + t];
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

std::vector<SweepRow> run_sweep(const MacroMap& base, const SweepParams& params,
                                const SweepProgress& progress) {
  check_sweep(base, params);
  std::vector<std::int64_t> jobs(static_cast<std::size_t>(sweep_job_count(params)));
  std::iota(jobs.begin(), jobs.end(), std::int64_t{0});
  return aggregate_sweep(params, run_trials(base, params, jobs, progress));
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
