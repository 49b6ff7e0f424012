// mission/detail/json_read — the pieces of a strict JSON reader that the mission reader
// (mission/mission_io.cpp) and the plan reader (plan/plan_io.cpp) share: RFC 6901 JSON
// pointers, describe() for the "got ..." part of a message, and a reader base whose failures
// are mission::InputError(file, pointer, message) with the typed integer getter on top.
// Internal (detail/): nlohmann is only forward-declared here; a user links nlohmann_json itself.
#pragma once

#include <cstddef>
#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <string_view>

namespace uavplan::mission::detail {

/// RFC 6901: '~' → "~0", '/' → "~1".
std::string escape_pointer_token(std::string_view key);

/// The pointer of an object's field / an array's element below `pointer`.
std::string child(const std::string& pointer, std::string_view key);
std::string child(const std::string& pointer, std::size_t index);

/// What a rejected value was, for the "got ..." part of a message: its JSON text when at most
/// 60 characters, otherwise a truncated string or "an object with N fields" / "an array of N
/// elements".
std::string describe(const nlohmann::json& j);

/// A reader of one file: every failure names the file and the JSON pointer.
class JsonReader {
 public:
  explicit JsonReader(std::string file);

  /// Throws mission::InputError(file, pointer, message).
  [[noreturn]] void fail(const std::string& pointer, const std::string& message) const;
  const std::string& file() const { return file_; }

  /// An integer in [lo, hi]; anything else (a float, a string, out of range) fails with
  /// "expected an integer in [lo, hi], got <describe(j)>".
  std::int64_t integer(const nlohmann::json& j, const std::string& pointer, std::int64_t lo,
                       std::int64_t hi) const;

 private:
  std::string file_;
};

}  // namespace uavplan::mission::detail
