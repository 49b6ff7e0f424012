// coarse/q_learning — tabular Q-learning over any coarse::Model (Algorithm 1 of the paper, with
// every choice the paper leaves open as a named parameter), and the two learned coarse methods
// built on it: `paper` (Algorithm 1 as written, state = cell) and `energy` (state = cell ×
// battery, battery-feasible by construction).
//
// External documentation: paper Algorithm 1 and §IV (γ = 0.9, α = 0.1/(0.995 + 0.005·n(s,a)),
// ε = 0.9/t, N = 100 000, deltas = largest |ΔQ| per episode, Fig. 3); SPEC `coarse.method`.
// Measured effect of every parameter: docs/coarse.md.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "coarse/macro_map.hpp"
#include "coarse/mdp.hpp"

namespace uavplan::coarse {

/// How t of ε = ε0/t grows — the paper says "increment t (whatever its unit is)".
enum class EpsilonSchedule : std::uint8_t {
  per_episode,  ///< t = episode + 1 (literal reading: ε < 0.01 after 90 episodes)
  gridworld,    ///< t = 1 + 0.01·(1 + ⌊episode/100⌋), as in the gridworld code Algorithm 1 is
                ///< taken from (ε falls from 0.89 to 0.082 over 100 000 episodes)
  constant,     ///< ε = ε0 throughout
};
const char* to_string(EpsilonSchedule s);

/// Tie-breaking among equal maximal Q values (argmax / max_dict).
enum class TieBreak : std::uint8_t {
  lowest_index,  ///< first of U D L R (Python's max_dict over an ordered dict)
  random,        ///< uniform among the tied actions, from the learner's seeded rng
};
const char* to_string(TieBreak t);

/// Step size.
enum class AlphaRule : std::uint8_t {
  paper,     ///< α = α0 / (0.995 + 0.005·n(s,a)), n = updates of (s,a) so far (Algorithm 1)
  constant,  ///< α = α0
};

/// Convergence detector for the deltas (Fig. 3): the first episode i such that the largest
/// |ΔQ| stays ≤ threshold for `window` consecutive episodes starting at i. Not a stopping rule.
struct ConvergenceParams {
  double threshold{0.01};
  std::int64_t window{1000};
};

/// Generic learner parameters. Defaults are Algorithm 1's (paper §IV) where it gives one.
struct QLearningParams {
  std::int64_t episodes{100000};  ///< N
  double gamma{0.9};              ///< γ
  double alpha{0.1};              ///< α0 (ALPHA)
  AlphaRule alpha_rule{AlphaRule::paper};
  double epsilon{0.9};  ///< ε0 of ε = ε0/t
  EpsilonSchedule epsilon_schedule{EpsilonSchedule::per_episode};
  TieBreak tie_break{TieBreak::lowest_index};
  /// Cap on the moves of one episode (0 = none). An episode that hits it simply ends.
  std::int64_t max_steps_per_episode{100000};
  /// Stop early after this many consecutive episodes whose largest |ΔQ| ≤ quiet_tolerance and
  /// that ended in a terminal state (0 = never stop early; Algorithm 1 runs all N).
  std::int64_t stop_after_quiet_episodes{0};
  double quiet_tolerance{0.0};
  ConvergenceParams convergence;
  std::uint64_t seed{1};
  /// Warm start (re-planning, planner/replan.hpp): Q(s, a) row-major [s·num_actions + a] to
  /// start from instead of model.initial_q, e.g. the table of an earlier solve of the same state
  /// space on a map that has changed since. Empty = cold start. Terminal states stay 0 and masked
  /// actions are ignored. Must hold num_states·num_actions finite values (else
  /// std::invalid_argument).
  std::vector<double> initial_q{};
};

/// What the learner produced.
struct QLearningResult {
  int num_states{0};
  int num_actions{0};
  std::vector<double> q;       ///< row-major [s·num_actions + a]
  std::vector<double> deltas;  ///< largest |ΔQ| per episode (paper "deltas", Fig. 3)
  std::int64_t episodes_run{0};
  std::int64_t updates{0};                          ///< Q updates (= moves) in total
  std::int64_t capped_episodes{0};                  ///< episodes that hit max_steps_per_episode
  std::optional<std::int64_t> convergence_episode;  ///< per ConvergenceParams; none if never

  double q_at(int s, int a) const { return q[static_cast<std::size_t>(s) * num_actions + a]; }
};

/// Runs Algorithm 1 on the model: per episode, s = start, a = argmax Q[s]; until terminal (or the
/// cap): a = random_action(a, ε) (keep a with probability 1 − ε, else uniform over the allowed
/// actions), (s1, r) = step(s, a), a2 = argmax Q[s1] (taken BEFORE the update, as in the
/// pseudocode), Q[s][a] += α·(r + γ·max Q[s1] − Q[s][a]), s = s1, a = a2.
/// Random numbers: std::mt19937_64 seeded with `seed`, read through std::uniform_real_distribution
/// (ε tests) and std::uniform_int_distribution (random actions and ties). A deterministic model
/// (Model::deterministic) is asked once per visited state and the same stream comes from a
/// batched copy of the engine (coarse/detail/mt64.hpp): the results are identical, bit for bit,
/// to those through the virtual interface; only the speed differs (docs/coarse.md).
/// Throws std::invalid_argument for episodes < 0, γ ∉ [0, 1], α0 ∉ (0, 1], ε0 ∉ [0, 1],
/// negative caps/windows, or a model with no states/actions.
QLearningResult q_learning(const Model& model, const QLearningParams& params);

/// Argmax over the allowed actions of state s with lowest-index ties (−1 if none allowed).
int greedy_action(const Model& model, const QLearningResult& q, int s);

/// Greedy rollout from the start (lowest-index ties): the visited states (start first), stopping
/// at a terminal state, when step() ends the episode elsewhere (crashed; that state is not
/// appended), at a repeated state (loop = true; the repeated state is NOT appended), when no
/// action is allowed, or after max_steps moves.
struct Rollout {
  std::vector<int> states;
  std::vector<int> actions;  ///< actions[i] taken in states[i]
  bool terminal{false};
  bool loop{false};
  bool crashed{
      false};  ///< step() ended the episode in a non-terminal state (energy: empty battery)
};
Rollout greedy_rollout(const Model& model, const QLearningResult& q, std::int64_t max_steps);

// ---------------------------------------------------------------------------------------------
// `paper` method

/// Algorithm 1's learner settings with the documented readings of what it leaves open.
inline QLearningParams paper_learning_defaults() {
  QLearningParams p;
  p.epsilon_schedule = EpsilonSchedule::gridworld;
  p.max_steps_per_episode = 10000;
  return p;
}

/// Parameters of the paper method. learning.max_steps_per_episode etc. are documented defaults
/// for what the paper leaves open (docs/coarse.md has the measurements behind them).
struct PaperParams {
  PaperRewards rewards;
  OffGridRule off_grid{OffGridRule::stay_current_reward};
  PaperInit init{PaperInit::target_cell_reward};
  /// Algorithm 1's values, with the gridworld code's t schedule: read literally (t + 1 per
  /// episode) ε < 0.01 after 90 episodes and the greedy agent shuttles between the start's +1 and
  /// a neighbour for ever (measured: every episode hits the cap, the greedy route never reaches
  /// the destination; docs/coarse.md). The 10 000-move cap bounds such episodes.
  QLearningParams learning{paper_learning_defaults()};
};

/// The paper method's answer.
struct PaperResult {
  /// Greedy route from the start, battery tracked in the paper's accounting (the map's per-move
  /// energy, full at every PS). feasible = reaches the destination, no loop, no no-fly cell and
  /// the battery never below min — the learner has no battery in its state, so battery_depleted
  /// can be true; `reason` then says so.
  Route route;
  std::vector<std::string> policy;  ///< Fig. 2 letters, one string per row
  QLearningResult learning;
};

PaperResult plan_paper(const MacroMap& map, const PaperParams& params = {});

// ---------------------------------------------------------------------------------------------
// `energy` method

/// Defaults of the energy learner (docs/coarse.md "energy"): the model is deterministic, so
/// α = 1 (a sample IS the expectation) and γ = 1 (minimum total time; the crash penalty keeps
/// every episode finite); ε = 0 with the admissible heuristic initialisation (optimism drives
/// exploration, LRTA*-style); stop at the first episode that reaches the destination — or crashes
/// — without changing any Q (then its route is optimal in the model).
struct EnergyParams {
  EnergyModelParams model;
  QLearningParams learning{
      .episodes = 20000,
      .gamma = 1.0,
      .alpha = 1.0,
      .alpha_rule = AlphaRule::constant,
      .epsilon = 0.0,
      .epsilon_schedule = EpsilonSchedule::constant,
      .tie_break = TieBreak::lowest_index,
      .max_steps_per_episode = 0,  // 0 → 4·num_states (set by plan_energy)
      .stop_after_quiet_episodes = 1,
      .quiet_tolerance = 0.0,
      .convergence = {},
      .seed = 1,
      .initial_q = {},
  };
  /// Warm start of the energy learner (re-planning): the Q table of an earlier solve on the same
  /// grid with the same battery quantum (set model.quantum to that solve's quantum). Every entry
  /// is capped by this model's own admissible initial value, min(warm, initial_q): where the map
  /// only got worse (moves closed, costs up) the warm table is still an upper bound on Q*, so the
  /// "quiet episode" stop keeps proving optimality; where it got better the learner may keep a
  /// feasible but longer route (docs/replan.md). Empty = cold start.
  std::vector<double> warm_q{};
};

/// The energy method's answer.
struct EnergyResult {
  /// Greedy route re-simulated with the real-valued energies (battery-feasible by construction
  /// when feasible; simulate_route confirms it).
  Route route;
  /// Fig. 2 letters from every cell at full battery.
  std::vector<std::string> policy;
  QLearningResult learning;
  double quantum{0.0};  ///< battery quantum used
  int levels{0};        ///< B
};

EnergyResult plan_energy(const MacroMap& map, const EnergyParams& params = {});

}  // namespace uavplan::coarse
