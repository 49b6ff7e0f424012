// `uavplan sweep`: the paper's Fig. 4 experiment on the mission's grid (start, destination,
// no-fly cells, battery per move), n extra random power stations per point; the whole sweep, one
// shard of it (--shard I/N, merged later by `uavplan merge`) or spread over MPI ranks (--mpi).
#include "app/commands.hpp"
#include "app/plan_commands.hpp"
#include "app/sweep_run.hpp"

namespace uavplan::app {

int cmd_sweep(const SweepCliOptions& o, std::ostream& out, std::ostream& err) {
  if (o.mpi) return cmd_sweep_mpi(o, out, err);
  const SweepSetup setup = prepare_sweep(o);
  // Before the trials, which may take hours: an output folder that cannot be made fails now.
  std::filesystem::create_directories(setup.output_dir);
  std::vector<coarse::TrialOutcome> outcomes =
      coarse::run_trials(setup.base, setup.params, setup.jobs, progress_bar(err, o.quiet));
  write_sweep_output(setup, std::move(outcomes), out, err, o.quiet);
  return kExitOk;
}

}  // namespace uavplan::app
