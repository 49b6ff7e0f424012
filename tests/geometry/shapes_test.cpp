// The exact segment–box distance (geometry/shapes.hpp) against hand-computed values and against
// brute force: dense sampling of the point distance along random segments.
#include "geometry/shapes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace uavplan::geometry {
namespace {

const Box kUnit{Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(10.0, 10.0, 50.0)};

// The point distance minimised over n + 1 evenly spaced points of [p0, p1].
double sampled_distance_m(const Box& b, const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                          int n) {
  double best = distance_to_box_m(b, p0);
  for (int i = 1; i <= n; ++i) {
    const double t = static_cast<double>(i) / n;
    best = std::min(best, distance_to_box_m(b, p0 + t * (p1 - p0)));
  }
  return best;
}

TEST(SegmentBoxDistance, CornerPassedAt1p8MetresBetweenTwoSamples) {
  // A horizontal segment passing the box's vertical edge (10, 10) at 1.8 m, diagonally: 2 m
  // samples placed 1 m either side of the closest point see ≈ 2.06 m, the segment comes 1.8 m.
  const Eigen::Vector3d n = Eigen::Vector3d(1, 1, 0).normalized();
  const Eigen::Vector3d u = Eigen::Vector3d(1, -1, 0).normalized();
  const Eigen::Vector3d c = Eigen::Vector3d(10, 10, 30) + 1.8 * n;
  const Eigen::Vector3d a = c - 11.0 * u, b = c + 11.0 * u;
  EXPECT_NEAR(segment_box_distance_m(kUnit, a, b), 1.8, 1e-12);
  EXPECT_NEAR(sampled_distance_m(kUnit, a, b, 11), std::sqrt(1.8 * 1.8 + 1.0), 1e-12);
  EXPECT_NEAR(segment_box_distance_m(kUnit, b, a), 1.8, 1e-12);  // direction does not matter
}

TEST(SegmentBoxDistance, HandComputedCases) {
  // Parallel to a face (x = 10), 3 m off it, over the face: the distance is constant.
  EXPECT_DOUBLE_EQ(segment_box_distance_m(kUnit, {13, 2, 5}, {13, 8, 45}), 3.0);
  // Parallel to a face, starting beyond its edge: the closest point is where it enters.
  EXPECT_DOUBLE_EQ(segment_box_distance_m(kUnit, {13, -20, 5}, {13, 8, 5}), 3.0);
  // Parallel to the face but wholly beyond its edge: the end nearest the edge counts.
  EXPECT_DOUBLE_EQ(segment_box_distance_m(kUnit, {13, -20, 5}, {13, -4, 5}), 5.0);
  // Crossing the box, both ends outside: 0.
  EXPECT_DOUBLE_EQ(segment_box_distance_m(kUnit, {-5, 5, 20}, {15, 5, 20}), 0.0);
  // One end inside, the other far away: 0.
  EXPECT_DOUBLE_EQ(segment_box_distance_m(kUnit, {5, 5, 20}, {500, -300, 90}), 0.0);
  // Both ends inside (and on the surface): 0.
  EXPECT_DOUBLE_EQ(segment_box_distance_m(kUnit, {1, 1, 1}, {9, 9, 49}), 0.0);
  EXPECT_DOUBLE_EQ(segment_box_distance_m(kUnit, {10, 0, 0}, {10, 10, 50}), 0.0);
  // Degenerate segments are their point.
  EXPECT_DOUBLE_EQ(segment_box_distance_m(kUnit, {13, 14, 60}, {13, 14, 60}),
                   std::sqrt(9 + 16 + 100));
  EXPECT_DOUBLE_EQ(segment_box_distance_m(kUnit, {5, 5, 5}, {5, 5, 5}), 0.0);
  // Rising away from the top edge (x = 10, z = 50): closest at its start, offset (2, 0, 5).
  EXPECT_NEAR(segment_box_distance_m(kUnit, {12, 0, 55}, {12, 10, 65}), std::sqrt(29.0), 1e-12);
  // A thin box (zero thickness in y) between the ends of a segment along y.
  const Box wall{Eigen::Vector3d(0, 5, 0), Eigen::Vector3d(10, 5, 50)};
  EXPECT_DOUBLE_EQ(segment_box_distance_m(wall, {5, 0, 20}, {5, 10, 20}), 0.0);
  EXPECT_DOUBLE_EQ(segment_box_distance_m(wall, {5, 0, 51.5}, {5, 10, 51.5}), 1.5);
}

TEST(SegmentBoxDistance, MatchesBruteForceOnRandomSegments) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int near = 0, touching = 0;
  for (int i = 0; i < 3000; ++i) {
    const Eigen::Vector3d lo(40 * u(rng), 40 * u(rng), 40 * u(rng));
    // Every third box is flat along one axis (a degenerate, zero-thickness box).
    Eigen::Vector3d size(1 + 20 * u(rng), 1 + 20 * u(rng), 1 + 20 * u(rng));
    if (i % 3 == 0) size[i % 9 / 3] = 0.0;
    const Box b{lo, lo + size};
    Eigen::Vector3d p0(-20 + 100 * u(rng), -20 + 100 * u(rng), -20 + 100 * u(rng));
    Eigen::Vector3d p1(-20 + 100 * u(rng), -20 + 100 * u(rng), -20 + 100 * u(rng));
    if (i % 5 == 0) p1[i % 3] = p0[i % 3];  // parallel to a pair of faces
    if (i % 7 == 0) p1 = p0;                // degenerate
    const double exact = segment_box_distance_m(b, p0, p1);
    const int n = 20000;
    const double brute = sampled_distance_m(b, p0, p1, n);
    // Sampling can only overestimate, by at most half a sample spacing (distance is 1-Lipschitz).
    const double spacing = (p1 - p0).norm() / n;
    ASSERT_LE(exact, brute + 1e-9) << "case " << i;
    ASSERT_GE(exact, brute - 0.5 * spacing - 1e-9) << "case " << i;
    near += exact > 0.0 && exact < 5.0 ? 1 : 0;
    touching += exact == 0.0 ? 1 : 0;
  }
  // Plenty of close and of touching cases.
  EXPECT_GT(near, 100);
  EXPECT_GT(touching, 50);
}

}  // namespace
}  // namespace uavplan::geometry
