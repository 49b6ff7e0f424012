// World clearance (geometry/world.hpp) against the analytic oracle distance_to_box_m, for boxes
// and for an OctoMap file written and read back (.bt round trip).
#include "geometry/world.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

namespace uavplan::geometry {
namespace {

GridSpec small_grid() {
  // Built once and copied: GCC 12 warns falsely (-Wdangling-pointer) when the default altitude
  // list's initializer_list is inlined into many tests.
  static const GridSpec grid = [] {
    GridSpec g;
    g.rows = 3;
    g.cols = 3;
    return g;
  }();
  return grid;
}

// A box straddling the border of macro cells [1, 0] and [1, 1] (tests the per-cell bins).
const Box kBox{Eigen::Vector3d(780.0, 1000.0, 0.0), Eigen::Vector3d(830.0, 1040.0, 60.0)};

TEST(World, SphereAgainstBoxMatchesAnalyticDistance) {
  const World w(small_grid(), {kBox}, {});
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> ux(760.0, 850.0), uy(980.0, 1060.0), uz(-5.0, 80.0);
  int checked = 0;
  for (int i = 0; i < 4000; ++i) {
    const Eigen::Vector3d p(ux(rng), uy(rng), uz(rng));
    const double d = distance_to_box_m(kBox, p);
    if (std::abs(d - 2.0) < 1e-6) continue;  // the rim itself is a tie
    ASSERT_EQ(w.sphere_collides(p, 2.0), d < 2.0) << "p = " << p.transpose() << ", d = " << d;
    ++checked;
  }
  EXPECT_GT(checked, 3900);
}

TEST(World, JustInsideAndJustOutsideTheSafetyRadius) {
  const World w(small_grid(), {kBox}, {});
  const double r = 2.0;
  // Off a face, an edge and a corner, at r ∓ 1 cm.
  const Eigen::Vector3d face(830.0, 1020.0, 30.0), ex(1.0, 0.0, 0.0);
  const Eigen::Vector3d edge(830.0, 1040.0, 30.0), ee = Eigen::Vector3d(1.0, 1.0, 0.0).normalized();
  const Eigen::Vector3d corner(830.0, 1040.0, 60.0),
      ec = Eigen::Vector3d(1.0, 1.0, 1.0).normalized();
  for (const auto& [base, dir] :
       {std::pair{face, ex}, std::pair{edge, ee}, std::pair{corner, ec}}) {
    const Eigen::Vector3d inside = base + (r - 0.01) * dir;
    const Eigen::Vector3d outside = base + (r + 0.01) * dir;
    EXPECT_NEAR(distance_to_box_m(kBox, inside), r - 0.01, 1e-9);
    EXPECT_TRUE(w.sphere_collides(inside, r));
    EXPECT_FALSE(w.sphere_collides(outside, r));
    EXPECT_FALSE(w.clear(inside, r));
    EXPECT_TRUE(w.clear(outside, r));
  }
  // Inside the box and in the neighbouring macro cell's part of it.
  EXPECT_TRUE(w.sphere_collides({790.0, 1020.0, 10.0}, 0.0));
  EXPECT_TRUE(w.sphere_collides({820.0, 1020.0, 10.0}, 0.0));
  EXPECT_FALSE(w.sphere_collides({820.0, 1020.0, 62.5}, 2.0));
}

// A horizontal segment at z = 30 passing kBox's vertical edge (830, 1040) diagonally at
// offset_m, its 2 m samples 1 m either side of the closest point.
std::pair<Eigen::Vector3d, Eigen::Vector3d> corner_pass(double offset_m) {
  const Eigen::Vector3d n = Eigen::Vector3d(1, 1, 0).normalized();
  const Eigen::Vector3d u = Eigen::Vector3d(1, -1, 0).normalized();
  const Eigen::Vector3d c = Eigen::Vector3d(830, 1040, 30) + offset_m * n;
  return {c - 11.0 * u, c + 11.0 * u};
}

TEST(World, SegmentPassingACornerAt1p8MetresCollides) {
  const World w(small_grid(), {kBox}, {});
  const auto [a, b] = corner_pass(1.8);
  // Every 2 m sample is clear (the nearest two are ≈ 2.06 m away) ...
  for (int k = 0; k <= 11; ++k) EXPECT_FALSE(w.sphere_collides(a + (k / 11.0) * (b - a), 2.0));
  // ... but the segment itself comes within 1.8 m.
  EXPECT_TRUE(w.segment_collides(a, b, 2.0));
  EXPECT_TRUE(w.segment_collides(b, a, 2.0));
  const auto [a2, b2] = corner_pass(2.1);
  EXPECT_FALSE(w.segment_collides(a2, b2, 2.0));
  EXPECT_TRUE(w.segment_collides(a2, b2, 2.2));
  // A degenerate segment is its point; an end inside the radius is a collision.
  EXPECT_TRUE(w.segment_collides({831, 1020, 30}, {831, 1020, 30}, 2.0));
  EXPECT_FALSE(w.segment_collides({833, 1020, 30}, {833, 1020, 30}, 2.0));
  EXPECT_TRUE(w.segment_collides({831, 1020, 30}, {900, 1020, 30}, 2.0));
  EXPECT_THROW((void)w.segment_collides(a, b, -1.0), std::invalid_argument);
}

TEST(World, SegmentCollidesMatchesAnalyticDistance) {
  // Two boxes in different macro cells (the second far from the first: the bins are exercised).
  const Box far{Eigen::Vector3d(1700.0, 300.0, 0.0), Eigen::Vector3d(1703.0, 340.0, 90.0)};
  const World w(small_grid(), {kBox, far}, {});
  std::mt19937_64 rng(29);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int hits = 0, checked = 0;
  for (int i = 0; i < 4000; ++i) {
    const Box& near = (i % 2 == 0) ? kBox : far;
    const Eigen::Vector3d mid = 0.5 * (near.min_m + near.max_m);
    const Eigen::Vector3d half = 0.5 * (near.max_m - near.min_m) + Eigen::Vector3d::Constant(8);
    const auto point = [&] {
      return Eigen::Vector3d(
          mid + half.cwiseProduct(Eigen::Vector3d(2 * u(rng) - 1, 2 * u(rng) - 1, 2 * u(rng) - 1)));
    };
    const Eigen::Vector3d a = point();
    Eigen::Vector3d b = point();
    if (i % 5 == 0) b[i % 3] = a[i % 3];  // parallel to a pair of faces
    const double d =
        std::min(segment_box_distance_m(kBox, a, b), segment_box_distance_m(far, a, b));
    if (std::abs(d - 2.0) < 1e-9) continue;  // a tie at the rim
    ASSERT_EQ(w.segment_collides(a, b, 2.0), d < 2.0) << "case " << i << ", d = " << d;
    hits += d < 2.0 ? 1 : 0;
    ++checked;
  }
  EXPECT_GT(hits, 500);
  EXPECT_GT(checked - hits, 500);
}

TEST(World, BroadPhaseIsConservative) {
  const World w(small_grid(), {kBox}, {});
  EXPECT_TRUE(w.may_collide_aabb({700, 1000, 10}, {779, 1001, 11}, 2.0));
  EXPECT_FALSE(w.may_collide_aabb({700, 1000, 10}, {777, 1001, 11}, 2.0));
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 2400.0), uz(0.0, 100.0), us(0.0, 40.0);
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector3d lo(u(rng), u(rng), uz(rng));
    const Eigen::Vector3d hi = lo + Eigen::Vector3d(us(rng), us(rng), us(rng));
    if (w.may_collide_aabb(lo, hi, 2.0)) continue;
    for (int k = 0; k < 20; ++k) {
      const Eigen::Vector3d t(us(rng) / 40.0, us(rng) / 40.0, us(rng) / 40.0);
      const Eigen::Vector3d p = lo + t.cwiseProduct(hi - lo);
      ASSERT_FALSE(w.sphere_collides(p, 2.0)) << p.transpose();
    }
  }
}

TEST(World, ZonesAreClosedCylinders) {
  const World w(small_grid(), {}, {NoFlyZone{Eigen::Vector2d(1200, 1200), 100.0, 50.0}});
  EXPECT_TRUE(w.in_zone({1200, 1300, 50}));
  EXPECT_FALSE(w.in_zone({1200, 1300.01, 50}));
  EXPECT_FALSE(w.in_zone({1200, 1200, 50.01}));
  EXPECT_FALSE(w.sphere_collides({1200, 1200, 10}, 2.0));  // zones are not obstacles
}

TEST(World, BadInputThrows) {
  const Box inverted{Eigen::Vector3d(10, 0, 0), Eigen::Vector3d(0, 10, 10)};
  EXPECT_THROW(World(small_grid(), {inverted}, {}), std::invalid_argument);
  EXPECT_THROW(World(small_grid(), {}, {NoFlyZone{Eigen::Vector2d(0, 0), -1.0, 5.0}}),
               std::invalid_argument);
  const World w(small_grid());
  EXPECT_THROW((void)w.sphere_collides({0, 0, 0}, -1.0), std::invalid_argument);
  try {
    World(small_grid(), {}, {}, std::filesystem::path("/nonexistent/world.bt"));
    FAIL() << "expected a throw";
  } catch (const OctomapFileError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/world.bt: no such file");
  }
}

class OctomapFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        std::filesystem::temp_directory_path() /
        ("uavplan-world-test-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(OctomapFile, BtRoundTripKeepsTheVoxelsAndTheClearance) {
  // A box aligned with the 0.5 m lattice: its voxels' union is exactly the box.
  const Box b{Eigen::Vector3d(1100.0, 1200.0, 0.0), Eigen::Vector3d(1104.0, 1202.0, 3.0)};
  const std::filesystem::path file = dir_ / "box.bt";
  write_boxes_octomap(file, std::span<const Box>(&b, 1), 0.5);
  ASSERT_TRUE(std::filesystem::exists(file));
  const World w(small_grid(), {}, {}, file);
  ASSERT_TRUE(w.has_octomap());
  EXPECT_DOUBLE_EQ(w.octomap_resolution_m(), 0.5);
  const std::vector<Box> leaves = w.octomap_occupied_boxes();
  ASSERT_FALSE(leaves.empty());
  double volume = 0.0;
  Eigen::Vector3d lo = leaves.front().min_m, hi = leaves.front().max_m;
  for (const Box& l : leaves) {
    volume += (l.max_m - l.min_m).prod();
    lo = lo.cwiseMin(l.min_m);
    hi = hi.cwiseMax(l.max_m);
  }
  EXPECT_NEAR(volume, 4.0 * 2.0 * 3.0, 1e-6);  // pruning may merge leaves, volume stays
  EXPECT_NEAR((lo - b.min_m).norm(), 0.0, 1e-4);
  EXPECT_NEAR((hi - b.max_m).norm(), 0.0, 1e-4);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> ux(1094.0, 1110.0), uy(1194.0, 1208.0), uz(-3.0, 8.0);
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d p(ux(rng), uy(rng), uz(rng));
    const double d = distance_to_box_m(b, p);
    if (std::abs(d - 2.0) < 1e-3) continue;  // float keys: sub-millimetre slack at the rim
    ASSERT_EQ(w.sphere_collides(p, 2.0), d < 2.0) << "p = " << p.transpose() << ", d = " << d;
  }
  EXPECT_TRUE(w.sphere_collides({1106.0 - 0.01, 1201.0, 1.5}, 2.0));
  EXPECT_FALSE(w.sphere_collides({1106.0 + 0.01, 1201.0, 1.5}, 2.0));
  EXPECT_TRUE(w.may_collide_aabb({1105.0, 1201.0, 1.0}, {1105.5, 1201.5, 1.5}, 2.0));
  EXPECT_FALSE(w.may_collide_aabb({1200.0, 1201.0, 1.0}, {1201.0, 1202.0, 2.0}, 2.0));
}

TEST_F(OctomapFile, CapsuleAgainstTheTreeMatchesTheSameBoxes) {
  // Boxes on the 0.5 m lattice, so that their voxels are exactly the boxes: the OctoMap world
  // (FCL capsule against the tree) must answer as the box world (analytic distance) does, and as
  // the analytic distance to the tree's own leaves does.
  const std::vector<Box> boxes{
      {Eigen::Vector3d(1100.0, 1200.0, 0.0), Eigen::Vector3d(1104.0, 1202.0, 3.0)},
      {Eigen::Vector3d(1110.5, 1195.0, 2.0), Eigen::Vector3d(1111.0, 1205.0, 9.5)},
      {Eigen::Vector3d(1098.0, 1207.5, 0.0), Eigen::Vector3d(1113.0, 1208.0, 1.0)}};
  const std::filesystem::path file = dir_ / "boxes.bt";
  write_boxes_octomap(file, boxes, 0.5);
  const World tree(small_grid(), {}, {}, file);
  const World exact(small_grid(), boxes, {});
  const std::vector<Box> leaves = tree.octomap_occupied_boxes();
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> ux(1092.0, 1120.0), uy(1190.0, 1214.0), uz(-3.0, 14.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int hits = 0, checked = 0;
  for (int i = 0; i < 1500; ++i) {
    const Eigen::Vector3d a(ux(rng), uy(rng), uz(rng));
    Eigen::Vector3d b(ux(rng), uy(rng), uz(rng));
    if (i % 3 == 0) b = a + 3.0 * (b - a).normalized() * u(rng);  // short ones too
    if (i % 5 == 0) b[i % 3] = a[i % 3];                          // axis-parallel pieces
    double d = std::numeric_limits<double>::infinity();
    for (const Box& l : leaves) d = std::min(d, segment_box_distance_m(l, a, b));
    double d_boxes = std::numeric_limits<double>::infinity();
    for (const Box& x : boxes) d_boxes = std::min(d_boxes, segment_box_distance_m(x, a, b));
    ASSERT_NEAR(d, d_boxes, 1e-4) << "case " << i;  // the leaves are the boxes (float keys)
    if (std::abs(d - 2.0) < 1e-3) continue;         // float keys: sub-millimetre slack at the rim
    ASSERT_EQ(tree.segment_collides(a, b, 2.0), d < 2.0)
        << "case " << i << ": a = " << a.transpose() << ", b = " << b.transpose() << ", d = " << d;
    ASSERT_EQ(exact.segment_collides(a, b, 2.0), d < 2.0) << "case " << i;
    hits += d < 2.0 ? 1 : 0;
    ++checked;
  }
  EXPECT_GT(hits, 300);
  EXPECT_GT(checked - hits, 300);
  // The corner pass of the first box's vertical edge (1104, 1202) at 1.8 m and 2.1 m.
  const Eigen::Vector3d n = Eigen::Vector3d(1, 1, 0).normalized();
  const Eigen::Vector3d v = Eigen::Vector3d(1, -1, 0).normalized();
  for (const double offset : {1.8, 2.1}) {
    const Eigen::Vector3d c = Eigen::Vector3d(1104, 1202, 1.5) + offset * n;
    const Eigen::Vector3d a = c - 2.5 * v, b = c + 2.5 * v;
    double d = std::numeric_limits<double>::infinity();
    for (const Box& l : leaves) d = std::min(d, segment_box_distance_m(l, a, b));
    EXPECT_NEAR(d, offset, 1e-4);
    EXPECT_EQ(tree.segment_collides(a, b, 2.0), offset < 2.0) << offset;
  }
}

TEST_F(OctomapFile, JunkFileIsRejectedWithItsName) {
  const std::filesystem::path file = dir_ / "junk.bt";
  std::ofstream(file) << "not an octree";
  try {
    World(small_grid(), {}, {}, file);
    FAIL() << "expected a throw";
  } catch (const OctomapFileError& e) {
    EXPECT_EQ(std::string(e.what()), file.string() + ": not a readable OctoMap binary (.bt) file");
    EXPECT_EQ(e.reason(), "not a readable OctoMap binary (.bt) file");
  }
}

}  // namespace
}  // namespace uavplan::geometry
