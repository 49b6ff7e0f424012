// planner/trajectory — the refined pieces of a route stitched into one trajectory, with the battery
// and time along it by the SPEC energy model.
// Units: energy in full batteries, time in seconds, metres, world frame.
#pragma once

#include <optional>
#include <vector>

#include "mission/mission.hpp"
#include "plan/plan.hpp"
#include "planner/planner.hpp"
#include "planner/refine.hpp"

namespace uavplan::planner {

// ---------------------------------------------------------------------------------------------
// Stitching and the battery along the real trajectory (SPEC energy model).

struct Stitched {
  std::vector<plan::Waypoint> waypoints;
  std::vector<int> waypoint_route_index;  // route index of the piece each waypoint ends
  // For every leg (between recharges) the energy drawn and whether the battery broke min.
  double min_battery{1.0};
  int first_violation_route_index{-1};
  double distance_m{0.0}, energy{0.0};
};

// battery0 / t0 / airborne: re-planning from a mid-air state (no take-off event).
Stitched stitch(const std::vector<Piece>& pieces, const mission::Mission& m,
                const std::optional<AirborneStart>& air = std::nullopt);

}  // namespace uavplan::planner
