// The update-file reader (mission/update) on input the fuzzer (fuzz/fuzz_update_reader.cpp) found
// or that it cannot reach within its length limit: every such input must be an InputError naming
// the file, never another exception or a crash.
#include "mission/update.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "mission/mission_io.hpp"

namespace {

using ::testing::HasSubstr;
using uavplan::mission::InputError;
using uavplan::mission::Mission;

Mission small_mission() {
  return uavplan::mission::parse_mission(R"({
    "grid": { "rows": 5, "cols": 5, "cell_m": 400 },
    "start": [0, 0], "destination": [4, 4], "power_stations": [[2, 2]],
    "base_stations": [ { "id": "g1", "type": "ground", "position_m": [1000, 1000, 25] } ] })",
                                         "m.json");
}

/// The InputError's text, or a marker naming the other outcome (the test then fails on it).
std::string update_error(const std::string& text) {
  const Mission m = small_mission();
  try {
    (void)uavplan::mission::parse_update(text, "u.json", m);
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("not an InputError: ") + e.what();
  }
  return "no error";
}

// nlohmann refuses 1e400 with out_of_range (not parse_error) while lexing; it escaped the reader.
TEST(UpdateReader, NumberBeyondADoubleIsAnInputError) {
  const std::string what = update_error(
      R"({ "add_no_fly_zones": [ { "center_m": [1e400, 2], "radius_m": 1, "top_m": 1 } ] })");
  EXPECT_THAT(what, HasSubstr("u.json: "));
  EXPECT_THAT(what, HasSubstr("1e400"));
  EXPECT_THAT(what, ::testing::Not(HasSubstr("not an InputError")));
}

// A deeply nested value overflowed the stack (the lists are dumped and re-read as a mission):
// a 2 MB file was a segmentation fault.
TEST(UpdateReader, DeepNestingIsAnInputErrorNotAStackOverflow) {
  const std::size_t levels = 1'000'000;
  for (const std::string& prefix : {std::string(), std::string(R"({ "add_obstacles": )")}) {
    const std::string text =
        prefix + std::string(levels, '[') + std::string(levels, ']') + (prefix.empty() ? "" : "}");
    const std::string what = update_error(text);
    EXPECT_THAT(what, HasSubstr("u.json: "));
    EXPECT_THAT(what, HasSubstr("levels of nested arrays/objects"));
  }
}

TEST(UpdateReader, NestingUpToTheMissionLimitIsRead) {
  // 32 levels (the mission reader's limit): the nesting passes, the value is then refused as a
  // cell ("expected a macro cell"), not as too deep.
  const int depth = uavplan::mission::MissionLimits::max_json_depth;
  const std::string inner(static_cast<std::size_t>(depth - 2), '[');
  const std::string text =
      R"({ "add_no_fly_cells": [)" + inner + "1" + std::string(inner.size(), ']') + "] }";
  const std::string what = update_error(text);
  EXPECT_THAT(what, HasSubstr("u.json: /add_no_fly_cells/0"));
  EXPECT_THAT(what, ::testing::Not(HasSubstr("levels of nested")));
}

}  // namespace
