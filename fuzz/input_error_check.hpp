// The contract of a reader's InputError (SPEC: one clear message naming the file, the field and
// the expectation), checked by every JSON fuzzer on each error: what() is one line, the message is
// not empty, and the pointer is empty or an RFC 6901 pointer ("/a~1b" for the key "a/b").
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "mission/mission.hpp"

namespace uavplan::fuzz {

inline bool well_formed(const mission::InputError& e) {
  const std::string_view what = e.what();
  const std::string& p = e.pointer();
  if (what.find('\n') != std::string_view::npos || e.message().empty()) return false;
  if (!p.empty() && p.front() != '/') return false;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p[i] == '~' && (i + 1 == p.size() || (p[i + 1] != '0' && p[i + 1] != '1'))) return false;
  }
  return true;
}

}  // namespace uavplan::fuzz
