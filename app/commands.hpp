// app/commands — the subcommands of `uavplan`, one translation unit each, free of CLI11: cli.cpp
// parses the command line into these option structs and calls the matching function.
//
// Each function returns the process exit status (ExitCode) and writes only to the given streams.
// Input errors are thrown as mission::InputError and mapped to exit 2 by run_cli.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "mission/mission.hpp"

namespace uavplan::app {

/// SPEC exit codes.
enum ExitCode : int { kExitOk = 0, kExitInfeasible = 1, kExitBadInput = 2, kExitInternal = 3 };

/// `uavplan validate MISSION.json`.
struct ValidateOptions {
  std::filesystem::path mission;
  bool quiet{false};  ///< no progress on stderr (printed for large missions only)
};
/// Reads and validates the mission, prints a short summary to `out`; returns kExitOk.
int cmd_validate(const ValidateOptions& options, std::ostream& out, std::ostream& err);

/// Coverage of one flight altitude, as `validate` reports it.
struct AltitudeCoverage {
  double altitude_m{0.0};
  /// eq. 1 radius over the stations of each type: min and max (none: out of reach / no station).
  std::optional<double> ground_min_m, ground_max_m, aerial_min_m, aerial_max_m;
  int ground_out_of_reach{0};  ///< ground stations whose eq. 1 disc is empty at this altitude
  int aerial_out_of_reach{0};
  double covered_fraction{1.0};  ///< of the sample points (fine-cell centres over the whole area)
};

/// The coverage table of `validate`: for every altitude of the fine grid, eq. 1 radii per
/// station type and the covered fraction sampled with channel::CoverageField at fine-cell centres
/// over the whole area. Large grids are sampled on a coarser regular lattice (every k-th fine
/// cell), chosen so that samples × stations × altitudes stays ≤ ~2·10^7; samples_x/_y say how many.
/// A large mission (mission::large_mission) budgets the lattice by the stations a sample
/// actually looks at (the coverage field's bucket lists) instead of all of them.
struct CoverageSummary {
  std::vector<AltitudeCoverage> levels;
  long long samples_x{0}, samples_y{0};  ///< lattice size per altitude
  bool subsampled{false};                ///< true when not every fine-cell centre was sampled
  long long fine_x{0}, fine_y{0};        ///< fine-cell centres per axis over the whole area
  std::size_t field_bytes{0};            ///< channel::CoverageField::memory_bytes()
  std::size_t bucket_entries{0};         ///< channel::CoverageField::bucket_entries()
};
/// Per-altitude progress of the scan: (altitude index, altitude count); none when empty.
using CoverageProgress = std::function<void(std::size_t done, std::size_t total)>;
CoverageSummary summarize_coverage(const mission::Mission& m,
                                   const CoverageProgress& progress = {});

}  // namespace uavplan::app
