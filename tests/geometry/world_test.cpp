// World clearance (geometry/world.hpp) against the analytic oracle distance_to_box_m, for boxes
// and for an OctoMap file written and read back (.bt round trip).
#include "geometry/world.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

namespace uavplan::geometry {
namespace {

GridSpec small_grid() {
  GridSpec g;
  g.rows = 3;
  g.cols = 3;
  return g;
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
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/world.bt"), std::string::npos);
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

TEST_F(OctomapFile, JunkFileIsRejectedWithItsName) {
  const std::filesystem::path file = dir_ / "junk.bt";
  std::ofstream(file) << "not an octree";
  try {
    World(small_grid(), {}, {}, file);
    FAIL() << "expected a throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("junk.bt"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace uavplan::geometry
