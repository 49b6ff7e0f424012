// Seeded random missions with station lists and obstacles — every plan the planner
// calls feasible passes the independent verifier. Labelled `slow`.
#include <gtest/gtest.h>

#include <cstdio>

#include "plan/plan_io.hpp"
#include "plan/verify.hpp"
#include "planner/planner.hpp"
#include "planner_fixtures.hpp"
#include "random_missions.hpp"

using namespace uavplan;

TEST(PlannerRandom, EveryFeasiblePlanPassesVerify) {
  int feasible = 0, total = 0;
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    const mission::Mission m = fixtures::parse(fixtures::random_mission_json(seed));
    planner::PlannerOptions o = planner::options_from_mission(m);
    o.coarse_method = seed % 3 == 0 ? mission::CoarseMethod::exact : mission::CoarseMethod::energy;
    o.fine_method = seed % 2 == 0 ? mission::FineMethod::exact : mission::FineMethod::q;
    o.threads = 2;
    const auto r = planner::plan_mission(m, o);
    ++total;
    if (!r.plan.feasible) {
      EXPECT_FALSE(r.plan.reason.empty()) << "seed " << seed;
      continue;
    }
    ++feasible;
    const auto report = plan::verify_plan(m, r.plan);
    EXPECT_TRUE(report.ok()) << "seed " << seed << "\n" << plan::format_report(report);
  }
  std::printf("random missions: %d of %d feasible (each checked by verify)\n", feasible, total);
  EXPECT_GE(feasible, 20);  // the generator must exercise the feasible path, not only refusals
}
