// coarse/mdp — the paper model (Algorithm 1) and the energy-aware model over a MacroMap.
#include "coarse/mdp.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>

#include "coarse/detail/need.hpp"

namespace uavplan::coarse {

namespace {
using detail::opposite;
Move move_of(int a) { return static_cast<Move>(a); }
}  // namespace

const char* to_string(OffGridRule r) {
  switch (r) {
    case OffGridRule::stay_current_reward:
      return "stay_current_reward";
    case OffGridRule::stay_regular_reward:
      return "stay_regular_reward";
    case OffGridRule::forbidden:
      return "forbidden";
  }
  return "?";
}

const char* to_string(PaperInit i) {
  switch (i) {
    case PaperInit::target_cell_reward:
      return "target_cell_reward";
    case PaperInit::own_cell_reward:
      return "own_cell_reward";
    case PaperInit::zero:
      return "zero";
  }
  return "?";
}

const char* to_string(EnergyInit i) {
  switch (i) {
    case EnergyInit::heuristic:
      return "heuristic";
    case EnergyInit::zero:
      return "zero";
  }
  return "?";
}

// ---------------------------------------------------------------------------------------------
// Paper model

PaperMdp::PaperMdp(const MacroMap& map, const PaperRewards& rewards, OffGridRule off_grid,
                   PaperInit init)
    : map_(&map), rewards_(rewards), off_grid_(off_grid), init_(init) {
  for (double r : {rewards.power_station, rewards.regular, rewards.destination, rewards.no_fly}) {
    if (!std::isfinite(r)) throw std::invalid_argument("coarse::PaperMdp: rewards must be finite");
  }
}

double PaperMdp::reward(Cell c) const {
  switch (map_->kind(c)) {
    case CellKind::regular:
      return rewards_.regular;
    case CellKind::power_station:
      return rewards_.power_station;
    case CellKind::no_fly:
      return rewards_.no_fly;
    case CellKind::destination:
      return rewards_.destination;
  }
  return 0.0;
}

bool PaperMdp::allowed(int s, int a) const {
  if (off_grid_ != OffGridRule::forbidden) return true;
  return map_->open(map_->cell(s), move_of(a));
}

StepResult PaperMdp::step(int s, int a, std::mt19937_64& /*rng*/) const {
  const Cell c = map_->cell(s);
  const Move m = move_of(a);
  if (map_->open(c, m)) {
    const Cell c1 = neighbour(c, m);
    return {map_->index(c1), reward(c1), c1 == map_->destination()};
  }
  // Off the grid (or closed by the planner): the gridworld's move() leaves the agent in place.
  const double r = off_grid_ == OffGridRule::stay_regular_reward ? rewards_.regular : reward(c);
  return {s, r, false};
}

double PaperMdp::initial_q(int s, int a) const {
  if (terminal(s)) return 0.0;
  const Cell c = map_->cell(s);
  switch (init_) {
    case PaperInit::zero:
      return 0.0;
    case PaperInit::own_cell_reward:
      return reward(c);
    case PaperInit::target_cell_reward: {
      const Move m = move_of(a);
      if (map_->open(c, m)) return reward(neighbour(c, m));
      return off_grid_ == OffGridRule::stay_regular_reward ? rewards_.regular : reward(c);
    }
  }
  return 0.0;
}

// ---------------------------------------------------------------------------------------------
// Battery-free shortest time (reverse Dijkstra) — the energy learner's admissible heuristic.

std::vector<double> time_to_destination_s(const MacroMap& map) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> dist(static_cast<std::size_t>(map.num_cells()), inf);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
  const int d = map.index(map.destination());
  dist[static_cast<std::size_t>(d)] = 0.0;
  heap.push({0.0, d});
  while (!heap.empty()) {
    const auto [du, u] = heap.top();
    heap.pop();
    if (du > dist[static_cast<std::size_t>(u)]) continue;
    const Cell cu = map.cell(u);
    for (Move m : kAllMoves) {
      const Cell cv = neighbour(cu, m);  // predecessor candidate v, edge v → u is opposite(m)
      if (!map.contains(cv) || map.is_no_fly(cv) || cv == map.destination()) continue;
      const Move back = opposite(m);
      if (!map.open(cv, back)) continue;
      const double nd = du + map.time_s(cv, back);
      const int v = map.index(cv);
      if (nd < dist[static_cast<std::size_t>(v)]) {
        dist[static_cast<std::size_t>(v)] = nd;
        heap.push({nd, v});
      }
    }
  }
  return dist;
}

// ---------------------------------------------------------------------------------------------
// Energy model

EnergyMdp::EnergyMdp(const MacroMap& map, const EnergyModelParams& params)
    : map_(&map), params_(params) {
  if (!(params.quantum >= 0.0) || !std::isfinite(params.quantum)) {
    throw std::invalid_argument("coarse::EnergyMdp: quantum must be finite and ≥ 0 (0 = auto)");
  }
  if (!(params.empty_penalty_s >= 0.0) || !std::isfinite(params.empty_penalty_s)) {
    throw std::invalid_argument(
        "coarse::EnergyMdp: empty_penalty_s must be finite and ≥ 0 (0 = auto)");
  }
  double min_e = std::numeric_limits<double>::infinity();
  double max_e = 0.0;
  double max_t = 0.0;
  for (int i = 0; i < map.num_cells(); ++i) {
    for (Move m : kAllMoves) {
      if (!map.open(map.cell(i), m)) continue;
      min_e = std::min(min_e, map.energy(map.cell(i), m));
      max_e = std::max(max_e, map.energy(map.cell(i), m));
      max_t = std::max(max_t, map.time_s(map.cell(i), m));
    }
  }
  if (!std::isfinite(min_e)) min_e = max_e = 1.0;  // no open move at all: any quantum will do
  const bool uniform_energy = max_e - min_e <= 1e-12 * max_e;
  quantum_ = params.quantum > 0.0 ? params.quantum : (uniform_energy ? min_e : min_e / 8.0);
  // Quantisation rounds the usable range DOWN and move costs UP (relative slack 1e-10 absorbs
  // binary noise such as 0.1·10 ≠ 1), so model-feasible implies feasible with the real energies.
  const double usable = (1.0 - map.min_battery()) / quantum_;
  if (usable > static_cast<double>(1 << 20)) {
    throw std::invalid_argument(
        "coarse::EnergyMdp: quantum too small (more than 2^20 battery levels)");
  }
  levels_ = static_cast<int>(std::floor(usable + 1e-10));
  if (static_cast<double>(map.num_cells()) * (levels_ + 1) > static_cast<double>(1 << 27)) {
    throw std::invalid_argument("coarse::EnergyMdp: cells × battery levels exceeds 2^27 states");
  }
  quanta_.assign(static_cast<std::size_t>(map.num_cells()) * kNumMoves, 0);
  for (int i = 0; i < map.num_cells(); ++i) {
    for (Move m : kAllMoves) {
      if (!map.contains(neighbour(map.cell(i), m))) continue;
      const double k = std::ceil(map.energy(map.cell(i), m) / quantum_ - 1e-10);
      quanta_[static_cast<std::size_t>(i) * kNumMoves + static_cast<std::size_t>(m)] =
          static_cast<int>(std::clamp(k, 1.0, static_cast<double>(levels_ + 1)));
    }
  }
  penalty_s_ = params.empty_penalty_s > 0.0
                   ? params.empty_penalty_s
                   : static_cast<double>(num_states()) * (max_t + map.recharge_s()) + 1.0;
  if (params.init == EnergyInit::heuristic) heuristic_s_ = time_to_destination_s(map);
  need_ = detail::battery_need(map, static_cast<double>(levels_),
                               [&](Cell c, Move m) { return static_cast<double>(quanta(c, m)); });
  const Cell from = params.start ? params.start->cell : map.start();
  const double start_battery = params.start ? params.start->battery : 1.0;
  if (!map.contains(from)) {
    throw std::invalid_argument("coarse::EnergyMdp: start cell " + to_string(from) +
                                " is outside the grid");
  }
  if (!(start_battery >= 0.0 && start_battery <= 1.0)) {
    throw std::invalid_argument("coarse::EnergyMdp: the start battery must be in [0, 1]");
  }
  int b0 = levels_;
  const bool refill = map.recharge_s() == 0.0 && map.is_power_station(from);
  if (start_battery < 1.0 && !refill) {
    // Quanta above min_battery, rounded down (the same 1e-10 slack as the usable range).
    const double q = (start_battery - map.min_battery()) / quantum_;
    b0 = q < 0.0 ? 0 : static_cast<int>(std::min<double>(levels_, std::floor(q + 1e-10)));
  }
  start_ = state(from, b0);
}

bool EnergyMdp::can_finish(int s) const {
  const Cell c = cell_of(s);
  const double need = need_[static_cast<std::size_t>(map_->index(c))];
  if (!std::isfinite(need)) return false;
  // A good power station has need 0 (it can refill when recharge_s > 0; with recharge_s = 0 it
  // is always full).
  return static_cast<double>(battery_of(s)) >= need;
}

int EnergyMdp::quanta(Cell from, Move m) const {
  return quanta_[static_cast<std::size_t>(map_->index(from)) * kNumMoves +
                 static_cast<std::size_t>(m)];
}

bool EnergyMdp::terminal(int s) const { return cell_of(s) == map_->destination(); }

bool EnergyMdp::allowed(int s, int a) const {
  const Cell c = cell_of(s);
  if (a == kRecharge) {
    return map_->recharge_s() > 0.0 && map_->is_power_station(c) && battery_of(s) < levels_;
  }
  const Move m = move_of(a);
  return map_->open(c, m) && !map_->is_no_fly(neighbour(c, m));
}

StepResult EnergyMdp::step(int s, int a, std::mt19937_64& /*rng*/) const {
  const Cell c = cell_of(s);
  const int b = battery_of(s);
  if (a == kRecharge) return {state(c, levels_), -map_->recharge_s(), false};
  const Move m = move_of(a);
  const int k = quanta(c, m);
  if (k > b) return {s, -penalty_s_, true};  // the battery cannot pay for the move: crash
  const Cell c1 = neighbour(c, m);
  int b1 = b - k;
  // recharge_s = 0: a recharge is free, so the battery is full on leaving every power station.
  if (map_->recharge_s() == 0.0 && map_->is_power_station(c1)) b1 = levels_;
  return {state(c1, b1), -map_->time_s(c, m), c1 == map_->destination()};
}

double EnergyMdp::initial_q(int s, int a) const {
  if (terminal(s) || params_.init == EnergyInit::zero) return 0.0;
  const Cell c = cell_of(s);
  if (a == kRecharge) {
    const double h = heuristic_s_[static_cast<std::size_t>(map_->index(c))];
    return -(map_->recharge_s() + (can_finish(state(c, levels_)) ? h : penalty_s_));
  }
  const Move m = move_of(a);
  if (quanta(c, m) > battery_of(s)) return -penalty_s_;  // exactly the crash's value
  const Cell c1 = neighbour(c, m);
  // The state step() would lead to (without constructing an rng per call).
  const int b1 = (map_->recharge_s() == 0.0 && map_->is_power_station(c1))
                     ? levels_
                     : battery_of(s) - quanta(c, m);
  // The next state cannot finish: every continuation crashes (or never ends), Q* ≤ −(t + P).
  if (c1 != map_->destination() && !can_finish(state(c1, b1)))
    return -(map_->time_s(c, m) + penalty_s_);
  const double h = heuristic_s_[static_cast<std::size_t>(map_->index(c1))];
  return -(map_->time_s(c, m) + h);
}

}  // namespace uavplan::coarse
