// app/sweep_parts — the part files of a sharded sweep (SPEC "Sweeps beyond one machine"):
// `sweep --shard I/N` writes DIR/sweep.part-I-of-N.csv, `merge` reads them back, checks that
// they are the N parts of one sweep and hands every trial's outcome to coarse::aggregate_sweep.
//
// A part file is one identity line, a column header and one row per trial of the part:
//   # uavplan sweep part=2/3 mission_sha256=<64 hex> ps=0:60 trials=1000 seed=1 paper=0 energy=1
//   extra_ps,trial,exact_feasible,energy_feasible,energy_optimal,paper_feasible,paper_gap,...
//   0,1,0,0,0,0,0,0.4275,0
// Flags are 0/1; doubles are written in their shortest round-trip form (std::to_chars), so
// reading them back gives the same bits and the merged sweep.csv equals the single run's.
// Trials are interleaved: part I of N holds the jobs j (coarse::sweep_job_count numbering) with
// j mod N = I − 1, so each part gets every n in equal measure.
#pragma once

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <span>
#include <string>
#include <vector>

#include "coarse/sweep.hpp"

namespace uavplan::app {

/// Part `index` (1-based) of `count`.
struct Shard {
  int index{1};
  int count{1};
  friend bool operator==(const Shard&, const Shard&) = default;
};

/// "I/N" with 1 ≤ I ≤ N ≤ 1 000 000; util::InputError("--shard", "", ...) otherwise.
Shard parse_shard(const std::string& text);

/// The jobs of part `shard` among `job_count`: j ≡ index − 1 (mod count), ascending.
std::vector<std::int64_t> shard_jobs(std::int64_t job_count, Shard shard);

/// "sweep.part-I-of-N.csv".
std::string part_file_name(Shard shard);

/// What makes two parts halves of one sweep: the mission's bytes and every argument that changes
/// a trial or the aggregate (threads do not), and the number of parts.
struct SweepIdentity {
  std::string mission_sha256;  ///< SHA-256 of the mission file's bytes
  int ps_min{0};
  int ps_max{0};
  int trials{1};
  std::uint64_t seed{1};
  bool paper{false};
  bool energy{true};
  int shards{1};
  friend bool operator==(const SweepIdentity&, const SweepIdentity&) = default;
};

/// The parameters aggregate_sweep uses (ps range, trials, seed, which learners ran).
coarse::SweepParams aggregate_params(const SweepIdentity& id);

/// Writes a part file (identity line, header, one row per outcome in the given order).
void write_part_csv(std::ostream& out, const SweepIdentity& id, Shard shard,
                    std::span<const coarse::TrialOutcome> outcomes);

/// One part file as read back.
struct PartFile {
  std::filesystem::path file;
  SweepIdentity id;
  Shard shard;
  std::vector<coarse::TrialOutcome> outcomes;
};

/// Reads `text` (the contents of `file`) strictly: util::InputError("FILE:LINE", "", what was
/// expected) for a malformed line, a trial outside the sweep or outside this part, a trial twice
/// or missing.
PartFile parse_part_csv(const std::string& file, const std::string& text);

/// The part files named by `inputs` (folders: every sweep.part-I-of-N.csv inside; or part files
/// themselves), checked to be the N parts of one sweep: same identity, each of 1..N exactly once,
/// each with all of its trials. util::InputError naming the file and the problem otherwise.
/// Returns the identity and every trial's outcome.
struct MergedSweep {
  SweepIdentity id;
  std::vector<coarse::TrialOutcome> outcomes;
};
MergedSweep read_parts(const std::vector<std::filesystem::path>& inputs);

}  // namespace uavplan::app
