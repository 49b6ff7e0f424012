// coarse/exact — the reference solver: minimum mission time over (cell, battery) with real-valued
// per-move energies and recharge time (paper eqs. 3–5: minimise T subject to e ≥ e_min,
// e(S) = E_max), by label-setting Dijkstra; plus battery-feasible reachability of the destination
// from every cell (Fig. 4's "from any starting grid cell").
//
// External documentation: paper §III (problem formulation), Fig. 4; SPEC `coarse.method` exact.
// Units: seconds, full batteries.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "coarse/macro_map.hpp"

namespace uavplan::coarse {

/// Counters of one exact solve (for the bench).
struct ExactStats {
  std::int64_t labels_pushed{0};
  std::int64_t labels_settled{0};
};

/// Minimum-time route from `from.cell` (battery `from.battery` on leaving it; the map's start is
/// full, eq. 5) to the destination. No-fly cells and closed moves are never used. A label (time,
/// battery) is settled at a cell only if its battery exceeds every earlier-settled label's there
/// (earlier = not slower), which is exact Pareto dominance for this problem. At a power station:
/// with recharge_s = 0 the battery is refilled on arrival; with recharge_s > 0 both "recharge" (+
/// recharge_s, battery 1) and "fly on" are labels. Unreachable is a Route with feasible = false
/// and a reason:
///  - "destination walled off by no-fly cells / closed moves" when even an infinite battery
///    cannot reach it;
///  - "a gap between power stations exceeds the battery range" otherwise.
/// Throws std::invalid_argument when the cell is outside the grid or the battery ∉ [0, 1].
Route solve_exact(const MacroMap& map, ExactStats* stats = nullptr);
Route solve_exact_from(const MacroMap& map, StartState from, ExactStats* stats = nullptr);

/// Per cell: can the destination be reached from there starting with a full battery (battery
/// feasible, no no-fly, open moves)? No-fly cells are false; the destination is true. One
/// backward label-correcting search over "energy still needed", so O(cells·log) — used by the
/// sweep for every free cell at once. Agrees with solve_exact_from(map, {c, 1.0}).feasible
/// (tested).
std::vector<std::uint8_t> reachable_from_full(const MacroMap& map);

/// Fraction of free (non-no-fly, non-destination) cells from which the destination is reachable
/// per reachable_from_full; 1 when there are no free cells.
double reachable_fraction(const MacroMap& map, const std::vector<std::uint8_t>& reachable);

/// Fig. 2 letters of the exact solution: from every cell (full battery) the first move of its
/// optimal route; 'X' no-fly, '*' destination, '-' where the destination is unreachable (SPEC
/// has no letter for that). One solve per cell: for output on small maps, not for 1000 × 1000.
std::vector<std::string> exact_policy(const MacroMap& map);

}  // namespace uavplan::coarse
