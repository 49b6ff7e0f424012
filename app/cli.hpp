// app/cli — the `uavplan` command line (SPEC "Command line"): parses argv with CLI11 and runs one
// subcommand, writing to the given streams so that tests can run it in-process.
//
// Exit status (SPEC): 0 success; 1 infeasible mission or failed verify; 2 bad input or usage
// (one line naming file, JSON pointer and expectation); --help prints usage and returns 0.
// An unexpected internal exception prints "uavplan: internal error: ..." and returns 3.
#pragma once

#include <ostream>

namespace uavplan::app {

/// Runs `uavplan` with argv[0..argc) and returns its exit status.
int run_cli(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

}  // namespace uavplan::app
