// Incremental re-planning (planner/replan.hpp: touched_cells, planner/incremental_world.hpp,
// planner/replan_state.hpp; docs/replan.md): on the small in-code mission and seeded random
// updates (stations moved, added, removed; zones, no-fly cells, boxes), the re-plan that reuses
// the original plan's fine world except the touched cells gives the same bytes as the one that
// builds every cell, the touched set holds every cell whose voxel map actually changes (maps
// built both ways, compared), and the saved state round-trips and refuses what it does not
// belong to. The default mission's update is in incremental_default_test.cpp (slow).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <sstream>

#include "incremental_checks.hpp"
#include "plan/plan_io.hpp"
#include "planner/replan.hpp"
#include "planner/replan_state.hpp"
#include "planner_fixtures.hpp"

using namespace uavplan;
using ::testing::HasSubstr;

namespace {

planner::PlannerOptions options(const mission::Mission& m) {
  planner::PlannerOptions o = planner::options_from_mission(m);
  o.fine_method = mission::FineMethod::exact;
  o.threads = 2;
  return o;
}

// A random update of the small mission (5 × 5 cells of 400 m; stations g1, g2, a1; start [0, 0],
// destination [4, 4], power station [2, 2]), as update JSON. Seeded: the same k, the same update.
std::string random_update(std::uint32_t k) {
  std::mt19937 rng(1000 + k);
  const auto uni = [&](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  const auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); };
  std::ostringstream u;
  u << "{";
  const char* ids[] = {"g1", "g2", "a1"};
  switch (k % 6) {
    case 0:  // move one station
      u << R"("move_base_stations": [ { "id": ")" << ids[pick(3)] << R"(", "position_m": [)"
        << uni(0, 2000) << ", " << uni(0, 2000) << ", " << uni(20, 150) << "] } ]";
      break;
    case 1:  // remove one, add one
      u << R"("remove_base_stations": [")" << ids[pick(3)] << R"("], "add_base_stations": [ {)"
        << R"( "id": "n1", "type": "ground", "position_m": [)" << uni(0, 2000) << ", "
        << uni(0, 2000) << R"(, 25], "tx_power_dbm": )" << uni(8, 14) << " } ]";
      break;
    case 2:  // a zone
      u << R"("add_no_fly_zones": [ { "center_m": [)" << uni(0, 2000) << ", " << uni(0, 2000)
        << R"(], "radius_m": )" << uni(20, 150) << R"(, "top_m": )" << uni(20, 100) << " } ]";
      break;
    case 3: {  // a no-fly cell (not the start, the destination or the power station)
      int r = 0, c = 0;
      do {
        r = pick(5);
        c = pick(5);
      } while ((r == 0 && c == 0) || (r == 4 && c == 4) || (r == 2 && c == 2));
      u << R"("add_no_fly_cells": [[)" << r << ", " << c << "]]";
      break;
    }
    case 4: {  // a box
      const double x = uni(0, 1950), y = uni(0, 1950), h = uni(10, 80);
      u << R"("add_obstacles": [ { "min_m": [)" << x << ", " << y << R"(, 0], "max_m": [)"
        << x + uni(5, 50) << ", " << y + uni(5, 50) << ", " << h << "] } ]";
      break;
    }
    default:  // everything at once
      u << R"("move_base_stations": [ { "id": "a1", "position_m": [)" << uni(0, 2000) << ", "
        << uni(0, 2000) << R"(, 150] } ], "add_no_fly_zones": [ { "center_m": [)" << uni(0, 2000)
        << ", " << uni(0, 2000) << R"(], "radius_m": 50, "top_m": 80 } ], "add_obstacles": [ {)"
        << R"( "min_m": [900, 300, 0], "max_m": [930, 340, 50] } ])";
      break;
  }
  u << "}";
  return u.str();
}

struct Original {
  mission::Mission m;
  planner::PlannerResult r;  // the plan, with its fine world
};

const Original& original() {
  static const Original o = [] {
    Original x;
    x.m = fixtures::parse(fixtures::small_mission_json());
    planner::PlannerOptions po = options(x.m);
    po.keep_world = true;
    x.r = planner::plan_mission(x.m, po);
    return x;
  }();
  return o;
}

planner::WarmStart warm_of(const Original& o) {
  planner::WarmStart w;
  w.q = o.r.coarse.q;
  w.energy_quantum = o.r.coarse.energy_quantum;
  w.world = o.r.world;
  return w;
}

TEST(Incremental, TouchedCellsHoldEveryCellWhoseVoxelMapChanges) {
  const Original& o = original();
  ASSERT_TRUE(o.r.plan.feasible && o.r.world);
  std::size_t touched_total = 0, changed_total = 0, cases = 0;
  for (std::uint32_t k = 0; k < 24; ++k) {
    const std::string json = random_update(k);
    SCOPED_TRACE("update " + json);
    const mission::Mission updated =
        mission::apply_update(o.m, mission::parse_update(json, "u.json", o.m));
    const planner::TouchedCells t = planner::touched_cells(o.m, updated);
    EXPECT_FALSE(t.all) << t.why_all;
    const std::vector<std::size_t> changed = tests::changed_maps(o.m, updated);
    for (std::size_t i : changed) EXPECT_TRUE(t.cells[i]) << "cell index " << i;
    touched_total += t.count;
    changed_total += changed.size();
    ++cases;
  }
  // The test can fail both ways: updates change maps, and the touched sets are not everything.
  EXPECT_GT(changed_total, 0U);
  EXPECT_LT(touched_total, cases * o.m.grid.macro_count());
}

TEST(Incremental, ReplanEqualsTheFullRebuildByteForByte) {
  const Original& o = original();
  const planner::WarmStart warm = warm_of(o);
  planner::WarmStart full = warm;
  full.world.reset();
  const double end = o.r.plan.trajectory.back().t_s;
  int feasible = 0;
  for (std::uint32_t k = 0; k < 12; ++k) {
    const std::string json = random_update(k);
    const double T = k % 4 == 0 ? 0.0 : end * (0.1 + 0.8 * (k % 5) / 4.0);
    SCOPED_TRACE("update " + json + " at T = " + std::to_string(T));
    const mission::Mission updated =
        mission::apply_update(o.m, mission::parse_update(json, "u.json", o.m));
    planner::PlannerOptions po = options(o.m);
    po.keep_world = true;
    const auto inc = planner::replan_mission(o.m, o.r.plan, updated, T, po, warm);
    const auto ref = planner::replan_mission(o.m, o.r.plan, updated, T, po, full);
    EXPECT_EQ(plan::plan_to_json(inc.plan), plan::plan_to_json(ref.plan));
    EXPECT_EQ(inc.plan.reason, ref.plan.reason);
    ASSERT_TRUE(inc.planner.world && ref.planner.world);
    tests::expect_same_world(*inc.planner.world, *ref.planner.world);
    EXPECT_LE(inc.planner.stats.cells_built, ref.planner.stats.cells_built);
    EXPECT_EQ(ref.planner.stats.cells_built, o.m.grid.macro_count());
    EXPECT_THAT(inc.planner.stats.notes.back(), HasSubstr("incremental re-plan"));
    feasible += inc.plan.feasible;
  }
  EXPECT_GT(feasible, 0);
}

TEST(Incremental, StationChangesUnderSinrRebuildEveryCell) {
  mission::Mission m = fixtures::parse(fixtures::small_mission_json());
  m.radio.min_sinr_db = -3.0;
  mission::Mission moved = m;
  moved.base_stations[0].position_m.x() += 100.0;
  const planner::TouchedCells t = planner::touched_cells(m, moved);
  EXPECT_TRUE(t.all);
  EXPECT_EQ(t.count, m.grid.macro_count());
  EXPECT_THAT(t.why_all, HasSubstr("min_sinr_db"));
  // Interference depends on stations only: a zone still touches only the cells it overlaps.
  mission::Mission zoned = m;
  zoned.no_fly_zones.push_back({{200.0, 200.0}, 30.0, 100.0});
  const planner::TouchedCells z = planner::touched_cells(m, zoned);
  EXPECT_FALSE(z.all);
  EXPECT_EQ(z.count, 1U);  // the zone lies well inside cell [0, 0]
  EXPECT_TRUE(z.cells[0]);
  // The same mission touches nothing; another UAV touches everything.
  EXPECT_EQ(planner::touched_cells(m, m).count, 0U);
  mission::Mission other = m;
  other.uav.safety_radius_m = 3.0;
  EXPECT_TRUE(planner::touched_cells(m, other).all);
}

TEST(Incremental, ANoFlyCellTouchesItselfAndItsFourNeighbours) {
  const mission::Mission m = fixtures::parse(fixtures::small_mission_json());
  mission::Mission u = m;
  u.no_fly_cells.push_back({1, 3});
  const planner::TouchedCells t = planner::touched_cells(m, u);
  std::vector<geometry::MacroCell> cells;
  for (std::size_t i = 0; i < t.cells.size(); ++i) {
    if (t.cells[i]) cells.push_back(geometry::macro_from_index(m.grid, i));
  }
  EXPECT_THAT(cells,
              ::testing::UnorderedElementsAre(geometry::MacroCell{1, 3}, geometry::MacroCell{0, 3},
                                              geometry::MacroCell{2, 3}, geometry::MacroCell{1, 2},
                                              geometry::MacroCell{1, 4}));
  // ... and those are the cells whose maps change (the crossings into [1, 3]).
  EXPECT_THAT(tests::changed_maps(m, u), ::testing::UnorderedElementsAreArray([&] {
                std::vector<std::size_t> idx;
                for (const auto& c : cells) idx.push_back(geometry::macro_index(m.grid, c));
                return idx;
              }()));
}

// --- the saved state -----------------------------------------------------------------------------

TEST(ReplanState, RoundTripGivesTheSameWorldTableAndReplan) {
  const Original& o = original();
  const std::string bytes = planner::state_to_bytes(o.m, o.r);
  const planner::WarmStart w =
      planner::checked_warm_start(planner::parse_state(bytes, "s.state"), o.m, o.r.plan, "s.state");
  EXPECT_EQ(w.q, o.r.coarse.q);
  EXPECT_EQ(w.energy_quantum, o.r.coarse.energy_quantum);
  ASSERT_TRUE(w.world);
  tests::expect_same_world(*w.world, *o.r.world);
  // The same bytes again from what was read (nothing lost).
  planner::PlannerResult again = o.r;
  again.world = w.world;
  EXPECT_EQ(planner::state_to_bytes(o.m, again), bytes);
  // A re-plan from the state is the re-plan from re-deriving the original.
  const std::string json = random_update(2);
  const mission::Mission updated =
      mission::apply_update(o.m, mission::parse_update(json, "u.json", o.m));
  const double T = 0.4 * o.r.plan.trajectory.back().t_s;
  const planner::WarmStart derived = planner::previous_coarse(o.m, options(o.m));
  EXPECT_EQ(derived.reproduced, o.r.plan);
  const auto a = planner::replan_mission(o.m, o.r.plan, updated, T, options(o.m), w);
  const auto b = planner::replan_mission(o.m, o.r.plan, updated, T, options(o.m), derived);
  EXPECT_EQ(plan::plan_to_json(a.plan), plan::plan_to_json(b.plan));
}

std::string state_error(const std::string& bytes, const mission::Mission& m, const plan::Plan& p) {
  try {
    planner::checked_warm_start(planner::parse_state(bytes, "s.state"), m, p, "s.state");
  } catch (const mission::InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ReplanState, RefusesAnotherMissionAnotherPlanAndOtherFiles) {
  const Original& o = original();
  const std::string bytes = planner::state_to_bytes(o.m, o.r);
  EXPECT_EQ(state_error(bytes, o.m, o.r.plan), "no error");
  mission::Mission other = o.m;
  other.base_stations[1].tx_power_dbm += 1.0;
  EXPECT_THAT(
      state_error(bytes, other, o.r.plan),
      AllOf(HasSubstr("s.state"), HasSubstr("the mission differs"), HasSubstr("base_station g2")));
  plan::Plan p = o.r.plan;
  p.seed += 1;
  EXPECT_THAT(state_error(bytes, o.m, p), HasSubstr("saved with another plan"));
  EXPECT_THAT(state_error("{\"mission\": \"small\"}", o.m, o.r.plan),
              HasSubstr("does not start with UAVPLAN-STATE"));
  EXPECT_THAT(state_error(bytes.substr(0, bytes.size() / 2), o.m, o.r.plan),
              HasSubstr("truncated"));
  std::string v2 = bytes;
  v2[16] = 2;  // the version's low byte (little-endian machines)
  EXPECT_THAT(state_error(v2, o.m, o.r.plan), HasSubstr("got version 2"));
  EXPECT_THAT(state_error(bytes + "x", o.m, o.r.plan), HasSubstr("end mark"));
  // A huge grid declared in a small file is refused before anything is allocated for it: the
  // grid's rows and cols (u32) follow the header, the fingerprint, digest, quantum and table.
  std::string header = bytes;
  const std::size_t grid_at = 16 + 4 + 4 + 8 + planner::mission_fingerprint(o.m).size() + 8 + 8 +
                              8 + 8 * o.r.coarse.q.size();
  ASSERT_EQ(header[grid_at], 5);  // rows of the small mission (little-endian)
  for (std::size_t k : {grid_at, grid_at + 4}) {
    header[k] = static_cast<char>(0x60);  // 60000 = 0xEA60
    header[k + 1] = static_cast<char>(0xEA);
  }
  EXPECT_THAT(state_error(header, o.m, o.r.plan),
              HasSubstr("the grid it declares does not fit in the file"));
  planner::PlannerResult no_world = o.r;
  no_world.world.reset();
  EXPECT_THROW(planner::state_to_bytes(o.m, no_world), std::invalid_argument);
}

// A file damaged past its fingerprint and digest (which say nothing of the voxel maps' own grid
// or of the quantum's bytes) is refused too: maps of another shape or a warm start with a NaN or
// negative quantum never reach the re-plan.
TEST(ReplanState, RefusesVoxelMapsOfAnotherGridAndABadQuantum) {
  const Original& o = original();
  const std::string bytes = planner::state_to_bytes(o.m, o.r);
  const std::size_t quantum_at = 16 + 4 + 4 + 8 + planner::mission_fingerprint(o.m).size() + 8;
  const std::size_t grid_at = quantum_at + 8 + 8 + 8 * o.r.coarse.q.size();
  const auto with_double = [&](std::size_t at, double v) {
    std::string b = bytes;
    std::memcpy(b.data() + at, &v, sizeof v);
    return b;
  };
  double cell_m = 0.0;
  std::memcpy(&cell_m, bytes.data() + grid_at + 20, sizeof cell_m);  // after five u32
  ASSERT_EQ(cell_m, o.m.grid.cell_m);
  EXPECT_THAT(state_error(with_double(grid_at + 20, 2.0 * cell_m), o.m, o.r.plan),
              AllOf(HasSubstr("s.state"), HasSubstr("on another grid than the mission's")));
  EXPECT_THAT(state_error(with_double(grid_at + 28, 35.0), o.m, o.r.plan),  // the first altitude
              HasSubstr("on another grid than the mission's"));
  double quantum = 0.0;
  std::memcpy(&quantum, bytes.data() + quantum_at, sizeof quantum);
  ASSERT_EQ(quantum, o.r.coarse.energy_quantum);
  for (double bad : {std::nan(""), -quantum, 0.0}) {
    EXPECT_THAT(state_error(with_double(quantum_at, bad), o.m, o.r.plan),
                HasSubstr("a Q table with a battery quantum that is not a positive number"))
        << bad;
  }
}

}  // namespace
