// coarse/lazy_exact — lazy A* over (cell, battery) labels with bound-keyed pending moves.
#include "coarse/lazy_exact.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>

namespace uavplan::coarse {

namespace {

struct Label {
  double t_s;      ///< time on leaving the cell (after any recharge there)
  double battery;  ///< battery on leaving the cell
  double arrival;  ///< battery on arrival, before any recharge
  int cell;
  int parent;  ///< label index, −1 at the origin
  bool recharged;
};

/// A heap entry is a label (move < 0) or a pending move of a settled label (move = its index,
/// `label` = the settled label), keyed by the bound. Order: smallest rounded f; then the larger
/// time (deeper, see kLazyKeyResolutionS); then the fuller battery; then label and move indices
/// (deterministic).
struct Entry {
  std::int64_t f_key;
  double t_s;
  double battery;
  int label;
  int move;
  bool operator>(const Entry& o) const {
    if (f_key != o.f_key) return f_key > o.f_key;
    if (t_s != o.t_s) return t_s < o.t_s;
    if (battery != o.battery) return battery < o.battery;
    if (label != o.label) return label > o.label;
    return move > o.move;
  }
};

std::int64_t key_of(double f_s) { return std::llround(f_s / kLazyKeyResolutionS); }

/// Battery-free reachability of the destination, evaluating every move it follows.
bool connected_lazy(MacroMap& map, LazyMoves& moves, Cell from, LazyExactStats& st) {
  std::vector<std::uint8_t> seen(static_cast<std::size_t>(map.num_cells()), 0);
  std::vector<int> stack{map.index(from)};
  seen[static_cast<std::size_t>(map.index(from))] = 1;
  while (!stack.empty()) {
    const Cell c = map.cell(stack.back());
    stack.pop_back();
    if (c == map.destination()) return true;
    for (Move m : kAllMoves) {
      if (!map.open(c, m)) continue;
      const Cell c1 = neighbour(c, m);
      const auto i = static_cast<std::size_t>(map.index(c1));
      if (map.is_no_fly(c1) || seen[i] != 0) continue;
      if (!moves.evaluated(c, m)) {
        moves.evaluate(map, c, m);
        ++st.moves_evaluated;
        if (!map.open(c, m) || map.is_no_fly(c1)) continue;
      }
      seen[i] = 1;
      stack.push_back(map.index(c1));
    }
  }
  return false;
}

}  // namespace

Route solve_exact_lazy(MacroMap& map, LazyMoves& moves, const std::vector<double>& h_s,
                       StartState start, LazyExactStats* stats) {
  const Cell from = start.cell;
  const double battery = start.battery;
  if (!map.contains(from))
    throw std::invalid_argument("coarse::solve_exact_lazy: " + to_string(from) +
                                " is outside the grid");
  if (!(battery >= 0.0 && battery <= 1.0)) {
    throw std::invalid_argument("coarse::solve_exact_lazy: battery must be in [0, 1], got " +
                                std::to_string(battery));
  }
  if (h_s.size() != static_cast<std::size_t>(map.num_cells()))
    throw std::invalid_argument("coarse::solve_exact_lazy: one heuristic value per cell expected");
  Route route;
  LazyExactStats local;
  if (map.is_no_fly(from)) {
    route.reason = "the origin " + to_string(from) + " is a no-fly cell";
    return route;
  }
  const double floor_b = map.min_battery() - kBatteryTol;
  const bool free_recharge = map.recharge_s() == 0.0;
  const int n = map.num_cells();
  const int dest = map.index(map.destination());
  // As in solve_exact_from: the battery of the fullest settled label per cell. Labels of one
  // cell share h, so they are settled in time order (within the key resolution), and a label is
  // dominated iff its battery is not above this.
  std::vector<double> best(static_cast<std::size_t>(n), -std::numeric_limits<double>::infinity());
  std::vector<Label> labels;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> heap;
  const auto h = [&](int cell) { return h_s[static_cast<std::size_t>(cell)]; };
  auto push = [&](const Label& l) {
    if (l.battery <= best[static_cast<std::size_t>(l.cell)] + kBatteryTol) return;
    if (!std::isfinite(h(l.cell))) return;  // the bounds already prove it cannot finish
    labels.push_back(l);
    heap.push(
        {key_of(l.t_s + h(l.cell)), l.t_s, l.battery, static_cast<int>(labels.size()) - 1, -1});
    ++local.labels_pushed;
  };
  // The true relaxation of move m from label p: solve_exact_from's step 4, on values that are
  // the true ones (the move was evaluated).
  auto relax = [&](int p, Move m) {
    const Label l = labels[static_cast<std::size_t>(p)];
    const Cell c = map.cell(l.cell);
    if (!map.open(c, m)) return;
    const Cell c1 = neighbour(c, m);
    if (map.is_no_fly(c1)) return;
    const double b1 = l.battery - map.energy(c, m);
    if (b1 < floor_b) return;
    const double t1 = l.t_s + map.time_s(c, m);
    const int i1 = map.index(c1);
    if (i1 != dest && map.is_power_station(c1)) {
      if (free_recharge) {
        push({t1, 1.0, b1, i1, p, b1 < 1.0 - kBatteryTol});
      } else {
        push({t1, b1, b1, i1, p, false});
        push({t1 + map.recharge_s(), 1.0, b1, i1, p, true});
      }
    } else {
      push({t1, b1, b1, i1, p, false});
    }
  };
  // 1. The origin, as in solve_exact_from.
  const int origin = map.index(from);
  const bool origin_ps = map.is_power_station(from);
  push({0.0, (origin_ps && free_recharge) ? 1.0 : battery, battery, origin, -1,
        origin_ps && free_recharge && battery < 1.0 - kBatteryTol});
  if (origin_ps && !free_recharge && battery < 1.0 - kBatteryTol) {
    push({map.recharge_s(), 1.0, battery, origin, -1, true});
  }
  int found = -1;
  while (!heap.empty()) {
    const Entry e = heap.top();
    heap.pop();
    // 2. A pending move: evaluate it now (its key was a lower bound of every label it makes),
    //    then relax it with the true values.
    if (e.move >= 0) {
      const Cell c = map.cell(labels[static_cast<std::size_t>(e.label)].cell);
      const auto m = static_cast<Move>(e.move);
      if (!moves.evaluated(c, m)) {
        moves.evaluate(map, c, m);
        ++local.moves_evaluated;
      }
      relax(e.label, m);
      continue;
    }
    // 3. A label: skip it if a settled label at its cell is at least as full.
    const Label l = labels[static_cast<std::size_t>(e.label)];
    if (l.battery <= best[static_cast<std::size_t>(l.cell)] + kBatteryTol) continue;
    best[static_cast<std::size_t>(l.cell)] = l.battery;
    ++local.labels_settled;
    if (l.cell == dest) {
      found = e.label;
      break;
    }
    // 4. Its moves: evaluated ones relax at once; the others wait in the heap at their bound
    //    unless even the bound cannot be paid or cannot beat what is settled at the target.
    const Cell c = map.cell(l.cell);
    for (Move m : kAllMoves) {
      if (!map.open(c, m)) continue;
      const Cell c1 = neighbour(c, m);
      if (map.is_no_fly(c1)) continue;
      if (moves.evaluated(c, m)) {
        relax(e.label, m);
        continue;
      }
      const double b_bound = l.battery - map.energy(c, m);
      if (b_bound < floor_b) continue;
      const int i1 = map.index(c1);
      const double b_best = (i1 != dest && map.is_power_station(c1)) ? 1.0 : b_bound;
      if (b_best <= best[static_cast<std::size_t>(i1)] + kBatteryTol) continue;
      const double t_bound = l.t_s + map.time_s(c, m);
      if (!std::isfinite(h(i1))) continue;
      heap.push({key_of(t_bound + h(i1)), t_bound, b_bound, e.label, static_cast<int>(m)});
      ++local.pending_pushed;
    }
  }
  if (found < 0) {
    const bool conn = connected_lazy(map, moves, from, local);
    if (stats != nullptr) *stats = local;
    route.reason =
        conn ? "a gap between power stations exceeds the battery range: no "
               "battery-feasible route from " +
                   to_string(from) + " to the destination " + to_string(map.destination())
             : "the destination " + to_string(map.destination()) +
                   " is walled off by no-fly cells / closed moves from " + to_string(from);
    return route;
  }
  if (stats != nullptr) *stats = local;
  // 5. Reconstruct start → destination.
  std::vector<int> chain;
  for (int i = found; i >= 0; i = labels[static_cast<std::size_t>(i)].parent) chain.push_back(i);
  std::reverse(chain.begin(), chain.end());
  route.min_battery = 1.0;
  for (int i : chain) {
    const Label& l = labels[static_cast<std::size_t>(i)];
    route.steps.push_back({map.cell(l.cell), l.arrival, l.recharged});
    route.min_battery = std::min(route.min_battery, l.arrival);
    if (l.recharged) ++route.recharges;
  }
  route.time_s = labels[static_cast<std::size_t>(found)].t_s;
  route.reached_destination = true;
  route.feasible = true;
  return route;
}

}  // namespace uavplan::coarse
