// export/detail/atomic_write — write a text file so that readers see the old file or the whole
// new one: a temp file `.NAME.tmp-XXXXXX` in the same folder, fsync, rename. The same steps as
// plan/plan_io's write_plan_atomic; to be replaced by the project's shared atomic writer (util/)
// once it exists.
#pragma once

#include <filesystem>
#include <string_view>

namespace uavplan::exporter::detail {

/// Throws std::system_error naming the path; on failure `file` is left as it was and the temp
/// file is removed.
void write_text_atomic(const std::filesystem::path& file, std::string_view text);

}  // namespace uavplan::exporter::detail
