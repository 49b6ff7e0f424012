// util/input_error — the one exception type for rejected input (mission, plan, update, station and
// OctoMap files): which file, which field (RFC 6901 JSON pointer, "" for the whole document) and
// what was expected. The CLI maps it to exit 2 and prints what(), always a single line.
#pragma once

#include <stdexcept>
#include <string>

namespace uavplan::util {

/// what() is the one line the CLI prints:
/// `m.json: /base_stations/3/tx_power_dbm: expected a number in [-30, 60] dBm, got "abc"`.
/// Control characters from the input (a newline in a key or file name) are escaped in what(), so
/// the message stays one line; file(), pointer() and message() keep the raw text.
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string pointer, std::string message);
  const std::string& file() const { return file_; }
  const std::string& pointer() const { return pointer_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_, pointer_, message_;
};

}  // namespace uavplan::util
