// The only translation unit that includes CLI11 (it is slow to compile, DEPENDENCIES.md). Each
// subcommand is declared here with its options and dispatched to its cmd_*() function.
//
// To add a subcommand: declare its options struct and cmd_*() in commands.hpp, implement it in its
// own cmd_*.cpp, then add an add_*() below and one dispatch line in run_cli.
#include "app/cli.hpp"

#include <CLI/CLI.hpp>
#include <cstdlib>
#include <exception>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "app/commands.hpp"
#include "app/errors.hpp"
#include "app/export_command.hpp"
#include "app/plan_commands.hpp"
#include "mission/mission.hpp"

namespace uavplan::app {
namespace {

/// True in the processes of `mpirun … --mpi` other than rank 0, judged from the launcher's
/// environment because a command line that does not parse never reaches MPI_Init: only rank 0
/// reports a usage error, so K ranks print one line, not K.
bool quiet_mpi_rank(int argc, const char* const* argv) {
  bool mpi = false;
  for (int i = 1; i < argc; ++i) mpi = mpi || std::string_view(argv[i]) == "--mpi";
  if (!mpi) return false;
  for (const char* name : {"OMPI_COMM_WORLD_RANK", "PMIX_RANK", "PMI_RANK"}) {
    if (const char* rank = std::getenv(name)) return std::string_view(rank) != "0";
  }
  return false;
}

CLI::App* add_validate(CLI::App& app, ValidateOptions& o) {
  CLI::App* sub = app.add_subcommand(
      "validate", "Check a mission file; print a summary (grid, stations, battery, coverage)");
  sub->add_option("MISSION", o.mission, "mission JSON file (SPEC \"Mission file\")")->required();
  sub->add_flag("-q,--quiet", o.quiet, "no progress on stderr (large missions only print it)");
  return sub;
}

CLI::App* add_plan(CLI::App& app, PlanOptions& o) {
  CLI::App* sub = app.add_subcommand(
      "plan",
      "Plan the mission: coarse route and recharge stops, fine 3D trajectory (SPEC plan file)");
  sub->add_option("MISSION", o.mission, "mission JSON file")->required();
  sub->add_option("-o,--output", o.output, "write the plan here (atomically); default: stdout");
  sub->add_option("--images", o.images,
                  "also render the standard images (and convergence.csv) into DIR");
  sub->add_option("--seed", o.seed, "random seed (default: the mission's seed)");
  sub->add_option("--coarse", o.coarse,
                  "coarse method: paper | energy | exact (default: the mission's)");
  sub->add_option("--fine", o.fine, "fine method: q | exact (default: the mission's)");
  sub->add_flag("--coarse-only", o.coarse_only, "plan the coarse level alone (no trajectory)");
  sub->add_option("--policy", o.policy,
                  "full: the Fig. 2 policy from every cell (every cell's fine level built up "
                  "front) | route: no whole-grid policy, fine level built along the search "
                  "(default: full up to 2500 cells, route above)");
  sub->add_flag("--eager", o.eager,
                "build every cell's fine level up front even with --policy route (comparison)");
  sub->add_option("--threads", o.threads,
                  "worker threads (0 = all cores; the plan does not depend on it)");
  sub->add_option("--save-state", o.save_state,
                  "also write what `replan --state` needs (Q table, voxel maps; docs/replan.md)");
  sub->add_flag("-q,--quiet", o.quiet, "no progress on stderr");
  return sub;
}

CLI::App* add_verify(CLI::App& app, VerifyCliOptions& o) {
  CLI::App* sub = app.add_subcommand(
      "verify",
      "Check a plan against its mission independently of the planner (exit 1 on violations)");
  sub->add_option("MISSION", o.mission, "mission JSON file")->required();
  sub->add_option("PLAN", o.plan, "plan JSON file")->required();
  sub->add_option(
      "--from-time", o.from_time_s,
      "check space (zones, clearance, coverage) only from this time on (s; re-planned plans)");
  sub->add_option("--until-time", o.until_time_s,
                  "check space only up to this time (s; the flown part of a re-planned plan)");
  sub->add_option(
      "--update", o.update,
      "apply this map update to MISSION first (with --from-time T: the re-planned part)");
  return sub;
}

CLI::App* add_replan(CLI::App& app, ReplanCliOptions& o) {
  CLI::App* sub = app.add_subcommand(
      "replan", "Re-plan a plan from the UAV's state at time T on a changed map (docs/replan.md)");
  sub->add_option("MISSION", o.mission, "mission JSON file the plan was made for")->required();
  sub->add_option("PLAN", o.plan, "plan JSON file (feasible, with a trajectory)")->required();
  sub->add_option("UPDATE", o.update,
                  "update JSON file: stations moved/removed/added, zones, cells, boxes")
      ->required();
  sub->add_option("--at-time", o.at_time_s, "time T of the change, in [0, end of the plan] s")
      ->required();
  sub->add_option("-o,--output", o.output, "write the new plan here (atomically); default: stdout");
  sub->add_option("--images", o.images, "also render the new plan on the updated mission into DIR");
  sub->add_option("--threads", o.threads,
                  "worker threads (0 = all cores; the plan does not depend on it)");
  sub->add_flag("--cold", o.cold, "do not warm-start the coarse learner (for comparison)");
  sub->add_option("--state", o.state,
                  "the state `plan --save-state` wrote for PLAN: no re-planning of the original "
                  "mission, only the voxel maps the update touches are rebuilt");
  sub->add_flag("-q,--quiet", o.quiet, "no progress on stderr");
  return sub;
}

CLI::App* add_render(CLI::App& app, RenderCliOptions& o) {
  CLI::App* sub =
      app.add_subcommand("render", "Render a plan's images (3D views and figures) as PNG");
  sub->add_option("MISSION", o.mission, "mission JSON file")->required();
  sub->add_option("PLAN", o.plan, "plan JSON file")->required();
  sub->add_option("-o,--output", o.output_dir, "output folder")->required();
  sub->add_option("--width", o.width_px, "3D image width in pixels")->check(CLI::Range(64, 8192));
  sub->add_option("--height", o.height_px, "3D image height in pixels")
      ->check(CLI::Range(64, 8192));
  return sub;
}

CLI::App* add_radio(CLI::App& app, RadioCliOptions& o) {
  CLI::App* sub = app.add_subcommand(
      "radio", "Per point: the best base station and every quantity of the coverage rule");
  sub->add_option("MISSION", o.mission, "mission JSON file (stations and radio model)")->required();
  sub->add_option("--points", o.points, "CSV with the header x_m,y_m,z_m")->required();
  sub->add_option("-o,--output", o.output, "output CSV (default: stdout)");
  sub->add_flag("-q,--quiet", o.quiet, "no summary line on stderr");
  return sub;
}

CLI::App* add_sweep(CLI::App& app, SweepCliOptions& o) {
  CLI::App* sub = app.add_subcommand(
      "sweep",
      "The paper's Fig. 4: success rate against the number of extra random power stations");
  sub->add_option("MISSION", o.mission,
                  "mission JSON file (grid, start, destination, no-fly, battery)")
      ->required();
  sub->add_option("--ps", o.ps_range, "range of extra power stations MIN:MAX")->required();
  sub->add_option("--trials", o.trials, "trials per number of power stations")->required();
  sub->add_option("-o,--output", o.output_dir, "output folder for sweep.csv and sweep.png");
  sub->add_flag("--paper", o.paper, "also run the paper learner (slow)");
  sub->add_option("--threads", o.threads,
                  "worker threads (0 = all cores; results do not depend on it)");
  sub->add_option("--seed", o.seed, "random seed (default: the mission's seed)");
  sub->add_flag("-q,--quiet", o.quiet, "no progress bar on stderr");
  sub->add_option("--shard", o.shard,
                  "run part I of N (I/N, trials interleaved) and write DIR/sweep.part-I-of-N.csv "
                  "for 'uavplan merge'");
  sub->add_flag("--mpi", o.mpi,
                "split the trials over the ranks of mpirun (rank 0 writes the outputs)");
  return sub;
}

CLI::App* add_merge(CLI::App& app, MergeCliOptions& o) {
  CLI::App* sub = app.add_subcommand(
      "merge", "Merge the part files of 'sweep --shard I/N' into sweep.csv and sweep.png");
  sub->add_option("DIR", o.inputs, "folders holding sweep.part-I-of-N.csv files (or the files)")
      ->required();
  sub->add_option("-o,--output", o.output_dir, "output folder for sweep.csv and sweep.png")
      ->required();
  sub->add_flag("-q,--quiet", o.quiet, "no message on stderr");
  return sub;
}

CLI::App* add_export(CLI::App& app, ExportCliOptions& o) {
  CLI::App* sub = app.add_subcommand(
      "export", "Export a plan of a geo-referenced mission: QGroundControl legs or GeoJSON");
  sub->add_option("MISSION", o.mission, "mission JSON file with an origin")->required();
  sub->add_option("PLAN", o.plan, "plan JSON file")->required();
  sub->add_option("--format", o.format,
                  "qgc (DIR/leg-NN.plan) | geojson (DIR/plan.geojson) | octomap (DIR/route.bt)")
      ->required();
  sub->add_option("-o,--output", o.output_dir, "output folder")->required();
  return sub;
}

}  // namespace

int run_cli(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  CLI::App app{"uavplan - hierarchical RL path planner for cellular-connected UAVs", "uavplan"};
  app.require_subcommand(1);
  app.fallthrough(false);

  ValidateOptions validate;
  CLI::App* validate_cmd = add_validate(app, validate);
  PlanOptions plan;
  CLI::App* plan_cmd = add_plan(app, plan);
  VerifyCliOptions verify;
  CLI::App* verify_cmd = add_verify(app, verify);
  ReplanCliOptions replan;
  CLI::App* replan_cmd = add_replan(app, replan);
  RenderCliOptions render;
  CLI::App* render_cmd = add_render(app, render);
  SweepCliOptions sweep;
  CLI::App* sweep_cmd = add_sweep(app, sweep);
  RadioCliOptions radio;
  CLI::App* radio_cmd = add_radio(app, radio);
  MergeCliOptions merge;
  CLI::App* merge_cmd = add_merge(app, merge);
  ExportCliOptions export_options;
  CLI::App* export_cmd = add_export(app, export_options);

  // CLI11 reports an unknown first word as "A subcommand is required"; name it instead.
  if (argc > 1 && argv[1][0] != '-') {
    try {
      (void)app.get_subcommand(argv[1]);
    } catch (const CLI::OptionNotFound&) {
      std::string names;
      for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
        names += (names.empty() ? "" : ", ") + sub->get_name();
      }
      err << "uavplan: usage error: unknown subcommand \"" << argv[1]
          << "\"; expected one of: " << names << " (run 'uavplan --help')\n";
      return kExitBadInput;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e, out, err);  // prints usage to `out`, returns 0
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e, out, err);
  } catch (const CLI::ParseError& e) {
    // One clear line; usage errors are "bad input" (exit 2), not CLI11's own codes.
    if (quiet_mpi_rank(argc, argv)) return kExitBadInput;
    err << "uavplan: usage error: " << e.what() << " (run 'uavplan --help')\n";
    return kExitBadInput;
  }

  try {
    if (validate_cmd->parsed()) return cmd_validate(validate, out, err);
    if (plan_cmd->parsed()) return cmd_plan(plan, out, err);
    if (verify_cmd->parsed()) return cmd_verify(verify, out, err);
    if (replan_cmd->parsed()) return cmd_replan(replan, out, err);
    if (render_cmd->parsed()) return cmd_render(render, out, err);
    if (sweep_cmd->parsed()) return cmd_sweep(sweep, out, err);
    if (radio_cmd->parsed()) return cmd_radio(radio, out, err);
    if (merge_cmd->parsed()) return cmd_merge(merge, out, err);
    if (export_cmd->parsed()) return cmd_export(export_options, out, err);
  } catch (...) {
    return report_current_exception(err);
  }
  err << "uavplan: usage error: no subcommand given (run 'uavplan --help')\n";
  return kExitBadInput;
}

}  // namespace uavplan::app
