#include "python/coarse_env.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "coarse/exact.hpp"
#include "coarse/q_learning.hpp"
#include "geometry/grid.hpp"
#include "planner/coarse_adapter.hpp"

namespace uavplan::python {

namespace {

// The rng the coarse models take; their transitions are deterministic and never read it.
std::mt19937_64& unused_rng() {
  thread_local std::mt19937_64 rng(0);
  return rng;
}

}  // namespace

CoarseEnv::CoarseEnv(const mission::Mission& m, EnvMode mode, std::int64_t max_episode_steps)
    : mode_(mode), map_(std::make_unique<coarse::MacroMap>(planner::coarse_only_map(m))) {
  if (max_episode_steps < 0) {
    throw std::invalid_argument("CoarseEnv: max_episode_steps must be >= 0 (0 = default)");
  }
  // The same check as the coarse-only planner's: such a mission has no coarse route at all.
  const std::vector<std::uint8_t> uncovered = planner::uncovered_cells(m);
  for (const geometry::MacroCell& c : {m.start, m.destination}) {
    if (uncovered[geometry::macro_index(m.grid, c)]) {
      throw std::invalid_argument("CoarseEnv: cell " + geometry::to_string(c) + " (" +
                                  (c == m.start ? "start" : "destination") +
                                  ") has no covered voxel at any altitude");
    }
  }
  energy_ = std::make_unique<coarse::EnergyMdp>(*map_);
  if (mode_ == EnvMode::paper) {
    const mission::CoarseRewards& r = m.coarse.rewards;
    paper_ = std::make_unique<coarse::PaperMdp>(
        *map_, coarse::PaperRewards{r.power_station, r.regular, r.destination, r.no_fly});
  }
  max_steps_ = max_episode_steps > 0      ? max_episode_steps
               : mode_ == EnvMode::energy ? 4 * static_cast<std::int64_t>(energy_->num_states())
                                          : coarse::paper_learning_defaults().max_steps_per_episode;
  oracle_.assign(static_cast<std::size_t>(energy_->num_states()), -2);
  reset();
}

int CoarseEnv::num_actions() const {
  return mode_ == EnvMode::energy && map_->recharge_s() > 0.0 ? coarse::kNumMoves + 1
                                                              : coarse::kNumMoves;
}

EnvObservation CoarseEnv::reset() {
  state_ = energy_->start_state();
  steps_ = 0;
  done_ = false;
  depleted_ = false;
  return observation();
}

EnvObservation CoarseEnv::observation() const { return obs_of(state_); }

EnvObservation CoarseEnv::obs_of(int s) const {
  const coarse::Cell c = energy_->cell_of(s);
  return {c.row, c.col, energy_->battery_of(s)};
}

int CoarseEnv::index_of(const EnvObservation& o) const {
  if (!map_->contains({o.row, o.col}) || o.battery < 0 || o.battery > energy_->full()) {
    throw std::invalid_argument("CoarseEnv: observation (" + std::to_string(o.row) + ", " +
                                std::to_string(o.col) + ", " + std::to_string(o.battery) +
                                ") is outside the observation space");
  }
  return energy_->state({o.row, o.col}, o.battery);
}

double CoarseEnv::battery_fraction(const EnvObservation& o) const {
  index_of(o);
  return 1.0 - (energy_->full() - o.battery) * energy_->quantum();
}

bool CoarseEnv::allowed(const EnvObservation& o, int action) const {
  const int s = index_of(o);
  if (action < 0 || action >= num_actions()) return false;
  if (mode_ == EnvMode::paper) return paper_->allowed(map_->index({o.row, o.col}), action);
  return !energy_->terminal(s) && energy_->allowed(s, action);
}

EnvStep CoarseEnv::step(int action) {
  if (action < 0 || action >= num_actions()) {
    throw std::invalid_argument("CoarseEnv.step: action " + std::to_string(action) +
                                " is outside [0, " + std::to_string(num_actions()) + ")");
  }
  if (done_) throw std::logic_error("CoarseEnv.step: the episode is over; call reset()");
  EnvStep out;
  const coarse::Cell c = energy_->cell_of(state_);
  if (mode_ == EnvMode::energy) {
    if (!energy_->allowed(state_, action)) {
      // A masked action: the constraint the model never lets its learner break.
      out.reward = -energy_->empty_penalty_s();
      out.terminated = out.crashed = out.invalid_action = true;
    } else {
      const coarse::StepResult r = energy_->step(state_, action, unused_rng());
      out.reward = r.reward;
      out.reached_destination = energy_->terminal(r.s1);
      out.terminated = r.done;
      out.crashed = r.done && !out.reached_destination;
      state_ = r.s1;
    }
  } else {
    const coarse::StepResult r = paper_->step(map_->index(c), action, unused_rng());
    const coarse::Cell c1 = map_->cell(r.s1);
    int b1 = energy_->battery_of(state_);
    if (!(c1 == c)) {
      // The paper's accounting: a move costs its quanta; full again at every power station.
      const int k = energy_->quanta(c, static_cast<coarse::Move>(action));
      depleted_ = depleted_ || k > b1;
      b1 = map_->is_power_station(c1) ? energy_->full() : std::max(0, b1 - k);
    }
    out.reward = r.reward;
    out.terminated = out.reached_destination = r.done;
    state_ = energy_->state(c1, b1);
  }
  out.battery_depleted = depleted_;
  ++steps_;
  out.truncated = !out.terminated && steps_ >= max_steps_;
  done_ = out.terminated || out.truncated;
  out.obs = observation();
  return out;
}

std::optional<int> CoarseEnv::optimal_action(const EnvObservation& o) const {
  const int s = index_of(o);
  int& cached = oracle_[static_cast<std::size_t>(s)];
  if (cached == -2) {
    cached = -1;
    const coarse::Cell c{o.row, o.col};
    if (!(c == map_->destination()) && !map_->is_no_fly(c)) {
      const coarse::Route r =
          coarse::solve_exact_from(*map_, {c, std::clamp(battery_fraction(o), 0.0, 1.0)});
      if (r.feasible && r.steps.size() >= 2) {
        if (num_actions() > kRecharge && r.steps.front().recharge) {
          cached = kRecharge;
        } else {
          const coarse::Cell n = r.steps[1].cell;
          for (coarse::Move m : coarse::kAllMoves) {
            if (coarse::neighbour(c, m) == n) cached = static_cast<int>(m);
          }
        }
      }
    }
  }
  if (cached < 0) return std::nullopt;
  return cached;
}

}  // namespace uavplan::python
