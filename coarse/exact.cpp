// coarse/exact — label-setting Dijkstra over (cell, battery) and the backward reachability search.
#include "coarse/exact.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>
#include <tuple>

#include "coarse/detail/need.hpp"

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

/// Heap entry: earliest time first; among equal times the fuller battery first (it dominates);
/// then the label index, so the order (and the route) is deterministic.
struct Entry {
  double t_s;
  double battery;
  int label;
  bool operator>(const Entry& o) const {
    return std::tie(t_s, o.battery, label) > std::tie(o.t_s, battery, o.label);
  }
};

/// Can the destination be reached from `from` ignoring the battery (open moves, no no-fly)?
bool connected(const MacroMap& map, Cell from) {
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
      seen[i] = 1;
      stack.push_back(map.index(c1));
    }
  }
  return false;
}

}  // namespace

Route solve_exact(const MacroMap& map, ExactStats* stats) {
  return solve_exact_from(map, {map.start(), 1.0}, stats);
}

Route solve_exact_from(const MacroMap& map, StartState start, ExactStats* stats) {
  const Cell from = start.cell;
  const double battery = start.battery;
  if (!map.contains(from))
    throw std::invalid_argument("coarse::solve_exact_from: " + to_string(from) +
                                " is outside the grid");
  if (!(battery >= 0.0 && battery <= 1.0)) {
    throw std::invalid_argument("coarse::solve_exact_from: battery must be in [0, 1], got " +
                                std::to_string(battery));
  }
  Route route;
  if (map.is_no_fly(from)) {
    route.reason = "the origin " + to_string(from) + " is a no-fly cell";
    return route;
  }
  const double floor_b = map.min_battery() - kBatteryTol;
  const bool free_recharge = map.recharge_s() == 0.0;
  const int n = map.num_cells();
  // Battery of the best (= fullest) label settled so far at each cell; settled labels are never
  // slower than later ones, so a label is dominated iff its battery is not above this.
  std::vector<double> best(static_cast<std::size_t>(n), -std::numeric_limits<double>::infinity());
  std::vector<Label> labels;
  labels.reserve(static_cast<std::size_t>(n) * 2);
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> heap;
  ExactStats local;
  auto push = [&](const Label& l) {
    if (l.battery <= best[static_cast<std::size_t>(l.cell)] + kBatteryTol) return;
    labels.push_back(l);
    heap.push({l.t_s, l.battery, static_cast<int>(labels.size()) - 1});
    ++local.labels_pushed;
  };
  // 1. The origin: the UAV leaves with `battery` (eq. 5: full at the start). At a power station
  //    below full it may recharge first.
  const int origin = map.index(from);
  const bool origin_ps = map.is_power_station(from);
  push({0.0, (origin_ps && free_recharge) ? 1.0 : battery, battery, origin, -1,
        origin_ps && free_recharge && battery < 1.0 - kBatteryTol});
  if (origin_ps && !free_recharge && battery < 1.0 - kBatteryTol) {
    push({map.recharge_s(), 1.0, battery, origin, -1, true});
  }
  const int dest = map.index(map.destination());
  int found = -1;
  while (!heap.empty()) {
    // 2. Pop the earliest label; skip it if a settled label at its cell is at least as full.
    const Entry e = heap.top();
    heap.pop();
    const Label l = labels[static_cast<std::size_t>(e.label)];
    if (l.battery <= best[static_cast<std::size_t>(l.cell)] + kBatteryTol) continue;
    best[static_cast<std::size_t>(l.cell)] = l.battery;
    ++local.labels_settled;
    // 3. The first settled label at the destination is a minimum-time route.
    if (l.cell == dest) {
      found = e.label;
      break;
    }
    // 4. Relax the four moves: open, not into no-fly, battery stays ≥ min.
    const Cell c = map.cell(l.cell);
    for (Move m : kAllMoves) {
      if (!map.open(c, m)) continue;
      const Cell c1 = neighbour(c, m);
      if (map.is_no_fly(c1)) continue;
      const double b1 = l.battery - map.energy(c, m);
      if (b1 < floor_b) continue;
      const double t1 = l.t_s + map.time_s(c, m);
      const int i1 = map.index(c1);
      if (i1 != dest && map.is_power_station(c1)) {
        if (free_recharge) {
          push({t1, 1.0, b1, i1, e.label, b1 < 1.0 - kBatteryTol});
        } else {
          push({t1, b1, b1, i1, e.label, false});                     // fly on
          push({t1 + map.recharge_s(), 1.0, b1, i1, e.label, true});  // stop and recharge
        }
      } else {
        push({t1, b1, b1, i1, e.label, false});
      }
    }
  }
  if (stats != nullptr) *stats = local;
  if (found < 0) {
    route.reason = connected(map, from)
                       ? "a gap between power stations exceeds the battery range: no "
                         "battery-feasible route from " +
                             to_string(from) + " to the destination " + to_string(map.destination())
                       : "the destination " + to_string(map.destination()) +
                             " is walled off by no-fly cells / closed moves from " +
                             to_string(from);
    return route;
  }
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

std::vector<std::uint8_t> reachable_from_full(const MacroMap& map) {
  const std::vector<double> h = detail::battery_need(
      map, 1.0 - map.min_battery() + kBatteryTol, [&](Cell c, Move m) { return map.energy(c, m); });
  std::vector<std::uint8_t> out(h.size(), 0);
  for (std::size_t i = 0; i < h.size(); ++i) out[i] = std::isfinite(h[i]) ? 1 : 0;
  return out;
}

double reachable_fraction(const MacroMap& map, const std::vector<std::uint8_t>& reachable) {
  int free_cells = 0, ok = 0;
  for (int i = 0; i < map.num_cells(); ++i) {
    const Cell c = map.cell(i);
    if (map.is_no_fly(c) || c == map.destination()) continue;
    ++free_cells;
    ok += reachable[static_cast<std::size_t>(i)] != 0 ? 1 : 0;
  }
  return free_cells == 0 ? 1.0 : static_cast<double>(ok) / free_cells;
}

std::vector<std::string> exact_policy(const MacroMap& map) {
  std::vector<std::string> out(static_cast<std::size_t>(map.rows()),
                               std::string(static_cast<std::size_t>(map.cols()), '-'));
  for (int i = 0; i < map.num_cells(); ++i) {
    const Cell c = map.cell(i);
    char ch = '-';
    if (c == map.destination()) {
      ch = '*';
    } else if (map.is_no_fly(c)) {
      ch = 'X';
    } else {
      const Route r = solve_exact_from(map, {c, 1.0});
      if (r.feasible && r.steps.size() >= 2) {
        for (Move m : kAllMoves) {
          if (neighbour(c, m) == r.steps[1].cell) ch = to_letter(m);
        }
      }
    }
    out[static_cast<std::size_t>(c.row)][static_cast<std::size_t>(c.col)] = ch;
  }
  return out;
}

}  // namespace uavplan::coarse
