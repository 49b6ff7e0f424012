// `uavplan verify` and `uavplan render` on fleet plans: the hand-computed fixtures of
// tests/app/fixtures/fleet (the plans are tests/plan/fleet_verify_test.cpp's, checked equal
// there): the valid plan passes, each broken rule fails with its violation, render writes the
// fleet's images.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "cli_support.hpp"

namespace uavplan {
namespace {

namespace fs = std::filesystem;
using testing::run;

std::string fixture(const std::string& name) {
  return (fs::path(UAVPLAN_SOURCE_DIR) / "tests" / "app" / "fixtures" / "fleet" / name).string();
}

TEST(FleetCli, VerifyPassesTheValidPlan) {
  const auto r = run({"verify", fixture("small-fleet.json"), fixture("plan-ok.json")});
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_EQ(r.out.rfind("verify: OK (fleet of 2 UAVs, 13 waypoints, ", 0), 0u) << r.out;
}

TEST(FleetCli, VerifyFindsEachBrokenRule) {
  struct Case {
    const char* mission;
    const char* plan;
    const char* line;  // the start of a line of the report
  };
  const Case cases[] = {
      {"small-fleet.json", "plan-overbooked.json",
       "pad_overbooked uav a, b t=2 s cell [0, 0]: station [0, 0] holds 2 UAVs (a, b) on 1 pad "
       "from 2 s to 3 s"},
      {"small-fleet.json", "plan-hover-drain.json",
       "battery_below_min uav b waypoint 2 t=17 s at (50, 150, 20) m cell [1, 0]: battery -0.03 "
       "after hovering 90 s"},
      {"small-fleet.json", "plan-pads-missing.json",
       "pad_schedule uav b t=39 s cell [2, 0]: the trajectory holds a pad of [2, 0] from 39 s to "
       "49 s, but the plan's pads list has no such entry"},
      {"small-fleet-separation-45.json", "plan-ok.json",
       "separation uav a, b t=5 s at (90, 50, 10) m: a at (90, 50, 10) m and b at (50, 50, 1e-06) "
       "m are 41.23106 m apart, separation 45 m"},
  };
  for (const Case& c : cases) {
    const auto r = run({"verify", fixture(c.mission), fixture(c.plan)});
    EXPECT_EQ(r.code, 1) << c.plan << "\n" << r.out << r.err;
    EXPECT_NE(("\n" + r.out).find(std::string("\n") + c.line), std::string::npos) << c.plan << "\n"
                                                                                  << r.out;
  }
}

TEST(FleetCli, RenderWritesTheFleetImages) {
  const fs::path dir =
      fs::temp_directory_path() / ("uavplan_fleet_cli_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const auto r = run({"render", fixture("small-fleet.json"), fixture("plan-ok.json"), "-o",
                      dir.string(), "--width", "320", "--height", "240"});
  EXPECT_EQ(r.code, 0) << r.err;
  for (const char* f :
       {"3d_overview.png", "3d_top.png", "pads.png", "battery.png", "coverage.png"}) {
    EXPECT_TRUE(fs::is_regular_file(dir / f)) << f << "\n" << r.err;
  }
  EXPECT_FALSE(fs::exists(dir / "policy.png"));  // a fleet plan has no policy map
  fs::remove_all(dir);
}

TEST(FleetCli, RenderRefusesAPlanOfAnotherFleet) {
  const fs::path dir =
      fs::temp_directory_path() / ("uavplan_fleet_cli2_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  // The fleet plan with a one-UAV mission: refused before anything is drawn.
  const std::string one_uav =
      (fs::path(UAVPLAN_SOURCE_DIR) / "data" / "fixtures" / "spec-example.json").string();
  const auto r = run({"render", one_uav, fixture("plan-ok.json"), "-o", dir.string()});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("plan-ok.json: /fleet: expected the mission's fleet [], got [a, b]"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir / "3d_overview.png"));
}

}  // namespace
}  // namespace uavplan
