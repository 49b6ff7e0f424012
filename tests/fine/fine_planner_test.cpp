// The fine MDP and its solvers (fine/fine_mdp.hpp, fine/fine_planner.hpp): hand-computed
// energies on an open cell (paper UAV: a 40 m fine cell takes 3 s = 0.005 battery; a 20 m climb
// 1.5 s + 1 s = 2.5/600; take-off to 40 m 5/600; landing 3/600), "no crossing" cases, and the
// Q-learner against the exact solver on seeded random cells.
#include "fine/fine_planner.hpp"

#include <gtest/gtest.h>

#include "tests/fine/fixtures.hpp"
#include "tests/fine/random_cells.hpp"

namespace uavplan::fine {
namespace {

using geometry::Move;
using geometry::Voxel;
using testing::open_mission;
using testing::space_of;

constexpr double kCell = 3.0 / 600.0;  // one 40 m fine cell

FineQuery face_query(const geometry::GridSpec& g, Voxel start, Move face) {
  FineQuery q;
  q.start = {start};
  q.goal = face_voxels(g, face);
  return q;
}

class OpenCell : public ::testing::Test {
 protected:
  mission::Mission m = open_mission();
  FineVoxelMap map = build_voxel_map(space_of(m), {1, 1});
  FineQParams qp;
};

TEST_F(OpenCell, MoveCostsAreTheSpecEnergy) {
  const FineMdp mdp(map, face_query(m.grid, {10, 0, 0}, Move::R), m.uav);
  const std::size_t s = geometry::voxel_index(m.grid, {10, 5, 1});
  EXPECT_NEAR(mdp.cost(s, static_cast<int>(Move::R)), kCell, 1e-15);
  EXPECT_NEAR(mdp.cost(s, static_cast<int>(Move::U)), kCell, 1e-15);
  EXPECT_NEAR(mdp.cost(s, static_cast<int>(Move::A)), 2.5 / 600.0, 1e-15);
  EXPECT_NEAR(mdp.cost(s, static_cast<int>(Move::W)), 1.5 / 600.0, 1e-15);
  EXPECT_NEAR(mission::takeoff_energy(m.uav, m.grid.altitudes_m.front()), 5.0 / 600.0, 1e-15);
  EXPECT_NEAR(mission::landing_energy(m.uav, m.grid.altitudes_m.front()), 3.0 / 600.0, 1e-15);
  const FineMdp::Step st = mdp.step(s, static_cast<int>(Move::R));
  EXPECT_EQ(st.s1, geometry::voxel_index(m.grid, {10, 6, 1}));
  EXPECT_NEAR(st.reward, -kCell, 1e-15);
  EXPECT_FALSE(st.done);
  // Leaving the cell is not an action of the fine MDP (the face is the goal instead).
  EXPECT_FALSE(mdp.allowed(geometry::voxel_index(m.grid, {10, 19, 0}), static_cast<int>(Move::R)));
  EXPECT_FALSE(mdp.allowed(geometry::voxel_index(m.grid, {10, 5, 4}), static_cast<int>(Move::A)));
}

TEST_F(OpenCell, StraightCrossing) {
  const FineQuery q = face_query(m.grid, {10, 0, 0}, Move::R);
  for (const FinePath& p : {solve_exact(map, q, m.uav), solve_q(map, q, m.uav, qp, 1)}) {
    ASSERT_EQ(p.status, FineStatus::found);
    EXPECT_NEAR(p.energy, 19 * kCell, 1e-12);
    EXPECT_NEAR(p.length_m, 760.0, 1e-9);
    EXPECT_NEAR(p.time_s, 57.0, 1e-9);
    EXPECT_EQ(p.moves.size(), 19u);
    EXPECT_EQ(p.voxels.back().col, 19);
    EXPECT_EQ(p.waypoints_W.size(), 20u);
    EXPECT_EQ(check_path(map, q, m.uav, p), "");
    EXPECT_TRUE(p.converged);
  }
}

TEST_F(OpenCell, TakeoffToAFace) {
  FineQuery q;
  q.takeoff = true;
  q.goal = face_voxels(m.grid, Move::R);
  for (const FinePath& p : {solve_exact(map, q, m.uav), solve_q(map, q, m.uav, qp, 2)}) {
    ASSERT_EQ(p.status, FineStatus::found);
    // Take-off at pad column 10, level 0, then 9 cells east.
    EXPECT_NEAR(p.energy, 5.0 / 600.0 + 9 * kCell, 1e-12);
    EXPECT_TRUE(p.takeoff);
    EXPECT_DOUBLE_EQ(p.waypoints_W.front().z(), 0.0);
    EXPECT_TRUE(geometry::is_pad(m.grid, {p.voxels.front().row, p.voxels.front().col}));
    EXPECT_EQ(p.voxels.front().level, 0);
    EXPECT_EQ(check_path(map, q, m.uav, p), "");
  }
}

TEST_F(OpenCell, DescendAndLand) {
  FineQuery q;
  q.start = {{10, 0, 2}};
  q.land = true;
  for (const FinePath& p : {solve_exact(map, q, m.uav), solve_q(map, q, m.uav, qp, 3)}) {
    ASSERT_EQ(p.status, FineStatus::found);
    // Two descents (1.5 s each), 9 cells to pad column 9, landing 3 s.
    EXPECT_NEAR(p.energy, (3.0 + 27.0 + 3.0) / 600.0, 1e-12);
    EXPECT_DOUBLE_EQ(p.waypoints_W.back().z(), 0.0);
    EXPECT_EQ(check_path(map, q, m.uav, p), "");
  }
  // Recharge over the pad at any altitude: no descent needed.
  FineQuery r;
  r.start = {{10, 0, 2}};
  r.goal = pad_column(m.grid);
  EXPECT_NEAR(solve_exact(map, r, m.uav).energy, 27.0 / 600.0, 1e-12);
  EXPECT_NEAR(solve_q(map, r, m.uav, qp, 4).energy, 27.0 / 600.0, 1e-12);
}

TEST_F(OpenCell, StartOnTheGoalIsAnEmptyPath) {
  const FineQuery q = face_query(m.grid, {4, 19, 3}, Move::R);
  const FinePath p = solve_q(map, q, m.uav, qp, 5);
  ASSERT_EQ(p.status, FineStatus::found);
  EXPECT_TRUE(p.moves.empty());
  EXPECT_DOUBLE_EQ(p.energy, 0.0);
  EXPECT_EQ(solve_exact(map, q, m.uav).moves.size(), 0u);
}

TEST(FinePlanner, WallGivesNoCrossingForBoth) {
  mission::Mission m = open_mission();
  m.obstacles = {geometry::Box{Eigen::Vector3d(1195, 790, 0), Eigen::Vector3d(1205, 1610, 500)}};
  const FineVoxelMap map = build_voxel_map(space_of(m), {1, 1});
  const FineQuery q = face_query(m.grid, {10, 0, 0}, Move::R);
  EXPECT_EQ(solve_exact(map, q, m.uav).status, FineStatus::no_crossing);
  const FinePath p = solve_q(map, q, m.uav, FineQParams{}, 1);
  EXPECT_EQ(p.status, FineStatus::no_crossing);
  EXPECT_EQ(p.episodes, 0);  // decided by the flood fill, not by running out of budget
  EXPECT_STREQ(to_string(p.status), "no crossing");
  // A gap over the wall's top at 100 m lets it through, climbing.
  m.obstacles[0].max_m.z() = 95.0;
  const FineVoxelMap over = build_voxel_map(space_of(m), {1, 1});
  const FinePath e = solve_exact(over, q, m.uav);
  ASSERT_EQ(e.status, FineStatus::found);
  // 19 cells + climb 40 → 100 m (60 m: 4.5 s + 3 s); descending is never needed at the face.
  EXPECT_NEAR(e.energy, (19 * 3.0 + 4.5 + 3.0) / 600.0, 1e-12);
  EXPECT_NEAR(solve_q(over, q, m.uav, FineQParams{}, 1).energy, e.energy, 1e-12);
}

TEST(FinePlanner, BlockedStartIsNoCrossing) {
  mission::Mission m = open_mission();
  m.obstacles = {geometry::Box{Eigen::Vector3d(800, 1200, 0), Eigen::Vector3d(830, 1230, 50)}};
  const FineVoxelMap map = build_voxel_map(space_of(m), {1, 1});
  ASSERT_FALSE(map.free({10, 0, 0}));
  const FineQuery q = face_query(m.grid, {10, 0, 0}, Move::R);
  EXPECT_EQ(solve_exact(map, q, m.uav).status, FineStatus::no_crossing);
  EXPECT_EQ(solve_q(map, q, m.uav, FineQParams{}, 1).status, FineStatus::no_crossing);
}

TEST(FinePlanner, QLearnerMatchesExactOnRandomCells) {
  int found = 0;
  for (std::uint64_t seed = 1; seed <= 25; ++seed) {
    const testing::RandomCell rc = testing::random_cell(seed);
    const FinePath e = solve_exact(rc.map, rc.query, rc.mission.uav);
    const FinePath q = solve_q(rc.map, rc.query, rc.mission.uav, FineQParams{}, seed);
    ASSERT_EQ(q.status, e.status) << "seed " << seed << ": " << rc.description;
    ASSERT_EQ(check_path(rc.map, rc.query, rc.mission.uav, q), "") << "seed " << seed;
    ASSERT_EQ(check_path(rc.map, rc.query, rc.mission.uav, e), "") << "seed " << seed;
    if (e.status == FineStatus::found) {
      ++found;
      EXPECT_TRUE(q.converged) << "seed " << seed;
      EXPECT_LE(q.energy, e.energy * 1.01 + 1e-12) << "seed " << seed << ": " << rc.description;
      EXPECT_GE(q.energy, e.energy - 1e-12) << "seed " << seed;
    }
  }
  EXPECT_GT(found, 10);
}

TEST(FinePlanner, SameSeedSamePath) {
  const testing::RandomCell rc = testing::random_cell(77);
  const FinePath a = solve_q(rc.map, rc.query, rc.mission.uav, FineQParams{}, 9);
  const FinePath b = solve_q(rc.map, rc.query, rc.mission.uav, FineQParams{}, 9);
  EXPECT_EQ(a.voxels, b.voxels);
  EXPECT_EQ(a.episodes, b.episodes);
}

TEST(FinePlanner, MisuseThrows) {
  const mission::Mission m = open_mission();
  const FineVoxelMap map = build_voxel_map(space_of(m), {1, 1});
  FineQuery empty;
  EXPECT_THROW(solve_exact(map, empty, m.uav), std::invalid_argument);
  FineQuery outside;
  outside.start = {{20, 0, 0}};
  outside.land = true;
  EXPECT_THROW(solve_exact(map, outside, m.uav), std::invalid_argument);
  FineQParams bad;
  bad.max_episodes = 0;
  EXPECT_THROW(solve_q(map, face_query(m.grid, {0, 0, 0}, Move::R), m.uav, bad, 1),
               std::invalid_argument);
  mission::UavParams slow = m.uav;
  slow.speed_mps = 0.0;
  EXPECT_THROW(solve_exact(map, face_query(m.grid, {0, 0, 0}, Move::R), slow),
               std::invalid_argument);
}

}  // namespace
}  // namespace uavplan::fine
