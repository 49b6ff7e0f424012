// app/cmd_plan_fleet — `uavplan plan` on a fleet mission (cmd_plan hands it over).
#pragma once

#include <ostream>

#include "app/plan_commands.hpp"
#include "mission/mission.hpp"
#include "planner/planner.hpp"

namespace uavplan::app {

/// Plans the fleet with the options cmd_plan read; writes the plan; 0 feasible, 1 infeasible.
int cmd_plan_fleet(const mission::Mission& m, const planner::PlannerOptions& po,
                   const PlanOptions& o, std::ostream& out, std::ostream& err);

}  // namespace uavplan::app
