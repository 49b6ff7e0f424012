// `uavplan plan` for a mission with a `fleet` (SPEC "Several UAVs sharing power stations",
// docs/fleet.md): planner/fleet's plan, written like a one-UAV plan; the notes on stderr.
#include "app/cmd_plan_fleet.hpp"

#include <chrono>

#include "app/commands.hpp"
#include "plan/plan_io.hpp"
#include "planner/fleet.hpp"

namespace uavplan::app {

int cmd_plan_fleet(const mission::Mission& m, const planner::PlannerOptions& po,
                   const PlanOptions& o, std::ostream& out, std::ostream& err) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  if (!o.quiet) err << "uavplan: fleet of " << m.fleet.size() << " UAVs ..." << std::endl;
  const planner::FleetPlannerResult r = planner::plan_fleet(m, po);
  if (o.output) {
    plan::write_plan_atomic(r.plan, *o.output);
  } else {
    out << plan::plan_to_json(r.plan);
  }
  if (!o.quiet) {
    for (const auto& n : r.notes) err << "uavplan: note: " << n << '\n';
    for (const auto& n : r.plan.notes) err << "uavplan: note: " << n << '\n';
    const auto& s = r.plan.fleet_summary;
    err << "uavplan: " << (r.plan.feasible ? "feasible" : "INFEASIBLE") << " fleet plan, "
        << m.fleet.size() << " UAVs, sum of arrivals " << s.sum_time_s << " s (lower bound "
        << s.lower_bound_s << " s), makespan " << s.makespan_s << " s, waits " << s.wait_s << " s ("
        << std::chrono::duration<double>(Clock::now() - t0).count() << " s)\n";
    if (o.images) {
      err << "uavplan: note: --images draws one-UAV plans; draw a fleet plan with `uavplan "
             "render`\n";
    }
  }
  if (!r.plan.feasible) {
    err << "uavplan: infeasible: " << r.plan.reason << '\n';
    return kExitInfeasible;
  }
  return kExitOk;
}

}  // namespace uavplan::app
