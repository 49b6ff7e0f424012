// Sweep (Fig. 4): Wilson intervals, random placement, thread-count independence, CSV.
#include "coarse/sweep.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <sstream>

#include "coarse/exact.hpp"

namespace uavplan::coarse {
namespace {

using ::testing::HasSubstr;

TEST(Sweep, WilsonInterval) {
  // Reference values (Wilson score, z = 1.96).
  const Proportion a = wilson_interval(0, 10);
  EXPECT_DOUBLE_EQ(a.value, 0.0);
  EXPECT_NEAR(a.lo, 0.0, 1e-12);
  EXPECT_NEAR(a.hi, 0.27753, 1e-4);
  const Proportion b = wilson_interval(5, 10);
  EXPECT_NEAR(b.lo, 0.23659, 1e-4);
  EXPECT_NEAR(b.hi, 0.76341, 1e-4);
  EXPECT_THROW((void)wilson_interval(3, 2), std::invalid_argument);
}

TEST(Sweep, RandomPowerStations) {
  MacroMap base(20, 20);
  base.set_endpoints({1, 1}, {14, 14});
  base.set_kind({3, 3}, CellKind::power_station);  // replaced by the random ones
  base.set_kind({5, 5}, CellKind::no_fly);
  const MacroMap m = with_random_power_stations(base, 25, 99);
  EXPECT_EQ(m.count(CellKind::power_station), 26);  // + the start
  EXPECT_TRUE(m.is_no_fly({5, 5}));
  EXPECT_EQ(m.start(), (Cell{1, 1}));
  EXPECT_EQ(m.destination(), (Cell{14, 14}));
  EXPECT_EQ(to_ascii(m), to_ascii(with_random_power_stations(base, 25, 99)));
  EXPECT_NE(to_ascii(m), to_ascii(with_random_power_stations(base, 25, 100)));
  EXPECT_THROW((void)with_random_power_stations(MacroMap(2, 2), 3, 1), std::invalid_argument);
  EXPECT_NE(trial_seed(1, 10, 0), trial_seed(1, 10, 1));
  EXPECT_NE(trial_seed(1, 10, 0), trial_seed(1, 11, 0));
}

TEST(Sweep, IndependentOfThreadCount) {
  MacroMap base(10, 10);
  base.set_endpoints({1, 1}, {8, 8});
  SweepParams p;
  p.ps_min = 0;
  p.ps_max = 4;
  p.trials = 12;
  p.seed = 5;
  p.run_paper = true;
  p.paper.learning.episodes = 300;
  p.threads = 1;
  std::int64_t calls = 0, last = 0;
  const auto one = run_sweep(base, p, [&](std::int64_t done, std::int64_t total) {
    ++calls;
    last = done;
    EXPECT_EQ(total, 60);
  });
  EXPECT_EQ(calls, 60);
  EXPECT_EQ(last, 60);
  p.threads = 3;
  const auto three = run_sweep(base, p);
  std::ostringstream a, b;
  write_sweep_csv(a, one);
  write_sweep_csv(b, three);
  EXPECT_EQ(a.str(), b.str());
  EXPECT_THAT(a.str(), HasSubstr("extra_ps,trials,exact_feasible"));
  ASSERT_EQ(one.size(), 5u);
  // 18 moves between (1,1) and (8,8) with 10 a charge and no extra PS: never feasible.
  EXPECT_EQ(one[0].exact_feasible.successes, 0);
  for (const SweepRow& r : one) {
    // The energy learner succeeds exactly when a route exists and is then optimal.
    EXPECT_EQ(r.energy_success.successes, r.exact_feasible.successes);
    if (r.exact_feasible.successes > 0) {
      EXPECT_DOUBLE_EQ(r.energy_optimal_fraction, 1.0);
    }
    EXPECT_LE(r.paper_success.successes, r.exact_feasible.successes);
    EXPECT_LE(r.all_reachable.successes, r.exact_feasible.successes);
  }
}

TEST(Sweep, ShardsAggregateLikeOneRun) {
  MacroMap base(10, 10);
  base.set_endpoints({1, 1}, {8, 8});
  SweepParams p;
  p.ps_min = 1;
  p.ps_max = 5;
  p.trials = 7;
  p.seed = 11;
  p.run_paper = true;
  p.paper.learning.episodes = 200;
  p.threads = 2;
  std::ostringstream whole;
  write_sweep_csv(whole, run_sweep(base, p));

  // Three interleaved shards, each on its own, gathered in a scrambled order.
  ASSERT_EQ(sweep_job_count(p), 35);
  std::vector<TrialOutcome> all;
  for (std::int64_t shard = 0; shard < 3; ++shard) {
    std::vector<std::int64_t> jobs;
    for (std::int64_t j = shard; j < sweep_job_count(p); j += 3) jobs.push_back(j);
    std::int64_t last_total = 0;
    const auto part =
        run_trials(base, p, jobs, [&](std::int64_t, std::int64_t total) { last_total = total; });
    EXPECT_EQ(last_total, static_cast<std::int64_t>(jobs.size()));
    ASSERT_EQ(part.size(), jobs.size());
    for (std::size_t i = 0; i < jobs.size(); ++i) {
      EXPECT_EQ(part[i], run_trial(base, p, jobs[i]));
      EXPECT_EQ(part[i].extra_ps, p.ps_min + static_cast<int>(jobs[i] / p.trials));
      EXPECT_EQ(part[i].trial, static_cast<int>(jobs[i] % p.trials));
    }
    all.insert(all.end(), part.begin(), part.end());
  }
  std::shuffle(all.begin(), all.end(), std::mt19937_64(3));
  std::ostringstream merged;
  write_sweep_csv(merged, aggregate_sweep(p, all));
  EXPECT_EQ(merged.str(), whole.str());

  // Every (n, trial) exactly once.
  std::vector<TrialOutcome> missing(all.begin() + 1, all.end());
  EXPECT_THROW((void)aggregate_sweep(p, missing), std::invalid_argument);
  std::vector<TrialOutcome> twice = all;
  twice.push_back(all[4]);
  EXPECT_THROW((void)aggregate_sweep(p, twice), std::invalid_argument);
  std::vector<TrialOutcome> swapped = all;
  swapped[0] = all[1];  // one twice, one missing, same count
  EXPECT_THROW((void)aggregate_sweep(p, swapped), std::invalid_argument);
  std::vector<TrialOutcome> outside = all;
  outside[0].trial = p.trials;
  EXPECT_THROW((void)aggregate_sweep(p, outside), std::invalid_argument);
  const std::vector<std::int64_t> bad_job{sweep_job_count(p)};
  EXPECT_THROW((void)run_trials(base, p, bad_job), std::invalid_argument);
}

}  // namespace
}  // namespace uavplan::coarse
