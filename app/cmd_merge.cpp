// `uavplan merge DIR... -o OUT`: the N part files of a sharded sweep → the sweep.csv and
// sweep.png a single run writes (app/sweep_parts checks that they are the parts of one sweep).
#include "app/commands.hpp"
#include "app/plan_commands.hpp"
#include "app/sweep_parts.hpp"
#include "app/sweep_run.hpp"

namespace uavplan::app {

int cmd_merge(const MergeCliOptions& o, std::ostream& out, std::ostream& err) {
  MergedSweep merged = read_parts(o.inputs);
  write_sweep_result(aggregate_params(merged.id), std::move(merged.outcomes), o.output_dir, out,
                     err, o.quiet);
  return kExitOk;
}

}  // namespace uavplan::app
