// Small helpers shared by the coarse benchmarks: a wall clock, medians, fixture loading.
#pragma once

#include <algorithm>
#include <chrono>
#include <ctime>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "coarse/macro_map.hpp"

namespace uavplan::coarse::bench {

inline double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// CPU time of the process (single-threaded benches: of the thread).
inline double cpu_s() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

inline double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

inline MacroMap load_fixture(const std::string& name, const UniformCosts& costs = {}) {
  const std::string path = std::string(UAVPLAN_SOURCE_DIR) + "/tests/coarse/fixtures/" + name;
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_ascii_map(ss.str(), costs);
}

/// The default mission's UAV (data/default.json): 13.333333333333334 m/s, 600 s, 800 m cells.
inline UniformCosts default_mission_costs() { return {800.0, 13.333333333333334, 600.0}; }

}  // namespace uavplan::coarse::bench
