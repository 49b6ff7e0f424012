// util/atomic_write — the one way uavplan writes an output file (plans, PNGs, CSV, exports):
// a hidden temporary sibling from mkstemp (unique, so two processes writing the same path never
// share it), fsync, rename over the target, fsync of the folder. A reader sees the old file or
// the complete new one, never a half-written file.
#pragma once

#include <filesystem>
#include <string_view>

namespace uavplan::util {

/// Writes `bytes` to `file` atomically, mode 0644 less the umask. Throws std::system_error
/// "cannot write <what><file>: <step>" (what: e.g. "plan ", may be empty) and leaves no
/// temporary file behind.
void write_file_atomic(const std::filesystem::path& file, std::string_view bytes,
                       std::string_view what = "");

}  // namespace uavplan::util
