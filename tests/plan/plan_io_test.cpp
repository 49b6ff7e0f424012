// Tests of the plan file: round trip, byte-identical output, the pinned layout, atomic writes
// and the reader's error messages (file, JSON pointer, expectation).
#include "plan/plan_io.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "tests/plan/test_plans.hpp"

namespace uavplan::plan {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::scratch_dir;
using ::testing::StartsWith;

std::string slurp(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> names_in(const fs::path& d) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(d)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

/// Awkward doubles: not representable in decimal, extremes, denormals, negative zero.
Plan awkward_plan() {
  Plan p = testing::small_plan();
  p.trajectory[1].battery = 0.1 + 0.2;  // 0.30000000000000004
  p.trajectory[2].t_s = 1.0 / 3.0;
  p.trajectory[2].position_m = {1e22, 5e-324, -0.0};
  p.trajectory[3].position_m = {123456.789, std::nextafter(1.0, 2.0), 1e-300};
  p.summary.energy = 2.0 / 3.0;
  p.mission = "quote\" backslash\\ newline\n unicode é 東京";
  p.seed = std::numeric_limits<std::uint64_t>::max();
  return p;
}

TEST(PlanIo, RoundTripFullPlanIsExact) {
  for (const Plan& p : {testing::small_plan(), awkward_plan()}) {
    const Plan back = parse_plan(plan_to_json(p), "mem.json");
    EXPECT_EQ(back, p);
    EXPECT_FALSE(back.coarse_only);
  }
  // Bit-level check of the hardest values (== would accept -0 vs 0: we print -0 as 0 on purpose).
  const Plan back = parse_plan(plan_to_json(awkward_plan()), "mem.json");
  EXPECT_EQ(back.trajectory[1].battery, 0.1 + 0.2);
  EXPECT_EQ(back.trajectory[2].position_m.y(), 5e-324);
  EXPECT_FALSE(std::signbit(back.trajectory[2].position_m.z()));
}

TEST(PlanIo, EveryMethodRoundTrips) {
  for (auto c : {mission::CoarseMethod::paper, mission::CoarseMethod::energy,
                 mission::CoarseMethod::exact}) {
    for (auto f : {mission::FineMethod::q, mission::FineMethod::exact}) {
      Plan p = testing::small_plan();
      p.coarse_method = c;
      p.fine_method = f;
      const std::string text = plan_to_json(p);
      EXPECT_THAT(text, HasSubstr(std::string("\"method\": \"") + mission::to_string(c) + "\","));
      EXPECT_THAT(text, HasSubstr(std::string("\"fine\": {\"method\": \"") + mission::to_string(f) +
                                  "\"}"));
      EXPECT_EQ(parse_plan(text, "mem.json"), p);
    }
  }
}

TEST(PlanIo, RoundTripCoarseOnlyAndInfeasible) {
  const Plan coarse = testing::small_coarse_plan();
  const std::string text = plan_to_json(coarse);
  EXPECT_EQ(text.find("\"trajectory\""), std::string::npos);
  const Plan back = parse_plan(text, "mem.json");
  EXPECT_TRUE(back.coarse_only);
  EXPECT_EQ(back, coarse);

  Plan bad;
  bad.mission = "m";
  bad.feasible = false;
  bad.reason = "destination [14, 14] is walled off by no-fly cells";
  bad.coarse_only = true;
  const std::string bad_text = plan_to_json(bad);
  EXPECT_THAT(bad_text, HasSubstr("\"reason\": \"destination [14, 14] is walled off"));
  EXPECT_EQ(parse_plan(bad_text, "mem.json"), bad);
  // An infeasible plan may be as short as this (no coarse, no summary).
  const Plan minimal = parse_plan(R"({"mission": "m", "feasible": false, "reason": "why"})", "m");
  EXPECT_FALSE(minimal.feasible);
  EXPECT_EQ(minimal.reason, "why");
}

TEST(PlanIo, LayoutIsPinned) {
  // The exact bytes of a small plan: SPEC order, one step / waypoint per line, shortest doubles.
  Plan p;
  p.mission = "tiny";
  p.feasible = true;
  p.coarse_method = mission::CoarseMethod::energy;
  p.fine_method = mission::FineMethod::q;
  p.seed = 3;
  p.route = {{{1, 1}, 1.0, true}, {{2, 1}, 0.9, false}};
  p.policy = {"D*"};
  p.trajectory = {testing::wp(0.0, 1220, 1220, 0, 1.0, WaypointEvent::takeoff),
                  testing::wp(3.0, 1220, 1220, 40, 0.991667, WaypointEvent::land)};
  p.summary = {3.0, 40.0, 0.008333, 0.991667, 0, 1};
  const std::string expected =
      "{\n"
      "  \"mission\": \"tiny\",\n"
      "  \"feasible\": true,\n"
      "  \"coarse\": {\n"
      "    \"method\": \"energy\",\n"
      "    \"route\": [\n"
      "      {\"cell\": [1, 1], \"battery\": 1, \"recharge\": true},\n"
      "      {\"cell\": [2, 1], \"battery\": 0.9}\n"
      "    ],\n"
      "    \"policy\": [\n"
      "      \"D*\"\n"
      "    ]\n"
      "  },\n"
      "  \"trajectory\": [\n"
      "    {\"t_s\": 0, \"position_m\": [1220, 1220, 0], \"battery\": 1, \"event\": \"takeoff\"},\n"
      "    {\"t_s\": 3, \"position_m\": [1220, 1220, 40], \"battery\": 0.991667, \"event\": "
      "\"land\"}\n"
      "  ],\n"
      "  \"summary\": {\"time_s\": 3, \"distance_m\": 40, \"energy\": 0.008333, \"min_battery\": "
      "0.991667, \"recharges\": 0, \"coarse_steps\": 1},\n"
      "  \"fine\": {\"method\": \"q\"},\n"
      "  \"seed\": 3\n"
      "}\n";
  EXPECT_EQ(plan_to_json(p), expected);
}

TEST(PlanIo, WritesAreByteIdentical) {
  const fs::path d = scratch_dir();
  const Plan p = awkward_plan();
  write_plan_atomic(p, d / "a.json");
  write_plan_atomic(p, d / "b.json");
  EXPECT_EQ(slurp(d / "a.json"), slurp(d / "b.json"));
  EXPECT_EQ(slurp(d / "a.json"), plan_to_json(p));
  EXPECT_EQ(read_plan(d / "a.json"), p);
  fs::remove_all(d);
}

TEST(PlanIo, AtomicWriteLeavesOnlyTheFile) {
  const fs::path d = scratch_dir();
  write_plan_atomic(testing::small_plan(), d / "plan.json");
  EXPECT_EQ(names_in(d), std::vector<std::string>{"plan.json"});
  // Overwriting replaces the whole content, still no temp file left.
  write_plan_atomic(testing::small_coarse_plan(), d / "plan.json");
  EXPECT_EQ(names_in(d), std::vector<std::string>{"plan.json"});
  EXPECT_EQ(read_plan(d / "plan.json"), testing::small_coarse_plan());
  fs::remove_all(d);
}

TEST(PlanIo, FailedWritesLeaveNoFileAndKeepTheOldOne) {
  const fs::path d = scratch_dir();
  // 1. Folder does not exist: nothing can be created.
  EXPECT_THROW(write_plan_atomic(testing::small_plan(), d / "missing" / "plan.json"),
               std::system_error);
  EXPECT_FALSE(fs::exists(d / "missing"));
  // 2. The target is a directory: the temp file is written, the rename fails, the temp is removed.
  fs::create_directory(d / "plan.json");
  try {
    write_plan_atomic(testing::small_plan(), d / "plan.json");
    ADD_FAILURE() << "expected std::system_error";
  } catch (const std::system_error& e) {
    EXPECT_THAT(e.what(), HasSubstr((d / "plan.json").string()));
  }
  EXPECT_EQ(names_in(d), std::vector<std::string>{"plan.json"});
  EXPECT_TRUE(fs::is_empty(d / "plan.json"));
  fs::remove(d / "plan.json");
  // 3. A plan that cannot be serialised (NaN) never touches an existing file.
  write_plan_atomic(testing::small_plan(), d / "plan.json");
  const std::string before = slurp(d / "plan.json");
  Plan nan_plan = testing::small_plan();
  nan_plan.trajectory[3].battery = std::numeric_limits<double>::quiet_NaN();
  try {
    write_plan_atomic(nan_plan, d / "plan.json");
    ADD_FAILURE() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("/trajectory/3/battery"));
  }
  EXPECT_EQ(slurp(d / "plan.json"), before);
  EXPECT_EQ(names_in(d), std::vector<std::string>{"plan.json"});
  fs::remove_all(d);
}

/// The InputError of parsing `text`, or a test failure.
mission::InputError error_of(const std::string& text) {
  try {
    parse_plan(text, "p.json");
  } catch (const mission::InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for: " << text;
  return mission::InputError("", "", "");
}

/// The valid plan's text with one substring replaced (must occur).
std::string edited(const std::string& from, const std::string& to) {
  std::string text = plan_to_json(testing::small_plan());
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(PlanIo, ReadErrorsNameThePointer) {
  {
    // A number beyond a double's range is refused while parsing: an InputError, not a crash.
    const auto e =
        error_of(edited("\"battery\": 0.785, \"event\"", "\"battery\": 1e400, \"event\""));
    EXPECT_EQ(e.pointer(), "/trajectory/3/battery");
    EXPECT_EQ(e.message(),
              "expected a finite number (magnitude at most 1.7976931348623157e308), got 1e400");
  }
  {
    const auto e =
        error_of(edited("\"battery\": 0.785, \"event\"", "\"battery\": \"abc\", \"event\""));
    EXPECT_EQ(e.pointer(), "/trajectory/3/battery");
    EXPECT_EQ(e.message(), "expected a number, got \"abc\"");
    EXPECT_STREQ(e.what(), "p.json: /trajectory/3/battery: expected a number, got \"abc\"");
  }
  {
    const auto e = error_of(edited("\"energy\": 0.45, ", ""));
    EXPECT_EQ(e.pointer(), "/summary");
    EXPECT_EQ(e.message(), "missing required field \"energy\"");
  }
  {
    const auto e = error_of(edited("\"event\": \"land\"", "\"event\": \"crash\""));
    EXPECT_EQ(e.pointer(), "/trajectory/7/event");
    EXPECT_THAT(e.message(), HasSubstr("expected one of \"takeoff\", \"recharge\", \"land\""));
  }
  {
    const auto e = error_of(edited("{\"cell\": [0, 1]", "{\"cell\": [0, 1, 2]"));
    EXPECT_EQ(e.pointer(), "/coarse/route/1/cell");
  }
  {
    const auto e = error_of(edited("{\"cell\": [0, 1]", "{\"cell\": [0, 1.5]"));
    EXPECT_EQ(e.pointer(), "/coarse/route/1/cell/1");
    EXPECT_THAT(e.message(), StartsWith("expected an integer"));
  }
  {
    const auto e = error_of(edited("\"position_m\": [150, 50, 10]", "\"position_m\": [150, 50]"));
    EXPECT_EQ(e.pointer(), "/trajectory/2/position_m");
  }
  {
    const auto e = error_of(edited("\"recharges\": 1", "\"recharges\": -1"));
    EXPECT_EQ(e.pointer(), "/summary/recharges");
  }
  {
    const auto e = error_of(edited("\"feasible\": true", "\"feasible\": \"yes\""));
    EXPECT_EQ(e.pointer(), "/feasible");
  }
  {
    const auto e = error_of("{\"mission\": \"m\",\n \"feasible\": tru }");
    EXPECT_EQ(e.pointer(), "");
    EXPECT_THAT(e.message(), StartsWith("not valid JSON: "));
    EXPECT_THAT(e.message(), HasSubstr("line 2"));
  }
  {
    const auto e = error_of(std::string(100, '[') + std::string(100, ']'));
    EXPECT_THAT(e.message(), HasSubstr("expected at most 16 levels of nested arrays/objects"));
  }
  {
    // The shared strict reader: a key given twice is refused, not silently the last one.
    const auto e = error_of("{\"mission\": \"m\", \"feasible\": false, \"feasible\": true}");
    EXPECT_EQ(e.pointer(), "/feasible");
    EXPECT_EQ(e.message(), "expected each field once, got \"feasible\" twice");
  }
  {
    // The methods are SPEC's names (the planner's enums), as the mission reader has them.
    const auto e = error_of(edited("\"method\": \"exact\",", "\"method\": \"sarsa\","));
    EXPECT_EQ(e.pointer(), "/coarse/method");
    EXPECT_EQ(e.message(), "expected \"paper\", \"energy\" or \"exact\", got \"sarsa\"");
  }
  {
    const auto e =
        error_of(edited("\"fine\": {\"method\": \"exact\"}", "\"fine\": {\"method\": 1}"));
    EXPECT_EQ(e.pointer(), "/fine/method");
  }
  {
    const auto e =
        error_of(edited("\"fine\": {\"method\": \"exact\"}", "\"fine\": {\"method\": \"ppo\"}"));
    EXPECT_EQ(e.pointer(), "/fine/method");
    EXPECT_EQ(e.message(), "expected \"q\" or \"exact\", got \"ppo\"");
  }
  EXPECT_EQ(error_of("[]").message(), "expected an object, got []");
  EXPECT_EQ(error_of("{\"feasible\": true}").message(), "missing required field \"mission\"");
}

TEST(PlanIo, ReadFileErrors) {
  const fs::path d = scratch_dir();
  try {
    read_plan(d / "nope.json");
    ADD_FAILURE() << "expected InputError";
  } catch (const mission::InputError& e) {
    EXPECT_EQ(e.file(), (d / "nope.json").string());
    EXPECT_EQ(e.message(), "no such file");
  }
  EXPECT_THROW(read_plan(d), mission::InputError);  // a directory
  { std::ofstream(d / "empty.json"); }
  EXPECT_THROW(read_plan(d / "empty.json"), mission::InputError);
  fs::remove_all(d);
}

TEST(PlanIo, ExtraFieldsAreAllowed) {
  const Plan p = parse_plan(
      edited("\"feasible\": true", "\"feasible\": true, \"extra\": {\"a\": [1]}"), "p.json");
  EXPECT_EQ(p, testing::small_plan());
}

}  // namespace
}  // namespace uavplan::plan
