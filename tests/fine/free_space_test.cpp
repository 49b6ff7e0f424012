// The validity checker (fine/free_space.hpp): each no-fly reason on a hand-made point, the exact
// clearance of segments (a box corner passed between two samples), and segment_free against
// brute force: sampled point_free for the sampled reasons plus the analytic segment–box distance
// (its fast paths must not change the answer).
#include "fine/free_space.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "geometry/shapes.hpp"
#include "tests/fine/fixtures.hpp"

namespace uavplan::fine {
namespace {

using testing::open_mission;
using testing::space_of;

TEST(FreeSpace, EachReasonOnItsOwn) {
  mission::Mission m = open_mission();
  m.no_fly_cells = {{0, 2}};
  m.no_fly_zones = {geometry::NoFlyZone{Eigen::Vector2d(400, 400), 50.0, 60.0}};
  m.obstacles = {geometry::Box{Eigen::Vector3d(1000, 1000, 0), Eigen::Vector3d(1010, 1010, 50)}};
  const FreeSpace s = space_of(m);
  EXPECT_EQ(s.point_reasons({1200, 1200, 60}), kFree);
  EXPECT_EQ(s.point_reasons({2000, 400, 60}), kNoFlyCell);  // cell [0, 2]
  EXPECT_EQ(s.point_reasons({420, 400, 60}), kZone);
  EXPECT_EQ(s.point_reasons({420, 400, 60.5}), kFree);        // above the zone's top
  EXPECT_EQ(s.point_reasons({1011.5, 1005, 40}), kObstacle);  // 1.5 m < 2 m
  EXPECT_EQ(s.point_reasons({1012.5, 1005, 40}), kFree);      // 2.5 m
  EXPECT_EQ(s.point_reasons({-1, 5, 40}), kOutside);
  EXPECT_EQ(s.point_reasons({5, 5, -1}), kOutside);
  EXPECT_EQ(s.point_reasons({5, 5, 0}), kFree);  // the ground itself is flyable space
}

TEST(FreeSpace, CoverageFollowsTheSnrThreshold) {
  mission::Mission m = open_mission();
  channel::BaseStation bs;
  bs.position_m = {1200, 1200, 25};
  bs.tx_power_dbm = 0.0;
  m.base_stations = {bs};
  const FreeSpace s = space_of(m);
  const double r = *channel::coverage_radius_m(bs, 60.0, m.radio);
  ASSERT_GT(r, 50.0);
  ASSERT_LT(r, 1100.0);
  EXPECT_EQ(s.point_reasons({1200 + r - 0.01, 1200, 60}), kFree);
  EXPECT_EQ(s.point_reasons({1200 + r + 0.01, 1200, 60}), kUncovered);
  // A segment leaving the disc is uncovered, one inside it is free.
  EXPECT_TRUE(s.segment_free({1200, 1200, 60}, {1200 + r - 0.5, 1200, 60}));
  EXPECT_EQ(s.segment_reasons({1200, 1200, 60}, {1200 + r + 30, 1200, 60}), kUncovered);
}

TEST(FreeSpace, ThinWallBetweenFreeEndsBlocksTheSegment) {
  mission::Mission m = open_mission();
  m.obstacles = {
      geometry::Box{Eigen::Vector3d(1019.8, 900, 0), Eigen::Vector3d(1020.2, 1100, 200)}};
  const FreeSpace s = space_of(m);
  const Eigen::Vector3d a(1000, 1000, 60), b(1040, 1000, 60);
  EXPECT_TRUE(s.point_free(a));
  EXPECT_TRUE(s.point_free(b));
  EXPECT_EQ(s.segment_reasons(a, b), kObstacle);
  EXPECT_FALSE(s.segment_free(b, a));
}

TEST(FreeSpace, CornerPassedBetweenTwoSamplesIsBlocked) {
  // A horizontal segment passing the box's vertical edge (1010, 1010) diagonally at 1.8 m; its
  // 2 m samples lie 1 m either side of the closest point, ≈ 2.06 m from the box. Free by
  // sampling, but it comes closer than the 2 m safety radius.
  mission::Mission m = open_mission();
  m.obstacles = {geometry::Box{Eigen::Vector3d(1000, 1000, 0), Eigen::Vector3d(1010, 1010, 50)}};
  const FreeSpace s = space_of(m);
  const Eigen::Vector3d n = Eigen::Vector3d(1, 1, 0).normalized();
  const Eigen::Vector3d u = Eigen::Vector3d(1, -1, 0).normalized();
  for (const double offset : {1.8, 2.1}) {
    const Eigen::Vector3d c = Eigen::Vector3d(1010, 1010, 30) + offset * n;
    const Eigen::Vector3d a = c - 11.0 * u, b = c + 11.0 * u;
    for (int k = 0; k <= 11; ++k) ASSERT_TRUE(s.point_free(a + (k / 11.0) * (b - a))) << k;
    EXPECT_EQ(s.segment_free(a, b), offset > 2.0) << offset;
    EXPECT_EQ(s.segment_reasons(a, b, true), offset > 2.0 ? kFree : kObstacle) << offset;
  }
}

TEST(FreeSpace, SegmentFreeIsExactClearanceAndSampledRest) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int world = 0; world < 4; ++world) {
    mission::Mission m = open_mission();
    for (int i = 0; i < 25; ++i) {
      const Eigen::Vector3d lo(800 + 700 * u(rng), 800 + 700 * u(rng), 0.0);
      m.obstacles.push_back(
          {lo, lo + Eigen::Vector3d(5 + 60 * u(rng), 5 + 60 * u(rng), 30 + 90 * u(rng))});
    }
    for (int i = 0; i < 2; ++i) {
      channel::BaseStation bs;
      bs.position_m = {2400 * u(rng), 2400 * u(rng), 25};
      bs.tx_power_dbm = 12.0 + 8.0 * u(rng);
      m.base_stations.push_back(bs);
    }
    if (world % 2 == 1) m.radio.min_sinr_db = -3.0;  // SINR: no convex fast path
    m.no_fly_zones = {geometry::NoFlyZone{Eigen::Vector2d(1200, 1200), 80.0, 70.0}};
    const FreeSpace s = space_of(m);
    mission::Mission no_boxes = m;
    no_boxes.obstacles.clear();
    const FreeSpace rest = space_of(no_boxes);  // every reason but clearance
    int blocked = 0, total = 0, by_clearance_only = 0;
    for (int i = 0; i < 400; ++i) {
      const Eigen::Vector3d a(800 + 800 * u(rng), 800 + 800 * u(rng), 40 + 80 * u(rng));
      const Eigen::Vector3d b =
          a + Eigen::Vector3d(120 * (u(rng) - 0.5), 120 * (u(rng) - 0.5), 40 * (u(rng) - 0.5));
      const double len = (b - a).norm();
      const auto n = static_cast<long>(std::max(1.0, std::ceil(len / 2.0)));
      bool sampled = true;  // the other reasons, sampled
      for (long k = 0; k <= n && sampled; ++k) {
        sampled = rest.point_free(a + (static_cast<double>(k) / static_cast<double>(n)) * (b - a));
      }
      double clearance_m = std::numeric_limits<double>::infinity();
      for (const geometry::Box& box : m.obstacles) {
        clearance_m = std::min(clearance_m, geometry::segment_box_distance_m(box, a, b));
      }
      if (std::abs(clearance_m - 2.0) < 1e-9) continue;  // a tie at the rim
      const bool brute = sampled && clearance_m > 2.0;
      ASSERT_EQ(s.segment_free(a, b), brute) << "world " << world << " segment " << i;
      blocked += brute ? 0 : 1;
      by_clearance_only += sampled && !brute ? 1 : 0;
      ++total;
    }
    EXPECT_GT(blocked, 10);  // the check is exercised both ways
    EXPECT_GT(total - blocked, 10);
    EXPECT_GT(by_clearance_only, 5);
  }
}

// With no zones and no stations only the area, the ground and the no-fly cells are sampled, and
// segments inside open cells skip the samples (samples_inside_open_cells): the answer must be
// the samples' own, also for segments that touch a cell border, the grid's edge or the ground.
TEST(FreeSpace, OpenCellShortcutKeepsTheSampledAnswer) {
  mission::Mission m = open_mission();
  m.no_fly_cells = {{0, 2}, {2, 1}};
  const FreeSpace s = space_of(m);
  const double side_m = 3 * m.grid.cell_m;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  // Coordinates near the borders 0, 800, 1600, 2400 (exactly on them a quarter of the time).
  const auto near_border = [&]() {
    const double border = m.grid.cell_m * std::floor(4.0 * u(rng));
    const double r = u(rng);
    return r < 0.25 ? border : border + 30.0 * (u(rng) - 0.5);
  };
  int blocked = 0, free_ones = 0;
  for (int i = 0; i < 4000; ++i) {
    const bool border = i % 2 == 0;
    const Eigen::Vector3d a(border ? near_border() : side_m * u(rng),
                            border ? near_border() : side_m * u(rng),
                            i % 7 == 0 ? 0.0 : 120.0 * u(rng));
    const Eigen::Vector3d b =
        a + Eigen::Vector3d(60 * (u(rng) - 0.5), 60 * (u(rng) - 0.5), 20 * (u(rng) - 0.5));
    const auto n = static_cast<long>(std::max(1.0, std::ceil((b - a).norm() / 2.0)));
    std::uint8_t sampled = kFree;
    for (long k = 0; k <= n; ++k) {
      sampled |= s.point_reasons(a + (static_cast<double>(k) / static_cast<double>(n)) * (b - a));
    }
    ASSERT_EQ(s.segment_reasons(a, b, true), sampled) << "segment " << i;
    (sampled == kFree ? free_ones : blocked) += 1;
  }
  EXPECT_GT(blocked, 200);  // both answers are exercised
  EXPECT_GT(free_ones, 200);
}

TEST(FreeSpace, MisuseThrows) {
  const mission::Mission m = open_mission();
  EXPECT_THROW(FreeSpace(m, make_world(m), make_coverage(m), 2.5), std::invalid_argument);
  EXPECT_THROW(FreeSpace(m, make_world(m), make_coverage(m), 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace uavplan::fine
