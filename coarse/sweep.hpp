// coarse/sweep — the paper's Fig. 4 experiment and the random missions of the quality study:
// n random power stations besides start and destination, T seeded trials per n; per n the
// fraction of trials with a feasible route (exact), the learners' success rates, the mean
// fraction of free cells from which the destination is reachable, the fraction of trials where
// it is reachable from every free cell; Wilson 95 % intervals; CSV.
//
// External documentation: paper §V, Fig. 4 (20 × 20, start (1, 1), destination (14, 14), 0.1
// battery a move: success > 0 from 10 extra PSs, ≈ 1 from 30). Trials run on std::threads; every
// trial's randomness comes from trial_seed(seed, n, trial), so the result does not depend on the
// thread count. A sweep is split into per-trial outcomes (run_trials over any set of trial
// indices) and one aggregation over all of them in (n, trial) order (aggregate_sweep), so a single
// run, shards merged later and MPI ranks produce the same rows, bit for bit.
#pragma once

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <random>
#include <span>
#include <vector>

#include "coarse/macro_map.hpp"
#include "coarse/q_learning.hpp"

namespace uavplan::coarse {

/// A binomial proportion with its Wilson score interval.
struct Proportion {
  int successes{0};
  int trials{0};
  double value{0.0};  ///< successes / trials (0 when trials = 0)
  double lo{0.0};
  double hi{1.0};
};
/// Wilson score interval (z = 1.96 → 95 %). Throws std::invalid_argument unless
/// 0 ≤ successes ≤ trials.
Proportion wilson_interval(int successes, int trials, double z = 1.96);

/// A well-mixed 64-bit seed for one trial (splitmix64 over seed, n, trial).
std::uint64_t trial_seed(std::uint64_t seed, int extra_ps, int trial);

/// The base map with its power stations other than the start removed and `extra_ps` power
/// stations placed uniformly at random on distinct regular cells (not start, destination,
/// no-fly). Throws std::invalid_argument when there are fewer regular cells than extra_ps.
MacroMap with_random_power_stations(const MacroMap& base, int extra_ps, std::uint64_t seed);

/// Random missions for the quality study: rows × cols, uniform costs, start and destination at
/// random distinct cells, `power_stations` PSs and round(no_fly_fraction · cells) no-fly cells at
/// random free cells.
struct RandomMissionParams {
  int rows{20};
  int cols{20};
  int power_stations{30};
  double no_fly_fraction{0.1};
  UniformCosts costs{};
  double recharge_s{0.0};
};
MacroMap random_mission(const RandomMissionParams& params, std::uint64_t seed);

/// Sweep parameters. Learners are optional because the paper learner costs ~0.1–1 s a trial.
struct SweepParams {
  int ps_min{0};
  int ps_max{60};
  int trials{1000};
  std::uint64_t seed{1};
  unsigned threads{0};  ///< 0 = std::thread::hardware_concurrency()
  bool run_energy{true};
  bool run_paper{false};
  EnergyParams energy{};
  PaperParams paper{};
};

/// One row of the sweep (one n).
struct SweepRow {
  int extra_ps{0};
  int trials{0};
  Proportion exact_feasible;  ///< a battery-feasible route from the start exists
  Proportion energy_success;  ///< energy learner's route feasible (trials = 0 if not run)
  Proportion paper_success;   ///< paper learner's greedy route feasible (trials = 0 if not run)
  Proportion all_reachable;   ///< destination reachable from every free cell
  double mean_reachable_fraction{0.0};  ///< mean over trials of reachable_fraction
  double reachable_fraction_ci{0.0};    ///< 1.96·sd/√T (normal approximation)
  double energy_optimal_fraction{0.0};  ///< energy route time = exact time, among exact-feasible
  double paper_mean_gap{0.0};  ///< mean (paper time / exact time − 1) over paper-feasible trials
};

/// What one trial contributes to its row: everything aggregate_sweep needs, nothing else.
struct TrialOutcome {
  int extra_ps{0};  ///< n
  int trial{0};     ///< 0 ≤ trial < SweepParams::trials
  bool exact_feasible{false};
  bool energy_feasible{false};  ///< false when the energy learner was not run
  bool energy_optimal{false};   ///< energy route time = exact time (both feasible)
  bool paper_feasible{false};   ///< false when the paper learner was not run
  double paper_gap{0.0};        ///< paper time / exact time − 1 when both feasible, else 0
  double reachable{0.0};        ///< reachable_fraction of the trial's map
  bool all_reachable{false};    ///< reachable ≥ 1
  friend bool operator==(const TrialOutcome&, const TrialOutcome&) = default;
};

/// progress(done, total) is called (serialised, from worker threads) after each trial.
using SweepProgress = std::function<void(std::int64_t done, std::int64_t total)>;

/// Trials are numbered n-major: job = (n − ps_min) · trials + trial, 0 ≤ job < sweep_job_count.
std::int64_t sweep_job_count(const SweepParams& params);

/// Throws std::invalid_argument for ps_min < 0, ps_max < ps_min, trials < 1, or a grid with too
/// few regular cells for ps_max stations.
void check_sweep(const MacroMap& base, const SweepParams& params);

/// One trial (job numbered as above); depends only on (base, params without threads, job).
TrialOutcome run_trial(const MacroMap& base, const SweepParams& params, std::int64_t job);

/// run_trial for every job in `jobs` on params.threads threads; outcome i belongs to jobs[i].
/// progress counts up to jobs.size(). Throws as check_sweep, and std::invalid_argument for a job
/// outside [0, sweep_job_count).
std::vector<TrialOutcome> run_trials(const MacroMap& base, const SweepParams& params,
                                     std::span<const std::int64_t> jobs,
                                     const SweepProgress& progress = {});

/// The rows from every trial's outcome, in any order (sorted here, so sums run in (n, trial)
/// order whatever the order the trials finished in). Only ps_min, ps_max, trials, run_energy and
/// run_paper of `params` are used. Throws std::invalid_argument unless `outcomes` holds each
/// (n, trial) of the sweep exactly once.
std::vector<SweepRow> aggregate_sweep(const SweepParams& params,
                                      std::vector<TrialOutcome> outcomes);

/// Runs the whole sweep on `base` (grid, start, destination, no-fly cells, costs, battery
/// settings): run_trials over every job, then aggregate_sweep. Throws as check_sweep.
std::vector<SweepRow> run_sweep(const MacroMap& base, const SweepParams& params,
                                const SweepProgress& progress = {});

/// CSV with a header line; one line per row; proportions as value,lo,hi.
void write_sweep_csv(std::ostream& out, const std::vector<SweepRow>& rows);

}  // namespace uavplan::coarse
