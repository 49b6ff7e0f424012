// MacroMap: kinds, costs, ASCII round trip, the single route accounting, misuse messages.
#include "coarse/macro_map.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/coarse/fixtures.hpp"

namespace uavplan::coarse {
namespace {

using ::testing::HasSubstr;

TEST(MacroMap, UniformCostsArePaperValues) {
  // Paper §II: 800 m cells, 800 m/min, 10 min of battery → 0.1 battery and 60 s a move.
  const UniformCosts c{};
  EXPECT_NEAR(c.energy(), 0.1, 1e-15);
  EXPECT_NEAR(c.time_s(), 60.0, 1e-12);
  // SPEC: 13.333 m/s instead of 800/60 m/s makes a move cost slightly more than 0.1.
  const UniformCosts slow{800.0, 13.333, 600.0};
  EXPECT_GT(slow.energy(), 0.1 + 1e-6);
  MacroMap map(3, 4, c);
  EXPECT_TRUE(map.uniform_costs());
  EXPECT_DOUBLE_EQ(map.energy({1, 1}, Move::R), c.energy());
  EXPECT_FALSE(map.open({0, 0}, Move::U));  // leaves the grid
  EXPECT_TRUE(map.open({0, 0}, Move::D));
  map.set_energy({1, 1}, Move::R, 0.25);
  EXPECT_FALSE(map.uniform_costs());
  map.set_open({1, 1}, Move::L, false);
  EXPECT_FALSE(map.open({1, 1}, Move::L));
  EXPECT_TRUE(map.open({1, 0}, Move::R));  // the reverse move stays open: moves are directed
}

TEST(MacroMap, AsciiRoundTrip) {
  const MacroMap map = testing::fixture("forced_recharge.txt");
  EXPECT_EQ(map.rows(), 3);
  EXPECT_EQ(map.cols(), 11);
  EXPECT_EQ(map.start(), (Cell{0, 0}));
  EXPECT_EQ(map.destination(), (Cell{0, 10}));
  EXPECT_EQ(map.kind({0, 5}), CellKind::no_fly);
  EXPECT_EQ(map.kind({1, 5}), CellKind::power_station);
  EXPECT_EQ(map.kind({0, 0}), CellKind::power_station);  // the start is a PS
  EXPECT_EQ(map.count(CellKind::power_station), 2);
  const auto rows = to_ascii(map);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0], "S....X....D");
  EXPECT_EQ(rows[1], ".....P.....");
  EXPECT_EQ(parse_ascii_map("..D\nS..\n").start(), (Cell{1, 0}));
  EXPECT_EQ(parse_ascii_map("D.S\n").destination(), (Cell{0, 0}));  // corners swapped
}

TEST(MacroMap, AsciiErrorsNameTheLine) {
  try {
    (void)parse_ascii_map("S..\n.Q.\n..D\n");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("line 2 column 2"));
    EXPECT_THAT(e.what(), HasSubstr("'Q'"));
  }
  EXPECT_THROW((void)parse_ascii_map("S..\n..\n..D\n"), std::invalid_argument);
  try {
    (void)parse_ascii_map("S..\n...\n");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("exactly one S and one D"));
  }
}

TEST(MacroMap, MisuseThrows) {
  MacroMap map(4, 4);
  EXPECT_THROW(map.set_kind({4, 0}, CellKind::no_fly), std::invalid_argument);
  EXPECT_THROW(map.set_kind(map.start(), CellKind::no_fly), std::invalid_argument);
  EXPECT_THROW(map.set_kind({1, 1}, CellKind::destination), std::invalid_argument);
  EXPECT_THROW(map.set_start(map.destination()), std::invalid_argument);
  EXPECT_THROW(map.set_energy({0, 0}, Move::L, 0.1), std::invalid_argument);
  EXPECT_THROW(map.set_energy({0, 0}, Move::R, -0.1), std::invalid_argument);
  EXPECT_THROW(map.set_min_battery(1.0), std::invalid_argument);
  EXPECT_THROW(map.set_recharge_s(-1.0), std::invalid_argument);
  EXPECT_THROW(MacroMap(1, 1), std::invalid_argument);
  EXPECT_THROW(MacroMap(2, 2, UniformCosts{800.0, 0.0, 600.0}), std::invalid_argument);
}

TEST(SimulateRoute, PaperAccounting) {
  const MacroMap map = testing::fixture("corridor.txt");
  std::vector<Cell> cells;
  for (int c = 0; c <= 11; ++c) cells.push_back({0, c});
  const Route r = simulate_route(map, cells);
  ASSERT_TRUE(r.feasible) << r.reason;
  EXPECT_EQ(r.moves(), 11);
  EXPECT_NEAR(r.time_s, 660.0, 1e-9);
  EXPECT_NEAR(r.steps[5].battery, 0.5, 1e-12);  // arrival at P, before recharge
  EXPECT_TRUE(r.steps[5].recharge);
  EXPECT_FALSE(r.steps[0].recharge);  // leaves the start full
  EXPECT_NEAR(r.steps.back().battery, 0.4, 1e-12);
  EXPECT_NEAR(r.min_battery, 0.4, 1e-12);
  EXPECT_EQ(r.recharges, 1);
  // Without the station the battery runs out on the 11th move.
  MacroMap no_ps = map;
  no_ps.set_kind({0, 5}, CellKind::regular);
  const Route r2 = simulate_route(no_ps, cells);
  EXPECT_FALSE(r2.feasible);
  EXPECT_TRUE(r2.battery_depleted);
  EXPECT_THAT(r2.reason, HasSubstr("[0, 11]"));
  EXPECT_NEAR(r2.min_battery, -0.1, 1e-12);
  // Not neighbours.
  EXPECT_FALSE(simulate_route(map, {{0, 0}, {0, 2}}).feasible);
}

}  // namespace
}  // namespace uavplan::coarse
