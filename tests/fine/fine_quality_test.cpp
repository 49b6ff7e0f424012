// The fine quality study (docs/fine.md) as a test (label `slow`): on 500 seeded random macro cells
// the Q-learner's path is always valid, within 1 % of the exact energy on ≥ 99 % of the cells where
// a crossing exists, and says "no crossing" exactly when the exact solver does.
// bench/fine/fine_quality_bench.cpp prints the same study with timings.
#include <gtest/gtest.h>

#include "fine/fine_planner.hpp"
#include "tests/fine/random_cells.hpp"

namespace uavplan::fine {
namespace {

TEST(FineQuality, LearnerAgreesWithExactOn500RandomCells) {
  constexpr std::uint64_t kCells = 500;
  int found = 0, within = 0, converged = 0;
  for (std::uint64_t seed = 1000; seed < 1000 + kCells; ++seed) {
    const testing::RandomCell rc = testing::random_cell(seed);
    const FinePath e = solve_exact(rc.map, rc.query, rc.mission.uav);
    const FinePath q = solve_q(rc.map, rc.query, rc.mission.uav, FineQParams{}, seed);
    ASSERT_EQ(q.status, e.status) << "seed " << seed << ": " << rc.description;
    ASSERT_EQ(check_path(rc.map, rc.query, rc.mission.uav, q), "") << "seed " << seed;
    if (e.status != FineStatus::found) continue;
    ++found;
    ASSERT_GE(q.energy, e.energy - 1e-12) << "seed " << seed << ": exact is not optimal?";
    if (q.energy <= 1.01 * e.energy + 1e-12) ++within;
    if (q.converged) ++converged;
  }
  std::printf("cells %llu, crossings %d, learner within 1%% %d, converged %d\n",
              static_cast<unsigned long long>(kCells), found, within, converged);
  EXPECT_GE(found, 200);  // the study must contain plenty of crossings
  EXPECT_GE(within, static_cast<int>(0.99 * found));
}

}  // namespace
}  // namespace uavplan::fine
