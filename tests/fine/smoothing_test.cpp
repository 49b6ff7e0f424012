// Smoothing (fine/smoothing.hpp): a hand-computed shortcut on an open cell, and the invariants
// (free segments, fixed endpoints, bounds, energy never rising) on seeded random cells.
#include "fine/smoothing.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "fine/fine_planner.hpp"
#include "tests/fine/fixtures.hpp"
#include "tests/fine/random_cells.hpp"

namespace uavplan::fine {
namespace {

using testing::open_mission;
using testing::space_of;

TEST(Smoothing, LShapeBecomesTheDiagonal) {
  const mission::Mission m = open_mission();
  const FreeSpace s = space_of(m);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i <= 5; ++i) pts.emplace_back(820 + 40 * i, 1220, 40);
  for (int i = 1; i <= 5; ++i) pts.emplace_back(1020, 1220 - 40 * i, 40);
  const SmoothResult r = smooth_path(pts, s, m.uav);
  ASSERT_EQ(r.waypoints_W.size(), 2u);
  EXPECT_EQ(r.waypoints_W.front(), pts.front());
  EXPECT_EQ(r.waypoints_W.back(), pts.back());
  EXPECT_NEAR(r.energy_before, 400.0 / (800.0 / 60.0) / 600.0, 1e-12);  // 30 s
  EXPECT_NEAR(r.energy_after, std::sqrt(2.0) * 200.0 / (800.0 / 60.0) / 600.0, 1e-12);
  EXPECT_NEAR(r.length_m, std::sqrt(2.0) * 200.0, 1e-9);
  EXPECT_EQ(r.nlopt_result, "skipped");  // nothing left to optimise
  EXPECT_GT(r.energy_saved(), 0.0);
}

TEST(Smoothing, AroundACornerStaysFreeAndGetsShorter) {
  mission::Mission m = open_mission();
  // A building inside the L's corner: the diagonal is blocked, NLopt bends around it.
  m.obstacles = {geometry::Box{Eigen::Vector3d(900, 1100, 0), Eigen::Vector3d(1010, 1210, 200)}};
  const FreeSpace s = space_of(m);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i <= 6; ++i) pts.emplace_back(820 + 40 * i, 1260, 40);   // east to x = 1060
  for (int i = 1; i <= 7; ++i) pts.emplace_back(1060, 1260 - 40 * i, 40);  // south to y = 980
  for (std::size_t i = 0; i + 1 < pts.size(); ++i)
    ASSERT_TRUE(s.segment_free(pts[i], pts[i + 1])) << i;
  const geometry::Box bounds = macro_bounds_W(m.grid, {1, 1}, 200.0);
  const SmoothResult r = smooth_path(pts, s, m.uav, SmoothParams{}, bounds);
  EXPECT_LT(r.energy_after, r.energy_before);
  EXPECT_GT(r.waypoints_W.size(), 2u);  // the diagonal is blocked
  for (std::size_t i = 0; i + 1 < r.waypoints_W.size(); ++i) {
    EXPECT_TRUE(s.segment_free(r.waypoints_W[i], r.waypoints_W[i + 1])) << i;
  }
  EXPECT_FALSE(r.nlopt_result.empty());
  EXPECT_NE(r.nlopt_result, "skipped");
  EXPECT_GT(r.evaluations, 0);
  const double chord = (pts.back() - pts.front()).norm();
  EXPECT_GT(r.length_m, chord);  // cannot beat the blocked straight line
}

TEST(Smoothing, RandomCellsKeepTheInvariants) {
  int smoothed = 0;
  double saved = 0.0;
  for (std::uint64_t seed = 100; seed < 120; ++seed) {
    const testing::RandomCell rc = testing::random_cell(seed);
    const FinePath p = solve_exact(rc.map, rc.query, rc.mission.uav);
    if (p.status != FineStatus::found || p.waypoints_W.size() < 3) continue;
    const FreeSpace s(rc.mission, make_world(rc.mission), make_coverage(rc.mission));
    const geometry::Box bounds = macro_bounds_W(rc.mission.grid, rc.cell, 200.0);
    const SmoothResult r = smooth_path(p.waypoints_W, s, rc.mission.uav, SmoothParams{}, bounds);
    ASSERT_NEAR(r.energy_before, p.energy, 1e-12) << "seed " << seed;
    ASSERT_LE(r.energy_after, r.energy_before + 1e-15) << "seed " << seed;
    ASSERT_EQ(r.waypoints_W.front(), p.waypoints_W.front());
    ASSERT_EQ(r.waypoints_W.back(), p.waypoints_W.back());
    for (std::size_t i = 0; i + 1 < r.waypoints_W.size(); ++i) {
      ASSERT_TRUE(s.segment_free(r.waypoints_W[i], r.waypoints_W[i + 1])) << "seed " << seed;
    }
    for (const Eigen::Vector3d& q : r.waypoints_W) {
      ASSERT_TRUE((q.array() >= bounds.min_m.array() - 1e-9).all() &&
                  (q.array() <= bounds.max_m.array() + 1e-9).all())
          << "seed " << seed << ": " << q.transpose();
    }
    saved += r.energy_saved() / r.energy_before;
    ++smoothed;
  }
  EXPECT_GT(smoothed, 5);
  EXPECT_GT(saved / smoothed, 0.01);  // smoothing pays on average
}

TEST(Smoothing, MisuseThrows) {
  mission::Mission m = open_mission();
  m.obstacles = {geometry::Box{Eigen::Vector3d(1000, 1000, 0), Eigen::Vector3d(1010, 1300, 200)}};
  const FreeSpace s = space_of(m);
  const std::vector<Eigen::Vector3d> one{Eigen::Vector3d(900, 900, 40)};
  EXPECT_THROW(smooth_path(one, s, m.uav), std::invalid_argument);
  const std::vector<Eigen::Vector3d> blocked{Eigen::Vector3d(900, 1100, 40),
                                             Eigen::Vector3d(1100, 1100, 40)};
  EXPECT_THROW(smooth_path(blocked, s, m.uav), std::invalid_argument);
}

}  // namespace
}  // namespace uavplan::fine
