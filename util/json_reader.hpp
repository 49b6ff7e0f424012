// util/json_reader — the strict JSON reader shared by the mission, plan and update readers:
// parsing that refuses duplicate keys and deep nesting (nlohmann alone keeps the last of two equal
// keys silently), RFC 6901 pointers, typed getters with ranges, and objects that reject unknown
// keys with the nearest known name as a hint. Every failure is a util::InputError naming the file
// and the JSON pointer. nlohmann is only forward-declared here.
#pragma once

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace uavplan::util {

/// RFC 6901: '~' → "~0", '/' → "~1".
std::string escape_pointer_token(std::string_view key);

/// The pointer of an object's field / an array's element below `pointer`.
std::string child(const std::string& pointer, std::string_view key);
std::string child(const std::string& pointer, std::size_t index);

/// What a rejected value was, for the "got ..." part of a message: its JSON text when at most
/// 60 characters, otherwise a truncated string or "an object with N fields" / "an array of N
/// elements".
std::string describe(const nlohmann::json& j);

/// A bound or parameter as text: integral values without exponent ("10000000", not "1e+07"),
/// others as the shortest text that reads back to the same double.
std::string format_number(double v);

/// Case-insensitive Levenshtein distance, for "did you mean" hints.
std::size_t edit_distance(std::string_view a, std::string_view b);

/// "unknown field; did you mean \"x\"?" when a known name is close (edit distance at most
/// max(2, len/3), or one is a prefix of the other), else "unknown field; expected one of: ...".
std::string unknown_field_message(std::string_view key, const std::vector<const char*>& known);

/// An accepted interval of numbers, with its unit for messages ("[0, 1) (fraction ...)").
struct Range {
  double lo;
  double hi;
  bool lo_open{false};
  bool hi_open{false};
  const char* unit{""};

  bool contains(double v) const {
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  std::string text() const;
};

/// Parses JSON text, refusing duplicate keys ("expected each field once, got \"k\" twice" at the
/// key's pointer), more than `max_depth` nested arrays/objects, invalid JSON (with the byte
/// offset) and numbers beyond a double's range (at the value's pointer). Throws InputError(file).
nlohmann::json parse_json_strict(std::string_view text, const std::string& file, int max_depth);

/// A reader of one file: every failure names the file and the JSON pointer.
class JsonReader {
 public:
  explicit JsonReader(std::string file);

  /// Throws InputError(file, pointer, message).
  [[noreturn]] void fail(const std::string& pointer, const std::string& message) const;
  const std::string& file() const { return file_; }

  /// An integer in [lo, hi]; anything else (a float, a string, out of range) fails with
  /// "expected an integer in [lo, hi], got <describe(j)>".
  std::int64_t integer(const nlohmann::json& j, const std::string& pointer, std::int64_t lo,
                       std::int64_t hi) const;
  /// A JSON unsigned integer (all of uint64's range).
  std::uint64_t unsigned_integer(const nlohmann::json& j, const std::string& pointer) const;
  /// Any finite number / a number in `range`.
  double number(const nlohmann::json& j, const std::string& pointer) const;
  double number(const nlohmann::json& j, const std::string& pointer, const Range& range) const;
  /// An array of exactly `n` numbers in `range` (vectors such as position_m); `shape` names it
  /// in the message ("a point [x, y]").
  std::vector<double> numbers(const nlohmann::json& j, const std::string& pointer, std::size_t n,
                              const char* shape, const Range& range) const;
  bool boolean(const nlohmann::json& j, const std::string& pointer) const;
  /// Any string / a non-empty string of at most max_bytes.
  std::string string(const nlohmann::json& j, const std::string& pointer) const;
  std::string string(const nlohmann::json& j, const std::string& pointer,
                     std::size_t max_bytes) const;
  /// j itself when it is an object / an array, else a failure "expected an object, got ...".
  const nlohmann::json& object(const nlohmann::json& j, const std::string& pointer) const;
  const nlohmann::json& array(const nlohmann::json& j, const std::string& pointer) const;
  /// An array of at most max_size elements (`of` names them: "zones").
  const nlohmann::json& array(const nlohmann::json& j, const std::string& pointer, const char* of,
                              std::size_t max_size) const;
  /// A field of an object, or nullptr; require() fails with "missing required field" at pointer.
  static const nlohmann::json* find(const nlohmann::json& obj, const char* key);
  const nlohmann::json& require(const nlohmann::json& obj, const std::string& pointer,
                                const char* key) const;

  /// An object with a fixed set of known keys; unknown keys are rejected on construction with
  /// unknown_field_message().
  class Obj {
   public:
    Obj(const JsonReader& r, const nlohmann::json& j, std::string pointer,
        std::initializer_list<const char*> known);
    const nlohmann::json* find(const char* key) const { return JsonReader::find(j_, key); }
    const nlohmann::json& require(const char* key) const { return r_.require(j_, pointer_, key); }
    /// The same, failing at the field's own pointer: "/destination: required field missing".
    const nlohmann::json& require_field(const char* key) const;
    std::string at(const char* key) const { return child(pointer_, key); }
    const std::string& pointer() const { return pointer_; }

   private:
    const JsonReader& r_;
    const nlohmann::json& j_;
    std::string pointer_;
  };

 private:
  std::string file_;
};

}  // namespace uavplan::util
