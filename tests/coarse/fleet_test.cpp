// coarse/fleet: a hand-computed pad conflict (one tick of waiting, gap 1), the constraints of the
// low level, and CBS against a brute-force search over joint states on small fleets of a
// 20 × 20 map (every UAV's state: cell, airborne or on a pad, recharge progress, battery; one
// joint step per tick; the least sum of arrival ticks by Dijkstra). The oracle shares no code
// with coarse/fleet.cpp.
#include "coarse/fleet.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <queue>
#include <random>
#include <set>
#include <unordered_map>

namespace uavplan::coarse {
namespace {

// Moves of 60 s costing a quarter battery, a hover tick an eighth: batteries stay exact.
constexpr double kTick = 60.0;
const UniformCosts kCosts{800.0, 800.0 / 60.0, 240.0};
constexpr double kHoverPerS = 1.0 / (8.0 * 60.0);

MacroMap make_map(int rows, int cols, Cell start, Cell dest, const std::vector<Cell>& stations,
                  double recharge_s, const std::vector<Cell>& free = {}) {
  MacroMap m(rows, cols, kCosts);
  m.set_endpoints(start, dest);
  if (!free.empty()) {
    std::set<Cell> keep(free.begin(), free.end());
    for (int i = 0; i < m.num_cells(); ++i) {
      const Cell c = m.cell(i);
      if (keep.count(c) == 0 && c != start && c != dest) m.set_kind(c, CellKind::no_fly);
    }
  }
  for (Cell c : stations)
    if (c != start && c != dest) m.set_kind(c, CellKind::power_station);
  m.set_recharge_s(recharge_s);
  return m;
}

FleetProblem two_on_a_corridor() {
  // Row 0: A from (0,0) to (0,6); row 1: B from (1,0) to (1,6); the only station between them
  // is (0,3) (one pad), recharges take 2 ticks.
  const std::vector<Cell> ps{{0, 3}};
  FleetProblem p;
  p.agents.push_back({make_map(2, 7, {0, 0}, {0, 6}, ps, 120.0), 0.0});
  p.agents.push_back({make_map(2, 7, {1, 0}, {1, 6}, ps, 120.0), 0.0});
  p.pads.assign(14, 0);
  for (Cell c : std::vector<Cell>{{0, 3}, {0, 0}, {0, 6}, {1, 0}, {1, 6}})
    p.pads[static_cast<std::size_t>(c.row * 7 + c.col)] = 1;
  p.tick_s = kTick;
  p.hover_energy_per_s = kHoverPerS;
  return p;
}

TEST(CoarseFleet, OnePadMakesTheLaterUavWaitOneTick) {
  const FleetProblem p = two_on_a_corridor();
  const FleetResult r = solve_fleet(p);
  ASSERT_TRUE(r.feasible) << r.reason;
  // Alone: A 3 moves + 2 recharge ticks + 3 moves = 8; B 4 + 2 + 4 = 10 (it arrives empty and
  // cannot hover). Together B waits a tick on its start pad until A leaves (0,3) at tick 5.
  EXPECT_EQ(r.lower_bound_ticks, (std::vector<int>{8, 10}));
  EXPECT_EQ(r.paths[0].arrival_tick, 8);
  EXPECT_EQ(r.paths[1].arrival_tick, 11);
  EXPECT_EQ(r.sum_ticks, 19);
  EXPECT_EQ(r.makespan_ticks, 11);
  EXPECT_TRUE(r.stats.optimal);
  EXPECT_GE(r.stats.conflicts_resolved, 1);
  EXPECT_EQ(r.paths[1].wait_ticks(2), 1);
  EXPECT_EQ(r.paths[1].stops.front().leave_tick, 1);
  EXPECT_FALSE(first_pad_conflict(p, r.paths).found);
  // The station's holds: A [3, 5), B [5, 7).
  for (const FleetPath& f : r.paths) {
    for (const FleetStop& s : f.stops) {
      if (s.cell == Cell{0, 3}) {
        EXPECT_TRUE(s.recharge);
        EXPECT_EQ(s.hold_to - s.hold_from, 2);
      }
    }
  }
  EXPECT_EQ(first_pad_conflict(
                p, {r.lower_bound_ticks.size() == 2 ? solve_fleet(p).paths[0] : FleetPath{},
                    plan_fleet_agent(p, 1, {})})
                .found,
            true);
}

TEST(CoarseFleet, MakespanObjectiveAndConstraints) {
  FleetProblem p = two_on_a_corridor();
  // Forbidding B the pad at tick 4 and 5 delays its recharge to [6, 8): arrival 12.
  const FleetPath b = plan_fleet_agent(p, 1, {{3, 4}, {3, 5}});
  ASSERT_TRUE(b.feasible);
  EXPECT_EQ(b.arrival_tick, 12);
  // A destination blocked at tick 9 forces a landing at 10 or later: A hovers... or waits.
  const FleetPath a = plan_fleet_agent(p, 0, {{6, 9}});
  ASSERT_TRUE(a.feasible);
  EXPECT_EQ(a.arrival_tick, 10);
  p.objective = FleetObjective::makespan;
  const FleetResult r = solve_fleet(p);
  ASSERT_TRUE(r.feasible);
  EXPECT_EQ(r.makespan_ticks, 11);
}

/// True when the path is airborne at `cell` at some tick of [from, to): arriving or hovering
/// there, or leaving it, at such a tick (on its pad it is not airborne).
bool airborne_at(const MacroMap& map, const FleetPath& f, int cell, int from, int to) {
  for (std::size_t i = 0; i < f.stops.size(); ++i) {
    const FleetStop& s = f.stops[i];
    if (map.index(s.cell) != cell) continue;
    for (int t = from; t < to; ++t) {
      const bool on_pad =
          s.hold_from >= 0 && s.hold_from <= t && t < s.hold_to && t != s.leave_tick;
      const bool here =
          (i > 0 && s.arrive_tick <= t && t <= s.leave_tick) || (i == 0 && t == s.leave_tick);
      if (here && !on_pad) return true;
    }
  }
  return false;
}

TEST(CoarseFleet, AirConstraintsDelayOrKeepTheUav) {
  FleetProblem p = two_on_a_corridor();
  const int c03 = 3, c04 = 4;
  // Alone, A reaches (0,4) at tick 6 after its recharge on (0,3) during [3, 5).
  p.air.assign(2, {});
  p.air[0] = {{c04, 5, 7}};
  const FleetPath a = plan_fleet_agent(p, 0, {});
  ASSERT_TRUE(a.feasible) << a.reason;
  // It stays a tick longer on the pad (free) and reaches (0,4) at 7: arrival 9, not 8.
  EXPECT_EQ(a.arrival_tick, 9);
  EXPECT_FALSE(airborne_at(p.agents[0].map, a, c04, 5, 7));
  EXPECT_EQ(a.wait_ticks(2), 1);
  // Its own cell's air from tick 2 to 4: it may not arrive over (0,3) at 3; it waits on the
  // start pad and arrives at 4.
  p.air[0] = {{c03, 2, 4}};
  const FleetPath b = plan_fleet_agent(p, 0, {});
  ASSERT_TRUE(b.feasible) << b.reason;
  EXPECT_EQ(b.arrival_tick, 9);
  EXPECT_FALSE(airborne_at(p.agents[0].map, b, c03, 2, 4));
  // On its pad through the window [4, 5) it is not airborne: nothing changes.
  p.air[0] = {{c03, 4, 5}};
  EXPECT_EQ(plan_fleet_agent(p, 0, {}).arrival_tick, 8);
  // CBS under them: the root already respects them (its lower bound is the constrained one).
  p.air[0] = {{c04, 5, 7}};
  const FleetResult r = solve_fleet(p);
  ASSERT_TRUE(r.feasible) << r.reason;
  EXPECT_EQ(r.lower_bound_ticks[0], 9);
  EXPECT_FALSE(airborne_at(p.agents[0].map, r.paths[0], c04, 5, 7));
  EXPECT_FALSE(first_pad_conflict(p, r.paths).found);
  // Waiting on a pad is free, so an air window never makes a UAV infeasible on its own: over
  // its destination for [0, 1000) it lands at 1000.
  p.air[0] = {{6, 0, 1000}};
  const FleetResult late = solve_fleet(p);
  ASSERT_TRUE(late.feasible) << late.reason;
  EXPECT_EQ(late.paths[0].arrival_tick, 1000);
  EXPECT_FALSE(airborne_at(p.agents[0].map, late.paths[0], 6, 0, 1000));
  p.air.assign(1, {});
  EXPECT_THROW((void)solve_fleet(p), std::invalid_argument);
}

TEST(CoarseFleet, AUavThatCannotFlyAloneIsNamed) {
  FleetProblem p = two_on_a_corridor();
  p.agents[1].map = make_map(2, 7, {1, 0}, {1, 6}, {}, 120.0);  // no station: 6 moves > 4
  const FleetResult r = solve_fleet(p);
  EXPECT_FALSE(r.feasible);
  EXPECT_EQ(r.reason.rfind("UAV 1: a gap between power stations exceeds the battery range", 0), 0u)
      << r.reason;
}

TEST(CoarseFleet, NodeLimitFallsBackToPrioritizedPlanning) {
  FleetProblem p = two_on_a_corridor();
  p.max_nodes = 1;
  const FleetResult r = solve_fleet(p);
  ASSERT_TRUE(r.feasible) << r.reason;
  EXPECT_TRUE(r.stats.fallback);
  EXPECT_FALSE(r.stats.optimal);
  EXPECT_FALSE(first_pad_conflict(p, r.paths).found);
  EXPECT_GE(r.sum_ticks, 19);
}

// ---------------------------------------------------------------------------------------------
// The oracle: Dijkstra over joint states, one tick per step, cost = UAVs not yet landed.

struct Local {
  int cell{0}, pad{0}, p{0}, b{0}, done{0};  // b in eighths of a battery
  auto tie() const { return std::tie(cell, pad, p, b, done); }
  bool operator<(const Local& o) const { return tie() < o.tie(); }
  bool operator==(const Local& o) const { return tie() == o.tie(); }
};

struct Succ {
  Local s;
  int hold;  // cell whose pad is held during the tick, or -1
};

std::vector<Succ> successors(const FleetProblem& pr, std::size_t a, const Local& s) {
  const MacroMap& m = pr.agents[a].map;
  const int r = static_cast<int>(m.recharge_s() / kTick);
  const int dest = m.index(m.destination());
  std::vector<Succ> out;
  if (s.done != 0) return {{s, s.cell}};
  const int hover = static_cast<int>(std::lround(pr.hover_energy_per_s * kTick * 8.0));
  auto arrive = [&](int cell, int b) {
    if (b < 0) return;
    if (cell == dest) {
      out.push_back({{cell, 0, 0, b, 1}, -1});
      out.push_back({{cell, 0, 0, b, 0}, -1});
      return;
    }
    out.push_back({{cell, 0, 0, b, 0}, -1});
    const bool station =
        m.is_power_station(m.cell(cell)) && pr.pads[static_cast<std::size_t>(cell)] > 0;
    if (station) out.push_back({{cell, 1, 0, r == 0 ? 8 : b, 0}, -1});
  };
  if (s.pad != 0) {
    const int p1 = std::min(s.p + 1, r);
    out.push_back({{s.cell, 1, p1, p1 >= r ? 8 : s.b, 0}, s.cell});
  }
  arrive(s.cell, s.b - hover);
  for (Move mv : kAllMoves) {
    const Cell c = m.cell(s.cell);
    if (!m.open(c, mv)) continue;
    const Cell n = neighbour(c, mv);
    if (m.is_no_fly(n)) continue;
    arrive(m.index(n), s.b - 2);
  }
  return out;
}

std::uint64_t pack(const std::vector<Local>& v) {
  std::uint64_t x = 0;
  for (const Local& l : v) {
    x = (x << 18) |
        static_cast<std::uint64_t>((l.cell << 9) | (l.pad << 8) | (l.p << 5) | (l.b << 1) | l.done);
  }
  return x;
}

/// Least sum of arrival ticks, or −1 when no joint schedule exists.
int brute_force(const FleetProblem& pr) {
  const std::size_t k = pr.agents.size();
  std::vector<Local> s0;
  for (const FleetAgent& a : pr.agents) {
    const int r = static_cast<int>(a.map.recharge_s() / kTick);
    s0.push_back({a.map.index(a.map.start()), 1, r, 8, 0});
  }
  std::unordered_map<std::uint64_t, int> dist;
  using E = std::pair<int, std::vector<Local>>;
  std::priority_queue<E, std::vector<E>, std::greater<>> q;
  dist[pack(s0)] = 0;
  q.push({0, s0});
  while (!q.empty()) {
    auto [d, s] = q.top();
    q.pop();
    if (dist[pack(s)] < d) continue;
    int alive = 0;
    for (const Local& l : s) alive += l.done == 0 ? 1 : 0;
    if (alive == 0) return d;
    std::vector<std::vector<Succ>> each;
    bool dead = false;
    for (std::size_t a = 0; a < k; ++a) {
      each.push_back(successors(pr, a, s[a]));
      dead = dead || each.back().empty();  // stranded without battery
    }
    std::vector<std::size_t> pick(k, 0);
    while (!dead) {
      // Pads held during this tick (stays, UAVs landed before), and the landed ones after it.
      std::map<int, int> holds, parked;
      std::vector<Local> n(k);
      for (std::size_t a = 0; a < k; ++a) {
        const Succ& x = each[a][pick[a]];
        n[a] = x.s;
        if (x.hold >= 0) ++holds[x.hold];
        if (x.s.done != 0) ++parked[x.s.cell];
      }
      bool ok = true;
      for (auto [c, h] : holds) ok = ok && h <= pr.pads[static_cast<std::size_t>(c)];
      for (auto [c, h] : parked) ok = ok && h <= pr.pads[static_cast<std::size_t>(c)];
      if (ok) {
        const int nd = d + alive;
        const std::uint64_t key = pack(n);
        auto it = dist.find(key);
        if (it == dist.end() || nd < it->second) {
          dist[key] = nd;
          q.push({nd, n});
        }
      }
      std::size_t a = 0;
      while (a < k && ++pick[a] == each[a].size()) pick[a++] = 0;
      if (a == k) break;
    }
  }
  return -1;
}

/// Random small fleets of `agents` UAVs on a 2 × 7 corridor of free cells in the 20 × 20 grid
/// (the rest no-fly): starts at its left end, destinations at its right end 6 moves away, so
/// that every UAV that starts at the end must recharge (4 moves a charge) at one of the one or
/// two stations between. Returns how many trials made UAVs compete (sum > lower bound).
int compare_with_brute_force(int agents, int trials, std::uint32_t seed) {
  std::mt19937 rng(seed);
  int compared = 0, with_conflicts = 0;
  for (int trial = 0; trial < trials; ++trial) {
    std::vector<Cell> starts{{9, 4}, {10, 4}}, dests{{9, 10}, {10, 10}}, mid;
    for (int r = 9; r < 11; ++r)
      for (int c = 6; c < 9; ++c) mid.push_back({r, c});
    std::shuffle(mid.begin(), mid.end(), rng);
    if (agents > 2) {
      starts.push_back({9 + static_cast<int>(rng() % 2), 5});
      dests.push_back({9 + static_cast<int>(rng() % 2), 9});
    }
    std::shuffle(starts.begin(), starts.end(), rng);
    std::shuffle(dests.begin(), dests.end(), rng);
    std::vector<Cell> block;
    for (int r = 9; r < 11; ++r)
      for (int c = 4; c < 11; ++c) block.push_back({r, c});
    std::vector<Cell> stations{mid[0]};
    if (trial % 3 == 2) stations.push_back(mid[1]);
    const double recharge_s = kTick * (2 + trial % 2);
    FleetProblem p;
    p.tick_s = kTick;
    // Three UAVs hover at half a battery a tick: it keeps the joint state space small.
    p.hover_energy_per_s = agents == 2 ? kHoverPerS : 4.0 * kHoverPerS;
    p.pads.assign(400, 0);
    std::vector<Cell> all_ps = stations;
    for (int a = 0; a < agents; ++a) all_ps.push_back(starts[static_cast<std::size_t>(a)]);
    for (int a = 0; a < agents; ++a) {
      const Cell s = starts[static_cast<std::size_t>(a)];
      const Cell d = dests[static_cast<std::size_t>(a)];
      p.agents.push_back({make_map(20, 20, s, d, all_ps, recharge_s, block), 0.0});
      p.pads[static_cast<std::size_t>(s.row * 20 + s.col)] = 1;
      p.pads[static_cast<std::size_t>(d.row * 20 + d.col)] = 1;
    }
    for (Cell c : stations) p.pads[static_cast<std::size_t>(c.row * 20 + c.col)] = 1;
    const FleetResult r = solve_fleet(p);
    const int oracle = brute_force(p);
    EXPECT_EQ(r.feasible, oracle >= 0) << "trial " << trial << ": " << r.reason;
    if (oracle < 0 || !r.feasible) continue;
    EXPECT_TRUE(r.stats.optimal) << "trial " << trial;
    EXPECT_EQ(r.sum_ticks, oracle) << "trial " << trial;
    EXPECT_FALSE(first_pad_conflict(p, r.paths).found) << "trial " << trial;
    int lb = 0;
    for (int t : r.lower_bound_ticks) lb += t;
    with_conflicts += r.sum_ticks > lb ? 1 : 0;
    ++compared;
  }
  EXPECT_GE(compared, trials / 2);
  return with_conflicts;
}

TEST(CoarseFleet, CbsMatchesBruteForceOnTwoUavsOf20x20) {
  const int with_conflicts = compare_with_brute_force(2, 16, 20261221);
  EXPECT_GE(with_conflicts, 2) << "the instances must make UAVs compete for pads";
}

TEST(CoarseFleet, CorridorWithOneStationAgainstBruteForce) {
  // Both UAVs must recharge at (9, 7) for 3 ticks; A (3 moves away) first, B (4 moves away, its
  // arrival 3 ticks later than alone): alone 9 + 11 = 20, together 9 + 13 = 22.
  std::vector<Cell> block;
  for (int r = 9; r < 11; ++r)
    for (int c = 4; c < 11; ++c) block.push_back({r, c});
  const std::vector<Cell> ps{{9, 7}, {9, 4}, {10, 4}};
  FleetProblem p;
  p.tick_s = kTick;
  p.hover_energy_per_s = kHoverPerS;
  p.pads.assign(400, 0);
  p.agents.push_back({make_map(20, 20, {9, 4}, {9, 10}, ps, 180, block), 0.0});
  p.agents.push_back({make_map(20, 20, {10, 4}, {10, 10}, ps, 180, block), 0.0});
  for (int i : {9 * 20 + 7, 9 * 20 + 4, 10 * 20 + 4, 9 * 20 + 10, 10 * 20 + 10})
    p.pads[static_cast<std::size_t>(i)] = 1;
  const FleetResult r = solve_fleet(p);
  ASSERT_TRUE(r.feasible) << r.reason;
  EXPECT_EQ(r.lower_bound_ticks, (std::vector<int>{9, 11}));
  EXPECT_EQ(r.sum_ticks, 22);
  EXPECT_EQ(brute_force(p), 22);
}

TEST(CoarseFleet, AHoverBetweenTwoHoldsKeepsBothHolds) {
  // A may not wait on its start pad (forbidden at ticks 0–5), so it reaches the station (0,3) at
  // tick 3 with a quarter battery; that pad is forbidden at tick 4. Fullest way on: take the
  // pad at 3, leave it at 4 to hover a tick (an eighth), take it again at 5 and recharge over
  // 5 and 6 (2 ticks), then 3 moves: arrival 10. Hovering from 3 to 5 reaches the same tick
  // with an empty battery. Both holds, [3, 4) and [5, 7), must be in the path (the second once
  // replaced the first, so conflict detection missed the first).
  const FleetProblem p = two_on_a_corridor();
  std::vector<PadConstraint> forbid{{3, 4}};
  for (int t = 0; t < 6; ++t) forbid.push_back({0, t});
  const FleetPath f = plan_fleet_agent(p, 0, forbid);
  ASSERT_TRUE(f.feasible) << f.reason;
  EXPECT_EQ(f.arrival_tick, 10);
  std::vector<std::pair<int, int>> holds;
  for (const FleetStop& s : f.stops)
    if (s.cell == Cell{0, 3}) for_each_hold(s, [&](int a, int b) { holds.emplace_back(a, b); });
  EXPECT_EQ(holds, (std::vector<std::pair<int, int>>{{3, 4}, {5, 7}}));
  // B alone at the pad at tick 3 now overloads it.
  FleetPath b;
  b.feasible = true;
  FleetStop bs;
  bs.cell = {0, 3};
  bs.hold_from = 3;
  bs.hold_to = 4;
  b.stops = {bs};
  const PadConflict c = first_pad_conflict(p, {f, b});
  ASSERT_TRUE(c.found);
  EXPECT_EQ(c.cell, 3);
  EXPECT_EQ(c.tick, 3);
}

TEST(CoarseFleet, ALongOverlapIsResolvedByOneBranching) {
  // Recharges of 6 ticks at the one pad of (0,3): A holds it [3, 9) and B, alone, [4, 10).
  // B after A (B waits 5 ticks on its start pad) is optimal: 12 + 19 = 31. CBS branches on the
  // last tick of the overlap, so "B does not hold the pad at tick 8" moves B's hold past A's at
  // once (per-tick branching needed a node per tick of the overlap).
  FleetProblem p = two_on_a_corridor();
  for (FleetAgent& a : p.agents) a.map.set_recharge_s(360.0);
  const FleetResult r = solve_fleet(p);
  ASSERT_TRUE(r.feasible) << r.reason;
  EXPECT_EQ(r.lower_bound_ticks, (std::vector<int>{12, 14}));
  EXPECT_EQ(r.sum_ticks, 31);
  EXPECT_EQ(brute_force(p), 31);
  EXPECT_TRUE(r.stats.optimal);
  EXPECT_LE(r.stats.cbs_nodes, 3);
  EXPECT_FALSE(first_pad_conflict(p, r.paths).found);
}

TEST(CoarseFleet, ALandedUavsPadIsForbiddenForEverInOneChild) {
  // A lands at (0,3) after 3 moves and keeps its pad for ever; B must recharge there (2 ticks,
  // from tick 4). A waits on its start pad until B has left: A 6 + B 10 = 16. Target reasoning:
  // the child "B never holds (0,3) from tick 5 on" has no schedule, the other lands A at 6.
  const std::vector<Cell> ps{{0, 3}};
  FleetProblem p;
  p.agents.push_back({make_map(2, 7, {0, 0}, {0, 3}, ps, 120.0), 0.0});
  p.agents.push_back({make_map(2, 7, {1, 0}, {1, 6}, ps, 120.0), 0.0});
  p.pads.assign(14, 0);
  for (Cell c : std::vector<Cell>{{0, 3}, {0, 0}, {1, 0}, {1, 6}})
    p.pads[static_cast<std::size_t>(c.row * 7 + c.col)] = 1;
  p.tick_s = kTick;
  p.hover_energy_per_s = kHoverPerS;
  const FleetResult r = solve_fleet(p);
  ASSERT_TRUE(r.feasible) << r.reason;
  EXPECT_EQ(r.lower_bound_ticks, (std::vector<int>{3, 10}));
  EXPECT_EQ(r.paths[0].arrival_tick, 6);
  EXPECT_EQ(r.sum_ticks, 16);
  EXPECT_EQ(brute_force(p), 16);
  EXPECT_TRUE(r.stats.optimal);
  EXPECT_LE(r.stats.cbs_nodes, 2);
  EXPECT_FALSE(first_pad_conflict(p, r.paths).found);
}

// Registered apart with the slow label (tests/coarse/CMakeLists.txt).
TEST(CoarseFleet, CbsMatchesBruteForceOnThreeUavsOf20x20) {
  const int with_conflicts = compare_with_brute_force(3, 4, 7);
  EXPECT_GE(with_conflicts, 1) << "the instances must make UAVs compete for pads";
}

}  // namespace
}  // namespace uavplan::coarse
