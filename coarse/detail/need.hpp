// coarse/detail/need — backward search for the battery still needed to reach the destination.
// Shared by reachable_from_full (real energies) and the energy model (battery quanta).
#pragma once

#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

#include "coarse/macro_map.hpp"

namespace uavplan::coarse::detail {

inline Move opposite(Move m) {
  switch (m) {
    case Move::U:
      return Move::D;
    case Move::D:
      return Move::U;
    case Move::L:
      return Move::R;
    case Move::R:
      return Move::L;
  }
  return m;
}

/// need[c]: the least battery (in the units of `cost`) the UAV must have on LEAVING c, after any
/// recharge there, to reach the destination with recharges at power stations; +inf if it cannot
/// from a battery of `cap`. A power station that can reach the destination from `cap` has need 0
/// (it refills). Segment needs above `cap` are infeasible. No-fly cells and closed moves are never
/// used; need[destination] = 0.
/// Keys are not monotone (a power station re-enters at 0 once it is known to be good), so this is
/// label-correcting Dijkstra: stale heap entries are skipped and improved cells re-queued.
inline std::vector<double> battery_need(const MacroMap& map, double cap,
                                        const std::function<double(Cell, Move)>& cost) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> h(static_cast<std::size_t>(map.num_cells()), inf);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
  const int dest = map.index(map.destination());
  h[static_cast<std::size_t>(dest)] = 0.0;
  heap.push({0.0, dest});
  while (!heap.empty()) {
    const auto [hu, u] = heap.top();
    heap.pop();
    if (hu > h[static_cast<std::size_t>(u)]) continue;
    const Cell cu = map.cell(u);
    for (Move m : kAllMoves) {
      const Cell cv = neighbour(cu, m);  // predecessor v; the move v → u is opposite(m)
      if (!map.contains(cv) || map.is_no_fly(cv) || cv == map.destination()) continue;
      const Move into_u = opposite(m);
      if (!map.open(cv, into_u)) continue;
      const double need = cost(cv, into_u) + hu;
      if (need > cap) continue;
      const int v = map.index(cv);
      const double hv = map.is_power_station(cv) ? 0.0 : need;
      if (hv < h[static_cast<std::size_t>(v)]) {
        h[static_cast<std::size_t>(v)] = hv;
        heap.push({hv, v});
      }
    }
  }
  return h;
}

}  // namespace uavplan::coarse::detail
