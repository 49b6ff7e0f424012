// `uavplan plan`: the product's main job (SPEC "Command line"), and `uavplan verify`.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>

#include "app/cmd_plan_fleet.hpp"
#include "app/commands.hpp"
#include "app/plan_commands.hpp"
#include "mission/mission_io.hpp"
#include "mission/update.hpp"
#include "plan/plan_io.hpp"
#include "plan/verify.hpp"
#include "planner/planner.hpp"
#include "planner/replan_state.hpp"
#include "render/render.hpp"
#include "util/atomic_write.hpp"

namespace uavplan::app {
namespace {

using Clock = std::chrono::steady_clock;

}  // namespace

int cmd_plan(const PlanOptions& o, std::ostream& out, std::ostream& err) {
  const mission::Mission m = mission::read_mission(o.mission);
  planner::PlannerOptions po = planner::options_from_mission(m);
  if (o.seed) po.seed = *o.seed;
  if (o.coarse) {
    const auto c = mission::coarse_method_from_string(*o.coarse);
    if (!c)
      throw mission::InputError("--coarse", "",
                                "expected paper, energy or exact, got \"" + *o.coarse + "\"");
    po.coarse_method = *c;
  }
  if (o.fine) {
    const auto f = mission::fine_method_from_string(*o.fine);
    if (!f) throw mission::InputError("--fine", "", "expected q or exact, got \"" + *o.fine + "\"");
    po.fine_method = *f;
  }
  po.coarse_only = o.coarse_only;
  po.threads = o.threads;
  if (o.policy) {
    if (*o.policy == "full") {
      po.policy = planner::PolicyScope::full;
    } else if (*o.policy == "route") {
      po.policy = planner::PolicyScope::route;
    } else {
      throw mission::InputError("--policy", "",
                                "expected full or route, got \"" + *o.policy + "\"");
    }
  }
  po.eager = o.eager;
  // Output folders are checked before the work, so that a typo does not cost a whole plan.
  if (o.output && o.output->has_parent_path() &&
      !std::filesystem::is_directory(o.output->parent_path())) {
    throw mission::InputError(o.output->string(), "", "the output folder does not exist");
  }
  if (!m.fleet.empty()) {
    if (o.save_state) {
      throw mission::InputError("--save-state", "",
                                "expected a one-UAV mission (replan refuses fleets), got a fleet");
    }
    return cmd_plan_fleet(m, po, o, out, err);
  }
  if (o.save_state) {
    // What `replan --state` can start from: a full plan of a method that re-plans mid-flight.
    if (o.save_state->has_parent_path() &&
        !std::filesystem::is_directory(o.save_state->parent_path())) {
      throw mission::InputError(o.save_state->string(), "", "the output folder does not exist");
    }
    if (po.coarse_only) {
      throw mission::InputError("--save-state", "",
                                "expected a full plan (replan starts from a trajectory), got "
                                "--coarse-only");
    }
    if (po.coarse_method == mission::CoarseMethod::paper) {
      throw mission::InputError("--save-state", "",
                                "expected the energy or exact coarse method (replan cannot "
                                "re-plan a paper plan), got paper");
    }
    po.keep_world = true;
  }
  const auto t_start = Clock::now();
  Clock::time_point t_stage = t_start;
  if (!o.quiet) {
    po.progress = [&](std::string_view stage, double f) {
      if (f <= 0.0) {
        t_stage = Clock::now();
        err << "uavplan: " << stage << " ..." << std::endl;
      } else if (f >= 1.0) {
        err << "uavplan: " << stage << " done ("
            << std::chrono::duration<double>(Clock::now() - t_stage).count() << " s)" << std::endl;
      }
    };
  }
  const planner::PlannerResult r = planner::plan_mission(m, po);
  const std::string json = plan::plan_to_json(r.plan);
  if (o.output) {
    plan::write_plan_atomic(r.plan, *o.output);
  } else {
    out << json;
  }
  if (o.save_state) {
    if (r.plan.feasible) {
      util::write_file_atomic(*o.save_state, planner::state_to_bytes(m, r), "state ");
      if (!o.quiet) err << "uavplan: wrote the re-plan state " << o.save_state->string() << '\n';
    } else if (!o.quiet) {
      err << "uavplan: no re-plan state written: the plan is infeasible\n";
    }
  }
  if (o.images) {
    std::filesystem::create_directories(*o.images);
    render::RenderAllOptions ro;
    ro.deltas = r.coarse.deltas;
    for (const auto& f : render::render_all(m, r.plan, *o.images, ro)) {
      if (!o.quiet) err << "uavplan: wrote " << f.string() << '\n';
    }
    if (!r.plan.policy.empty()) {
      // The Fig. 2 letters as text too, one row per line (row 0 first, as in the paper).
      std::string text;
      for (const auto& row : r.plan.policy) text += row + '\n';
      util::write_file_atomic(*o.images / "policy.txt", text);
    }
    if (!r.coarse.deltas.empty()) {
      std::ostringstream csv;
      csv << "episode,max_abs_delta_q\n";
      for (std::size_t i = 0; i < r.coarse.deltas.size(); ++i)
        csv << i + 1 << ',' << r.coarse.deltas[i] << '\n';
      util::write_file_atomic(*o.images / "convergence.csv", csv.str());
    }
  }
  if (!o.quiet) {
    for (const auto& n : r.stats.notes) err << "uavplan: note: " << n << '\n';
    if (const planner::LazyFineStats& z = r.stats.lazy; z.used) {
      err << "uavplan: lazy fine level: " << z.cells_built << " of " << m.grid.macro_count()
          << " cells built (" << z.cells_rebuilt << " rebuilt after eviction), "
          << z.moves_evaluated << " moves evaluated, cache peak " << z.cache_peak_cells
          << " cells / " << static_cast<double>(z.cache_peak_bytes) / (1024.0 * 1024.0)
          << " MiB (capacity " << z.cache_capacity_cells
          << " cells); coarse search: " << z.labels_settled << " labels settled, "
          << z.labels_pushed << " queued, " << z.pending_pushed << " moves queued at their bound\n";
    }
    err << "uavplan: " << (r.plan.feasible ? "feasible" : "INFEASIBLE") << " plan, "
        << r.plan.summary.coarse_steps << " macro moves, " << r.plan.summary.recharges
        << " recharges, " << r.plan.summary.time_s << " s, min battery "
        << r.plan.summary.min_battery << " ("
        << std::chrono::duration<double>(Clock::now() - t_start).count() << " s)\n";
  }
  if (!r.plan.feasible) {
    err << "uavplan: infeasible: " << r.plan.reason << '\n';
    return kExitInfeasible;
  }
  return kExitOk;
}

int cmd_verify(const VerifyCliOptions& o, std::ostream& out, std::ostream& /*err*/) {
  mission::Mission m = mission::read_mission(o.mission);
  if (o.update) m = mission::apply_update(m, mission::read_update(*o.update, m));
  const plan::Plan p = plan::read_plan(o.plan);
  plan::VerifyOptions vo;
  vo.from_time_s = o.from_time_s;
  vo.until_time_s = o.until_time_s;
  if ((o.from_time_s && !std::isfinite(*o.from_time_s)) ||
      (o.until_time_s && !std::isfinite(*o.until_time_s)) ||
      (o.from_time_s && o.until_time_s && *o.from_time_s > *o.until_time_s)) {
    throw mission::InputError("--from-time/--until-time", "",
                              "expected finite times with --from-time <= --until-time");
  }
  const plan::VerifyReport rep = plan::verify_plan(m, p, vo);
  out << plan::format_report(rep);
  return rep.ok() ? kExitOk : kExitInfeasible;
}

namespace {

/// render draws a fleet plan with its mission's UAVs: the plan must have them, and its pads may
/// name only them (verify reports such plans; render cannot draw them).
void check_fleet_for_render(const mission::Mission& m, const plan::Plan& p,
                            const std::filesystem::path& plan_file) {
  if (!p.is_fleet() && m.fleet.empty()) return;
  std::string want, got;
  for (const auto& f : m.fleet) want += (want.empty() ? "" : ", ") + f.id;
  for (const auto& f : p.fleet) got += (got.empty() ? "" : ", ") + f.id;
  if (want != got) {
    throw mission::InputError(plan_file.string(), "/fleet",
                              "expected the mission's fleet [" + want + "], got [" + got + "]");
  }
  for (std::size_t i = 0; i < p.pads.size(); ++i) {
    const auto& id = p.pads[i].uav;
    if (std::none_of(p.fleet.begin(), p.fleet.end(), [&id](const auto& f) { return f.id == id; })) {
      throw mission::InputError(plan_file.string(), "/pads/" + std::to_string(i) + "/uav",
                                "expected the id of a UAV of the fleet, got \"" + id + "\"");
    }
  }
}

}  // namespace

int cmd_render(const RenderCliOptions& o, std::ostream& /*out*/, std::ostream& err) {
  const mission::Mission m = mission::read_mission(o.mission);
  const plan::Plan p = plan::read_plan(o.plan);
  check_fleet_for_render(m, p, o.plan);
  std::filesystem::create_directories(o.output_dir);
  render::RenderAllOptions ro;
  ro.view3d.width_px = o.width_px;
  ro.view3d.height_px = o.height_px;
  for (const auto& f : render::render_all(m, p, o.output_dir, ro))
    err << "uavplan: wrote " << f.string() << '\n';
  return kExitOk;
}

}  // namespace uavplan::app
