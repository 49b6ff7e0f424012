// Incremental re-planning on the default mission (docs/replan.md): data/default-update.json (a2
// moved, a zone added) and seeded random updates of the 20 × 20 mission, re-planned at several
// times with the original plan's fine world reused except the touched cells: the same bytes as
// building every cell, the same maps and fields in every cell, and every cell whose map changed
// is touched. Slow (full builds of 400 voxel maps to compare against: a few seconds each).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

#include "incremental_checks.hpp"
#include "mission/mission_io.hpp"
#include "mission/update.hpp"
#include "plan/plan_io.hpp"
#include "planner/replan.hpp"

using namespace uavplan;

namespace {

struct Default {
  mission::Mission m;
  planner::WarmStart warm;  // the original plan's table and world (previous_coarse)
};

const Default& default_mission() {
  static const Default d = [] {
    Default x;
    x.m = mission::read_mission(std::string(UAVPLAN_SOURCE_DIR) + "/data/default.json");
    planner::PlannerOptions o = planner::options_from_mission(x.m);
    o.threads = 2;
    x.warm = planner::previous_coarse(x.m, o);
    return x;
  }();
  return d;
}

// Returns whether the re-plan reached the fine level (a world to compare; an update that leaves
// the UAV's point with no way into the voxel grid stops before it).
bool expect_incremental_equals_full(const std::string& update_json, double T) {
  const Default& d = default_mission();
  EXPECT_TRUE(d.warm.reproduced.feasible && d.warm.world);
  if (!d.warm.world) return false;
  SCOPED_TRACE("update " + update_json + " at T = " + std::to_string(T));
  const mission::Mission updated =
      mission::apply_update(d.m, mission::parse_update(update_json, "u.json", d.m));
  planner::PlannerOptions o = planner::options_from_mission(d.m);
  o.threads = 2;
  o.keep_world = true;
  planner::WarmStart full = d.warm;
  full.world.reset();
  const auto inc = planner::replan_mission(d.m, d.warm.reproduced, updated, T, o, d.warm);
  const auto ref = planner::replan_mission(d.m, d.warm.reproduced, updated, T, o, full);
  EXPECT_EQ(plan::plan_to_json(inc.plan), plan::plan_to_json(ref.plan));
  EXPECT_EQ(inc.planner.world == nullptr, ref.planner.world == nullptr);
  if (!inc.planner.world || !ref.planner.world) return false;
  tests::expect_same_world(*inc.planner.world, *ref.planner.world);
  // Every map that differs from the original's (both built in full) lies in the touched set.
  const planner::TouchedCells t = planner::touched_cells(d.m, updated);
  EXPECT_FALSE(t.all) << t.why_all;
  std::size_t changed = 0;
  for (std::size_t i = 0; i < t.cells.size(); ++i) {
    if (tests::same_map(ref.planner.world->maps[i], d.warm.world->maps[i])) continue;
    ++changed;
    EXPECT_TRUE(t.cells[i]) << "cell "
                            << geometry::to_string(geometry::macro_from_index(d.m.grid, i));
  }
  EXPECT_GT(changed, 0U);
  EXPECT_LT(t.count, t.cells.size() / 2);
  EXPECT_EQ(inc.planner.stats.cells_built, t.count);
  return true;
}

TEST(IncrementalDefault, TheDefaultUpdateEqualsTheFullRebuild) {
  std::ifstream f(std::string(UAVPLAN_SOURCE_DIR) + "/data/default-update.json");
  std::stringstream json;
  json << f.rdbuf();
  EXPECT_TRUE(expect_incremental_equals_full(json.str(), 600.0));
  EXPECT_TRUE(expect_incremental_equals_full(json.str(), 0.0));
}

TEST(IncrementalDefault, RandomUpdatesEqualTheFullRebuild) {
  const Default& d = default_mission();
  const double end = d.warm.reproduced.trajectory.back().t_s;
  std::mt19937 rng(7);
  const auto uni = [&](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  // Moved and removed: stations away from the original route (moving one it relies on would
  // leave the UAV's point uncovered: no fine level to compare).
  const std::vector<std::string> moved = {"a1", "a2", "g8"}, removed = {"g9", "g10", "g9"};
  int compared = 0;
  for (int k = 0; k < 3; ++k) {
    std::ostringstream u;
    const std::string& a = moved[static_cast<std::size_t>(k)];
    const std::string& b = removed[static_cast<std::size_t>(k)];
    u << R"({ "move_base_stations": [ { "id": ")" << a << R"(", "position_m": [)" << uni(0, 16000)
      << ", " << uni(0, 16000) << R"(, 300] } ], "remove_base_stations": [")" << b
      << R"("], "add_base_stations": [ { "id": "new", "type": "ground", "position_m": [)"
      << uni(0, 16000) << ", " << uni(0, 16000) << R"(, 25], "tx_power_dbm": 20 } ],)"
      << R"( "add_no_fly_zones": [ { "center_m": [)" << uni(0, 16000) << ", " << uni(0, 16000)
      << R"(], "radius_m": 300, "top_m": 200 } ], "add_no_fly_cells": [[)" << 5 + k << ", "
      << 10 + k << R"(]], "add_obstacles": [ { "min_m": [)" << 4000 + 1000 * k
      << R"(, 4000, 0], "max_m": [)" << 4060 + 1000 * k << ", 4050, 90] } ] }";
    compared += expect_incremental_equals_full(u.str(), end * (0.15 + 0.2 * k));
  }
  EXPECT_EQ(compared, 3);
}

}  // namespace
