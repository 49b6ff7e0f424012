// export/detail/json_text — the few pieces of JSON text the exporters write by hand: numbers in
// a fixed or shortest form (std::to_chars: locale-independent, the same bytes everywhere) and
// escaped strings. Hand-written because the formats fix the decimals of coordinates.
#pragma once

#include <array>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>
#include <string_view>

namespace uavplan::exporter::detail {

/// v with exactly `decimals` decimals ("48.1234567890"); -0 is written as 0.
inline std::string fixed(double v, int decimals) {
  if (!std::isfinite(v)) throw std::invalid_argument("export: a coordinate is not finite");
  std::array<char, 64> buf{};
  auto r =
      std::to_chars(buf.data(), buf.data() + buf.size(), v, std::chars_format::fixed, decimals);
  std::string s(buf.data(), r.ptr);
  if (s.find_first_not_of("-0.") == std::string::npos && s.front() == '-') s.erase(0, 1);
  return s;
}

/// The shortest text that reads back to v ("13.333333333333334", "600"); -0 as 0.
inline std::string shortest(double v) {
  if (!std::isfinite(v)) throw std::invalid_argument("export: a number is not finite");
  if (v == 0.0) return "0";
  std::array<char, 64> buf{};
  auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return {buf.data(), r.ptr};
}

/// A JSON string literal: quotes, backslashes and control characters escaped, UTF-8 kept.
inline std::string quote(std::string_view s) {
  std::string out = "\"";
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += ch;
    } else if (c < 0x20) {
      static constexpr char hex[] = "0123456789abcdef";
      out += "\\u00";
      out += hex[c >> 4];
      out += hex[c & 15];
    } else {
      out += ch;
    }
  }
  return out + '"';
}

}  // namespace uavplan::exporter::detail
