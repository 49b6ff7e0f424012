// coarse/q_learning — Algorithm 1 over a Model, and the paper / energy methods built on it.
#include "coarse/q_learning.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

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

/// Argmax over allowed actions; ties lowest-index or uniformly random. -1 when none allowed.
struct Greedy {
  int action{-1};
  double value{0.0};
};

Greedy argmax(const Model& model, const double* qs, int s, int num_actions, TieBreak tie,
              std::mt19937_64& rng) {
  Greedy g;
  int ties = 0;
  for (int a = 0; a < num_actions; ++a) {
    if (!model.allowed(s, a)) continue;
    const double v = qs[a];
    if (g.action < 0 || v > g.value) {
      g = {a, v};
      ties = 1;
    } else if (v == g.value && tie == TieBreak::random) {
      // Reservoir sampling keeps the choice uniform among the tied actions.
      ++ties;
      if (std::uniform_int_distribution<int>(0, ties - 1)(rng) == 0) g.action = a;
    }
  }
  return g;
}

int random_allowed(const Model& model, int s, int num_actions, std::mt19937_64& rng) {
  int allowed[16];
  int n = 0;
  for (int a = 0; a < num_actions && n < 16; ++a) {
    if (model.allowed(s, a)) allowed[n++] = a;
  }
  if (n == 0) return -1;
  return allowed[std::uniform_int_distribution<int>(0, n - 1)(rng)];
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
  std::vector<std::uint32_t> count(SA, 0);  // update_counts_sa
  res.deltas.reserve(static_cast<std::size_t>(p.episodes));
  std::mt19937_64 rng(p.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::int64_t quiet = 0;

  for (std::int64_t episode = 0; episode < p.episodes; ++episode) {
    // 1. t grows per the schedule; ε = ε0/t.
    const double eps = epsilon_at(p, episode);
    // 2. s = start; a = argmax Q[s].
    int s = start;
    int a = argmax(model, &res.q[static_cast<std::size_t>(s) * A], s, A, p.tie_break, rng).action;
    double biggest_change = 0.0;
    bool ended = false;
    std::int64_t steps = 0;
    while (!model.terminal(s) && a >= 0) {
      if (p.max_steps_per_episode > 0 && steps >= p.max_steps_per_episode) {
        ++res.capped_episodes;
        break;
      }
      // 3. a = random_action(a, ε): keep a with probability 1 − ε, else uniform.
      if (eps > 0.0 && unit(rng) < eps) a = random_allowed(model, s, A, rng);
      // 4. r = grid.move(a); s2 = grid.current_state().
      const StepResult st = model.step(s, a, rng);
      const std::size_t sa = static_cast<std::size_t>(s) * A + a;
      // 5. alpha = ALPHA / (0.995 + update_counts_sa[s][a]·0.005); update_counts_sa[s][a] += 1.
      const double alpha = p.alpha_rule == AlphaRule::paper
                               ? p.alpha / (0.995 + 0.005 * static_cast<double>(count[sa]))
                               : p.alpha;
      ++count[sa];
      // 6. a2, max_q_s2a2 = max_dict(Q[s2]) — before the update, as in the pseudocode.
      Greedy next{-1, 0.0};
      if (!st.done)
        next =
            argmax(model, &res.q[static_cast<std::size_t>(st.s1) * A], st.s1, A, p.tie_break, rng);
      const double max_q_s1 = (st.done || next.action < 0) ? 0.0 : next.value;
      // 7. Q[s][a] += α·(r + γ·max Q[s2] − Q[s][a]); biggest_change = max(|ΔQ|).
      const double old_q = res.q[sa];
      res.q[sa] += alpha * (st.reward + p.gamma * max_q_s1 - res.q[sa]);
      biggest_change = std::max(biggest_change, std::abs(res.q[sa] - old_q));
      ++res.updates;
      ++steps;
      s = st.s1;
      a = next.action;
      if (st.done) {
        ended = true;
        break;
      }
    }
    if (model.terminal(s)) ended = true;
    // 8. deltas.append(biggest_change).
    res.deltas.push_back(biggest_change);
    res.episodes_run = episode + 1;
    if (p.stop_after_quiet_episodes > 0) {
      quiet = (ended && biggest_change <= p.quiet_tolerance) ? quiet + 1 : 0;
      if (quiet >= p.stop_after_quiet_episodes) break;
    }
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
  std::mt19937_64 unused(0);
  return argmax(model, &q.q[static_cast<std::size_t>(s) * q.num_actions], s, q.num_actions,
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
