#include "mission/detail/json_read.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <utility>

#include "mission/mission_io.hpp"

namespace uavplan::mission::detail {

using json = nlohmann::json;

std::string escape_pointer_token(std::string_view key) {
  std::string s;
  for (char ch : key) {
    if (ch == '~') {
      s += "~0";
    } else if (ch == '/') {
      s += "~1";
    } else {
      s += ch;
    }
  }
  return s;
}

std::string child(const std::string& pointer, std::string_view key) {
  return pointer + "/" + escape_pointer_token(key);
}
std::string child(const std::string& pointer, std::size_t index) {
  return pointer + "/" + std::to_string(index);
}

std::string describe(const json& j) {
  constexpr std::size_t max_chars = 60;
  // Parsed text never holds one (nlohmann refuses 1e400), but a DOM built in code may.
  if (j.is_number_float() && !std::isfinite(j.get<double>())) {
    return "a number outside the range of a double";
  }
  std::string text = j.dump(-1, ' ', false, json::error_handler_t::replace);
  if (text.size() <= max_chars) return text;
  if (j.is_string()) return text.substr(0, max_chars - 4) + "...\"";
  if (j.is_object()) return "an object with " + std::to_string(j.size()) + " fields";
  if (j.is_array()) return "an array of " + std::to_string(j.size()) + " elements";
  return text.substr(0, max_chars) + "...";
}

JsonReader::JsonReader(std::string file) : file_(std::move(file)) {}

void JsonReader::fail(const std::string& pointer, const std::string& message) const {
  throw InputError(file_, pointer, message);
}

std::int64_t JsonReader::integer(const json& j, const std::string& pointer, std::int64_t lo,
                                 std::int64_t hi) const {
  const std::string expect =
      "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  if (j.is_number_unsigned()) {
    const auto u = j.get<std::uint64_t>();
    if (u > static_cast<std::uint64_t>(hi)) fail(pointer, expect + ", got " + describe(j));
    const auto v = static_cast<std::int64_t>(u);
    if (v < lo) fail(pointer, expect + ", got " + describe(j));
    return v;
  }
  if (j.is_number_integer()) {
    const auto v = j.get<std::int64_t>();
    if (v < lo || v > hi) fail(pointer, expect + ", got " + describe(j));
    return v;
  }
  fail(pointer, expect + ", got " + describe(j));
}

}  // namespace uavplan::mission::detail
