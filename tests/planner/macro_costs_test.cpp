// The coarse map derived from the fine one (planner/macro_costs.hpp) on its own: hand-computed
// macro move costs on an open grid (hub to hub, with the take-off at the start and the landing at
// the destination), a wall that closes a face, and every move of the small mission against an
// oracle built from the exact fine solver entrance by entrance.
#include "planner/macro_costs.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "fine/fine_planner.hpp"
#include "mission/uav_model.hpp"
#include "planner/coarse_adapter.hpp"
#include "planner_fixtures.hpp"

namespace uavplan::planner {
namespace {

using geometry::MacroCell;
using geometry::Move;
using geometry::Voxel;

// 3 × 3 cells of 400 m, 4 × 4 fine cells of 100 m at one altitude of 30 m, no stations (coverage
// no constraint), no obstacles: a hub is the 2 × 2 pad, and the nearest hub voxels of two
// neighbours are 300 m apart (100 m to the face, 100 m across, 100 m on).
mission::Mission open_grid() {
  mission::Mission m;
  m.name = "open-grid";
  m.grid.rows = m.grid.cols = 3;
  m.grid.cell_m = 400.0;
  m.grid.fine_rows = m.grid.fine_cols = 4;
  m.grid.altitudes_m = {30.0};
  m.uav.speed_mps = 10.0;
  m.uav.endurance_s = 1000.0;
  m.start = {0, 0};
  m.destination = {2, 2};
  return m;
}

FineWorld world_of(const mission::Mission& m) {
  const fine::FreeSpace space(m, fine::make_world(m), fine::make_coverage(m));
  FineWorld fw;
  fw.grid = m.grid;
  fw.maps = fine::build_all_voxel_maps(space, 2);
  compute_hub_fields(fw, m, 2);
  return fw;
}

TEST(MacroCosts, OpenGridHandValues) {
  const mission::Mission m = open_grid();
  const FineWorld fw = world_of(m);
  ASSERT_FALSE(pad_failure(fw, m).has_value());
  EXPECT_EQ(fw.fields_of({1, 1}).hub.size(), 4U);
  const coarse::MacroMap map = derive_macro_map(fw, m);
  const double e300 = mission::flight_energy(m.uav, 300.0, 0.0);  // 30 s of 1000
  // A regular move: hub → face → neighbour's hub, 300 m level.
  EXPECT_NEAR(map.energy({1, 0}, coarse::Move::R), e300, 1e-15);
  EXPECT_NEAR(map.time_s({1, 0}, coarse::Move::R), 30.0, 1e-12);
  EXPECT_NEAR(map.energy({1, 1}, coarse::Move::U), e300, 1e-15);
  // Out of the start: the take-off (30 m up: 3 s + 30 · 0.05 s) comes first.
  EXPECT_NEAR(map.energy({0, 0}, coarse::Move::R), e300 + mission::takeoff_energy(m.uav, 30.0),
              1e-15);
  EXPECT_NEAR(map.time_s({0, 0}, coarse::Move::D), 33.0, 1e-12);
  // Into the destination: the landing (30 m down, 3 s) comes last.
  EXPECT_NEAR(map.energy({2, 1}, coarse::Move::R), e300 + mission::landing_energy(m.uav, 30.0),
              1e-15);
  EXPECT_NEAR(map.time_s({1, 2}, coarse::Move::D), 33.0, 1e-12);
  // Moves off the grid do not exist; every other one is open.
  EXPECT_FALSE(map.open({0, 0}, coarse::Move::U));
  EXPECT_TRUE(map.open({1, 1}, coarse::Move::L));
}

TEST(MacroCosts, AWallAlongAFaceClosesItsMoves) {
  mission::Mission m = open_grid();
  // A wall on the line x = 400 m (between columns 0 and 1), over the whole height.
  m.obstacles.push_back({Eigen::Vector3d(395.0, 0.0, 0.0), Eigen::Vector3d(405.0, 1200.0, 100.0)});
  const FineWorld fw = world_of(m);
  const coarse::MacroMap map = derive_macro_map(fw, m);
  for (int r = 0; r < 3; ++r) {
    EXPECT_FALSE(map.open({r, 0}, coarse::Move::R)) << r;
    EXPECT_FALSE(map.open({r, 1}, coarse::Move::L)) << r;
    EXPECT_TRUE(map.open({r, 1}, coarse::Move::R)) << r;
  }
}

TEST(MacroCosts, BlockedStartPadIsAPadFailure) {
  mission::Mission m = open_grid();
  m.obstacles.push_back({Eigen::Vector3d(100.0, 100.0, 0.0), Eigen::Vector3d(300.0, 300.0, 50.0)});
  const auto why = pad_failure(world_of(m), m);
  ASSERT_TRUE(why.has_value());
  EXPECT_NE(why->find("no take-off is possible at the start pad [0, 0]"), std::string::npos)
      << *why;
}

// The least energy of c → n by brute force: every entrance of the face, the exact fine solver
// from c's hub (or the take-off) to it and from across it to n's hub (or the landing).
double oracle_energy(const FineWorld& fw, const mission::Mission& m, const MacroCell& c,
                     Move face) {
  const MacroCell n = geometry::neighbour(c, face);
  const CellFields& fc = fw.fields_of(c);
  const CellFields& fn = fw.fields_of(n);
  double best = std::numeric_limits<double>::infinity();
  if (fc.hub.empty() || fn.hub.empty()) return best;
  for (const fine::Entrance& e : fine::entrances(fw.map(c), fw.map(n), face)) {
    fine::FineQuery out{.start = fc.hub, .takeoff = c == m.start, .goal = {e.from}, .land = false};
    fine::FineQuery in{
        .start = {e.to}, .takeoff = false, .goal = fn.hub, .land = n == m.destination};
    const fine::FinePath a = fine::solve_exact(fw.map(c), out, m.uav);
    const fine::FinePath b = fine::solve_exact(fw.map(n), in, m.uav);
    if (a.status != fine::FineStatus::found || b.status != fine::FineStatus::found) continue;
    const double cross = mission::segment_energy(m.uav, geometry::voxel_center_W(m.grid, c, e.from),
                                                 geometry::voxel_center_W(m.grid, n, e.to));
    best = std::min(best, a.energy + cross + b.energy);
  }
  return best;
}

TEST(MacroCosts, EveryMoveOfTheSmallMissionMatchesTheExactFineSolver) {
  const mission::Mission m =
      fixtures::parse(fixtures::small_mission_json(R"(, "no_fly_cells": [[1, 3]])"));
  const FineWorld fw = world_of(m);
  std::vector<std::string> notes;
  const coarse::MacroMap map = derive_macro_map(fw, m, &notes);
  int open = 0, closed = 0;
  for (int r = 0; r < m.grid.rows; ++r) {
    for (int col = 0; col < m.grid.cols; ++col) {
      const MacroCell c{r, col};
      if (fw.fields_of(c).hub.empty() && !endpoint(m, c)) {
        EXPECT_EQ(map.kind(to_coarse(c)), coarse::CellKind::no_fly) << geometry::to_string(c);
      }
      for (coarse::Move cm : coarse::kAllMoves) {
        if (!geometry::contains(m.grid, geometry::neighbour(c, to_geometry(cm)))) continue;
        const double expect = oracle_energy(fw, m, c, to_geometry(cm));
        SCOPED_TRACE(geometry::to_string(c) + " " + geometry::to_letter(to_geometry(cm)));
        ASSERT_EQ(map.open(to_coarse(c), cm), std::isfinite(expect));
        if (!std::isfinite(expect)) {
          ++closed;
          continue;
        }
        ++open;
        EXPECT_NEAR(map.energy(to_coarse(c), cm), expect, 1e-12);
        EXPECT_GT(map.time_s(to_coarse(c), cm), 0.0);
      }
    }
  }
  EXPECT_GT(open, 40);
  EXPECT_GE(closed, 8);  // into and out of the no-fly cell [1, 3]
  EXPECT_EQ(map.kind({1, 3}), coarse::CellKind::no_fly);
}

}  // namespace
}  // namespace uavplan::planner
