// python/coarse_env — the coarse MDP of a mission as a step-by-step environment (issue #15: the
// Python module's uavplan.CoarseEnv, Gymnasium-style), with the exact solver as its oracle.
//
// The map is the one `uavplan plan --coarse-only` plans on (planner::coarse_only_map: SPEC's
// accounting, each macro move costs cell_m/(speed·endurance) of a battery), so the optimum of
// this environment is the coarse-only exact plan's, and any agent trained on it can be scored
// against optimal_action. Nothing is re-implemented: transitions and rewards are the coarse
// layer's models (coarse::EnergyMdp, coarse::PaperMdp), the oracle is coarse::solve_exact_from.
//
// Modes (docs/python.md has the full table):
//  * energy: state (cell, battery quanta) of coarse::EnergyMdp; actions U D L R, plus recharge
//    when recharge_s > 0; reward −seconds of the move (−recharge_s for a recharge); a move the
//    battery cannot pay for ends the episode with −empty_penalty_s (the crash). An action the
//    model masks (off the grid, into a no-fly cell, recharge where there is no station or at
//    full battery) is a crash too: the agent learns the constraint, the oracle never does it.
//  * paper: Algorithm 1's coarse::PaperMdp (state = cell, reward of the entered cell, no-fly
//    cells may be entered with their penalty, off-grid moves stay with the current cell's
//    reward); actions U D L R. The observation still carries the battery in the paper's
//    accounting (full at every power station, as the paper learner's route accounting), and
//    battery_depleted says when a move needed more than was left; it does not end the episode.
// Observations are (row, col, battery quanta above min_battery); episodes end at the destination
// (terminated), on a crash (terminated, energy only) or after max_episode_steps (truncated).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "coarse/macro_map.hpp"
#include "coarse/mdp.hpp"
#include "mission/mission.hpp"

namespace uavplan::python {

enum class EnvMode { energy, paper };

/// What the agent sees: a macro cell and the battery in quanta above min_battery (0 … B).
struct EnvObservation {
  int row{0};
  int col{0};
  int battery{0};
  friend bool operator==(const EnvObservation&, const EnvObservation&) = default;
};

/// One step's outcome (Gymnasium's (obs, reward, terminated, truncated, info)).
struct EnvStep {
  EnvObservation obs;
  double reward{0.0};
  bool terminated{false};
  bool truncated{false};
  bool reached_destination{false};
  bool crashed{false};           ///< energy mode: empty battery or a masked action
  bool invalid_action{false};    ///< the action was masked in that state (energy: a crash)
  bool battery_depleted{false};  ///< paper mode: a move needed more battery than was left
};

class CoarseEnv {
 public:
  static constexpr int kRecharge = coarse::EnergyMdp::kRecharge;

  /// Throws std::invalid_argument when the start or destination has no covered voxel (the
  /// coarse-only plan is infeasible before any search) or max_episode_steps < 0.
  /// max_episode_steps 0 = default: 4 · states (energy, the learner's cap) or 10 000 (paper).
  CoarseEnv(const mission::Mission& m, EnvMode mode, std::int64_t max_episode_steps = 0);
  CoarseEnv(const CoarseEnv&) = delete;  // the models point into map_
  CoarseEnv& operator=(const CoarseEnv&) = delete;

  EnvMode mode() const { return mode_; }
  int num_actions() const;  ///< 5 in energy mode with recharge_s > 0, else 4
  int rows() const { return map_->rows(); }
  int cols() const { return map_->cols(); }
  int battery_levels() const { return energy_->full() + 1; }  ///< B + 1
  double quantum() const { return energy_->quantum(); }       ///< full batteries per quantum
  double empty_penalty_s() const { return energy_->empty_penalty_s(); }
  std::int64_t max_episode_steps() const { return max_steps_; }
  const coarse::MacroMap& map() const { return *map_; }

  /// The start, full battery; clears the step count.
  EnvObservation reset();
  /// The current observation.
  EnvObservation observation() const;
  /// Takes an action. Throws std::invalid_argument for an action outside [0, num_actions) and
  /// std::logic_error when the episode is over (call reset()).
  EnvStep step(int action);
  bool done() const { return done_; }
  std::int64_t steps() const { return steps_; }

  /// True when the model allows the action in that state (energy: never a crash by masking;
  /// paper: every action is allowed). Throws std::invalid_argument for an observation outside
  /// the spaces.
  bool allowed(const EnvObservation& o, int action) const;
  /// The battery (full batteries) an observation stands for: 1 − (B − b) · quantum, the level
  /// reached from a full battery after B − b quanta.
  double battery_fraction(const EnvObservation& o) const;
  /// The exact solver's action from that state (coarse::solve_exact_from on the same map):
  /// the recharge action when its optimal route recharges here first (energy mode,
  /// recharge_s > 0), else the move toward its second cell. std::nullopt at the destination, in
  /// a no-fly cell (paper mode may enter one) and where no battery-feasible route exists. Cached
  /// per state.
  std::optional<int> optimal_action(const EnvObservation& o) const;

 private:
  int index_of(const EnvObservation& o) const;  ///< energy-model state; throws outside
  EnvObservation obs_of(int energy_state) const;

  EnvMode mode_;
  std::unique_ptr<coarse::MacroMap> map_;
  std::unique_ptr<coarse::EnergyMdp> energy_;  ///< states, quanta, battery accounting
  std::unique_ptr<coarse::PaperMdp> paper_;    ///< paper mode's transitions and rewards
  std::int64_t max_steps_{0};
  int state_{0};  ///< energy-model state index (cell, battery)
  std::int64_t steps_{0};
  bool done_{false};
  bool depleted_{false};
  mutable std::vector<int> oracle_;  ///< per state: −2 unknown, −1 none, else the action
};

}  // namespace uavplan::python
