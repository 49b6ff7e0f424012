// The two-level planner end to end on small missions: plans verify independently, infeasible
// missions say why, results are reproducible byte for byte.
#include "planner/planner.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "plan/plan_io.hpp"
#include "plan/verify.hpp"
#include "planner_fixtures.hpp"

using namespace uavplan;
using ::testing::HasSubstr;

namespace {

planner::PlannerResult run(const mission::Mission& m, mission::CoarseMethod c,
                           mission::FineMethod f, bool coarse_only = false) {
  planner::PlannerOptions o = planner::options_from_mission(m);
  o.coarse_method = c;
  o.fine_method = f;
  o.coarse_only = coarse_only;
  o.threads = 2;
  return planner::plan_mission(m, o);
}

std::string report_of(const mission::Mission& m, const plan::Plan& p) {
  return plan::format_report(plan::verify_plan(m, p));
}

}  // namespace

TEST(Planner, SmallMissionPlansAndVerifiesWithEveryFineMethod) {
  const mission::Mission m = fixtures::parse(fixtures::small_mission_json());
  for (auto fine : {mission::FineMethod::exact, mission::FineMethod::q}) {
    const auto r = run(m, mission::CoarseMethod::exact, fine);
    ASSERT_TRUE(r.plan.feasible) << r.plan.reason;
    EXPECT_TRUE(plan::verify_plan(m, r.plan).ok()) << report_of(m, r.plan);
    // 8 macro moves at least (Manhattan distance), one recharge at [2, 2] at least: the battery
    // holds 5 moves.
    EXPECT_GE(r.plan.summary.coarse_steps, 8);
    EXPECT_GE(r.plan.summary.recharges, 1);
    ASSERT_GE(r.plan.trajectory.size(), 3U);
    EXPECT_EQ(r.plan.trajectory.front().event, plan::WaypointEvent::takeoff);
    EXPECT_EQ(r.plan.trajectory.back().event, plan::WaypointEvent::land);
    EXPECT_DOUBLE_EQ(r.plan.trajectory.front().position_m.z(), 0.0);
    EXPECT_DOUBLE_EQ(r.plan.trajectory.back().position_m.z(), 0.0);
    EXPECT_GE(r.plan.summary.min_battery, m.uav.min_battery);
    // The trajectory cannot be shorter than the straight line from pad to pad.
    EXPECT_GT(r.plan.summary.distance_m, std::hypot(1600.0, 1600.0));
  }
}

TEST(Planner, LearnedCoarseMethodsPlanToo) {
  const mission::Mission m = fixtures::parse(fixtures::small_mission_json());
  const auto exact = run(m, mission::CoarseMethod::exact, mission::FineMethod::exact);
  const auto energy = run(m, mission::CoarseMethod::energy, mission::FineMethod::exact);
  ASSERT_TRUE(energy.plan.feasible) << energy.plan.reason;
  EXPECT_TRUE(plan::verify_plan(m, energy.plan).ok()) << report_of(m, energy.plan);
  EXPECT_EQ(energy.plan.summary.coarse_steps, exact.plan.summary.coarse_steps);
  const auto paper = run(m, mission::CoarseMethod::paper, mission::FineMethod::exact);
  if (paper.plan.feasible) {
    EXPECT_TRUE(plan::verify_plan(m, paper.plan).ok()) << report_of(m, paper.plan);
  } else {
    EXPECT_FALSE(paper.plan.reason.empty());
  }
}

TEST(Planner, SameSeedSameBytes) {
  const mission::Mission m = fixtures::parse(fixtures::small_mission_json());
  const auto a = run(m, mission::CoarseMethod::energy, mission::FineMethod::q);
  planner::PlannerOptions o = planner::options_from_mission(m);
  o.threads = 1;  // the thread count must not matter either
  const auto b = planner::plan_mission(m, o);
  EXPECT_EQ(plan::plan_to_json(a.plan), plan::plan_to_json(b.plan));
}

TEST(Planner, CoarseOnlyPlanVerifies) {
  const mission::Mission m = fixtures::parse(fixtures::small_mission_json());
  const auto r = run(m, mission::CoarseMethod::exact, mission::FineMethod::exact, true);
  ASSERT_TRUE(r.plan.feasible) << r.plan.reason;
  EXPECT_TRUE(r.plan.trajectory.empty());
  EXPECT_TRUE(plan::verify_plan(m, r.plan).ok()) << report_of(m, r.plan);
  EXPECT_EQ(r.plan.summary.coarse_steps, 8);
  ASSERT_EQ(r.plan.policy.size(), 5U);
  EXPECT_EQ(r.plan.policy[4][4], '*');
}

TEST(Planner, DestinationWalledOffIsInfeasibleWithReason) {
  const mission::Mission m = fixtures::parse(
      fixtures::small_mission_json(R"(, "no_fly_cells": [[3, 4], [4, 3], [3, 3]])"));
  const auto r = run(m, mission::CoarseMethod::exact, mission::FineMethod::exact);
  EXPECT_FALSE(r.plan.feasible);
  EXPECT_THAT(r.plan.reason, HasSubstr("walled off"));
  // A learner's own "no route" is completed by the exact solver's diagnosis.
  const auto learned = run(m, mission::CoarseMethod::energy, mission::FineMethod::q);
  EXPECT_FALSE(learned.plan.feasible);
  EXPECT_THAT(learned.plan.reason, HasSubstr("energy: "));
  EXPECT_THAT(learned.plan.reason, HasSubstr("walled off"));
}

TEST(Planner, BatteryTooSmallForTheGapIsInfeasibleWithReason) {
  std::string json = fixtures::small_mission_json();
  json.replace(json.find(R"("power_stations": [[2, 2]])"), 26, R"("power_stations": [])");
  const mission::Mission m = fixtures::parse(json);
  const auto r = run(m, mission::CoarseMethod::exact, mission::FineMethod::exact);
  EXPECT_FALSE(r.plan.feasible);
  EXPECT_THAT(r.plan.reason, HasSubstr("battery"));
}

TEST(Planner, BlockedStartPadIsInfeasibleWithReason) {
  // A box over the whole start cell's centre.
  std::string json = fixtures::small_mission_json();
  const std::string box = R"("min_m": [560, 560, 0], "max_m": [640, 640, 45])";
  json.replace(json.find(box), box.size(), R"("min_m": [150, 150, 0], "max_m": [250, 250, 100])");
  const mission::Mission m = fixtures::parse(json);
  const auto r = run(m, mission::CoarseMethod::exact, mission::FineMethod::exact);
  EXPECT_FALSE(r.plan.feasible);
  EXPECT_THAT(r.plan.reason, HasSubstr("take-off"));
  EXPECT_THAT(r.plan.reason, HasSubstr("[0, 0]"));
}

TEST(Planner, NoPowerStationInReachOfAWideGap) {
  // Only a power station far off the way and out of reach: 5 moves a battery, [4, 0] is 4 moves
  // from the start but 4 more from the destination, and it lies in a coverage hole.
  std::string json = fixtures::small_mission_json();
  json.replace(json.find(R"("power_stations": [[2, 2]])"), 26, R"("power_stations": [[4, 0]])");
  const mission::Mission m = fixtures::parse(json);
  const auto r = run(m, mission::CoarseMethod::exact, mission::FineMethod::exact);
  EXPECT_FALSE(r.plan.feasible);
  EXPECT_FALSE(r.plan.reason.empty());
}

// 3GPP UMa-AV with a sector antenna (SPEC "Radio models"): the planner's no-fly voxels come from
// the coverage probability (channel::CoverageField) and the verifier recomputes p with its own
// TR 36.777 code (plan/detail/radio_3gpp): a plan of one must pass the other. With the stations
// 26 dB weaker the same trajectory leaves coverage, and verify says where with p.
TEST(Planner, ThreeGppMissionPlansAndVerifiesAndAWeakerMapFailsOnCoverageProbability) {
  const auto mission_json = [](int g1_dbm, int g2_dbm) {
    std::string j = fixtures::small_mission_json();
    const auto swap = [&j](const std::string& from, const std::string& to) {
      const auto at = j.find(from);
      ASSERT_NE(at, std::string::npos) << from;
      j.replace(at, from.size(), to);
    };
    swap(R"("min_snr_db": 10 })",
         R"("min_snr_db": 10, "model": "3gpp-uma-av", "min_coverage_probability": 0.9 })");
    swap(R"("position_m": [1000, 1000, 25],
                       "tx_power_dbm": 14 })",
         R"("position_m": [1000, 1000, 25], "tx_power_dbm": )" + std::to_string(g1_dbm) +
             R"(, "antenna": { "type": "3gpp-sector", "azimuth_deg": 45, "downtilt_deg": 5,
                                   "elements": 4 } })");
    swap(R"("position_m": [300, 300, 25],
                       "tx_power_dbm": 10 })",
         R"("position_m": [300, 300, 25], "tx_power_dbm": )" + std::to_string(g2_dbm) + "}");
    return j;
  };
  const mission::Mission m = fixtures::parse(mission_json(46, 46));
  ASSERT_EQ(m.radio.model, channel::RadioModel::uma_av);
  ASSERT_TRUE(m.base_stations[0].antenna.has_value());
  EXPECT_EQ(m.base_stations[0].antenna->elements, 4);
  const auto r = run(m, mission::CoarseMethod::exact, mission::FineMethod::exact);
  ASSERT_TRUE(r.plan.feasible) << r.plan.reason;
  EXPECT_TRUE(plan::verify_plan(m, r.plan).ok()) << report_of(m, r.plan);

  const mission::Mission weak = fixtures::parse(mission_json(20, 20));
  const plan::VerifyReport report = plan::verify_plan(weak, r.plan);
  EXPECT_GT(report.count(plan::ViolationKind::coverage), 0U);
  EXPECT_THAT(report_of(weak, r.plan), HasSubstr("coverage probability"));
}
