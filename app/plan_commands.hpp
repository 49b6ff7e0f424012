// app/plan_commands — the subcommands that plan, check and draw: plan, verify, render, sweep,
// merge.
// Like commands.hpp, free of CLI11: cli.cpp fills these option structs.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "mission/mission.hpp"

namespace uavplan::app {

/// `uavplan plan MISSION [-o PLAN] [--images DIR] [--seed N] [--coarse M] [--fine M]
/// [--coarse-only] [--threads N] [--save-state FILE] [--quiet]`.
struct PlanOptions {
  std::filesystem::path mission;
  std::optional<std::filesystem::path> output;  ///< none: the plan goes to stdout
  std::optional<std::filesystem::path> images;  ///< render the standard images there
  std::optional<std::uint64_t> seed;            ///< none: the mission's seed
  std::optional<std::string> coarse;            ///< paper | energy | exact (none: mission's)
  std::optional<std::string> fine;              ///< q | exact (none: mission's)
  bool coarse_only{false};
  unsigned threads{0};
  /// Also write the re-plan state (planner/replan_state.hpp) of a feasible plan here.
  std::optional<std::filesystem::path> save_state;
  bool quiet{false};
  std::optional<std::string> policy;  ///< full | route (none: auto, planner::PolicyScope)
  bool eager{false};                  ///< build every cell's fine level up front
};
/// Plans; writes the plan (atomically) even when infeasible. 0 feasible, 1 infeasible.
int cmd_plan(const PlanOptions& o, std::ostream& out, std::ostream& err);

/// `uavplan verify MISSION PLAN [--from-time T] [--until-time T]`: 0 when the plan honours the
/// mission, 1 with violations. The window limits the space checks (re-planned plans,
/// docs/replan.md; plan::VerifyOptions::from_time_s / until_time_s).
struct VerifyCliOptions {
  std::filesystem::path mission;
  std::filesystem::path plan;
  std::optional<double> from_time_s;
  std::optional<double> until_time_s;
  /// Check against MISSION changed by this update file (the new part of a re-planned plan).
  std::optional<std::filesystem::path> update;
};
int cmd_verify(const VerifyCliOptions& o, std::ostream& out, std::ostream& err);

/// `uavplan replan MISSION PLAN UPDATE --at-time T [-o NEW_PLAN] [--images DIR] [--threads N]
/// [--cold] [--state FILE] [--quiet]` (docs/replan.md): re-plans PLAN from the UAV's state at T on
/// the mission changed by UPDATE. 0 feasible, 1 infeasible, 2 bad input (T outside the plan, an
/// infeasible or coarse-only plan, a plan of another mission, a bad update).
struct ReplanCliOptions {
  std::filesystem::path mission;
  std::filesystem::path plan;
  std::filesystem::path update;
  double at_time_s{0.0};
  std::optional<std::filesystem::path> output;  ///< none: the new plan goes to stdout
  std::optional<std::filesystem::path> images;  ///< render the updated mission's images there
  unsigned threads{0};
  bool cold{false};  ///< no warm start (for comparison)
  /// The state `plan --save-state` wrote beside PLAN: no re-planning of the original mission.
  std::optional<std::filesystem::path> state;
  bool quiet{false};
};
int cmd_replan(const ReplanCliOptions& o, std::ostream& out, std::ostream& err);

/// `uavplan render MISSION PLAN -o DIR`.
struct RenderCliOptions {
  std::filesystem::path mission;
  std::filesystem::path plan;
  std::filesystem::path output_dir;
  int width_px{1280};
  int height_px{960};
};
int cmd_render(const RenderCliOptions& o, std::ostream& out, std::ostream& err);

/// `uavplan sweep MISSION --ps MIN:MAX --trials N [-o DIR] [--paper] [--threads N]
/// [--shard I/N | --mpi]`.
struct SweepCliOptions {
  std::filesystem::path mission;
  std::string ps_range{"0:60"};
  int trials{100};
  std::filesystem::path output_dir{"out/sweep"};
  bool paper{false};  ///< also run the paper learner (slow: ~0.1–1 s a trial)
  unsigned threads{0};
  std::optional<std::uint64_t> seed;
  bool quiet{false};
  std::string shard;  ///< "I/N": run part I of N and write DIR/sweep.part-I-of-N.csv; "" = all
  bool mpi{false};    ///< split the trials over the MPI ranks (rank 0 writes the outputs)
};
int cmd_sweep(const SweepCliOptions& o, std::ostream& out, std::ostream& err);
/// The --mpi path (app/mpi_sweep.cpp; without UAVPLAN_MPI app/no_mpi_sweep.cpp: exit 2).
int cmd_sweep_mpi(const SweepCliOptions& o, std::ostream& out, std::ostream& err);

/// `uavplan merge DIR... -o OUT`: the part files of `sweep --shard` → OUT/sweep.csv, sweep.png.
struct MergeCliOptions {
  std::vector<std::filesystem::path> inputs;  ///< folders of part files, or part files
  std::filesystem::path output_dir;
  bool quiet{false};
};
int cmd_merge(const MergeCliOptions& o, std::ostream& out, std::ostream& err);

/// `uavplan radio MISSION --points POINTS.csv [-o OUT.csv]` (SPEC "Radio models").
struct RadioCliOptions {
  std::filesystem::path mission;
  std::filesystem::path points;
  std::optional<std::filesystem::path> output;  ///< none: the CSV goes to stdout
  bool quiet{false};
};
int cmd_radio(const RadioCliOptions& o, std::ostream& out, std::ostream& err);

}  // namespace uavplan::app
