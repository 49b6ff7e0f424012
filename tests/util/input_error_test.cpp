#include "util/input_error.hpp"

#include <gtest/gtest.h>

#include <string>

namespace uavplan::util {
namespace {

TEST(InputError, WhatIsOneLineFilePointerMessage) {
  const InputError e("m.json", "/uav/speed_mps", "expected a number");
  EXPECT_EQ(std::string(e.what()), "m.json: /uav/speed_mps: expected a number");
  EXPECT_EQ(std::string(InputError("m.json", "", "empty file").what()), "m.json: empty file");
  EXPECT_EQ(std::string(InputError("", "", "x").what()), "<mission>: x");
}

TEST(InputError, ControlCharactersFromTheInputAreEscapedInWhatOnly) {
  const InputError e("a\nb.json", "/k\t", std::string("got \"\x01\""));
  EXPECT_EQ(std::string(e.what()), "a\\nb.json: /k\\t: got \"\\x01\"");
  EXPECT_EQ(e.file(), "a\nb.json");
  EXPECT_EQ(e.message(), "got \"\x01\"");
}

}  // namespace
}  // namespace uavplan::util
