// coarse/lazy_exact — the exact solver (coarse/exact.hpp) with lazy edge evaluation, for maps
// whose true move costs are expensive (the planner derives each one from two macro cells' voxel
// maps and hub fields): lazy A* in the manner of Cohen, Phillips & Likhachev's lazy weighted A*
// and Dellin & Srinivasa's LazySP. The map starts with LOWER BOUNDS (every move open with an
// energy and a time that the true ones cannot undercut; every cell of the mission's kind, which
// the true map can only narrow: a power station may turn regular, any cell no-fly). Relaxing a
// label pushes each not-yet-evaluated move as a pending entry keyed by its bound; only when that
// entry is popped is the move evaluated (LazyMoves::evaluate overwrites the bounds with the true
// values) and relaxed for real. Since the bound key never exceeds the true key, the first label
// settled at the destination is a minimum-time route of the TRUE map — what solve_exact_from
// returns on the fully evaluated map — while only the moves the search pops are evaluated.
//
// External documentation: paper eqs. 3–5 (minimise T, e ≥ e_min, e(S) = E_max); README "Cost
// model". Units: seconds, full batteries.
#pragma once

#include <cstdint>
#include <vector>

#include "coarse/exact.hpp"
#include "coarse/macro_map.hpp"

namespace uavplan::coarse {

/// The true values of a lazily priced map.
class LazyMoves {
 public:
  virtual ~LazyMoves() = default;
  /// True when the map already holds the true open flag, energy and time of the move and the
  /// true kind of the cell it leads to.
  virtual bool evaluated(Cell from, Move m) const = 0;
  /// Writes them into `map`. Contract (what makes the search exact): the true energy and time
  /// are ≥ the bounds the map held, and the target's kind only loses options (power_station →
  /// regular → no_fly; the destination stays). `from`'s own kind is already the true one.
  virtual void evaluate(MacroMap& map, Cell from, Move m) = 0;
};

/// Counters of one lazy solve.
struct LazyExactStats {
  std::int64_t labels_pushed{0};
  std::int64_t labels_settled{0};
  std::int64_t pending_pushed{0};   ///< moves queued at their bound
  std::int64_t moves_evaluated{0};  ///< LazyMoves::evaluate calls
};

/// Keys are f = t + h rounded to this resolution: ties within it are broken toward the label
/// that has flown longer (nearer the goal), so that on a map of equal moves the search runs
/// straight at the destination instead of filling the rectangle of equal-f cells, and
/// floating-point noise in sums of equal moves does not split true ties. The price is that the
/// route's time may exceed the optimum by at most this much per move.
inline constexpr double kLazyKeyResolutionS = 1e-9;

/// Minimum-time route from `from` to the destination on the true map behind `map` (evaluated
/// lazily through `moves`; `map` ends up holding the true values of every evaluated move).
/// `h_s[cell]`: an ADMISSIBLE lower bound on the time from the cell to the destination on the
/// true map, whatever the battery there (h[destination] = 0; +inf where no route exists). It
/// need not be consistent: the search keeps a Pareto set of settled (time, battery) labels per
/// cell instead of relying on labels being settled in time order. time_to_destination_s (battery
/// free, consistent) and battery_time_to_destination_s (battery aware, tighter) on the bounds map
/// both are. `from`'s kind must be the true one.
/// Same rules, labels and reasons as solve_exact_from; an unreachable destination is diagnosed
/// by a search that evaluates every move it needs (the component of `from`).
/// Throws std::invalid_argument as solve_exact_from does, or when h_s has the wrong size.
Route solve_exact_lazy(MacroMap& map, LazyMoves& moves, const std::vector<double>& h_s,
                       StartState from, LazyExactStats* stats = nullptr);

/// The lazy search's battery-aware heuristic: per cell, the minimum time to the destination
/// from that cell WITH A FULL BATTERY on `map`, in a relaxation where
///  - the flight is cut at recharge stops (power stations of `map`, each stop costing
///    recharge_s, to full), and each piece between stops only has to satisfy
///    "min-energy path ≤ 1 − min_battery" while it is priced at its min-time path among the
///    cells from which the stop is within that energy (not both on the same path);
///  - flying through a power station without stopping is allowed (as with recharge_s > 0).
/// It never exceeds solve_exact_from(map, {c, b}).time_s for any battery b (proof in the .cpp),
/// hence, on a bounds map, the true optimum: an admissible heuristic for solve_exact_lazy. Unlike
/// time_to_destination_s it counts the detours to power stations that the battery forces, which
/// grow with the route's length. +inf where even the relaxation cannot reach the destination;
/// 0 at the destination. No-fly cells get +inf. Cost: one search of a battery's range (two
/// Dijkstras) per power station that can reach the destination (no voxel map), O(stations · range²
/// · log).
std::vector<double> battery_time_to_destination_s(const MacroMap& map);

}  // namespace uavplan::coarse
