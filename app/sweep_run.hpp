// app/sweep_run — what `sweep` (one process, a shard, or an MPI rank) and `merge` share: the
// checked setup of a sweep from its command line, the progress bar, and the outputs (a part file
// for a shard; otherwise sweep.csv, sweep.png and the CSV on stdout), so that every way of running
// a sweep writes the same bytes.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "app/plan_commands.hpp"
#include "app/sweep_parts.hpp"
#include "coarse/macro_map.hpp"
#include "coarse/sweep.hpp"

namespace uavplan::app {

/// A sweep ready to run: every input read and checked.
struct SweepSetup {
  coarse::MacroMap base;
  coarse::SweepParams params;
  SweepIdentity identity;
  std::optional<Shard> shard;      ///< set with --shard: write a part file
  std::vector<std::int64_t> jobs;  ///< the trials to run (all, or the shard's)
  std::filesystem::path output_dir;
};

/// Reads and checks the mission and the arguments (util::InputError, exit 2, otherwise). Creates
/// no file or folder.
SweepSetup prepare_sweep(const SweepCliOptions& o);

/// The progress bar on `err` ("sweep [####    ] done/total trials"; `label` after "sweep"), or
/// nothing when quiet. Expects serialised calls (run_trials serialises them).
coarse::SweepProgress progress_bar(std::ostream& err, bool quiet, const std::string& label = "");

/// Writes the result of `setup` from the outcomes of its jobs (any order): with a shard its part
/// file; otherwise as write_sweep_result.
void write_sweep_output(const SweepSetup& setup, std::vector<coarse::TrialOutcome> outcomes,
                        std::ostream& out, std::ostream& err, bool quiet);

/// Aggregates every trial of a sweep and writes DIR/sweep.csv, DIR/sweep.png and the CSV on
/// `out` (creating DIR).
void write_sweep_result(const coarse::SweepParams& params,
                        std::vector<coarse::TrialOutcome> outcomes,
                        const std::filesystem::path& output_dir, std::ostream& out,
                        std::ostream& err, bool quiet);

}  // namespace uavplan::app
