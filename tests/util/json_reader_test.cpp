#include "util/json_reader.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "util/input_error.hpp"

namespace uavplan::util {
namespace {

using ::testing::HasSubstr;
using json = nlohmann::json;

InputError parse_error(const std::string& text, int max_depth = 8) {
  try {
    (void)parse_json_strict(text, "f.json", max_depth);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for " << text;
  return InputError("", "", "");
}

TEST(StrictJson, RefusesADuplicateKeyAtItsPointer) {
  const InputError e = parse_error(R"({"a": {"b": 1, "b": 2}})");
  EXPECT_EQ(e.file(), "f.json");
  EXPECT_EQ(e.pointer(), "/a/b");
  EXPECT_EQ(e.message(), "expected each field once, got \"b\" twice");
  // The same key in two different objects is fine.
  EXPECT_NO_THROW((void)parse_json_strict(R"({"a": {"b": 1}, "c": {"b": 2}})", "f.json", 8));
}

TEST(StrictJson, RefusesNestingDeeperThanTheLimitWithThePointerOfTheDeepestLevel) {
  const InputError e = parse_error(R"({"a": [[[1]]]})", 3);
  EXPECT_EQ(e.pointer(), "/a/0/0");
  EXPECT_EQ(e.message(), "expected at most 3 levels of nested arrays/objects, got more");
  EXPECT_NO_THROW((void)parse_json_strict(R"({"a": [[1]]})", "f.json", 3));
  // 10^5 brackets end as one error, not a stack overflow.
  EXPECT_THAT(parse_error(std::string(100000, '[')).message(), HasSubstr("levels of nested"));
}

TEST(StrictJson, NamesInvalidTextAndOverflowingNumbers) {
  EXPECT_THAT(parse_error("{\"a\": tru}").message(), HasSubstr("not valid JSON: "));
  const InputError big = parse_error(R"({"x": [1, 2, 1e400]})");
  EXPECT_EQ(big.pointer(), "/x/2");
  EXPECT_THAT(big.message(), HasSubstr("got 1e400"));
}

TEST(JsonPointer, EscapesTildeAndSlash) {
  EXPECT_EQ(escape_pointer_token("a~b/c"), "a~0b~1c");
  EXPECT_EQ(child("/x", "a/b"), "/x/a~1b");
  EXPECT_EQ(child("/x", std::size_t{3}), "/x/3");
}

TEST(Describe, ShortValuesVerbatimLongOnesSummarised) {
  EXPECT_EQ(describe(json("abc")), "\"abc\"");
  EXPECT_EQ(describe(json::parse("[1,2]")), "[1,2]");
  json big = json::array();
  for (int i = 0; i < 100; ++i) big.push_back(i);
  EXPECT_EQ(describe(big), "an array of 100 elements");
}

TEST(UnknownField, SuggestsTheNearestNameOrListsThemAll) {
  EXPECT_EQ(unknown_field_message("speed_mp", {"speed_mps", "endurance_s"}),
            "unknown field; did you mean \"speed_mps\"?");
  EXPECT_EQ(unknown_field_message("zzzzzzzz", {"rows", "cols"}),
            "unknown field; expected one of: rows, cols");
  EXPECT_EQ(edit_distance("ROWS", "rows"), 0u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
}

TEST(JsonReader, TypedGettersSayWhatTheyExpected) {
  const JsonReader r("f.json");
  const json doc = json::parse(R"({"n": 1.5, "i": 7, "s": "", "b": 1, "o": {"k": 1, "xy_": 2}})");
  EXPECT_DOUBLE_EQ(r.number(doc["n"], "/n", {0.0, 2.0}), 1.5);
  try {
    (void)r.number(doc["n"], "/n", {0.0, 1.0, false, true, "m"});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "f.json: /n: expected a number in [0, 1) m, got 1.5");
  }
  EXPECT_EQ(r.integer(doc["i"], "/i", 0, 10), 7);
  EXPECT_THROW((void)r.integer(doc["n"], "/n", 0, 10), InputError);
  EXPECT_THROW((void)r.integer(doc["i"], "/i", 0, 6), InputError);
  EXPECT_EQ(r.string(doc["s"], "/s"), "");
  EXPECT_THROW((void)r.string(doc["s"], "/s", 10), InputError);  // must be non-empty
  EXPECT_THROW((void)r.boolean(doc["b"], "/b"), InputError);
  try {
    const JsonReader::Obj o(r, doc["o"], "/o", {"k", "xy"});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.pointer(), "/o/xy_");
    EXPECT_EQ(e.message(), "unknown field; did you mean \"xy\"?");
  }
  const JsonReader::Obj o(r, doc["o"], "/o", {"k", "xy_"});
  EXPECT_NE(o.find("k"), nullptr);
  EXPECT_EQ(o.find("missing"), nullptr);
  try {
    (void)o.require("missing");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "f.json: /o: missing required field \"missing\"");
  }
}

TEST(Range, TextShowsOpenAndClosedEndsAndTheUnit) {
  EXPECT_EQ((Range{0.0, 1e7, true, false, "s"}).text(), "(0, 10000000] s");
  EXPECT_EQ((Range{0.25, 1.0}).text(), "[0.25, 1]");
  EXPECT_TRUE((Range{0.0, 1.0, true, true}).contains(0.5));
  EXPECT_FALSE((Range{0.0, 1.0, true, true}).contains(0.0));
}

}  // namespace
}  // namespace uavplan::util
