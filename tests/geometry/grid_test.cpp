// Grid indexing and conversions (geometry/grid.hpp): hand-computed values and round trips.
#include "geometry/grid.hpp"

#include <gtest/gtest.h>

#include <utility>

namespace uavplan::geometry {
namespace {

TEST(Grid, MacroAndVoxelIndicesRoundTrip) {
  const GridSpec g;  // 20×20 cells of 800 m, 20×20 fine, 5 altitudes
  for (std::size_t i = 0; i < g.macro_count(); ++i)
    EXPECT_EQ(macro_index(g, macro_from_index(g, i)), i);
  for (std::size_t i = 0; i < g.voxels_per_macro(); ++i) {
    EXPECT_EQ(voxel_index(g, voxel_from_index(g, i)), i);
  }
  EXPECT_EQ(voxel_index(g, Voxel{1, 2, 3}), (3u * 20 + 1) * 20 + 2);
}

TEST(Grid, CentresAndCheckedTwins) {
  const GridSpec g;
  // Voxel [2, 3, 1] of macro [1, 4]: x = 4·800 + 3.5·40, y = 800 + 2.5·40, z = 60.
  const Eigen::Vector3d p = voxel_center_W(g, {1, 4}, {2, 3, 1});
  EXPECT_DOUBLE_EQ(p.x(), 3340.0);
  EXPECT_DOUBLE_EQ(p.y(), 900.0);
  EXPECT_DOUBLE_EQ(p.z(), 60.0);
  EXPECT_EQ(macro_cell_of(g, {3340.0, 900.0}), (MacroCell{1, 4}));
  EXPECT_FALSE(macro_cell_of_checked(g, {-0.1, 5.0}).has_value());
  EXPECT_FALSE(macro_cell_of_checked(g, {16000.0, 5.0}).has_value());
  EXPECT_EQ(*macro_cell_of_checked(g, {15999.9, 0.0}), (MacroCell{0, 19}));
  EXPECT_EQ(*fine_cell_of_M_checked(g, {799.9, 0.0}), (FineCell{0, 19}));
  EXPECT_FALSE(fine_cell_of_M_checked(g, {800.0, 0.0}).has_value());
}

TEST(Grid, PadIsTheCentreFineCell) {
  const GridSpec g;  // even count: four pads meet at the centre
  EXPECT_EQ(pad_cell(g), (FineCell{10, 10}));
  int pads = 0;
  for (int r = 0; r < g.fine_rows; ++r) {
    for (int c = 0; c < g.fine_cols; ++c) pads += is_pad(g, {r, c}) ? 1 : 0;
  }
  EXPECT_EQ(pads, 4);
  GridSpec odd = g;
  odd.fine_rows = odd.fine_cols = 5;
  EXPECT_EQ(pad_cell(odd), (FineCell{2, 2}));
  EXPECT_TRUE(is_pad(odd, {2, 2}));
  EXPECT_FALSE(is_pad(odd, {1, 2}));
}

TEST(Grid, MovesAndLetters) {
  for (char c : std::string("UDLRAW")) EXPECT_EQ(to_letter(*move_from_letter(c)), c);
  EXPECT_FALSE(move_from_letter('X').has_value());
  EXPECT_EQ(neighbour({3, 3}, Move::U), (MacroCell{2, 3}));
  EXPECT_EQ(neighbour({3, 3}, Move::R), (MacroCell{3, 4}));
}

TEST(Grid, VoxelNeighbourMovesOneIndexAndMayLeaveTheCell) {
  const Voxel v{2, 5, 1};
  EXPECT_EQ(neighbour(v, Move::U), (Voxel{1, 5, 1}));  // row − 1
  EXPECT_EQ(neighbour(v, Move::D), (Voxel{3, 5, 1}));  // row + 1
  EXPECT_EQ(neighbour(v, Move::L), (Voxel{2, 4, 1}));  // col − 1
  EXPECT_EQ(neighbour(v, Move::R), (Voxel{2, 6, 1}));  // col + 1
  EXPECT_EQ(neighbour(v, Move::A), (Voxel{2, 5, 2}));  // one altitude level up
  EXPECT_EQ(neighbour(v, Move::W), (Voxel{2, 5, 0}));  // one level down
  // Each move is undone by its opposite.
  const std::pair<Move, Move> pairs[] = {
      {Move::U, Move::D}, {Move::L, Move::R}, {Move::A, Move::W}};
  for (const auto& [m, back] : pairs) {
    EXPECT_EQ(neighbour(neighbour(v, m), back), v);
    EXPECT_EQ(neighbour(neighbour(v, back), m), v);
  }
  // No range check: from the corner voxel, U, L and W leave the cell (contains() says so).
  const GridSpec g;  // 20×20 fine cells, 5 levels
  const Voxel corner{0, 0, 0};
  EXPECT_TRUE(contains(g, corner));
  EXPECT_EQ(neighbour(corner, Move::U), (Voxel{-1, 0, 0}));
  EXPECT_FALSE(contains(g, neighbour(corner, Move::U)));
  EXPECT_FALSE(contains(g, neighbour(corner, Move::L)));
  EXPECT_FALSE(contains(g, neighbour(corner, Move::W)));
  EXPECT_TRUE(contains(g, neighbour(corner, Move::A)));
}

}  // namespace
}  // namespace uavplan::geometry
