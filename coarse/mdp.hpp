// coarse/mdp — the coarse MDPs as one small model interface shared by the learners (AI-Toolbox
// style: model apart from algorithm): the paper's formulation (state = cell, shaped rewards,
// Algorithm 1) and the energy-aware one (state = cell × quantised battery, reward = −time).
//
// External documentation: paper §IV and Algorithm 1 (rewards PS +1, regular −0.1, destination
// +1000, no-fly −30; Q initialised to the rewards); SPEC `coarse.method` paper | energy.
// Units: rewards of the paper model are the paper's unitless values; rewards of the energy model
// are −seconds. Battery in full batteries.
#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "coarse/macro_map.hpp"

namespace uavplan::coarse {

/// One transition: next state, reward, whether the episode ended there.
struct StepResult {
  int s1{0};
  double reward{0.0};
  bool done{false};
};

/// What a tabular learner needs to know about a model. States and actions are dense integers.
/// Implementations must be deterministic given the rng (the coarse ones ignore it: their
/// transitions are deterministic; the rng is there for stochastic test worlds).
class Model {
 public:
  virtual ~Model() = default;
  virtual int num_states() const = 0;
  virtual int num_actions() const = 0;
  /// Where every episode starts.
  virtual int start_state() const = 0;
  /// Terminal states have Q ≡ 0 and are never updated.
  virtual bool terminal(int s) const = 0;
  /// Masked actions are never chosen, neither greedily nor at random. Every non-terminal state
  /// reachable from the start must allow at least one action.
  virtual bool allowed(int s, int a) const = 0;
  /// Initial Q(s, a) (Algorithm 1: "Q[s, a] with initial values equal to rewards").
  virtual double initial_q(int s, int a) const = 0;
  /// Takes action a in state s. Precondition: allowed(s, a) and !terminal(s).
  virtual StepResult step(int s, int a, std::mt19937_64& rng) const = 0;
  /// True when step() depends on (s, a) only — it ignores the rng and has no side effects — and
  /// terminal() / allowed() never change: the learner may then ask each state once and keep the
  /// answers in flat arrays (what its inner loop costs otherwise is mostly these virtual calls).
  virtual bool deterministic() const { return false; }
};

/// Rewards of Algorithm 1 (paper §IV; SPEC mission `coarse.rewards`). Received on ENTERING a cell.
struct PaperRewards {
  double power_station{1.0};  ///< start included
  double regular{-0.1};
  double destination{1000.0};
  double no_fly{-30.0};
};

/// What a move that leaves the grid (or a move the planner closed) does in the paper model —
/// the paper does not say.
enum class OffGridRule : std::uint8_t {
  /// Stay in place and receive the current cell's reward again: what the gridworld code the
  /// pseudocode comes from does (grid.move() ignores the action and returns the reward of the
  /// cell the agent is in). At a power station this pays +1 per bump.
  stay_current_reward,
  /// Stay in place and receive the regular-cell reward (−0.1): a wasted step.
  stay_regular_reward,
  /// The action does not exist there (masked, like the gridworld's `actions` dict).
  forbidden,
};
const char* to_string(OffGridRule r);

/// How Q is initialised — Algorithm 1 says "equal to rewards at each corresponding cell or state
/// and obtain the initial action of each state with the movement to the neighbouring cell that
/// contains the maximum reward", which only makes sense if Q(s, a) is the reward of the cell a
/// leads to (target_cell_reward, the default).
enum class PaperInit : std::uint8_t { target_cell_reward, own_cell_reward, zero };
const char* to_string(PaperInit i);

/// The paper's model: state = cell index, actions U D L R, reward of the entered cell, episode
/// over at the destination. Entering a no-fly cell is allowed with its penalty (Algorithm 1).
class PaperMdp final : public Model {
 public:
  PaperMdp(const MacroMap& map, const PaperRewards& rewards = {},
           OffGridRule off_grid = OffGridRule::stay_current_reward,
           PaperInit init = PaperInit::target_cell_reward);
  int num_states() const override { return map_->num_cells(); }
  int num_actions() const override { return kNumMoves; }
  int start_state() const override { return map_->index(map_->start()); }
  bool terminal(int s) const override { return s == map_->index(map_->destination()); }
  bool allowed(int s, int a) const override;
  double initial_q(int s, int a) const override;
  StepResult step(int s, int a, std::mt19937_64& rng) const override;
  bool deterministic() const override { return true; }
  /// Reward for entering cell c.
  double reward(Cell c) const;
  const MacroMap& map() const { return *map_; }

 private:
  const MacroMap* map_;
  PaperRewards rewards_;
  OffGridRule off_grid_;
  PaperInit init_;
};

/// How the energy learner's Q starts.
enum class EnergyInit : std::uint8_t {
  /// Q(s, a) = −(time of a + battery-free shortest time from the next cell to the destination)
  /// when the next state can still finish (battery ≥ its backward-search need in quanta), else
  /// −(time of a + crash penalty); a crash is −penalty exactly. Both are upper bounds on Q*
  /// (optimistic, admissible): greedy Q-learning then behaves like LRTA*/RTDP and an episode
  /// without any Q change proves its route optimal. Default.
  heuristic,
  /// Q ≡ 0: optimistic too (all rewards are negative) but uninformed; needs many more episodes.
  zero,
};
const char* to_string(EnergyInit i);

/// Parameters of the energy model.
struct EnergyModelParams {
  /// Battery quantum in full batteries; state battery b ∈ {0 … B} counts quanta above
  /// min_battery, B = floor((1 − min_battery)/quantum). A move costs ceil(energy/quantum) quanta
  /// (rounded UP, within kBatteryTol), so a route feasible in the model is feasible with the real
  /// energies. 0 = auto: the common move energy when all open moves cost the same energy
  /// (exact, 1 quantum a move), else min move energy / 8 (limits the over-estimate to ≤ 1/8 of
  /// the cheapest move).
  double quantum{0.0};
  /// Reward of a move the battery cannot pay for (the episode ends: crash), in −seconds.
  /// 0 = auto: num_states · (max move time + recharge_s) + 1 s, more than any route costs, so
  /// the optimal policy never prefers crashing to a feasible route.
  double empty_penalty_s{0.0};
  EnergyInit init{EnergyInit::heuristic};
  /// Where episodes start (re-planning, planner/replan.hpp): a cell other than the map's start,
  /// with its battery on leaving it. Empty = the map's start, full (paper eq. 5). The start
  /// battery is rounded DOWN to quanta above min_battery (conservative); at a power station with
  /// recharge_s = 0 the battery is full (the free recharge happens on the spot).
  std::optional<StartState> start{};
};

/// The energy-aware model: state = (cell, battery quanta). Actions 0–3 = U D L R; action 4 =
/// "recharge here" (only at a power station below full, only when recharge_s > 0; with
/// recharge_s = 0 the battery is refilled on arrival at every power station for free).
/// Reward = −time of the move (−recharge_s for a recharge); no-fly cells and closed moves are
/// masked; a move that needs more quanta than are left ends the episode with −empty_penalty_s.
class EnergyMdp final : public Model {
 public:
  static constexpr int kRecharge = 4;
  /// Throws std::invalid_argument when quantum < 0 or not finite, it gives more than 2^20
  /// battery levels, cells × levels exceeds 2^27 states, the start cell lies outside the grid or
  /// the start battery ∉ [0, 1]. (B = 0 is allowed: every move
  /// crashes.) Keeps a pointer to `map`: the map must outlive the model.
  explicit EnergyMdp(const MacroMap& map, const EnergyModelParams& params = {});
  int num_states() const override { return map_->num_cells() * (levels_ + 1); }
  int num_actions() const override { return kNumMoves + 1; }
  int start_state() const override { return start_; }
  bool terminal(int s) const override;
  bool allowed(int s, int a) const override;
  double initial_q(int s, int a) const override;
  StepResult step(int s, int a, std::mt19937_64& rng) const override;
  bool deterministic() const override { return true; }

  int state(Cell c, int battery) const { return map_->index(c) * (levels_ + 1) + battery; }
  Cell cell_of(int s) const { return map_->cell(s / (levels_ + 1)); }
  int battery_of(int s) const { return s % (levels_ + 1); }
  int full() const { return levels_; }         ///< B
  double quantum() const { return quantum_; }  ///< full batteries per quantum
  int quanta(Cell from, Move m) const;         ///< ceil(energy/quantum) of an in-grid move
  double empty_penalty_s() const { return penalty_s_; }
  /// True when (cell, battery) can reach the destination in this model (exact, from a backward
  /// search in quanta). Used for the admissible initialisation and by plan_energy to answer
  /// "no route" without learning when the start itself cannot.
  bool can_finish(int s) const;
  const MacroMap& map() const { return *map_; }

 private:
  const MacroMap* map_;
  EnergyModelParams params_;
  double quantum_{0.0};
  int levels_{0};
  double penalty_s_{0.0};
  int start_{0};
  std::vector<int> quanta_;          ///< per (cell, move)
  std::vector<double> heuristic_s_;  ///< battery-free shortest time to the destination per cell
  std::vector<double> need_;         ///< quanta needed on leaving a cell (detail::battery_need)
};

/// Battery-free shortest time (s) from every cell to the destination over open moves avoiding
/// no-fly cells (Dijkstra on the reverse graph); +inf where the destination cannot be reached.
std::vector<double> time_to_destination_s(const MacroMap& map);

}  // namespace uavplan::coarse
