// planner/coarse_adapter — every conversion between the mission's types and the coarse layer's.
// The coarse layer is a leaf that knows nothing of missions (coarse/macro_map.hpp): its cells,
// moves, methods, rewards and routes are its own types. This file turns a mission into coarse
// parameters and maps, and a coarse answer back into plan values, so that the rest of the
// planner and the CLI (`sweep`) never convert by hand.
// Units: metres, seconds, full batteries.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "coarse/coarse.hpp"
#include "geometry/grid.hpp"
#include "mission/mission.hpp"
#include "mission/uav_model.hpp"
#include "plan/plan.hpp"

namespace uavplan::planner {

// coarse::Move and geometry::Move list the horizontal moves in the same order, so a move
// converts by its value; these keep the two enums from drifting apart.
static_assert(static_cast<int>(coarse::Move::U) == static_cast<int>(geometry::Move::U));
static_assert(static_cast<int>(coarse::Move::D) == static_cast<int>(geometry::Move::D));
static_assert(static_cast<int>(coarse::Move::L) == static_cast<int>(geometry::Move::L));
static_assert(static_cast<int>(coarse::Move::R) == static_cast<int>(geometry::Move::R));
static_assert(coarse::kNumMoves == 4);
// The coarse leaf cannot see mission/uav_model.hpp: it keeps its own copy of the battery
// tolerance, which must be the one the planner checks trajectories with.
static_assert(coarse::kBatteryTol == mission::kBatteryTolerance);

/// A macro cell in the coarse layer's type and back.
inline coarse::Cell to_coarse(const geometry::MacroCell& c) { return {c.row, c.col}; }
inline geometry::MacroCell to_geometry(const coarse::Cell& c) { return {c.row, c.col}; }
/// A horizontal move in the other layer's type (A and W have no coarse counterpart).
inline geometry::Move to_geometry(coarse::Move m) {
  return static_cast<geometry::Move>(static_cast<int>(m));
}
inline coarse::Move to_coarse(geometry::Move m) {
  return static_cast<coarse::Move>(static_cast<int>(m));
}

/// The move that leads from a to its 4-neighbour b.
geometry::Move move_between(const geometry::MacroCell& a, const geometry::MacroCell& b);

/// The coarse layer's method for SPEC's `coarse.method`.
coarse::Method to_coarse(mission::CoarseMethod m);

/// The coarse parameters of a mission: the method, the paper's rewards, episodes, γ and α, and
/// `seed` for both learners.
coarse::CoarseParams coarse_params(const mission::Mission& m, mission::CoarseMethod method,
                                   std::uint64_t seed);

/// The macro cells of a coarse route in flying order and where the UAV recharges; never at the
/// destination, since the landing there ends the mission (even at a power station).
struct RouteCells {
  std::vector<geometry::MacroCell> cells;
  std::vector<bool> recharge;  ///< one flag per cell
};
RouteCells route_cells(const coarse::Route& route);

/// The plan's SPEC `coarse.route` (cells, battery estimates, recharge stops, none at the
/// destination) and `coarse.policy` from a coarse answer.
void fill_route(plan::Plan& p, const coarse::CoarseResult& cr);

/// True for the mission's start and destination.
bool endpoint(const mission::Mission& m, const geometry::MacroCell& c);

/// One flag per macro cell (macro_index order): 1 when no voxel centre of the cell is covered
/// at any altitude, so that the fine level could not fly there at all. All 0 when the mission
/// lists no base stations (coverage is then no constraint, SPEC).
std::vector<std::uint8_t> uncovered_cells(const mission::Mission& m);

/// The coarse map of the mission's own cell kinds: uniform costs per macro move (SPEC
/// --coarse-only: cell_m/(speed·endurance) of a battery, cell_m/speed seconds, the same values
/// as mission::macro_move_energy / macro_move_time_s), start, destination, power stations,
/// no-fly cells, recharge time and minimum battery.
coarse::MacroMap mission_kinds_map(const mission::Mission& m);

/// The coarse map SPEC's --coarse-only accounting uses: mission_kinds_map plus, when base
/// stations are listed, the macro cells in which no voxel centre is covered at any altitude
/// (uncovered_cells; the endpoints excepted), since no trajectory could cross them. The reason
/// for the cells made no-fly is appended to `notes` when given.
coarse::MacroMap coarse_only_map(const mission::Mission& m,
                                 std::vector<std::string>* notes = nullptr);

}  // namespace uavplan::planner
