// Voxel maps (fine/voxel_map.hpp): the blocked set against eq. 1's coverage disc, reasons,
// move symmetry, faces and entrances, the bulk builder's determinism.
#include "fine/voxel_map.hpp"

#include <gtest/gtest.h>

#include "tests/fine/fixtures.hpp"

namespace uavplan::fine {
namespace {

using geometry::MacroCell;
using geometry::Move;
using geometry::Voxel;
using testing::open_mission;
using testing::space_of;

TEST(VoxelMap, UncoveredSetIsOutsideTheEq1Disc) {
  mission::Mission m = open_mission();
  channel::BaseStation bs;
  bs.position_m = {1150, 1290, 25};  // inside cell [1, 1], off the fine lattice
  bs.tx_power_dbm = -2.0;
  m.base_stations = {bs};
  const FreeSpace s = space_of(m);
  const FineVoxelMap map = build_voxel_map(s, {1, 1});
  const geometry::GridSpec& g = m.grid;
  for (int k = 0; k < g.levels(); ++k) {
    const auto radius =
        channel::coverage_radius_m(bs, g.altitudes_m[static_cast<std::size_t>(k)], m.radio);
    ASSERT_TRUE(radius.has_value());
    int inside = 0, outside = 0;
    for (int r = 0; r < g.fine_rows; ++r) {
      for (int c = 0; c < g.fine_cols; ++c) {
        const Voxel v{r, c, k};
        const Eigen::Vector3d p = geometry::voxel_center_W(g, {1, 1}, v);
        const double d = (p.head<2>() - bs.position_m.head<2>()).norm();
        if (std::abs(d - *radius) < 1e-6) continue;
        const bool uncovered = (map.reason(v) & kUncovered) != 0;
        EXPECT_EQ(uncovered, d > *radius) << "level " << k << " voxel " << r << "," << c;
        (d > *radius ? outside : inside) += 1;
      }
    }
    EXPECT_GT(inside, 10) << "level " << k;
    EXPECT_GT(outside, 10) << "level " << k;
  }
}

TEST(VoxelMap, ReasonsForZoneNoFlyCellAndObstacle) {
  mission::Mission m = open_mission();
  m.no_fly_cells = {{1, 2}};
  m.no_fly_zones = {geometry::NoFlyZone{Eigen::Vector2d(1020, 1020), 15.0, 70.0}};  // voxel [5,5]
  m.obstacles = {geometry::Box{Eigen::Vector3d(1380, 1380, 0), Eigen::Vector3d(1381, 1381, 100)}};
  const FreeSpace s = space_of(m);
  const FineVoxelMap map = build_voxel_map(s, {1, 1});
  EXPECT_EQ(map.reason({5, 5, 0}), kZone);        // 40 m, below the zone's top of 70 m
  EXPECT_EQ(map.reason({5, 5, 1}), kZone);        // 60 m
  EXPECT_EQ(map.reason({5, 5, 2}), kFree);        // 80 m: above the top
  EXPECT_EQ(map.reason({5, 6, 0}), kFree);        // 40 m east of the zone's centre
  EXPECT_EQ(map.reason({14, 14, 0}), kObstacle);  // centre (1380, 1380) touches the mast
  EXPECT_EQ(map.reason({14, 14, 3}), kObstacle);  // 100 m: on the mast's top
  EXPECT_EQ(map.reason({14, 14, 4}), kFree);      // 120 m: 20 m above it
  const FineVoxelMap nf = build_voxel_map(s, {1, 2});
  EXPECT_EQ(nf.free_count(), 0u);
  for (std::uint8_t r : nf.reasons) EXPECT_EQ(r, kNoFlyCell);
  EXPECT_NE(summary(nf).find("no-fly cell 2000"), std::string::npos) << summary(nf);
}

TEST(VoxelMap, ObstacleWithinSafetyRadiusBlocksTheVoxel) {
  mission::Mission m = open_mission();
  // Voxel [3, 3] of cell [1, 1] has its centre at (940, 940); a box 1.9 m east of it blocks,
  // one 2.1 m east of [3, 6]'s centre (1060, 940) does not block that voxel.
  m.obstacles = {geometry::Box{Eigen::Vector3d(941.9, 930, 0), Eigen::Vector3d(945, 950, 100)},
                 geometry::Box{Eigen::Vector3d(1062.1, 930, 0), Eigen::Vector3d(1065, 950, 100)}};
  const FreeSpace s = space_of(m);
  const FineVoxelMap map = build_voxel_map(s, {1, 1});
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(map.reason({3, 3, k}), kObstacle);
    EXPECT_EQ(map.reason({3, 6, k}), kFree);
    EXPECT_FALSE(map.can_move({3, 6, k}, Move::R));  // the segment east passes the box
  }
}

TEST(VoxelMap, MovesAreSymmetricAndOnlyBetweenFreeVoxels) {
  mission::Mission m = open_mission();
  // Fine column c of cell [1, 1] has its centre at x = 820 + 40·c: the wall at x = 1040 lies
  // between columns 5 and 6, across rows 3–6 (y = 940…1060).
  m.obstacles = {geometry::Box{Eigen::Vector3d(1039.8, 910, 0), Eigen::Vector3d(1040.2, 1090, 200)},
                 geometry::Box{Eigen::Vector3d(1200, 1200, 0), Eigen::Vector3d(1300, 1250, 90)}};
  const FreeSpace s = space_of(m);
  const FineVoxelMap map = build_voxel_map(s, {1, 1});
  const geometry::GridSpec& g = m.grid;
  int walls = 0;
  for (std::size_t i = 0; i < map.voxel_count(); ++i) {
    const Voxel v = geometry::voxel_from_index(g, i);
    for (int a = 0; a < 6; ++a) {
      const auto mv = static_cast<Move>(a);
      if (!map.can_move(v, mv)) continue;
      EXPECT_TRUE(map.free(v));
      Voxel t = v;
      if (mv == Move::U) --t.row;
      if (mv == Move::D) ++t.row;
      if (mv == Move::L) --t.col;
      if (mv == Move::R) ++t.col;
      if (mv == Move::A) ++t.level;
      if (mv == Move::W) --t.level;
      if (!geometry::contains(g, t)) continue;  // across a face
      EXPECT_TRUE(map.free(t));
      EXPECT_TRUE(map.can_move(t, opposite(mv)));
    }
    // The thin wall cuts the R moves of column 5 in rows 3–6 but blocks no voxel.
    if (v.col == 5 && v.row >= 3 && v.row <= 6) {
      EXPECT_TRUE(map.free(v));
      EXPECT_FALSE(map.can_move(v, Move::R));
      ++walls;
    }
  }
  EXPECT_EQ(walls, 4 * g.levels());
}

TEST(VoxelMap, FacesAcrossAndEntrances) {
  mission::Mission m = open_mission();
  const geometry::GridSpec& g = m.grid;
  EXPECT_EQ(face_voxels(g, Move::R).size(), static_cast<std::size_t>(g.fine_rows * g.levels()));
  EXPECT_EQ(across(g, {7, 19, 2}, Move::R), (Voxel{7, 0, 2}));
  EXPECT_EQ(across(g, {0, 4, 1}, Move::U), (Voxel{19, 4, 1}));
  EXPECT_THROW(across(g, {7, 18, 2}, Move::R), std::invalid_argument);
  EXPECT_THROW(face_voxels(g, Move::A), std::invalid_argument);
  // A mast on the border x = 1600 between rows 4 and 5 (y = 1000) of cells [1, 1] | [1, 2].
  m.obstacles = {geometry::Box{Eigen::Vector3d(1599, 999, 0), Eigen::Vector3d(1601, 1001, 70)}};
  const FreeSpace s = space_of(m);
  const FineVoxelMap a = build_voxel_map(s, {1, 1});
  const FineVoxelMap b = build_voxel_map(s, {1, 2});
  const std::vector<Entrance> e = entrances(a, b, Move::R);
  // Rows 4 and 5 at levels 0 and 1 (40, 60 m) pass 20 m from the mast's axis: free. Check the
  // count against the direct rule instead: both free, crossing segment free.
  std::size_t expect = 0;
  for (const Voxel& v : face_voxels(g, Move::R)) {
    const Voxel t = across(g, v, Move::R);
    if (s.segment_free(geometry::voxel_center_W(g, {1, 1}, v),
                       geometry::voxel_center_W(g, {1, 2}, t))) {
      ++expect;
    }
  }
  EXPECT_EQ(e.size(), expect);
  EXPECT_EQ(e.size(), face_voxels(g, Move::R).size());
  EXPECT_THROW(entrances(a, b, Move::L), std::invalid_argument);
  // A wall on the border blocks the crossings below its top only.
  m.obstacles = {geometry::Box{Eigen::Vector3d(1599.5, 800, 0), Eigen::Vector3d(1600.5, 1600, 70)}};
  const FreeSpace s2 = space_of(m);
  const std::vector<Entrance> e2 =
      entrances(build_voxel_map(s2, {1, 1}), build_voxel_map(s2, {1, 2}), Move::R);
  EXPECT_EQ(e2.size(), static_cast<std::size_t>(g.fine_rows * 3));  // levels 80, 100, 120 m
  for (const Entrance& x : e2) EXPECT_GE(x.from.level, 2);
}

TEST(VoxelMap, BulkBuilderEqualsSingleBuildsForAnyThreadCount) {
  mission::Mission m = open_mission();
  channel::BaseStation bs;
  bs.position_m = {600, 1700, 25};
  bs.tx_power_dbm = 8.0;
  m.base_stations = {bs};
  m.obstacles = {geometry::Box{Eigen::Vector3d(300, 300, 0), Eigen::Vector3d(900, 420, 80)}};
  m.no_fly_cells = {{2, 2}};
  const FreeSpace s = space_of(m);
  const std::vector<FineVoxelMap> one = build_all_voxel_maps(s, 1);
  const std::vector<FineVoxelMap> three = build_all_voxel_maps(s, 3);
  ASSERT_EQ(one.size(), 9u);
  for (std::size_t i = 0; i < one.size(); ++i) {
    const FineVoxelMap single = build_voxel_map(s, geometry::macro_from_index(m.grid, i));
    EXPECT_EQ(one[i].cell, single.cell);
    EXPECT_EQ(one[i].reasons, single.reasons);
    EXPECT_EQ(one[i].moves, single.moves);
    EXPECT_EQ(one[i].ground, single.ground);
    EXPECT_EQ(three[i].reasons, single.reasons);
    EXPECT_EQ(three[i].moves, single.moves);
  }
  EXPECT_THROW(build_voxel_map(s, {3, 0}), std::invalid_argument);
}

TEST(VoxelMap, GroundLinkOfThePads) {
  mission::Mission m = open_mission();
  const geometry::GridSpec& g = m.grid;
  EXPECT_EQ(pad_column(g).size(), static_cast<std::size_t>(4 * g.levels()));
  // A canopy at 20–25 m over pad cell [10, 10] of cell [1, 1] (centre (1220, 1220)).
  m.obstacles = {geometry::Box{Eigen::Vector3d(1210, 1210, 20), Eigen::Vector3d(1230, 1230, 25)}};
  const FreeSpace s = space_of(m);
  const FineVoxelMap map = build_voxel_map(s, {1, 1});
  EXPECT_FALSE(map.ground_link({10, 10}));
  EXPECT_TRUE(map.ground_link({9, 9}));
  EXPECT_TRUE(map.ground_link({9, 10}));
  EXPECT_FALSE(map.ground_link({0, 0}));  // not a pad
  EXPECT_TRUE(map.free({10, 10, 0}));     // 40 m is 15 m above the canopy
}

}  // namespace
}  // namespace uavplan::fine
