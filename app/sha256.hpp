// app/sha256 — SHA-256 (FIPS 180-4) of a byte string, as 64 lower-case hex digits. It names the
// mission a sweep ran on in its part files, so `merge` can refuse parts of different missions;
// a cryptographic hash because part files travel between machines and users (sha256sum agrees).
#pragma once

#include <string>
#include <string_view>

namespace uavplan::app {

/// SHA-256 of `bytes`, hex encoded (64 characters, lower case).
std::string sha256_hex(std::string_view bytes);

}  // namespace uavplan::app
