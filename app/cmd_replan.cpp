// `uavplan replan MISSION PLAN UPDATE --at-time T`: re-planning on a changed map
// (planner/replan.hpp, docs/replan.md).
#include <chrono>
#include <cmath>
#include <sstream>

#include "app/commands.hpp"
#include "app/plan_commands.hpp"
#include "mission/mission_io.hpp"
#include "plan/plan_io.hpp"
#include "planner/planner.hpp"
#include "planner/replan.hpp"
#include "planner/replan_state.hpp"
#include "render/render.hpp"

namespace uavplan::app {

int cmd_replan(const ReplanCliOptions& o, std::ostream& out, std::ostream& err) {
  using Clock = std::chrono::steady_clock;
  const auto t_start = Clock::now();
  // 1. Inputs, each checked with a message naming the file and the field (exit 2).
  const mission::Mission m = mission::read_mission(o.mission);
  if (!m.fleet.empty()) {
    throw mission::InputError(o.mission.string(), "/fleet",
                              "expected a one-UAV mission: replan does not take fleets (plan the "
                              "fleet again with `uavplan plan`)");
  }
  const plan::Plan old = plan::read_plan(o.plan);
  const std::string plan_file = o.plan.string();
  if (old.mission != m.name) {
    throw mission::InputError(
        plan_file, "/mission",
        "expected a plan of mission \"" + m.name + "\", got \"" + old.mission + "\"");
  }
  if (!old.feasible) {
    throw mission::InputError(
        plan_file, "/feasible",
        "expected a feasible plan (re-planning starts from its trajectory), got false");
  }
  if (old.coarse_only || old.trajectory.empty()) {
    throw mission::InputError(plan_file, "/trajectory",
                              "expected a full plan with a trajectory, got a coarse-only plan");
  }
  const double end_s = old.trajectory.back().t_s;
  if (!(std::isfinite(o.at_time_s) && o.at_time_s >= 0.0 && o.at_time_s <= end_s)) {
    std::ostringstream msg;
    msg << "expected a time in [0, " << end_s << "] s (the plan's span), got " << o.at_time_s;
    throw mission::InputError("--at-time", "", msg.str());
  }
  planner::PlannerOptions po = planner::options_from_mission(m);
  po.seed = old.seed;
  if (old.coarse_method == mission::CoarseMethod::paper) {
    throw mission::InputError(plan_file, "/coarse/method",
                              "expected energy or exact (the paper learner always starts at the "
                              "mission's start, it cannot re-plan mid-flight), got \"paper\"");
  }
  po.coarse_method = old.coarse_method;
  po.fine_method = old.fine_method;
  po.threads = o.threads;
  const mission::MapUpdate update = mission::read_update(o.update, m);
  const mission::Mission updated = mission::apply_update(m, update);
  if (o.output && o.output->has_parent_path() &&
      !std::filesystem::is_directory(o.output->parent_path())) {
    throw mission::InputError(o.output->string(), "", "the output folder does not exist");
  }

  // 2. What the re-plan takes over from PLAN: the previous coarse Q table (the warm start) and
  //    the fine world (reused for every cell the update does not touch). From the state file
  //    `plan --save-state` wrote, checked against MISSION and PLAN; else re-derived by planning
  //    the original mission again with the plan's own seed and methods (the plan file carries
  //    neither).
  planner::WarmStart warm;
  if (o.state) {
    warm = planner::checked_warm_start(planner::read_state(*o.state), m, old, *o.state);
    if (o.cold || po.coarse_method != mission::CoarseMethod::energy || !(o.at_time_s > 0.0)) {
      warm.q.clear();  // the same warm start as without the state
    }
  } else if (!o.cold && po.coarse_method == mission::CoarseMethod::energy && o.at_time_s > 0.0 &&
             o.at_time_s < end_s) {
    if (!o.quiet) err << "uavplan: re-deriving the previous coarse Q table ..." << std::endl;
    warm = planner::previous_coarse(m, po);
    if (!o.quiet && !(warm.reproduced == old)) {
      err << "uavplan: note: PLAN differs from the plan this mission, seed and methods give now; "
             "the warm start uses the table of the latter\n";
    }
  }
  if (!o.quiet) err << "uavplan: re-planning from t = " << o.at_time_s << " s ..." << std::endl;
  const auto t_replan = Clock::now();
  const planner::ReplanResult r = planner::replan_mission(m, old, updated, o.at_time_s, po, warm);
  const double replan_s = std::chrono::duration<double>(Clock::now() - t_replan).count();

  // 3. Output, like `plan`: the plan (atomically) even when infeasible.
  if (o.output) {
    plan::write_plan_atomic(r.plan, *o.output);
  } else {
    out << plan::plan_to_json(r.plan);
  }
  if (o.images && r.plan.feasible) {
    std::filesystem::create_directories(*o.images);
    for (const auto& f : render::render_all(updated, r.plan, *o.images, {})) {
      if (!o.quiet) err << "uavplan: wrote " << f.string() << '\n';
    }
  }
  if (!o.quiet) {
    for (const auto& n : r.planner.stats.notes) err << "uavplan: note: " << n << '\n';
    err << "uavplan: state at t = " << o.at_time_s << " s: (" << r.state.position_m.x() << ", "
        << r.state.position_m.y() << ", " << r.state.position_m.z() << ") m, battery "
        << r.state.battery << (r.state.after_recharge ? " (after the recharge)" : "")
        << (r.state.landed ? " (landed: nothing left to fly)" : "") << '\n';
    err << "uavplan: " << (r.plan.feasible ? "feasible" : "INFEASIBLE") << " re-plan, "
        << (r.warm_started ? "warm" : "cold") << " start, " << r.planner.stats.coarse_episodes
        << " coarse episodes, " << r.plan.summary.time_s << " s mission, re-plan " << replan_s
        << " s (total " << std::chrono::duration<double>(Clock::now() - t_start).count() << " s)\n";
  }
  if (!r.plan.feasible) {
    err << "uavplan: infeasible: " << r.plan.reason << '\n';
    return kExitInfeasible;
  }
  return kExitOk;
}

}  // namespace uavplan::app
