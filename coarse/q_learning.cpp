// coarse/q_learning — Algorithm 1 over a Model, and the paper / energy methods built on it.
#include "coarse/q_learning.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

#include "coarse/detail/mt64.hpp"

namespace uavplan::coarse {

const char* to_string(EpsilonSchedule s) {
  switch (s) {
    case EpsilonSchedule::per_episode:
      return "per_episode";
    case EpsilonSchedule::gridworld:
      return "gridworld";
    case EpsilonSchedule::constant:
      return "constant";
  }
  return "?";
}

const char* to_string(TieBreak t) {
  switch (t) {
    case TieBreak::lowest_index:
      return "lowest_index";
    case TieBreak::random:
      return "random";
  }
  return "?";
}

namespace {

void check(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("coarse::q_learning: " + what);
}

double epsilon_at(const QLearningParams& p, std::int64_t episode) {
  switch (p.epsilon_schedule) {
    case EpsilonSchedule::per_episode:
      return p.epsilon / static_cast<double>(episode + 1);
    case EpsilonSchedule::gridworld:
      // t = 1.0; every 100 episodes (starting with episode 0): t += 0.01.
      return p.epsilon / (1.0 + 0.01 * static_cast<double>(episode / 100 + 1));
    case EpsilonSchedule::constant:
      return p.epsilon;
  }
  return p.epsilon;
}

/// The learner's random numbers: std::mt19937_64 seeded with QLearningParams::seed, read
/// through std::uniform_real_distribution<double>(0, 1) (ε tests) and
/// std::uniform_int_distribution<int>(0, n − 1) (random actions, random ties).
struct StdDraws {
  explicit StdDraws(std::uint64_t seed) : engine(seed) {}
  void set_epsilon(double eps) { eps_ = eps; }
  /// Algorithm 1's random_action test: one uniform draw u, explore when u < ε.
  bool explore() { return unit01(engine) < eps_; }
  int below(int n) { return std::uniform_int_distribution<int>(0, n - 1)(engine); }
  std::mt19937_64 engine;  ///< also handed to Model::step (stochastic models share the stream)
  std::uniform_real_distribution<double> unit01{0.0, 1.0};
  double eps_{0.0};
};

/// The same numbers, draw for draw (tests/coarse/mt64_test.cpp), from the batched engine — for
/// models whose step() takes no random numbers (Model::deterministic). The mappings are
/// libstdc++'s; with another standard library the learner keeps StdDraws (FastDraws below).
struct BatchDraws {
  explicit BatchDraws(std::uint64_t seed) : engine(seed) {}
  void set_epsilon(double eps) {  // ε > 0 (the learner skips the test for ε = 0)
    if (eps != eps_) last_ = detail::last_word_below(eps_ = eps);
  }
  bool explore() { return engine() <= last_; }  // ⇔ unit_of(word) < ε
  int below(int n) { return detail::below(engine, n); }
  detail::Mt64 engine;
  double eps_{-1.0};
  std::uint64_t last_{0};
};

#if defined(__GLIBCXX__)
using FastDraws = BatchDraws;
#else
using FastDraws = StdDraws;
#endif

/// For lookups that never draw (lowest-index ties).
struct NoDraws {
  int below(int /*n*/) { return 0; }
};

/// What the inner loop asks about a state: its allowed actions (bit a = action a), whether it
/// is terminal, and where a world keeps its transitions.
struct StateInfo {
  std::uint32_t mask{0};
  bool terminal{false};
  std::uint32_t row{0};
};

/// A model as the learner's inner loop sees it, straight through the virtual interface (any
/// model; the only one for stochastic ones).
class VirtualWorld {
 public:
  VirtualWorld(const Model& model, int num_actions) : model_(&model), A_(num_actions) {}
  StateInfo look(int s) const {
    StateInfo i{0, model_->terminal(s)};
    for (int a = 0; a < A_; ++a)
      if (model_->allowed(s, a)) i.mask |= 1u << a;
    return i;
  }
  template <int kA>
  StepResult step(int s, const StateInfo& /*info*/, int a, StdDraws& draws) const {
    return model_->step(s, a, draws.engine);
  }

 private:
  const Model* model_;
  int A_;
};

/// A deterministic model (Model::deterministic) asked once per state, on the state's first
/// visit, and kept in flat arrays: the inner loop then makes no virtual call. The answers are
/// the model's own, so the learner computes exactly what it computes through VirtualWorld.
/// Transitions are stored only for visited states, in visiting order: most of the energy
/// model's states are never visited, and a table of all of them would cost more (allocation and
/// page faults) than its short learning runs take.
class TableWorld {
 public:
  TableWorld(const Model& model, int num_states, int num_actions)
      : model_(&model),
        A_(static_cast<std::size_t>(num_actions)),
        info_(static_cast<std::size_t>(num_states), 0) {}
  StateInfo look(int s) {
    std::uint64_t i = info_[static_cast<std::size_t>(s)];
    if ((i & kKnown) == 0) [[unlikely]]
      i = fill(s);
    return {static_cast<std::uint32_t>(i & 0xffffu), (i & kTerminal) != 0,
            static_cast<std::uint32_t>(i >> 32)};
  }
  /// kA > 0: the number of actions, known at compile time.
  template <int kA, class Draws>
  StepResult step(int /*s*/, const StateInfo& info, int a, Draws& /*draws*/) const {
    const std::size_t A = kA > 0 ? static_cast<std::size_t>(kA) : A_;
    const Next& n = next_[static_cast<std::size_t>(info.row) * A + static_cast<std::size_t>(a)];
    return {n.s1, n.reward, n.done};
  }

 private:
  // Per state: bits 0–15 the allowed actions, then "known" and "terminal"; bits 32–63 the row of
  // its transitions in next_. 64-bit, so it cannot alias the learner's 32-bit update counts.
  static constexpr std::uint64_t kKnown = 1u << 16, kTerminal = 1u << 17;
  struct Next {
    double reward;
    int s1;
    bool done;
  };
  [[gnu::noinline]] std::uint64_t fill(int s) {
    std::uint64_t info = kKnown;
    if (model_->terminal(s)) {
      info |= kTerminal;  // step() is never taken from a terminal state: no row
    } else {
      info |= static_cast<std::uint64_t>(next_.size() / A_) << 32;
      next_.resize(next_.size() + A_);
    }
    Next* row = next_.data() + (info >> 32) * A_;
    for (int a = 0; a < static_cast<int>(A_); ++a) {
      if (!model_->allowed(s, a)) continue;
      info |= 1u << a;
      if ((info & kTerminal) != 0) continue;
      const StepResult st = model_->step(s, a, unused_);
      row[a] = {st.reward, st.s1, st.done};
    }
    info_[static_cast<std::size_t>(s)] = info;
    return info;
  }
  const Model* model_;
  std::size_t A_;
  std::vector<std::uint64_t> info_;
  std::vector<Next> next_;
  std::mt19937_64 unused_{0};  // what step() is handed; deterministic models ignore it
};

/// Argmax over the allowed actions of a row of Q; ties lowest-index or uniformly random. −1 when
/// none is allowed.
struct Greedy {
  int action{-1};
  double value{0.0};
};

template <class Draws>
[[gnu::noinline]] Greedy argmax_any(const double* qs, std::uint32_t mask, int num_actions,
                                    TieBreak tie, Draws& draws) {
  Greedy g;
  int ties = 0;
  for (int a = 0; a < num_actions; ++a) {
    if (((mask >> a) & 1u) == 0) continue;
    const double v = qs[a];
    if (g.action < 0 || v > g.value) {
      g = {a, v};
      ties = 1;
    } else if (tie == TieBreak::random && v == g.value) {
      // Reservoir sampling keeps the choice uniform among the tied actions.
      ++ties;
      if (draws.below(ties) == 0) g.action = a;
    }
  }
  return g;
}

/// The same; kA > 0 is the number of actions, known at compile time: then the usual case (every
/// action allowed, lowest-index ties) is a straight compare chain in the caller's loop and the
/// rest a call.
template <int kA, class Draws>
Greedy argmax(const double* qs, std::uint32_t mask, int num_actions, TieBreak tie, Draws& draws) {
  if (kA > 0 && tie == TieBreak::lowest_index && mask == (1u << kA) - 1u) [[likely]] {
    Greedy g{0, qs[0]};
    for (int a = 1; a < kA; ++a) {
      if (qs[a] > g.value) g = {a, qs[a]};
    }
    return g;
  }
  return argmax_any(qs, mask, kA > 0 ? kA : num_actions, tie, draws);
}

/// Uniform over the allowed actions (the k-th allowed one, k uniform), −1 when none is.
template <class Draws>
[[gnu::noinline]] int random_allowed_any(std::uint32_t mask, int num_actions, Draws& draws) {
  const int n = std::popcount(mask);
  if (n == 0) return -1;
  int k = draws.below(n);
  for (int a = 0; a < num_actions; ++a) {
    if (((mask >> a) & 1u) != 0 && k-- == 0) return a;
  }
  return -1;
}

template <int kA, class Draws>
int random_allowed(std::uint32_t mask, int num_actions, Draws& draws) {
  const int A = kA > 0 ? kA : num_actions;
  if (mask == (1u << A) - 1u) [[likely]]
    return draws.below(A);
  return random_allowed_any(mask, A, draws);
}

/// Algorithm 1's episodes (the loop of q_learning) on res.q, over either view of the model.
/// Compile-time shape: kA > 0 is the number of actions; kPaper = the paper's α rule with
/// lowest-index ties (Algorithm 1 as the paper method runs it), which leaves the inner loop
/// without the branches on them and with registers to spare.
template <int kA, bool kPaper, class Draws, class World>
void run_episodes(World& world, int start, const QLearningParams& p, QLearningResult& res) {
  const int A = kA > 0 ? kA : res.num_actions;
  std::vector<std::uint32_t> count(res.q.size(), 0);  // update_counts_sa
  res.deltas.reserve(static_cast<std::size_t>(p.episodes));
  Draws rng(p.seed);
  const std::int64_t cap = p.max_steps_per_episode > 0 ? p.max_steps_per_episode
                                                       : std::numeric_limits<std::int64_t>::max();
  // Locals, not reads through p: stores to Q could alias p's doubles as far as the compiler knows.
  const bool paper_alpha = kPaper || p.alpha_rule == AlphaRule::paper;
  const double alpha0 = p.alpha, gamma = p.gamma;
  const TieBreak tie = kPaper ? TieBreak::lowest_index : p.tie_break;
  double* const q = res.q.data();
  std::int64_t quiet = 0, updates = 0, capped = 0;
  const StateInfo start_info = world.look(start);

  for (std::int64_t episode = 0; episode < p.episodes; ++episode) {
    // 1. t grows per the schedule; ε = ε0/t.
    const double eps = epsilon_at(p, episode);
    if (eps > 0.0) rng.set_epsilon(eps);
    // 2. s = start; a = argmax Q[s].
    int s = start;
    StateInfo si = start_info;
    int a = argmax<kA>(&q[static_cast<std::size_t>(s) * A], si.mask, A, tie, rng).action;
    double biggest_change = 0.0;
    bool ended = false;
    std::int64_t steps = 0;
    while (!si.terminal && a >= 0) {
      if (steps >= cap) {
        ++capped;
        break;
      }
      // 3. a = random_action(a, ε): keep a with probability 1 − ε, else uniform.
      if (eps > 0.0 && rng.explore()) a = random_allowed<kA>(si.mask, A, rng);
      // 4. r = grid.move(a); s2 = grid.current_state().
      const StepResult st = world.template step<kA>(s, si, a, rng);
      const std::size_t sa = static_cast<std::size_t>(s) * A + static_cast<std::size_t>(a);
      // 5. alpha = ALPHA / (0.995 + update_counts_sa[s][a]·0.005); update_counts_sa[s][a] += 1.
      const double alpha =
          paper_alpha ? alpha0 / (0.995 + 0.005 * static_cast<double>(count[sa])) : alpha0;
      ++count[sa];
      // 6. a2, max_q_s2a2 = max_dict(Q[s2]) — before the update, as in the pseudocode.
      const StateInfo s1i = world.look(st.s1);
      Greedy next{-1, 0.0};
      if (!st.done)
        next = argmax<kA>(&q[static_cast<std::size_t>(st.s1) * A], s1i.mask, A, tie, rng);
      const double max_q_s1 = (st.done || next.action < 0) ? 0.0 : next.value;
      // 7. Q[s][a] += α·(r + γ·max Q[s2] − Q[s][a]); biggest_change = max(|ΔQ|).
      const double old_q = q[sa];
      q[sa] += alpha * (st.reward + gamma * max_q_s1 - q[sa]);
      biggest_change = std::max(biggest_change, std::abs(q[sa] - old_q));
      ++steps;
      s = st.s1;
      si = s1i;
      a = next.action;
      if (st.done) {
        ended = true;
        break;
      }
    }
    updates += steps;
    if (si.terminal) ended = true;
    // 8. deltas.append(biggest_change).
    res.deltas.push_back(biggest_change);
    res.episodes_run = episode + 1;
    if (p.stop_after_quiet_episodes > 0) {
      quiet = (ended && biggest_change <= p.quiet_tolerance) ? quiet + 1 : 0;
      if (quiet >= p.stop_after_quiet_episodes) break;
    }
  }
  res.updates = updates;
  res.capped_episodes = capped;
}

template <class Draws, class World>
void run_episodes(World& world, int start, const QLearningParams& p, QLearningResult& res) {
  // The coarse models' move set (U D L R) gets the compile-time width.
  if (res.num_actions != kNumMoves)
    run_episodes<0, false, Draws>(world, start, p, res);
  else if (p.alpha_rule == AlphaRule::paper && p.tie_break == TieBreak::lowest_index)
    run_episodes<kNumMoves, true, Draws>(world, start, p, res);
  else
    run_episodes<kNumMoves, false, Draws>(world, start, p, res);
}

}  // namespace

QLearningResult q_learning(const Model& model, const QLearningParams& p) {
  check(p.episodes >= 0, "episodes must be ≥ 0");
  check(p.gamma >= 0.0 && p.gamma <= 1.0, "gamma must be in [0, 1]");
  check(p.alpha > 0.0 && p.alpha <= 1.0, "alpha must be in (0, 1]");
  check(p.epsilon >= 0.0 && p.epsilon <= 1.0, "epsilon must be in [0, 1]");
  check(p.max_steps_per_episode >= 0 && p.stop_after_quiet_episodes >= 0, "caps must be ≥ 0");
  check(p.quiet_tolerance >= 0.0, "quiet_tolerance must be ≥ 0");
  check(p.convergence.window >= 1 && p.convergence.threshold >= 0.0,
        "convergence window ≥ 1, threshold ≥ 0");
  const int S = model.num_states();
  const int A = model.num_actions();
  check(S > 0 && A > 0 && A <= 16, "model needs ≥ 1 state and 1–16 actions");
  const int start = model.start_state();
  check(start >= 0 && start < S, "start state out of range");

  QLearningResult res;
  res.num_states = S;
  res.num_actions = A;
  const auto SA = static_cast<std::size_t>(S) * static_cast<std::size_t>(A);
  res.q.assign(SA, 0.0);
  for (int s = 0; s < S && p.initial_q.empty(); ++s) {
    if (model.terminal(s)) continue;  // terminal Q ≡ 0: "the value of the terminal state is 0"
    for (int a = 0; a < A; ++a) {
      if (model.allowed(s, a)) res.q[static_cast<std::size_t>(s) * A + a] = model.initial_q(s, a);
    }
  }
  if (!p.initial_q.empty()) {  // warm start: the given table instead of the model's values
    check(p.initial_q.size() == SA, "initial_q must hold num_states·num_actions values");
    for (int s = 0; s < S; ++s) {
      if (model.terminal(s)) continue;
      for (int a = 0; a < A; ++a) {
        const std::size_t sa = static_cast<std::size_t>(s) * A + a;
        if (!model.allowed(s, a)) continue;
        check(std::isfinite(p.initial_q[sa]), "initial_q must be finite");
        res.q[sa] = p.initial_q[sa];
      }
    }
  }
  if (model.deterministic()) {
    TableWorld world(model, S, A);
    run_episodes<FastDraws>(world, start, p, res);
  } else {
    VirtualWorld world(model, A);
    run_episodes<StdDraws>(world, start, p, res);
  }

  // Convergence (Fig. 3): the earliest i with deltas[i … i+window) all ≤ threshold.
  const auto n = static_cast<std::int64_t>(res.deltas.size());
  std::int64_t run = 0;
  for (std::int64_t i = 0; i < n; ++i) {
    run = res.deltas[static_cast<std::size_t>(i)] <= p.convergence.threshold ? run + 1 : 0;
    if (run >= p.convergence.window) {
      res.convergence_episode = i - run + 1;
      break;
    }
  }
  if (!res.convergence_episode && n < p.episodes && run > 0 && p.stop_after_quiet_episodes > 0) {
    res.convergence_episode = n - run;  // stopped early while quiet: converged at the quiet run
  }
  return res;
}

int greedy_action(const Model& model, const QLearningResult& q, int s) {
  NoDraws unused;
  return argmax<0>(&q.q[static_cast<std::size_t>(s) * q.num_actions],
                   VirtualWorld(model, q.num_actions).look(s).mask, q.num_actions,
                   TieBreak::lowest_index, unused)
      .action;
}

Rollout greedy_rollout(const Model& model, const QLearningResult& q, std::int64_t max_steps) {
  Rollout r;
  std::mt19937_64 rng(0);
  std::vector<std::uint8_t> seen(static_cast<std::size_t>(model.num_states()), 0);
  int s = model.start_state();
  r.states.push_back(s);
  seen[static_cast<std::size_t>(s)] = 1;
  for (std::int64_t i = 0; i < max_steps; ++i) {
    if (model.terminal(s)) {
      r.terminal = true;
      break;
    }
    const int a = greedy_action(model, q, s);
    if (a < 0) break;
    const StepResult st = model.step(s, a, rng);
    r.actions.push_back(a);
    if (st.done && !model.terminal(st.s1)) {
      r.crashed = true;
      break;
    }
    if (seen[static_cast<std::size_t>(st.s1)] != 0) {
      r.loop = true;
      break;
    }
    seen[static_cast<std::size_t>(st.s1)] = 1;
    r.states.push_back(st.s1);
    s = st.s1;
  }
  if (model.terminal(s)) r.terminal = true;
  return r;
}

// ---------------------------------------------------------------------------------------------
// paper

namespace {

std::vector<std::string> letters(const MacroMap& map, const std::function<char(Cell)>& letter) {
  std::vector<std::string> out(static_cast<std::size_t>(map.rows()),
                               std::string(static_cast<std::size_t>(map.cols()), '.'));
  for (int r = 0; r < map.rows(); ++r) {
    for (int c = 0; c < map.cols(); ++c) {
      const Cell cell{r, c};
      char ch;
      if (cell == map.destination())
        ch = '*';
      else if (map.is_no_fly(cell))
        ch = 'X';
      else
        ch = letter(cell);
      out[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)] = ch;
    }
  }
  return out;
}
}  // namespace

PaperResult plan_paper(const MacroMap& map, const PaperParams& params) {
  const PaperMdp mdp(map, params.rewards, params.off_grid, params.init);
  PaperResult res;
  res.learning = q_learning(mdp, params.learning);
  const Rollout ro = greedy_rollout(mdp, res.learning, 4LL * map.num_cells());
  std::vector<Cell> cells;
  cells.reserve(ro.states.size());
  for (int s : ro.states) cells.push_back(map.cell(s));
  res.route = simulate_route(map, cells);
  res.route.loop = ro.loop;
  if (ro.loop && !ro.terminal) {
    const Cell next = map.cell(ro.states.back());
    std::string reason =
        "the greedy policy loops: from " + to_string(next) + " it returns to a cell it has visited";
    if (res.route.battery_depleted) reason += "; " + res.route.reason;
    res.route.reason = reason;
    res.route.feasible = false;
  }
  if (res.route.feasible == false && res.route.reason.empty()) res.route.reason = "no route";
  res.policy = letters(map, [&](Cell c) {
    const int a = greedy_action(mdp, res.learning, map.index(c));
    return a < 0 ? '-' : to_letter(static_cast<Move>(a));
  });
  return res;
}

// ---------------------------------------------------------------------------------------------
// energy

EnergyResult plan_energy(const MacroMap& map, const EnergyParams& params) {
  const EnergyMdp mdp(map, params.model);
  QLearningParams lp = params.learning;
  if (lp.max_steps_per_episode == 0) lp.max_steps_per_episode = 4LL * mdp.num_states();
  EnergyResult res;
  res.quantum = mdp.quantum();
  res.levels = mdp.full();
  // The model's own backward bound proves "no route" without learning (every episode would end
  // in a crash and LRTA* would have to raise the values of the whole state space to the penalty).
  if (!mdp.can_finish(mdp.start_state())) lp.episodes = 0;
  if (!params.warm_q.empty()) {
    const std::size_t SA =
        static_cast<std::size_t>(mdp.num_states()) * static_cast<std::size_t>(mdp.num_actions());
    if (params.warm_q.size() != SA) {
      throw std::invalid_argument(
          "coarse::plan_energy: warm_q must hold num_states·num_actions values (same grid and "
          "battery quantum as the solve it comes from)");
    }
    lp.initial_q.assign(SA, 0.0);
    for (int s = 0; s < mdp.num_states(); ++s) {
      if (mdp.terminal(s)) continue;
      for (int a = 0; a < mdp.num_actions(); ++a) {
        if (!mdp.allowed(s, a)) continue;
        const std::size_t sa =
            static_cast<std::size_t>(s) * static_cast<std::size_t>(mdp.num_actions()) +
            static_cast<std::size_t>(a);
        // Capped by the admissible initial value: never less informed than a cold start.
        lp.initial_q[sa] = std::min(params.warm_q[sa], mdp.initial_q(s, a));
      }
    }
  }
  res.learning = q_learning(mdp, lp);
  const Rollout ro = greedy_rollout(mdp, res.learning, 4LL * mdp.num_states());
  // States → cells; a recharge action keeps the cell and marks it.
  std::vector<Cell> cells;
  std::vector<bool> recharge;
  for (std::size_t i = 0; i < ro.states.size(); ++i) {
    const Cell c = mdp.cell_of(ro.states[i]);
    if (!cells.empty() && cells.back() == c) {
      recharge.back() = true;  // (c, b) → (c, B): the recharge action
      continue;
    }
    cells.push_back(c);
    recharge.push_back(false);
  }
  if (params.model.start) {
    // Re-planning from a mid-flight state: the model's start battery (in quanta) was rounded
    // down, the accounting uses the real one.
    res.route = map.recharge_s() > 0.0
                    ? simulate_route_from(map, cells, params.model.start->battery, recharge)
                    : simulate_route_from(map, cells, params.model.start->battery);
  } else {
    res.route =
        map.recharge_s() > 0.0 ? simulate_route(map, cells, recharge) : simulate_route(map, cells);
  }
  res.route.loop = ro.loop;
  if (!ro.terminal) {
    res.route.feasible = false;
    const Cell last = cells.empty() ? map.start() : cells.back();
    if (res.learning.episodes_run == 0) {
      res.route.reason =
          "no battery-feasible route from the start in the energy model (battery quantum " +
          std::to_string(mdp.quantum()) + "): found by its backward bound, no learning needed";
    } else if (ro.crashed) {
      res.route.reason =
          "the energy learner found no battery-feasible route (its best policy runs the battery "
          "empty after " +
          to_string(last) + ")";
    } else if (ro.loop) {
      res.route.reason =
          "the energy learner found no route (its greedy policy loops at " + to_string(last) + ")";
    } else {
      res.route.reason = "the energy learner found no route (stuck at " + to_string(last) + ")";
    }
  }
  res.policy = letters(map, [&](Cell c) {
    const int a = greedy_action(mdp, res.learning, mdp.state(c, mdp.full()));
    return (a < 0 || a >= kNumMoves) ? '-' : to_letter(static_cast<Move>(a));
  });
  return res;
}

}  // namespace uavplan::coarse
