// Q-learning: hand-computed updates (Algorithm 1 on a 1 × 3 grid), the cliff world (Sutton &
// Barto Example 6.6, 3 × 12), determinism, the ε schedules, the paper and energy methods.
#include "coarse/q_learning.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <ostream>
#include <string>
#include <vector>

#include "coarse/exact.hpp"
#include "coarse/sweep.hpp"
#include "tests/coarse/fixtures.hpp"

namespace uavplan::coarse {
namespace {

using ::testing::HasSubstr;

// 1 × 3 "S.D", rewards of Algorithm 1, off-grid moves forbidden (so S has only R; the middle
// cell has L and R), ε = 0, Q initialised to the rewards of the target cells:
//   Q(S,R) = −0.1, Q(M,L) = +1 (the start is a PS), Q(M,R) = +1000.
// Episode 1: α = 0.1/0.995; Q(S,R) = −0.1 + α(−0.1 + 0.9·1000 + 0.1) = 90.35226130653266;
//            Q(M,R) = 1000 + α(1000 + 0 − 1000) = 1000 (terminal: no bootstrap).
// Episode 2: α = 0.1/(0.995 + 0.005) = 0.1;
//            Q(S,R) = 90.35226130653266 + 0.1·(−0.1 + 900 − 90.35226130653266) = 171.3070351758794.
TEST(QLearning, HandComputedUpdates) {
  const MacroMap map = parse_ascii_map("S.D\n");
  const PaperMdp mdp(map, {}, OffGridRule::forbidden, PaperInit::target_cell_reward);
  EXPECT_DOUBLE_EQ(mdp.initial_q(0, static_cast<int>(Move::R)), -0.1);
  EXPECT_DOUBLE_EQ(mdp.initial_q(1, static_cast<int>(Move::L)), 1.0);
  EXPECT_DOUBLE_EQ(mdp.initial_q(1, static_cast<int>(Move::R)), 1000.0);
  EXPECT_FALSE(mdp.allowed(0, static_cast<int>(Move::L)));
  QLearningParams p;
  p.epsilon = 0.0;
  p.episodes = 1;
  const auto r1 = q_learning(mdp, p);
  const int R = static_cast<int>(Move::R);
  EXPECT_NEAR(r1.q_at(0, R), 90.35226130653266, 1e-12);
  EXPECT_NEAR(r1.q_at(1, R), 1000.0, 1e-12);
  ASSERT_EQ(r1.deltas.size(), 1u);
  EXPECT_NEAR(r1.deltas[0], 90.45226130653266, 1e-12);
  EXPECT_EQ(r1.updates, 2);
  p.episodes = 2;
  const auto r2 = q_learning(mdp, p);
  EXPECT_NEAR(r2.q_at(0, R), 171.3070351758794, 1e-10);
  EXPECT_NEAR(r2.deltas[1], 171.3070351758794 - 90.35226130653266, 1e-10);
}

TEST(QLearning, OffGridStayPaysTheCurrentCell) {
  // The gridworld reading: a move off the grid stays and pays the current cell's reward, so at
  // the start (a PS) it pays +1; Q is initialised with that reward too.
  const MacroMap map = parse_ascii_map("S.D\n");
  const PaperMdp stay(map);
  std::mt19937_64 rng(1);
  const StepResult st = stay.step(0, static_cast<int>(Move::L), rng);
  EXPECT_EQ(st.s1, 0);
  EXPECT_DOUBLE_EQ(st.reward, 1.0);
  EXPECT_DOUBLE_EQ(stay.initial_q(0, static_cast<int>(Move::U)), 1.0);
  const PaperMdp regular(map, {}, OffGridRule::stay_regular_reward);
  EXPECT_DOUBLE_EQ(regular.step(0, static_cast<int>(Move::L), rng).reward, -0.1);
}

/// Sutton & Barto's cliff world (Example 6.6) with `rows` rows and 12 columns: start bottom-left,
/// goal bottom-right, the cells between them a cliff (−100, back to the start); −1 a move;
/// off-grid moves stay.
class Cliff final : public Model {
 public:
  explicit Cliff(int rows) : rows_(rows) {}
  int num_states() const override { return rows_ * 12; }
  int num_actions() const override { return 4; }
  int start_state() const override { return (rows_ - 1) * 12; }
  bool terminal(int s) const override { return s == rows_ * 12 - 1; }
  bool allowed(int, int) const override { return true; }
  double initial_q(int, int) const override { return 0.0; }
  StepResult step(int s, int a, std::mt19937_64&) const override {
    int r = s / 12, c = s % 12;
    const Cell n = neighbour({r, c}, static_cast<Move>(a));
    if (n.row >= 0 && n.row < rows_ && n.col >= 0 && n.col < 12) {
      r = n.row;
      c = n.col;
    }
    if (r == rows_ - 1 && c > 0 && c < 11) return {start_state(), -100.0, false};
    const int s1 = r * 12 + c;
    return {s1, -1.0, terminal(s1)};
  }

 private:
  int rows_;
};

TEST(QLearning, CliffWorldLearnsTheEdgePath) {
  // Q-learning (off-policy) learns the optimal path along the cliff edge: up, 11 × right, down —
  // 13 moves, return −13 (Sutton & Barto Fig. 6.4), even while exploring with ε = 0.1.
  const Cliff cliff(3);
  QLearningParams p;
  p.episodes = 3000;
  p.gamma = 1.0;
  p.alpha = 0.5;
  p.alpha_rule = AlphaRule::constant;
  p.epsilon = 0.1;
  p.epsilon_schedule = EpsilonSchedule::constant;
  p.tie_break = TieBreak::random;
  p.seed = 7;
  const auto res = q_learning(cliff, p);
  const Rollout ro = greedy_rollout(cliff, res, 100);
  ASSERT_TRUE(ro.terminal);
  EXPECT_EQ(ro.states.size(), 14u);  // 13 moves
  for (std::size_t i = 1; i + 1 < ro.states.size(); ++i)
    EXPECT_EQ(ro.states[i] / 12, 1) << i;  // the edge row
  const int up = static_cast<int>(Move::U);
  EXPECT_NEAR(res.q_at(cliff.start_state(), up), -13.0, 1e-6);
}

TEST(QLearning, SameSeedSameResult) {
  const MacroMap map = testing::fixture("fig2.txt");
  PaperParams p;
  p.learning.episodes = 3000;
  p.learning.tie_break = TieBreak::random;
  p.learning.seed = 11;
  const PaperResult a = plan_paper(map, p);
  const PaperResult b = plan_paper(map, p);
  EXPECT_EQ(a.learning.q, b.learning.q);
  EXPECT_EQ(a.learning.deltas, b.learning.deltas);
  EXPECT_EQ(a.policy, b.policy);
  p.learning.seed = 12;
  const PaperResult c = plan_paper(map, p);
  EXPECT_NE(a.learning.deltas, c.learning.deltas);
}

/// FNV-1a over the bit patterns of the values (byte order independent): pins a whole table.
std::uint64_t bits_hash(const std::vector<double>& v) {
  std::uint64_t h = 1469598103934665603ull;
  for (double d : v) {
    std::uint64_t b;
    std::memcpy(&b, &d, sizeof b);
    for (int i = 0; i < 8; ++i) {
      h ^= (b >> (8 * i)) & 0xffu;
      h *= 1099511628211ull;
    }
  }
  return h;
}

struct GoldenCase {
  const char* name;
  TieBreak tie;
  OffGridRule off_grid;
  EpsilonSchedule schedule;
  std::int64_t episodes, cap;
  std::uint64_t seed;
  // What the learner produced for this seed (recorded from the implementation of Algorithm 1
  // before its inner loop was tabulated; any change to the order of random draws, the α/ε
  // arithmetic or the update changes them).
  std::int64_t updates, capped, convergence;
  std::uint64_t q_hash, deltas_hash;
  double q_start_down, delta0;
  friend void PrintTo(const GoldenCase& g, std::ostream* os) { *os << g.name; }
};

class PaperLearnerGolden : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(PaperLearnerGolden, BitIdenticalForTheSeed) {
  const GoldenCase& g = GetParam();
  const MacroMap map = testing::fixture("fig2.txt");
  PaperParams p;
  p.off_grid = g.off_grid;
  p.learning.tie_break = g.tie;
  p.learning.epsilon_schedule = g.schedule;
  p.learning.episodes = g.episodes;
  p.learning.max_steps_per_episode = g.cap;
  p.learning.seed = g.seed;
  p.learning.convergence = {1.0, 20};
  const PaperResult r = plan_paper(map, p);
  const QLearningResult& l = r.learning;
  EXPECT_EQ(l.updates, g.updates);
  EXPECT_EQ(l.capped_episodes, g.capped);
  EXPECT_EQ(l.convergence_episode.value_or(-1), g.convergence);
  ASSERT_EQ(l.deltas.size(), static_cast<std::size_t>(g.episodes));
  EXPECT_EQ(l.q_at(map.index(map.start()), static_cast<int>(Move::D)), g.q_start_down);
  EXPECT_EQ(l.deltas[0], g.delta0);
  EXPECT_EQ(bits_hash(l.q), g.q_hash);
  EXPECT_EQ(bits_hash(l.deltas), g.deltas_hash);
}

INSTANTIATE_TEST_SUITE_P(
    Fig2, PaperLearnerGolden,
    ::testing::Values(GoldenCase{"defaults", TieBreak::lowest_index,
                                 OffGridRule::stay_current_reward, EpsilonSchedule::gridworld, 5000,
                                 10000, 1, 741144, 0, 2948, 0xfb4a5a033cc4aeabull,
                                 0x2d3bc693ab69f7b5ull, 63.991892781541125, 90.452261306532662},
                      GoldenCase{"random_ties", TieBreak::random, OffGridRule::stay_current_reward,
                                 EpsilonSchedule::gridworld, 5000, 10000, 7, 729888, 0, 2786,
                                 0x953b3e0cae451285ull, 0x2a894dae7954edb5ull, 63.83251058837844,
                                 90.452261306532662},
                      GoldenCase{"forbidden", TieBreak::lowest_index, OffGridRule::forbidden,
                                 EpsilonSchedule::gridworld, 5000, 10000, 3, 761864, 0, 3099,
                                 0xbae76a971426a108ull, 0x5c0ffad456adc685ull, 63.501669120862637,
                                 90.452261306532662},
                      GoldenCase{"per_episode_capped", TieBreak::lowest_index,
                                 OffGridRule::stay_current_reward, EpsilonSchedule::per_episode,
                                 200, 500, 1, 100000, 200, 0, 0x4f05b45e55a0a62eull,
                                 0xde481bc93de0fe8aull, 4.2103066191803968, 0.096737664827106204}),
    [](const ::testing::TestParamInfo<GoldenCase>& i) { return std::string(i.param.name); });

/// A model seen only through the virtual interface: forwards to another model but does not
/// declare itself deterministic, so the learner takes its general path (every call through the
/// Model interface, the standard library's engine and distributions) instead of the tabulated
/// one with the batched engine.
class Opaque final : public Model {
 public:
  explicit Opaque(const Model& m) : m_(&m) {}
  int num_states() const override { return m_->num_states(); }
  int num_actions() const override { return m_->num_actions(); }
  int start_state() const override { return m_->start_state(); }
  bool terminal(int s) const override { return m_->terminal(s); }
  bool allowed(int s, int a) const override { return m_->allowed(s, a); }
  double initial_q(int s, int a) const override { return m_->initial_q(s, a); }
  StepResult step(int s, int a, std::mt19937_64& rng) const override { return m_->step(s, a, rng); }

 private:
  const Model* m_;
};

void expect_same_learning(const QLearningResult& a, const QLearningResult& b) {
  EXPECT_EQ(a.q, b.q);
  EXPECT_EQ(a.deltas, b.deltas);
  EXPECT_EQ(a.updates, b.updates);
  EXPECT_EQ(a.capped_episodes, b.capped_episodes);
  EXPECT_EQ(a.episodes_run, b.episodes_run);
  EXPECT_EQ(a.convergence_episode, b.convergence_episode);
}

TEST(QLearning, TabulatedPathEqualsTheGeneralOne) {
  // Every reading of the paper model (off-grid rules incl. masked actions, tie-breaking,
  // schedules, α rules, caps, a warm start), and the energy model with both initialisations.
  const MacroMap map = testing::fixture("fig2.txt");
  for (OffGridRule og :
       {OffGridRule::stay_current_reward, OffGridRule::stay_regular_reward, OffGridRule::forbidden})
    for (TieBreak tie : {TieBreak::lowest_index, TieBreak::random})
      for (EpsilonSchedule sched :
           {EpsilonSchedule::gridworld, EpsilonSchedule::per_episode, EpsilonSchedule::constant})
        for (AlphaRule alpha : {AlphaRule::paper, AlphaRule::constant}) {
          const PaperMdp mdp(map, {}, og);
          ASSERT_TRUE(mdp.deterministic());
          QLearningParams p = paper_learning_defaults();
          p.episodes = 400;
          p.max_steps_per_episode = 300;
          p.tie_break = tie;
          p.epsilon_schedule = sched;
          p.epsilon = sched == EpsilonSchedule::constant ? 0.2 : 0.9;
          p.alpha_rule = alpha;
          p.seed = 5;
          SCOPED_TRACE(std::string(to_string(og)) + " " + to_string(tie) + " " + to_string(sched) +
                       (alpha == AlphaRule::paper ? " paper" : " constant"));
          const QLearningResult fast = q_learning(mdp, p);
          expect_same_learning(fast, q_learning(Opaque(mdp), p));
          p.initial_q = fast.q;  // warm start from the table just learned
          p.seed = 6;
          expect_same_learning(q_learning(mdp, p), q_learning(Opaque(mdp), p));
        }
  for (EnergyInit init : {EnergyInit::heuristic, EnergyInit::zero}) {
    EnergyModelParams mp;
    mp.init = init;
    const EnergyMdp mdp(map, mp);
    ASSERT_TRUE(mdp.deterministic());
    QLearningParams p = EnergyParams{}.learning;
    p.max_steps_per_episode = 4LL * mdp.num_states();
    SCOPED_TRACE(to_string(init));
    const QLearningResult fast = q_learning(mdp, p);
    EXPECT_GT(fast.updates, 0);
    expect_same_learning(fast, q_learning(Opaque(mdp), p));
  }
}

/// One state; every action ends the episode with reward 0; action 0 starts far ahead, so every
/// other action taken is an exploratory one. step() counts them.
class Bandit final : public Model {
 public:
  int num_states() const override { return 2; }
  int num_actions() const override { return 4; }
  int start_state() const override { return 0; }
  bool terminal(int s) const override { return s == 1; }
  bool allowed(int, int) const override { return true; }
  double initial_q(int, int a) const override { return a == 0 ? 1e9 : 0.0; }
  StepResult step(int, int a, std::mt19937_64&) const override {
    if (a != 0) ++explored;
    return {1, 0.0, true};
  }
  mutable int explored{0};
};

TEST(QLearning, EpsilonSchedulesAsDocumented) {
  // per_episode: ε = 0.9/(i+1): over 1000 episodes E[explored] = ¾·Σ 0.9/(i+1) ≈ 5.0.
  // gridworld: ε = 0.9/(1 + 0.01·(1 + ⌊i/100⌋)) ∈ [0.818, 0.891]: E[explored] ≈ ¾·1000·0.85 ≈ 640.
  QLearningParams p;
  p.episodes = 1000;
  Bandit a;
  (void)q_learning(a, p);
  EXPECT_LT(a.explored, 20);
  p.epsilon_schedule = EpsilonSchedule::gridworld;
  Bandit b;
  (void)q_learning(b, p);
  EXPECT_GT(b.explored, 580);
  EXPECT_LT(b.explored, 700);
  EXPECT_THROW((void)q_learning(b,
                                [] {
                                  QLearningParams q;
                                  q.gamma = 1.5;
                                  return q;
                                }()),
               std::invalid_argument);
  EXPECT_THROW((void)q_learning(b,
                                [] {
                                  QLearningParams q;
                                  q.episodes = -1;
                                  return q;
                                }()),
               std::invalid_argument);
}

TEST(QLearning, ConvergenceEpisodeDefinition) {
  // 1 × 3 grid, ε = 0: deltas shrink geometrically; the convergence episode is the first whose
  // delta and the next window−1 deltas are all ≤ threshold.
  const MacroMap map = parse_ascii_map("S.D\n");
  const PaperMdp mdp(map, {}, OffGridRule::forbidden);
  QLearningParams p;
  p.epsilon = 0.0;
  p.episodes = 400;
  p.convergence = {1.0, 10};
  const auto r = q_learning(mdp, p);
  ASSERT_TRUE(r.convergence_episode.has_value());
  const auto i = static_cast<std::size_t>(*r.convergence_episode);
  for (std::size_t j = i; j < i + 10; ++j) EXPECT_LE(r.deltas[j], 1.0);
  ASSERT_GT(i, 0u);
  EXPECT_GT(r.deltas[i - 1], 1.0);
}

TEST(PaperMethod, ShortCorridorReachesTheDestination) {
  const MacroMap map = parse_ascii_map("S....D\n......\n");
  PaperParams p;
  p.learning.episodes = 2000;
  const PaperResult r = plan_paper(map, p);
  ASSERT_TRUE(r.route.feasible) << r.route.reason;
  EXPECT_EQ(r.route.moves(), 5);
  EXPECT_NEAR(r.route.min_battery, 0.5, 1e-12);
  ASSERT_EQ(r.policy.size(), 2u);
  EXPECT_EQ(r.policy[0], "RRRRR*");
  EXPECT_EQ(r.learning.episodes_run, 2000);
}

TEST(PaperMethod, CrossesANoFlyCellWhenThatIsTheOnlyWay) {
  // Reward shaping is not a constraint: −30 is small against +1000 (paper §V).
  const MacroMap map = parse_ascii_map("S.X.D\n");
  PaperParams p;
  p.learning.episodes = 2000;
  const PaperResult r = plan_paper(map, p);
  EXPECT_TRUE(r.route.reached_destination);
  EXPECT_EQ(r.route.no_fly_crossed, 1);
  EXPECT_FALSE(r.route.feasible);
  EXPECT_THAT(r.route.reason, HasSubstr("no-fly"));
  EXPECT_EQ(r.policy[0][2], 'X');
  EXPECT_FALSE(solve_exact(map).feasible);
}

TEST(PaperMethod, LiteralScheduleLoopsAtTheStart) {
  // Read literally (t + 1 per episode), ε < 0.01 after 90 episodes and the greedy agent keeps
  // re-entering the start's PS (+1): the greedy route never reaches the destination.
  const MacroMap map = testing::fixture("fig2.txt");
  PaperParams p;
  p.learning.episodes = 300;
  p.learning.max_steps_per_episode = 2000;
  p.learning.epsilon_schedule = EpsilonSchedule::per_episode;
  const PaperResult r = plan_paper(map, p);
  EXPECT_FALSE(r.route.reached_destination);
  EXPECT_TRUE(r.route.loop);
  EXPECT_GT(r.learning.capped_episodes, 200);
}

struct EnergyCase {
  const char* fixture;
  double recharge_s;
  double time_s;
  int recharges;
  double min_battery;
};

class EnergyEqualsExact : public ::testing::TestWithParam<EnergyCase> {};

TEST_P(EnergyEqualsExact, OnFixtures) {
  const EnergyCase& c = GetParam();
  MacroMap map = testing::fixture(c.fixture);
  map.set_recharge_s(c.recharge_s);
  const Route exact = solve_exact(map);
  const EnergyResult e = plan_energy(map);
  ASSERT_TRUE(exact.feasible) << exact.reason;
  ASSERT_TRUE(e.route.feasible) << e.route.reason;
  EXPECT_NEAR(exact.time_s, c.time_s, 1e-9);
  EXPECT_NEAR(e.route.time_s, c.time_s, 1e-9);
  EXPECT_EQ(e.route.recharges, c.recharges);
  EXPECT_EQ(exact.recharges, c.recharges);
  EXPECT_NEAR(e.route.min_battery, c.min_battery, 1e-9);
  EXPECT_NEAR(exact.min_battery, c.min_battery, 1e-9);
  // Battery-feasible by construction: re-simulating the cells with the real energies agrees.
  std::vector<Cell> cells;
  std::vector<bool> flags;
  for (const auto& s : e.route.steps) {
    cells.push_back(s.cell);
    flags.push_back(s.recharge);
  }
  const Route again = simulate_route(map, cells, flags);
  EXPECT_TRUE(again.feasible) << again.reason;
  EXPECT_NEAR(again.time_s, c.time_s, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Fixtures, EnergyEqualsExact,
                         ::testing::Values(EnergyCase{"corridor.txt", 0.0, 660.0, 1, 0.4},
                                           EnergyCase{"corridor.txt", 300.0, 960.0, 1, 0.4},
                                           EnergyCase{"detour.txt", 0.0, 960.0, 1, 0.2},
                                           EnergyCase{"forced_recharge.txt", 0.0, 720.0, 1, 0.4},
                                           EnergyCase{"forced_recharge.txt", 120.0, 840.0, 1, 0.4},
                                           EnergyCase{"optional_recharge.txt", 0.0, 420.0, 1, 0.6},
                                           EnergyCase{"optional_recharge.txt", 120.0, 420.0, 0,
                                                      0.3}),
                         [](const ::testing::TestParamInfo<EnergyCase>& pinfo) {
                           std::string name = pinfo.param.fixture;
                           name = name.substr(0, name.find('.')) + "_recharge" +
                                  std::to_string(static_cast<int>(pinfo.param.recharge_s)) + "s";
                           return name;
                         });

TEST(EnergyMethod, Fig2MatchesExact) {
  const MacroMap map = testing::fixture("fig2.txt");
  const Route exact = solve_exact(map);
  const EnergyResult e = plan_energy(map);
  ASSERT_TRUE(e.route.feasible) << e.route.reason;
  EXPECT_NEAR(e.route.time_s, exact.time_s, 1e-9);
  EXPECT_EQ(e.levels, 10);
  EXPECT_NEAR(e.quantum, 0.1, 1e-12);
  EXPECT_LT(e.learning.episodes_run, EnergyParams{}.learning.episodes);  // stopped when quiet
}

TEST(EnergyMethod, NoRouteIsAStatusWithAReason) {
  for (const char* name : {"walled.txt", "gap.txt"}) {
    const EnergyResult e = plan_energy(testing::fixture(name));
    EXPECT_FALSE(e.route.feasible) << name;
    EXPECT_THAT(e.route.reason, HasSubstr("no battery-feasible route")) << name;
  }
}

TEST(EnergyMethod, QuantisationRoundsUp) {
  // 13.333 m/s: a move costs 0.100002 of a battery. Uniform costs → quantum = that energy,
  // B = floor(1/0.100002) = 9 moves a charge (SPEC note), so a 10-move corridor is infeasible.
  const UniformCosts slow{800.0, 13.333, 600.0};
  const MacroMap map = parse_ascii_map("S.........D\n", slow);
  const EnergyMdp mdp(map);
  EXPECT_EQ(mdp.full(), 9);
  EXPECT_FALSE(plan_energy(map).route.feasible);
  EXPECT_FALSE(solve_exact(map).feasible);
  // Non-uniform energies: a quantum of 1/8 of the cheapest move, costs rounded up.
  MacroMap m2 = parse_ascii_map("S..D\n");
  m2.set_energy({0, 0}, Move::R, 0.13);
  const EnergyMdp mdp2(m2);
  EXPECT_NEAR(mdp2.quantum(), 0.1 / 8.0, 1e-15);
  EXPECT_EQ(mdp2.quanta({0, 0}, Move::R), 11);  // 0.13/0.0125 = 10.4 → 11
  EXPECT_EQ(mdp2.quanta({0, 1}, Move::R), 8);
}

}  // namespace
}  // namespace uavplan::coarse

namespace uavplan::coarse {
namespace {

TEST(EnergyMethod, RefinedEnergiesStayFeasibleAndNeverBeatExact) {
  // Real-valued per-move energies in [0.05, 0.15] (as the fine level would supply): the model
  // rounds them up to quanta of min/8, so a route it reports is feasible with the real values
  // (re-simulated) and never faster than the exact optimum; it may miss routes that only fit
  // within the rounding slack.
  int exact_feasible = 0, energy_feasible = 0, equal = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    RandomMissionParams p;
    p.rows = p.cols = 10;
    p.power_stations = 6;
    p.no_fly_fraction = 0.1;
    MacroMap map = random_mission(p, seed);
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> e(0.05, 0.15);
    for (int i = 0; i < map.num_cells(); ++i) {
      for (Move m : kAllMoves) {
        if (map.open(map.cell(i), m)) map.set_energy(map.cell(i), m, e(rng));
      }
    }
    const Route exact = solve_exact(map);
    const EnergyResult r = plan_energy(map);
    exact_feasible += exact.feasible;
    if (!r.route.feasible) continue;
    ++energy_feasible;
    ASSERT_TRUE(exact.feasible) << "seed " << seed;
    std::vector<Cell> cells;
    for (const auto& s : r.route.steps) cells.push_back(s.cell);
    const Route again = simulate_route(map, cells);
    EXPECT_TRUE(again.feasible) << "seed " << seed << ": " << again.reason;
    EXPECT_GE(r.route.time_s, exact.time_s - 1e-9) << "seed " << seed;
    equal += std::abs(r.route.time_s - exact.time_s) < 1e-9;
  }
  std::printf("[refined energies] exact feasible %d, energy feasible %d, equal to the optimum %d\n",
              exact_feasible, energy_feasible, equal);
  EXPECT_GT(energy_feasible, 5);
}

}  // namespace
}  // namespace uavplan::coarse
