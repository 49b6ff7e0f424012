// The least-energy field (fine/fine_planner.hpp energy_field) and goal-only reachability
// (fine/fine_mdp.hpp can_reach_goal): hand values on an open cell (paper UAV: a 40 m fine cell
// 3 s = 0.005 battery, a 20 m climb 1.5 s + 1 s, a 20 m descent 1.5 s), and both against the
// exact solver, query by query, on seeded random cells.
#include <gtest/gtest.h>

#include <random>

#include "fine/fine_mdp.hpp"
#include "fine/fine_planner.hpp"
#include "tests/fine/fixtures.hpp"
#include "tests/fine/random_cells.hpp"

namespace uavplan::fine {
namespace {

using geometry::Move;
using geometry::Voxel;

constexpr double kCell = 3.0 / 600.0;  // one 40 m fine cell

TEST(EnergyField, OpenCellHandValuesInBothDirections) {
  const mission::Mission m = testing::open_mission();
  const FineVoxelMap map = build_voxel_map(testing::space_of(m), {1, 1});
  const geometry::GridSpec& g = m.grid;
  const Voxel seed{10, 0, 0};
  const FineQuery q{.start = {seed}, .takeoff = false, .goal = {seed}, .land = false};
  const FineMdp mdp(map, q, m.uav);
  const std::vector<FieldSeed> seeds{{geometry::voxel_index(g, seed), 0.0, 0.0}};
  const EnergyField fwd = energy_field(mdp, seeds, FieldDirection::forward);
  const EnergyField bwd = energy_field(mdp, seeds, FieldDirection::backward);
  const std::size_t level0 = geometry::voxel_index(g, {10, 5, 0});
  const std::size_t level1 = geometry::voxel_index(g, {10, 5, 1});
  // Five cells east at the same level: the same both ways, 15 s.
  EXPECT_NEAR(fwd.energy[level0], 5 * kCell, 1e-15);
  EXPECT_NEAR(bwd.energy[level0], 5 * kCell, 1e-15);
  EXPECT_NEAR(fwd.time_s[level0], 15.0, 1e-12);
  // One level up: reaching it climbs (2.5 s), coming back from it descends (1.5 s); 16.5 s.
  EXPECT_NEAR(fwd.energy[level1], 5 * kCell + 2.5 / 600.0, 1e-15);
  EXPECT_NEAR(bwd.energy[level1], 5 * kCell + 1.5 / 600.0, 1e-15);
  EXPECT_NEAR(fwd.time_s[level1], 16.5, 1e-12);
  EXPECT_NEAR(bwd.time_s[level1], 16.5, 1e-12);
  // Seed energy and time carry over (a take-off already paid, say).
  const std::vector<FieldSeed> paid{{geometry::voxel_index(g, seed), 0.25, 7.0}};
  const EnergyField shifted = energy_field(mdp, paid, FieldDirection::forward);
  EXPECT_NEAR(shifted.energy[level0], 0.25 + 5 * kCell, 1e-15);
  EXPECT_NEAR(shifted.time_s[level0], 22.0, 1e-12);
}

TEST(EnergyField, MatchesTheExactSolverOnRandomCells) {
  std::mt19937_64 pick(5);
  int compared = 0;
  for (std::uint64_t cell = 1; cell <= 6; ++cell) {
    const testing::RandomCell rc = testing::random_cell(cell);
    const geometry::GridSpec& g = rc.mission.grid;
    // Seeds: the free voxels of the cell's west face, at energy 0.
    std::vector<Voxel> face;
    for (const Voxel& v : face_voxels(g, Move::L)) {
      if (rc.map.free(v)) face.push_back(v);
    }
    if (face.empty()) continue;
    std::vector<FieldSeed> seeds;
    for (const Voxel& v : face) seeds.push_back({geometry::voxel_index(g, v), 0.0, 0.0});
    const FineQuery q{.start = face, .takeoff = false, .goal = face, .land = false};
    const FineMdp mdp(rc.map, q, rc.mission.uav);
    const EnergyField fwd = energy_field(mdp, seeds, FieldDirection::forward);
    const EnergyField bwd = energy_field(mdp, seeds, FieldDirection::backward);
    std::uniform_int_distribution<std::size_t> any(0, rc.map.voxel_count() - 1);
    for (int k = 0; k < 40; ++k) {
      const std::size_t s = any(pick);
      const Voxel v = geometry::voxel_from_index(g, s);
      const FinePath to = solve_exact(rc.map, {.start = face, .goal = {v}}, rc.mission.uav);
      const FinePath from = solve_exact(rc.map, {.start = {v}, .goal = face}, rc.mission.uav);
      ASSERT_EQ(to.status == FineStatus::found, std::isfinite(fwd.energy[s])) << cell << " " << s;
      ASSERT_EQ(from.status == FineStatus::found, std::isfinite(bwd.energy[s])) << cell << " " << s;
      if (to.status == FineStatus::found) {
        EXPECT_NEAR(fwd.energy[s], to.energy, 1e-12);
      }
      if (from.status == FineStatus::found) {
        EXPECT_NEAR(bwd.energy[s], from.energy, 1e-12);
      }
      ++compared;
    }
  }
  EXPECT_GT(compared, 100);
}

TEST(Reachability, GoalOnlyEntryPointMatchesTheExactSolver) {
  int reachable = 0, unreachable = 0;
  for (std::uint64_t cell = 11; cell <= 16; ++cell) {
    const testing::RandomCell rc = testing::random_cell(cell);
    const geometry::GridSpec& g = rc.mission.grid;
    const std::vector<std::uint8_t> reach = can_reach_goal(rc.map, rc.query.goal, rc.query.land);
    for (std::size_t s = 0; s < rc.map.voxel_count(); s += 11) {
      FineQuery q = rc.query;
      q.takeoff = false;
      q.start = {geometry::voxel_from_index(g, s)};
      const bool found = solve_exact(rc.map, q, rc.mission.uav).status == FineStatus::found;
      ASSERT_EQ(reach[s] != 0, found)
          << "cell seed " << cell << " voxel " << s << ": " << rc.description;
      (found ? reachable : unreachable) += 1;
    }
    // The MDP's own flood fill is the same set.
    FineQuery q = rc.query;
    q.takeoff = true;
    EXPECT_EQ(FineMdp(rc.map, q, rc.mission.uav).can_reach_goal(), reach);
  }
  EXPECT_GT(reachable, 0);
  EXPECT_GT(unreachable, 0);
}

TEST(Reachability, EmptyGoalReachesNothingAndOutsideGoalThrows) {
  const mission::Mission m = testing::open_mission();
  const FineVoxelMap map = build_voxel_map(testing::space_of(m), {1, 1});
  const std::vector<std::uint8_t> none = can_reach_goal(map, {}, false);
  EXPECT_EQ(std::count(none.begin(), none.end(), 0), static_cast<long>(map.voxel_count()));
  // Landing: every voxel of the open cell reaches the pad's ground.
  const std::vector<std::uint8_t> land = can_reach_goal(map, {}, true);
  EXPECT_EQ(std::count(land.begin(), land.end(), 1), static_cast<long>(map.voxel_count()));
  const std::vector<Voxel> outside{{20, 0, 0}};
  EXPECT_THROW((void)can_reach_goal(map, outside, false), std::invalid_argument);
}

}  // namespace
}  // namespace uavplan::fine
