// Quality study (slow): learned routes against the exact optimum on seeded random missions
// (docs/coarse.md). 20 × 20 and 40 × 40, 10–60 power stations, 0–15 % no-fly cells, a third of them
// with a 120 s recharge. Asserts: the energy learner is feasible whenever exact is and equal to
// the optimum on ≥ 99 %; prints the paper learner's feasibility rate, gap, no-fly crossings and
// battery depletions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "coarse/exact.hpp"
#include "coarse/q_learning.hpp"
#include "coarse/sweep.hpp"

namespace uavplan::coarse {
namespace {

RandomMissionParams study_mission(int i) {
  RandomMissionParams p;
  p.rows = p.cols = (i % 2 == 0) ? 20 : 40;
  p.power_stations = 10 + (i * 7) % 51;
  p.no_fly_fraction = 0.15 * static_cast<double>((i * 3) % 7) / 6.0;
  p.recharge_s = (i % 3 == 0) ? 120.0 : 0.0;
  return p;
}

TEST(Quality, EnergyLearnerMatchesExact) {
  constexpr int kMissions = 240;
  int exact_feasible = 0, optimal = 0;
  std::vector<double> gaps;
  for (int i = 0; i < kMissions; ++i) {
    const MacroMap map = random_mission(study_mission(i), 5000 + static_cast<std::uint64_t>(i));
    const Route exact = solve_exact(map);
    const EnergyResult e = plan_energy(map);
    if (!exact.feasible) {
      EXPECT_FALSE(e.route.feasible) << "mission " << i;  // cannot beat the reference
      continue;
    }
    ++exact_feasible;
    ASSERT_TRUE(e.route.feasible) << "mission " << i << ": " << e.route.reason;
    const double gap = e.route.time_s / exact.time_s - 1.0;
    ASSERT_GE(gap, -1e-9) << "mission " << i;  // exact is optimal
    gaps.push_back(gap);
    if (gap <= 1e-9) ++optimal;
  }
  std::sort(gaps.begin(), gaps.end());
  std::printf(
      "[quality] energy: %d/%d exact-feasible missions, optimal on %d (%.1f %%), max gap %.4f\n",
      exact_feasible, kMissions, optimal, 100.0 * optimal / std::max(1, exact_feasible),
      gaps.empty() ? 0.0 : gaps.back());
  EXPECT_GE(exact_feasible, 100);
  EXPECT_GE(optimal, static_cast<int>(0.99 * exact_feasible));
}

TEST(Quality, PaperLearnerReport) {
  // Fewer missions (the paper learner runs 100 000 episodes each): 20 × 20 only, 40 missions.
  constexpr int kMissions = 40;
  int exact_feasible = 0, reached = 0, feasible = 0, crossed = 0, depleted = 0, loops = 0;
  std::vector<double> gaps;
  for (int i = 0; i < kMissions; ++i) {
    RandomMissionParams p = study_mission(2 * i);
    p.recharge_s = 0.0;
    const MacroMap map = random_mission(p, 7000 + static_cast<std::uint64_t>(i));
    const Route exact = solve_exact(map);
    const PaperResult r = plan_paper(map);
    exact_feasible += exact.feasible;
    reached += r.route.reached_destination;
    feasible += r.route.feasible;
    crossed += r.route.no_fly_crossed > 0;
    depleted += r.route.battery_depleted;
    loops += r.route.loop;
    if (r.route.feasible) {
      EXPECT_TRUE(exact.feasible) << "mission " << i;
      gaps.push_back(r.route.time_s / exact.time_s - 1.0);
      EXPECT_GE(gaps.back(), -1e-9) << "mission " << i;
    }
  }
  std::sort(gaps.begin(), gaps.end());
  const double median = gaps.empty() ? 0.0 : gaps[gaps.size() / 2];
  std::printf(
      "[quality] paper: %d missions, exact feasible %d; greedy route reaches D %d, feasible %d, "
      "crosses no-fly %d, battery depleted %d, loops %d; gap median %.3f max %.3f\n",
      kMissions, exact_feasible, reached, feasible, crossed, depleted, loops, median,
      gaps.empty() ? 0.0 : gaps.back());
  EXPECT_LE(feasible, exact_feasible);
}

}  // namespace
}  // namespace uavplan::coarse
