// The planning subcommands end to end through run_cli: plan, verify, render, sweep — exit codes,
// files written (or not), byte-identical output, and the one-line errors of bad input.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli.hpp"
#include "tests/app/cli_support.hpp"
#include "tests/mission/test_support.hpp"
#include "tests/planner/planner_fixtures.hpp"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;
using uavplan::testing::CliResult;
using uavplan::testing::run;
using uavplan::testing::TempDir;

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

std::size_t count_lines(const std::string& s) {
  return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n'));
}

}  // namespace

TEST(PlanCli, PlanWritesAPlanThatVerifies) {
  TempDir dir;
  const fs::path mission = dir.write("m.json", uavplan::fixtures::small_mission_json());
  const fs::path plan = dir.path() / "plan.json";
  const CliResult r = run({"plan", mission.string(), "-o", plan.string(), "--threads", "2"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(r.out.empty());  // the plan went to the file
  EXPECT_THAT(r.err, HasSubstr("feasible plan"));
  EXPECT_THAT(r.err, HasSubstr("voxel maps ..."));  // progress per stage
  const auto j = nlohmann::json::parse(slurp(plan));
  EXPECT_TRUE(j.at("feasible").get<bool>());
  EXPECT_EQ(j.at("trajectory").front().at("event"), "takeoff");
  EXPECT_EQ(j.at("trajectory").back().at("event"), "land");
  const CliResult v = run({"verify", mission.string(), plan.string()});
  EXPECT_EQ(v.code, 0) << v.out;
  EXPECT_THAT(v.out, HasSubstr("verify: OK"));
  // No temporary file is left beside the plan.
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir.path())) ++files;
  EXPECT_EQ(files, 2U);
}

TEST(PlanCli, SameSeedSameBytesWhateverTheThreadsAndStdoutMatchesTheFile) {
  TempDir dir;
  const fs::path mission = dir.write("m.json", uavplan::fixtures::small_mission_json());
  const CliResult a = run({"plan", mission.string(), "-q", "--threads", "1"});
  const CliResult b = run({"plan", mission.string(), "-q", "--threads", "2"});
  ASSERT_EQ(a.code, 0);
  EXPECT_EQ(a.out, b.out);
  EXPECT_TRUE(a.err.empty());  // --quiet
  const fs::path plan = dir.path() / "p.json";
  ASSERT_EQ(run({"plan", mission.string(), "-q", "-o", plan.string()}).code, 0);
  EXPECT_EQ(slurp(plan), a.out);
  // Another seed is a different run of the learners, still a valid plan.
  const CliResult c = run({"plan", mission.string(), "-q", "--seed", "99"});
  ASSERT_EQ(c.code, 0);
  EXPECT_THAT(c.out, HasSubstr("\"seed\": 99"));
}

TEST(PlanCli, EveryMethodCombinationPlansAndVerifies) {
  TempDir dir;
  const fs::path mission = dir.write("m.json", uavplan::fixtures::small_mission_json());
  for (const char* coarse : {"energy", "exact"}) {
    for (const char* fine : {"q", "exact"}) {
      const fs::path plan = dir.path() / (std::string(coarse) + "-" + fine + ".json");
      const CliResult r = run({"plan", mission.string(), "-q", "--coarse", coarse, "--fine", fine,
                               "-o", plan.string()});
      ASSERT_EQ(r.code, 0) << coarse << "/" << fine << ": " << r.err;
      const CliResult v = run({"verify", mission.string(), plan.string()});
      EXPECT_EQ(v.code, 0) << coarse << "/" << fine << ":\n" << v.out;
    }
  }
}

TEST(PlanCli, CoarseOnlyPlanHasNoTrajectoryAndVerifies) {
  TempDir dir;
  const fs::path mission = dir.write("m.json", uavplan::fixtures::small_mission_json());
  const fs::path plan = dir.path() / "c.json";
  ASSERT_EQ(run({"plan", mission.string(), "-q", "--coarse-only", "-o", plan.string()}).code, 0);
  const auto j = nlohmann::json::parse(slurp(plan));
  EXPECT_FALSE(j.contains("trajectory"));
  EXPECT_EQ(j.at("coarse").at("policy").size(), 5U);
  EXPECT_EQ(run({"verify", mission.string(), plan.string()}).code, 0);
}

TEST(PlanCli, InfeasibleMissionExitsOneAndStillWritesThePlanWithAReason) {
  TempDir dir;
  const fs::path mission = dir.write(
      "m.json",
      uavplan::fixtures::small_mission_json(R"(, "no_fly_cells": [[3, 4], [4, 3], [3, 3]])"));
  const fs::path plan = dir.path() / "plan.json";
  const CliResult r = run({"plan", mission.string(), "-o", plan.string(), "--coarse", "exact"});
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.err, HasSubstr("infeasible: "));
  const auto j = nlohmann::json::parse(slurp(plan));
  EXPECT_FALSE(j.at("feasible").get<bool>());
  EXPECT_THAT(j.at("reason").get<std::string>(), HasSubstr("walled off"));
  // verify refuses an infeasible plan (exit 1), it does not crash on it.
  EXPECT_EQ(run({"verify", mission.string(), plan.string()}).code, 1);
}

TEST(PlanCli, TamperedPlanFailsVerify) {
  TempDir dir;
  const fs::path mission = dir.write("m.json", uavplan::fixtures::small_mission_json());
  const CliResult r = run({"plan", mission.string(), "-q"});
  ASSERT_EQ(r.code, 0);
  auto j = nlohmann::json::parse(r.out);
  auto& w = j.at("trajectory").at(3);
  w["battery"] = w.at("battery").get<double>() + 0.05;
  const fs::path plan = dir.write("tampered.json", j.dump(2));
  const CliResult v = run({"verify", mission.string(), plan.string()});
  EXPECT_EQ(v.code, 1);
  EXPECT_THAT(v.out, HasSubstr("battery_mismatch"));
}

TEST(PlanCli, BadInputIsOneLineAndExitTwoWithNoOutputFile) {
  TempDir dir;
  const fs::path mission = dir.write("m.json", uavplan::fixtures::small_mission_json());
  const fs::path plan = dir.path() / "plan.json";
  CliResult r = run({"plan", mission.string(), "--coarse", "greedy", "-o", plan.string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "--coarse: expected paper, energy or exact, got \"greedy\"\n");
  EXPECT_FALSE(fs::exists(plan));
  r = run({"plan", mission.string(), "--fine", "dqn"});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(count_lines(r.err), 1U);
  r = run({"plan", mission.string(), "-o", (dir.path() / "no/such/dir/plan.json").string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("the output folder does not exist"));
  r = run({"plan", (dir.path() / "missing.json").string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(count_lines(r.err), 1U);
  // A plan file that is not a plan.
  const fs::path junk = dir.write("junk.json", R"({"mission": "small", "feasible": "yes"})");
  r = run({"verify", mission.string(), junk.string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("/feasible"));
}

TEST(PlanCli, RenderAndPlanImagesWriteTheStandardSet) {
  TempDir dir;
  const fs::path mission = dir.write("m.json", uavplan::fixtures::small_mission_json());
  const fs::path plan = dir.path() / "plan.json";
  const fs::path images = dir.path() / "images";
  ASSERT_EQ(
      run({"plan", mission.string(), "-q", "-o", plan.string(), "--images", images.string()}).code,
      0);
  for (const char* f :
       {"3d_overview.png", "3d_top.png", "policy.png", "battery.png", "coverage.png",
        "convergence.png", "convergence.csv", "policy.txt", "legs.png"}) {
    EXPECT_TRUE(fs::exists(images / f)) << f;
  }
  const std::string csv = slurp(images / "convergence.csv");
  EXPECT_EQ(csv.rfind("episode,max_abs_delta_q\n", 0), 0U);
  const std::string policy = slurp(images / "policy.txt");
  EXPECT_EQ(count_lines(policy), 5U);
  EXPECT_EQ(policy.substr(4 * 6 + 4, 1), "*");  // row 4, column 4: the destination
  const fs::path again = dir.path() / "again";
  const CliResult r = run({"render", mission.string(), plan.string(), "-o", again.string(),
                           "--width", "320", "--height", "240"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(again / "3d_overview.png"));
  // The figures do not depend on the 3D size: same plan, same policy map bytes.
  EXPECT_EQ(slurp(again / "policy.png"), slurp(images / "policy.png"));
}

TEST(PlanCli, SweepWritesCsvAndFigureAndRefusesBadRanges) {
  TempDir dir;
  const fs::path mission = dir.write("m.json", uavplan::fixtures::small_mission_json());
  const fs::path out = dir.path() / "sweep";
  const CliResult r = run({"sweep", mission.string(), "--ps", "0:4", "--trials", "5", "-o",
                           out.string(), "--threads", "2"});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string csv = slurp(out / "sweep.csv");
  EXPECT_EQ(count_lines(csv), 6U);  // header + n = 0..4
  EXPECT_EQ(csv, r.out);
  EXPECT_TRUE(fs::exists(out / "sweep.png"));
  EXPECT_THAT(r.err, HasSubstr("25/25 trials"));  // the progress bar ends at the total
  const CliResult same = run({"sweep", mission.string(), "--ps", "0:4", "--trials", "5", "-o",
                              out.string(), "--threads", "1", "-q"});
  EXPECT_EQ(same.out, r.out);  // independent of the thread count
  for (const char* bad : {"5:2", "x:3", "-1:2", "3"}) {
    const CliResult b =
        run({"sweep", mission.string(), "--ps", bad, "--trials", "5", "-o", out.string()});
    EXPECT_EQ(b.code, 2) << bad;
    EXPECT_THAT(b.err, HasSubstr("--ps: expected MIN:MAX")) << bad;
  }
  const CliResult many = run({"sweep", mission.string(), "--ps", "0:500", "--trials", "5"});
  EXPECT_EQ(many.code, 2);
  EXPECT_THAT(many.err, HasSubstr("extra power stations fit"));
}

TEST(PlanCli, ReplanOnAChangedMapAndVerifyBothHalves) {
  // The replan test's case (tests/planner/replan_test.cpp): a zone appears across the route at
  // T = 190 s, mid-segment.
  TempDir dir;
  const fs::path mission = dir.write("m.json", uavplan::fixtures::small_mission_json());
  const fs::path update = dir.write(
      "u.json",
      R"({ "add_no_fly_zones": [ { "center_m": [1400, 1625], "radius_m": 60, "top_m": 100 } ] })");
  const fs::path plan = dir.path() / "plan.json";
  const fs::path replanned = dir.path() / "replanned.json";
  ASSERT_EQ(run({"plan", mission.string(), "-q", "--fine", "exact", "-o", plan.string()}).code, 0);
  const CliResult r = run({"replan", mission.string(), plan.string(), update.string(), "--at-time",
                           "190", "-o", replanned.string(), "-q"});
  ASSERT_EQ(r.code, 0) << r.err;
  // The new part honours the changed map, the flown part the original one.
  CliResult v = run({"verify", mission.string(), replanned.string(), "--update", update.string(),
                     "--from-time", "190"});
  EXPECT_EQ(v.code, 0) << v.out;
  v = run({"verify", mission.string(), replanned.string(), "--until-time", "190"});
  EXPECT_EQ(v.code, 0) << v.out;
  // The old plan flies into the new zone after T: the change mattered.
  v = run({"verify", mission.string(), plan.string(), "--update", update.string(), "--from-time",
           "190"});
  EXPECT_EQ(v.code, 1);
  EXPECT_THAT(v.out, HasSubstr("no_fly_zone"));
  // Bad input: T beyond the plan, a bad update; no output file then.
  const fs::path none = dir.path() / "none.json";
  CliResult b = run({"replan", mission.string(), plan.string(), update.string(), "--at-time", "1e6",
                     "-o", none.string()});
  EXPECT_EQ(b.code, 2);
  EXPECT_EQ(count_lines(b.err), 1U);
  const fs::path bad =
      dir.write("bad.json", R"({ "add_no_fly_zones": [ { "center_m": [1, 2] } ] })");
  b = run({"replan", mission.string(), plan.string(), bad.string(), "--at-time", "10", "-o",
           none.string()});
  EXPECT_EQ(b.code, 2);
  EXPECT_THAT(b.err, HasSubstr("/add_no_fly_zones/0"));
  EXPECT_FALSE(fs::exists(none));
}

/// The small mission (m.json), an update that adds a zone (u.json) and the mission's plan
/// (plan.json, --fine exact) with its re-plan state (plan.state), in dir.
struct SavedState {
  fs::path mission, update, plan, state;
  CliResult planned;  ///< of `plan m.json --fine exact -o plan.json --save-state plan.state`
};
SavedState plan_with_state(const TempDir& dir) {
  SavedState s;
  s.mission = dir.write("m.json", uavplan::fixtures::small_mission_json());
  s.update = dir.write(
      "u.json",
      R"({ "add_no_fly_zones": [ { "center_m": [1400, 1625], "radius_m": 60, "top_m": 100 } ] })");
  s.plan = dir.path() / "plan.json";
  s.state = dir.path() / "plan.state";
  s.planned = run({"plan", s.mission.string(), "--fine", "exact", "-o", s.plan.string(),
                   "--save-state", s.state.string()});
  return s;
}

TEST(PlanCli, ReplanFromASavedStateGivesTheSameBytesAndRefusesAnotherPlan) {
  TempDir dir;
  const auto [mission, update, plan, state, p] = plan_with_state(dir);
  const fs::path plain = dir.path() / "plain.json", plan2 = dir.path() / "plan2.json";
  ASSERT_EQ(p.code, 0) << p.err;
  EXPECT_THAT(p.err, HasSubstr("wrote the re-plan state"));
  ASSERT_TRUE(fs::exists(state));
  // The plan itself is the one without --save-state.
  ASSERT_EQ(run({"plan", mission.string(), "-q", "--fine", "exact", "-o", plain.string()}).code, 0);
  EXPECT_EQ(slurp(plan), slurp(plain));
  // With and without the state, warm and cold: the same re-planned bytes.
  for (const bool cold : {false, true}) {
    std::vector<std::string> a = {"replan",        mission.string(), plan.string(),
                                  update.string(), "--at-time",      "190"};
    if (cold) a.push_back("--cold");
    std::vector<std::string> b = a;
    b.insert(b.end(), {"--state", state.string()});
    const CliResult without = run(a), with = run(b);
    ASSERT_EQ(without.code, 0) << without.err;
    ASSERT_EQ(with.code, 0) << with.err;
    EXPECT_EQ(with.out, without.out) << (cold ? "cold" : "warm");
    EXPECT_THAT(with.err, HasSubstr("voxel maps rebuilt, the others reused"));
    EXPECT_THAT(with.err, Not(HasSubstr("re-deriving")));
  }
  // Another plan of the mission (another seed), another mission, not a state: exit 2, one line.
  ASSERT_EQ(
      run({"plan", mission.string(), "-q", "--fine", "exact", "--seed", "9", "-o", plan2.string()})
          .code,
      0);
  const fs::path none = dir.path() / "none.json";
  CliResult b = run({"replan", mission.string(), plan2.string(), update.string(), "--at-time",
                     "190", "--state", state.string(), "-o", none.string()});
  EXPECT_EQ(b.code, 2);
  EXPECT_EQ(count_lines(b.err), 1U) << b.err;
  EXPECT_THAT(b.err, HasSubstr("saved with another plan"));
  const fs::path other = dir.write(
      "other.json", uavplan::fixtures::small_mission_json(R"(, "no_fly_cells": [[3, 0]])"));
  b = run({"replan", other.string(), plan.string(), update.string(), "--at-time", "190", "--state",
           state.string(), "-o", none.string()});
  EXPECT_EQ(b.code, 2);
  EXPECT_THAT(b.err, HasSubstr("the mission differs"));
  EXPECT_THAT(b.err, HasSubstr("no_fly_cell [3, 0]"));
  b = run({"replan", mission.string(), plan.string(), update.string(), "--at-time", "190",
           "--state", update.string(), "-o", none.string()});
  EXPECT_EQ(b.code, 2);
  EXPECT_THAT(b.err, HasSubstr("u.json: expected a uavplan re-plan state file"));
  EXPECT_FALSE(fs::exists(none));
  // --save-state needs a plan that replan can start from.
  b = run({"plan", mission.string(), "--coarse-only", "--save-state", state.string()});
  EXPECT_EQ(b.code, 2);
  EXPECT_THAT(b.err, HasSubstr("--save-state: expected a full plan"));
  b = run({"plan", mission.string(), "--coarse", "paper", "--save-state", state.string()});
  EXPECT_EQ(b.code, 2);
  EXPECT_THAT(b.err, HasSubstr("got paper"));
}

// A damaged state file (cut anywhere: in the header, the fingerprint, the Q table, the voxel maps,
// just before the end mark; empty; other bytes; one byte too many) is bad input: exit 2, one line
// naming the file and what is wrong, and no output file.
TEST(PlanCli, ReplanRefusesATruncatedOrGarbageStateInOneLine) {
  TempDir dir;
  // A lambda cannot capture structured bindings before clang 16: plain names.
  const SavedState saved = plan_with_state(dir);
  ASSERT_EQ(saved.planned.code, 0) << saved.planned.err;
  const fs::path &mission = saved.mission, &update = saved.update, &plan = saved.plan;
  const std::string bytes = slurp(saved.state);
  ASSERT_GT(bytes.size(), 4096U);
  const fs::path none = dir.path() / "none.json";
  const auto replan_with = [&](const std::string& content) {
    const fs::path bad = dir.write("bad.state", content);
    return run({"replan", mission.string(), plan.string(), update.string(), "--at-time", "190",
                "--state", bad.string(), "-o", none.string()});
  };
  const std::vector<std::pair<std::string, std::string>> cases{
      {"", "truncated at the header"},
      {bytes.substr(0, 10), "truncated at the header"},
      {bytes.substr(0, 40), "truncated at the mission"},
      {bytes.substr(0, 2000), "truncated"},
      {bytes.substr(0, bytes.size() / 2), "truncated"},
      {bytes.substr(0, bytes.size() - 1), "truncated at the end mark"},
      {bytes + "x", "a bad end mark"},
      {std::string(bytes.size(), '\x5a'), "does not start with UAVPLAN-STATE"},
      {"UAVPLAN-STATE\n" + std::string(200, '\x01'), "does not start with UAVPLAN-STATE"}};
  for (const auto& [content, why] : cases) {
    const CliResult r = replan_with(content);
    EXPECT_EQ(r.code, 2) << content.size() << " bytes: " << r.err;
    EXPECT_EQ(count_lines(r.err), 1U) << r.err;
    EXPECT_THAT(r.err, HasSubstr("bad.state: expected a uavplan re-plan state file"));
    EXPECT_THAT(r.err, HasSubstr(why)) << content.size() << " bytes";
    EXPECT_FALSE(fs::exists(none));
  }
  // The intact file still works.
  EXPECT_EQ(replan_with(bytes).code, 0);
}

// --policy route plans lazily (the stderr report, an empty Fig. 2 policy) and verifies;
// --policy full is the default's output on a small grid; a bad value is exit 2 naming the flag.
TEST(PlanCli, PolicyScopeRouteIsLazyFullIsTheDefault) {
  TempDir dir;
  const fs::path mission = dir.write("m.json", uavplan::fixtures::small_mission_json());
  const fs::path def = dir.path() / "default.json", full = dir.path() / "full.json",
                 route = dir.path() / "route.json";
  ASSERT_EQ(run({"plan", mission.string(), "-o", def.string(), "-q"}).code, 0);
  ASSERT_EQ(run({"plan", mission.string(), "-o", full.string(), "-q", "--policy", "full"}).code, 0);
  EXPECT_EQ(slurp(def), slurp(full));
  const CliResult r = run(
      {"plan", mission.string(), "-o", route.string(), "--policy", "route", "--coarse", "exact"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("lazy fine level: "));
  EXPECT_THAT(r.err, HasSubstr(" of 25 cells built"));
  const auto j = nlohmann::json::parse(slurp(route));
  EXPECT_TRUE(j.at("coarse").at("policy").empty());
  EXPECT_EQ(run({"verify", mission.string(), route.string()}).code, 0);
  const CliResult e =
      run({"plan", mission.string(), "--policy", "route", "--eager", "-q", "--coarse", "exact"});
  EXPECT_EQ(e.code, 0) << e.err;
  EXPECT_EQ(e.out, slurp(route));  // the same route on this mission: the same bytes
  const CliResult bad = run({"plan", mission.string(), "--policy", "all"});
  EXPECT_EQ(bad.code, 2);
  EXPECT_THAT(bad.err, HasSubstr("--policy"));
  EXPECT_THAT(bad.err, HasSubstr("expected full or route"));
}
