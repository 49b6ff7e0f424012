// The fleet plan file (docs/fleet.md): round trip, the pinned layout of a member, waits and pad
// holds, and the reader's errors; one-UAV plans keep their bytes (no wait_s, no fleet keys).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "plan/plan_io.hpp"
#include "tests/plan/test_plans.hpp"

namespace uavplan::plan {
namespace {

using ::testing::HasSubstr;

std::string error_of(const std::string& text) {
  try {
    (void)parse_plan(text, "p.json");
  } catch (const mission::InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(FleetPlanIo, RoundTripKeepsEveryField) {
  const Plan p = testing::small_fleet_plan();
  const std::string text = plan_to_json(p);
  const Plan back = parse_plan(text, "p.json");
  EXPECT_EQ(back, p);
  EXPECT_EQ(plan_to_json(back), text);
}

TEST(FleetPlanIo, CoarseOnlyRoundTrip) {
  Plan p = testing::small_fleet_plan();
  p.coarse_only = true;
  for (auto& f : p.fleet) f.trajectory.clear();
  const std::string text = plan_to_json(p);
  EXPECT_THAT(text, ::testing::Not(HasSubstr("\"trajectory\"")));
  EXPECT_EQ(parse_plan(text, "p.json"), p);
}

TEST(FleetPlanIo, LayoutOfWaitsPadsAndSummary) {
  const std::string text = plan_to_json(testing::small_fleet_plan());
  EXPECT_THAT(text, HasSubstr("\n  \"fleet\": [\n    {\"id\": \"a\", \"feasible\": true,\n"
                              "     \"coarse\": {\"method\": \"exact\", \"route\": [\n"
                              "       {\"cell\": [0, 0], \"battery\": 1},"));
  EXPECT_THAT(text, HasSubstr("{\"t_s\": 5, \"position_m\": [50, 50, 0], \"battery\": 1, "
                              "\"wait_s\": 6, \"event\": \"takeoff\"}"));
  EXPECT_THAT(text, HasSubstr("\"wait_s\": 4, \"event\": \"wait\"}"));
  EXPECT_THAT(text, HasSubstr("\n  \"summary\": {\"makespan_s\": 50, \"sum_time_s\": 77, "
                              "\"wait_s\": 11, \"lower_bound_s\": 75, \"gap_s\": 2},\n"));
  EXPECT_THAT(text, HasSubstr("\n    {\"cell\": [0, 0], \"pad\": 0, \"uav\": \"b\", \"from_s\": 5, "
                              "\"to_s\": 11},"));
  EXPECT_THAT(text, ::testing::Not(HasSubstr("\"policy\"")));
}

TEST(FleetPlanIo, OneUavPlanHasNoFleetKeys) {
  const std::string text = plan_to_json(testing::small_plan());
  for (const char* key : {"\"fleet\"", "\"pads\"", "\"wait_s\"", "\"notes\"", "makespan_s"})
    EXPECT_THAT(text, ::testing::Not(HasSubstr(key))) << key;
}

TEST(FleetPlanIo, ReaderErrorsNameThePointer) {
  std::string text = plan_to_json(testing::small_fleet_plan());
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    const auto at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    t.replace(at, from.size(), to);
    return t;
  };
  EXPECT_EQ(error_of(replaced("\"wait_s\": 6", "\"wait_s\": \"six\"")),
            "p.json: /fleet/1/trajectory/0/wait_s: expected a number, got \"six\"");
  EXPECT_EQ(error_of(replaced("\"event\": \"wait\"", "\"event\": \"hover\"")),
            "p.json: /fleet/1/trajectory/2/event: expected one of \"takeoff\", \"recharge\", "
            "\"land\", \"wait\", got \"hover\"");
  EXPECT_THAT(error_of(replaced("\"pad\": 0, \"uav\": \"b\"", "\"pad\": -1, \"uav\": \"b\"")),
              ::testing::StartsWith("p.json: /pads/1/pad: expected an integer in [0, "));
  EXPECT_THAT(error_of(replaced("\"makespan_s\": 50, ", "")), HasSubstr("/summary"));
  EXPECT_THAT(error_of(replaced("{\"id\": \"b\", ", "{")), HasSubstr("/fleet/1"));
}

}  // namespace
}  // namespace uavplan::plan
