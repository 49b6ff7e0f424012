// Test helper: read an ASCII fixture from tests/coarse/fixtures.
#pragma once

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "coarse/macro_map.hpp"

namespace uavplan::coarse::testing {

inline std::string fixture_text(const std::string& name) {
  const std::string path = std::string(UAVPLAN_SOURCE_DIR) + "/tests/coarse/fixtures/" + name;
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open fixture " + path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline MacroMap fixture(const std::string& name, const UniformCosts& costs = {}) {
  return parse_ascii_map(fixture_text(name), costs);
}

}  // namespace uavplan::coarse::testing
