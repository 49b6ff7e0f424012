// Sweep (Fig. 4): Wilson intervals, random placement, thread-count independence, CSV.
#include "coarse/sweep.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace uavplan::coarse
