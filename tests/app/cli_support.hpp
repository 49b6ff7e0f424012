// Test support shared by tests/app: runs the command line in-process (app::run_cli, argv[0]
// "uavplan") and keeps its exit status and both output streams.
#pragma once

#include <sstream>
#include <string>
#include <vector>

#include "app/cli.hpp"

namespace uavplan::testing {

struct CliResult {
  int code{-1};
  std::string out, err;
};

/// `uavplan ARGS...` through run_cli; `args` excludes the program name.
inline CliResult run(const std::vector<std::string>& args) {
  std::vector<const char*> argv{"uavplan"};
  for (const auto& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  CliResult r;
  r.code = uavplan::app::run_cli(static_cast<int>(argv.size()), argv.data(), out, err);
  r.out = out.str();
  r.err = err.str();
  return r;
}

}  // namespace uavplan::testing
