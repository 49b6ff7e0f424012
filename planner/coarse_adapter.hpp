// planner/coarse_adapter — every conversion between the mission's types and the coarse layer's.
// The coarse layer is a leaf that knows nothing of missions (coarse/macro_map.hpp): its cells,
// moves, methods, rewards and routes are its own types. This file turns a mission into coarse
// parameters and maps and a coarse answer back into plan values, so that the rest of the planner
// and the CLI (`sweep`) never convert by hand.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "coarse/coarse.hpp"
#include "geometry/grid.hpp"
#include "mission/mission.hpp"
#include "plan/plan.hpp"

namespace uavplan::planner {

coarse::Cell to_coarse(const geometry::MacroCell& c);
geometry::MacroCell to_geometry(const coarse::Cell& c);
// coarse::Move and geometry::Move share the order U D L R (coarse/macro_map.hpp).
geometry::Move to_geometry(coarse::Move m);
coarse::Move to_coarse(geometry::Move m);

// The move that leads from a to its 4-neighbour b.
geometry::Move move_between(const geometry::MacroCell& a, const geometry::MacroCell& b);

void fill_route(plan::Plan& p, const coarse::CoarseResult& cr);

// Macro cells whose voxel centres are uncovered at every altitude (issue #3 §1).
std::vector<std::uint8_t> uncovered_cells(const mission::Mission& m);

coarse::MacroMap mission_kinds_map(const mission::Mission& m);

bool endpoint(const mission::Mission& m, const geometry::MacroCell& c);

/// The coarse map SPEC's --coarse-only accounting uses: uniform cost per macro move
/// (cell_m/(speed·endurance), cell_m/speed), the mission's power stations, no-fly cells, plus
/// (issue #3 §1) macro cells in which no voxel centre is covered at any altitude when base
/// stations are listed. Reasons for cells made no-fly are appended to `notes` when given.
coarse::MacroMap coarse_only_map(const mission::Mission& m,
                                 std::vector<std::string>* notes = nullptr);

/// The coarse parameters of a mission (paper rewards/episodes/γ/α; seeds from `seed`).
coarse::CoarseParams coarse_params(const mission::Mission& m, mission::CoarseMethod method,
                                   std::uint64_t seed);

}  // namespace uavplan::planner
