#include "util/input_error.hpp"

#include <cstdio>
#include <utility>

namespace uavplan::util {
namespace {

/// Bytes below 0x20 and DEL as \n, \t, \r or \xHH: a message must stay one line.
std::string one_line(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (const char ch : s) {
    const auto u = static_cast<unsigned char>(ch);
    if (u >= 0x20 && u != 0x7f) {
      out += ch;
    } else if (ch == '\n') {
      out += "\\n";
    } else if (ch == '\t') {
      out += "\\t";
    } else if (ch == '\r') {
      out += "\\r";
    } else {
      char buf[5];
      std::snprintf(buf, sizeof buf, "\\x%02x", u);
      out += buf;
    }
  }
  return out;
}

std::string join_error(const std::string& file, const std::string& pointer,
                       const std::string& message) {
  std::string s = file.empty() ? std::string("<mission>") : file;
  s += ": ";
  if (!pointer.empty()) s += pointer + ": ";
  return one_line(s + message);
}

}  // namespace

InputError::InputError(std::string file, std::string pointer, std::string message)
    : std::runtime_error(join_error(file, pointer, message)),
      file_(std::move(file)),
      pointer_(std::move(pointer)),
      message_(std::move(message)) {}

}  // namespace uavplan::util
