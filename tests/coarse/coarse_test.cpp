// plan_coarse: the three methods through one entry point agree on a fixture with a known optimum.
#include "coarse/coarse.hpp"

#include <gtest/gtest.h>

#include "tests/coarse/fixtures.hpp"

namespace uavplan::coarse {
namespace {

TEST(PlanCoarse, AllMethodsOnTheDetourFixture) {
  const MacroMap map = testing::fixture("detour.txt");
  CoarseParams p;
  p.paper.learning.episodes = 20000;
  for (Method m : {Method::exact, Method::energy, Method::paper}) {
    p.method = m;
    const CoarseResult r = plan_coarse(map, p);
    ASSERT_EQ(r.policy.size(), 3u) << to_string(m);
    EXPECT_EQ(r.policy[0].back(), '*') << to_string(m);
    EXPECT_EQ(r.deltas.empty(), m == Method::exact) << to_string(m);
    if (m == Method::paper) {
      // No battery in its state: +1000·γ^12 beats the detour, so it flies the 12 direct moves
      // and runs the battery empty on the 11th.
      EXPECT_TRUE(r.route.reached_destination);
      EXPECT_TRUE(r.route.battery_depleted);
      EXPECT_FALSE(r.route.feasible);
      EXPECT_EQ(r.route.moves(), 12);
    } else {
      ASSERT_TRUE(r.route.feasible) << to_string(m) << ": " << r.route.reason;
      EXPECT_NEAR(r.route.time_s, 960.0, 1e-9) << to_string(m);  // 16 moves via P
    }
  }
  EXPECT_STREQ(to_string(Method::energy), "energy");
}

}  // namespace
}  // namespace uavplan::coarse
