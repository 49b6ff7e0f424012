// Marching squares (render/detail/contour.hpp): hand-drawn masks, and the closed-outline
// invariant on random masks.
#include "render/detail/contour.hpp"

#include <gtest/gtest.h>

#include <map>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

namespace uavplan::render::detail {
namespace {

std::vector<std::uint8_t> mask_of(const std::vector<const char*>& rows) {
  std::vector<std::uint8_t> m;
  for (const char* r : rows) {
    for (const char* c = r; *c != '\0'; ++c) m.push_back(*c == '#' ? 1 : 0);
  }
  return m;
}

TEST(MarchingSquares, OneInsideSampleIsCutOffByOneSegment) {
  // Top-left corner inside: left-edge midpoint to top-edge midpoint of the single square.
  const auto s = marching_squares(mask_of({"#.", ".."}), 2, 2);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0], (ContourSegment{0.0, 0.5, 0.5, 0.0}));
  // The complement has the same outline.
  EXPECT_EQ(marching_squares(mask_of({".#", "##"}), 2, 2), s);
  // Bottom half inside: one horizontal segment through the middle, left to right.
  EXPECT_EQ(marching_squares(mask_of({"..", "##"}), 2, 2),
            (std::vector<ContourSegment>{{0.0, 0.5, 1.0, 0.5}}));
}

TEST(MarchingSquares, SaddlesCutOffEachInsideCorner) {
  // Code 5 (top-left and bottom-right inside): two segments, one per inside corner.
  EXPECT_EQ(marching_squares(mask_of({"#.", ".#"}), 2, 2),
            (std::vector<ContourSegment>{{0.0, 0.5, 0.5, 0.0}, {1.0, 0.5, 0.5, 1.0}}));
  // Code 10 (top-right and bottom-left).
  EXPECT_EQ(marching_squares(mask_of({".#", "#."}), 2, 2),
            (std::vector<ContourSegment>{{0.5, 0.0, 1.0, 0.5}, {0.0, 0.5, 0.5, 1.0}}));
}

TEST(MarchingSquares, UniformMasksAndDegenerateSizesHaveNoOutline) {
  EXPECT_TRUE(marching_squares(mask_of({"###", "###"}), 3, 2).empty());
  EXPECT_TRUE(marching_squares(mask_of({"...", "..."}), 3, 2).empty());
  EXPECT_TRUE(marching_squares(mask_of({"#.#.#"}), 5, 1).empty());  // one row: no squares
  EXPECT_TRUE(marching_squares({}, 0, 0).empty());
  EXPECT_THROW(marching_squares(mask_of({"##"}), 3, 1), std::invalid_argument);
}

TEST(MarchingSquares, ABlockGivesOneClosedLoopRoundIt) {
  // A 3 × 3 block in a 5 × 5 mask: the 12 squares on its rim carry one segment each, and every
  // segment end is shared by exactly two segments (one closed loop).
  const auto s = marching_squares(mask_of({".....", ".###.", ".###.", ".###.", "....."}), 5, 5);
  ASSERT_EQ(s.size(), 12u);
  std::map<std::pair<double, double>, int> ends;
  for (const auto& e : s) {
    ++ends[{e.x0, e.y0}];
    ++ends[{e.x1, e.y1}];
  }
  EXPECT_EQ(ends.size(), 12u);
  for (const auto& [p, n] : ends) EXPECT_EQ(n, 2) << p.first << ", " << p.second;
  // The loop passes half a sample outside the block: (0.5, 2) on the left, (2, 3.5) below.
  EXPECT_EQ(ends.count({0.5, 2.0}), 1u);
  EXPECT_EQ(ends.count({2.0, 3.5}), 1u);
}

TEST(MarchingSquares, OutlinesOfRandomMasksAreClosed) {
  // With an empty border every outline closes: each segment end is shared by an even number of
  // segment ends (2, or 4 where a saddle's two segments meet others at a square's edge).
  std::mt19937_64 rng(41);
  for (int trial = 0; trial < 50; ++trial) {
    const int nx = 12, ny = 9;
    std::vector<std::uint8_t> m(static_cast<std::size_t>(nx) * ny, 0);
    for (int j = 1; j + 1 < ny; ++j) {
      for (int i = 1; i + 1 < nx; ++i) m[static_cast<std::size_t>(j) * nx + i] = rng() % 2;
    }
    std::map<std::pair<double, double>, int> ends;
    for (const auto& e : marching_squares(m, nx, ny)) {
      ++ends[{e.x0, e.y0}];
      ++ends[{e.x1, e.y1}];
    }
    for (const auto& [p, n] : ends) ASSERT_EQ(n % 2, 0) << "trial " << trial;
    ASSERT_FALSE(ends.empty());
  }
}

}  // namespace
}  // namespace uavplan::render::detail
