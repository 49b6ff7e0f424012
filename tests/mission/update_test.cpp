// The update-file reader (mission/update) on input the fuzzer (fuzz/fuzz_update_reader.cpp) found
// or that it cannot reach within its length limit: every such input must be a one-line InputError
// naming the file, never another exception or a crash.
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

// A key or an id from the input may hold control characters; the error stays one line (SPEC: one
// clear message) with them written as \n, \t or \xHH. The update fuzzer found a key "a\nb".
TEST(UpdateReader, ControlCharactersInKeysAndIdsStayOnOneLine) {
  const std::string key = update_error(R"({ "add\nzones\u0001": [] })");
  EXPECT_THAT(key, HasSubstr("u.json: /add\\nzones\\x01: unknown field"));
  EXPECT_EQ(key.find('\n'), std::string::npos) << key;
  const std::string id = update_error(R"({ "remove_base_stations": ["g\t1\n"] })");
  EXPECT_THAT(id, HasSubstr("got \"g\\t1\\n\""));
  EXPECT_EQ(id.find('\n'), std::string::npos) << id;
}

TEST(MissionReaderError, AKeyWithANewlineStaysOnOneLine) {
  try {
    (void)uavplan::mission::parse_mission(R"({ "uav": { "speed\nmps": 1 } })", "m.json");
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_THAT(what, HasSubstr("m.json: /uav/speed\\nmps: unknown field"));
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    EXPECT_EQ(e.pointer(), "/uav/speed\nmps");  // the pointer itself is the exact key
  }
}

// RFC 6901: '~' and '/' in a key are written ~0 and ~1 in the pointer.
TEST(UpdateReader, UnknownKeysAreEscapedInThePointer) {
  EXPECT_THAT(update_error(R"({ "add/zones~": [] })"), HasSubstr("u.json: /add~1zones~0: unknown"));
  EXPECT_THAT(update_error(R"({ "move_base_stations": [ { "id": "g1", "p/m": [1, 2, 3] } ] })"),
              HasSubstr("u.json: /move_base_stations/0/p~1m: unknown"));
}

}  // namespace
