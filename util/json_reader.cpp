#include "util/json_reader.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "util/input_error.hpp"

namespace uavplan::util {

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

std::string format_number(double v) {
  if (std::abs(v) < 1e15 && v == std::floor(v)) return std::to_string(static_cast<std::int64_t>(v));
  std::array<char, 64> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return std::string(buf.data(), r.ptr);
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  auto lower = [](char ch) {
    return (ch >= 'A' && ch <= 'Z') ? static_cast<char>(ch - 'A' + 'a') : ch;
  };
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t subst = prev[j - 1] + (lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, subst});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

namespace {
std::string joined(const std::vector<const char*>& names) {
  std::string s;
  for (const char* k : names) s += (s.empty() ? "" : ", ") + std::string(k);
  return s;
}
}  // namespace

std::string unknown_field_message(std::string_view key, const std::vector<const char*>& known) {
  const char* best = nullptr;
  std::size_t best_d = std::numeric_limits<std::size_t>::max();
  for (const char* k : known) {
    const std::size_t d = edit_distance(key, k);
    if (d < best_d) {
      best_d = d;
      best = k;
    }
  }
  const std::string_view b = best ? best : "";
  const bool prefix = !key.empty() && (b.starts_with(key) || key.starts_with(b));
  if (best && (best_d <= std::max<std::size_t>(2, b.size() / 3) || prefix)) {
    return std::string("unknown field; did you mean \"") + best + "\"?";
  }
  return "unknown field; expected one of: " + joined(known);
}

std::string Range::text() const {
  // Appending (not "(" + format_number(...)) sidesteps a GCC 12 -Wrestrict false positive.
  std::string s(lo_open ? "(" : "[");
  s += format_number(lo);
  s += ", ";
  s += format_number(hi);
  s += hi_open ? ")" : "]";
  if (*unit) {
    s += ' ';
    s += unit;
  }
  return s;
}

// ---------------------------------------------------------------------------------------------
// Parsing with duplicate-key detection and a nesting limit, through a SAX pass whose frames follow
// the document so that every failure has the pointer of where it happened.

namespace {

struct Frame {
  bool object{false};
  std::string token;     ///< current key (object) or element index (array), as a pointer token
  std::size_t count{0};  ///< elements seen so far (array)
  std::set<std::string> keys;
};

std::string pointer_of(const std::vector<Frame>& frames) {
  std::string p;
  for (const auto& f : frames) p += "/" + f.token;
  return p;
}

/// The checks of parse_json_strict as a SAX handler: nlohmann's parser callback (parse with a
/// callback) rescans the enclosing array for discarded values at every object's end, which is
/// quadratic in an array of objects (10^5 base stations: minutes). A first pass through this
/// handler sees the same events in the same order and fails at the same place with the same
/// message; the document is then parsed without a callback.
class StrictSax : public json::json_sax_t {
 public:
  StrictSax(const JsonReader& r, int max_depth) : r_(r), max_depth_(max_depth) {}

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(json::number_integer_t) override { return value(); }
  bool number_unsigned(json::number_unsigned_t) override { return value(); }
  bool number_float(json::number_float_t, const json::string_t&) override { return value(); }
  bool string(json::string_t&) override { return value(); }
  bool binary(json::binary_t&) override { return value(); }
  bool start_object(std::size_t) override { return start(true); }
  bool start_array(std::size_t) override { return start(false); }
  bool end_object() override { return end(); }
  bool end_array() override { return end(); }
  bool key(json::string_t& key) override {
    Frame& f = frames_.back();
    f.token = escape_pointer_token(key);
    if (!f.keys.insert(key).second) {
      r_.fail(pointer_of(frames_), "expected each field once, got \"" + key + "\" twice");
    }
    return true;
  }
  bool parse_error(std::size_t, const std::string&, const json::exception& ex) override {
    if (const auto* e = dynamic_cast<const json::parse_error*>(&ex)) {
      // what() = "[json.exception.parse_error.101] parse error at line 1, column 5: ...".
      std::string what = e->what();
      if (const auto pos = what.find("] ");
          what.starts_with("[json.exception") && pos != std::string::npos) {
        what = what.substr(pos + 2);
      }
      r_.fail("", "not valid JSON: " + what + " (byte " + std::to_string(e->byte) + ")");
    }
    if (dynamic_cast<const json::out_of_range*>(&ex) != nullptr) {
      // nlohmann refuses numbers beyond a double's range (406 "number overflow parsing
      // '1e400'") while lexing them: the frames still say where the value was (an array
      // element not counted).
      begin_element();
      const std::string p = pointer_of(frames_);
      std::string what = ex.what();
      std::string literal = "a number outside the range of a double";
      if (const auto q0 = what.find('\''), q1 = what.rfind('\'');
          q0 != std::string::npos && q1 > q0) {
        literal = what.substr(q0 + 1, q1 - q0 - 1);
      }
      r_.fail(
          p, "expected a finite number (magnitude at most 1.7976931348623157e308), got " + literal);
    }
    r_.fail("", std::string("not valid JSON: ") + ex.what());
    return false;
  }

 private:
  // An element starts inside an array: give it the next index.
  void begin_element() {
    if (!frames_.empty() && !frames_.back().object) {
      frames_.back().token = std::to_string(frames_.back().count++);
    }
  }
  bool value() {
    begin_element();
    return true;
  }
  bool start(bool object) {
    begin_element();
    if (frames_.size() >= static_cast<std::size_t>(max_depth_)) {
      r_.fail(pointer_of(frames_), "expected at most " + std::to_string(max_depth_) +
                                       " levels of nested arrays/objects, got more");
    }
    Frame f;
    f.object = object;
    frames_.push_back(std::move(f));
    return true;
  }
  bool end() {
    frames_.pop_back();
    return true;
  }

  const JsonReader& r_;
  int max_depth_;
  std::vector<Frame> frames_;
};

}  // namespace

json parse_json_strict(std::string_view text, const std::string& file, int max_depth) {
  const JsonReader r(file);
  // 1. The checks (duplicate keys, nesting, syntax, number range), failing where the text does.
  StrictSax sax(r, max_depth);
  json::sax_parse(text.begin(), text.end(), &sax, json::input_format_t::json, /*strict=*/true,
                  /*ignore_comments=*/false);
  // 2. The document: the same text, now known to be valid.
  try {
    return json::parse(text.begin(), text.end(), nullptr, /*allow_exceptions=*/true,
                       /*ignore_comments=*/false);
  } catch (const json::exception& e) {
    r.fail("", std::string("not valid JSON: ") + e.what());
  }
  return json();  // not reached: fail throws
}

// ---------------------------------------------------------------------------------------------
// Typed getters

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

std::uint64_t JsonReader::unsigned_integer(const json& j, const std::string& pointer) const {
  if (!j.is_number_unsigned()) {
    fail(pointer, "expected an integer in [0, 18446744073709551615], got " + describe(j));
  }
  return j.get<std::uint64_t>();
}

double JsonReader::number(const json& j, const std::string& pointer) const {
  if (!j.is_number()) fail(pointer, "expected a number, got " + describe(j));
  const double v = j.get<double>();
  if (!std::isfinite(v))
    fail(pointer, "expected a number, got a number outside the range of a double");
  return v;
}

double JsonReader::number(const json& j, const std::string& pointer, const Range& range) const {
  if (!j.is_number())
    fail(pointer, "expected a number in " + range.text() + ", got " + describe(j));
  const double v = j.get<double>();
  if (!std::isfinite(v) || !range.contains(v)) {
    fail(pointer, "expected a number in " + range.text() + ", got " + describe(j));
  }
  return v;
}

std::vector<double> JsonReader::numbers(const json& j, const std::string& pointer, std::size_t n,
                                        const char* shape, const Range& range) const {
  if (!j.is_array() || j.size() != n) {
    fail(pointer, std::string("expected ") + shape + " (" + std::to_string(n) + " numbers in " +
                      range.text() + "), got " + describe(j));
  }
  std::vector<double> v;
  for (std::size_t i = 0; i < n; ++i) v.push_back(number(j[i], child(pointer, i), range));
  return v;
}

bool JsonReader::boolean(const json& j, const std::string& pointer) const {
  if (!j.is_boolean()) fail(pointer, "expected true or false, got " + describe(j));
  return j.get<bool>();
}

std::string JsonReader::string(const json& j, const std::string& pointer) const {
  if (!j.is_string()) fail(pointer, "expected a string, got " + describe(j));
  return j.get<std::string>();
}

std::string JsonReader::string(const json& j, const std::string& pointer,
                               std::size_t max_bytes) const {
  const std::string expect =
      "expected a non-empty string of at most " + std::to_string(max_bytes) + " bytes";
  if (!j.is_string()) fail(pointer, expect + ", got " + describe(j));
  const auto& s = j.get_ref<const std::string&>();
  if (s.empty() || s.size() > max_bytes) fail(pointer, expect + ", got " + describe(j));
  return s;
}

const json& JsonReader::object(const json& j, const std::string& pointer) const {
  if (!j.is_object()) fail(pointer, "expected an object, got " + describe(j));
  return j;
}

const json& JsonReader::array(const json& j, const std::string& pointer) const {
  if (!j.is_array()) fail(pointer, "expected an array, got " + describe(j));
  return j;
}

const json& JsonReader::array(const json& j, const std::string& pointer, const char* of,
                              std::size_t max_size) const {
  const std::string expect =
      std::string("expected an array of at most ") + std::to_string(max_size) + " " + of;
  if (!j.is_array()) fail(pointer, expect + ", got " + describe(j));
  if (j.size() > max_size)
    fail(pointer, expect + ", got " + std::to_string(j.size()) + " elements");
  return j;
}

const json* JsonReader::find(const json& obj, const char* key) {
  const auto it = obj.find(key);
  return it == obj.end() ? nullptr : &*it;
}

const json& JsonReader::require(const json& obj, const std::string& pointer,
                                const char* key) const {
  const json* v = find(obj, key);
  if (v == nullptr) fail(pointer, std::string("missing required field \"") + key + "\"");
  return *v;
}

JsonReader::Obj::Obj(const JsonReader& r, const json& j, std::string pointer,
                     std::initializer_list<const char*> known)
    : r_(r), j_(j), pointer_(std::move(pointer)) {
  const std::vector<const char*> names(known);
  if (!j.is_object()) {
    r.fail(pointer_, "expected an object (fields: " + joined(names) + "), got " + describe(j));
  }
  for (const auto& item : j.items()) {
    const std::string& key = item.key();
    if (std::none_of(names.begin(), names.end(), [&](const char* k) { return key == k; })) {
      r.fail(child(pointer_, key), unknown_field_message(key, names));
    }
  }
}

const json& JsonReader::Obj::require_field(const char* key) const {
  const json* v = find(key);
  if (v == nullptr) r_.fail(at(key), "required field missing");
  return *v;
}

}  // namespace uavplan::util
