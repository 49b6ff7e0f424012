// app/errors — the one place where an exception leaving a command becomes an exit code and one
// line on stderr. What each layer throws, and what it becomes here:
// - util::InputError, from every reader (mission, plan, update, station file) and from the
//   verifier and exporter for a mission they cannot use: exit 2, its what() (FILE: /ptr: ...).
// - geometry::OctomapFileError, from World opening an OctoMap the reader accepted (replaced since
//   it was read): exit 2, "uavplan: OctoMap FILE: reason".
// - std::system_error and std::filesystem::filesystem_error, an output that cannot be written
//   (util's atomic write) or an input folder that cannot be listed: exit 2, "uavplan: what".
// - std::bad_alloc: exit 3, "uavplan: out of memory".
// - Anything else (std::invalid_argument / std::out_of_range from a library precondition, which a
//   validated input never reaches, so it is a bug; render's GL and cairo failures): exit 3,
//   "uavplan: internal error: what".
// CLI11's usage errors are handled in cli.cpp before a command runs (exit 2).
#pragma once

#include <ostream>

namespace uavplan::app {

/// Call inside a catch (...) block: prints the one line for the exception in flight to `err` and
/// returns the exit code above.
int report_current_exception(std::ostream& err);

}  // namespace uavplan::app
