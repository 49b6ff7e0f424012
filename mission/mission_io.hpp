// mission/mission_io — the strict reader of SPEC's mission JSON: text in, a validated Mission or a
// one-line mission::InputError out (`FILE: /json/pointer: expected ..., got ...`).
//
// Every field of SPEC "Mission file" is typed and range-checked; missing optional fields take the
// defaults of mission.hpp (docs/mission.md lists them with their sources in the paper). Unknown
// and duplicate keys are errors (the nearest known name is suggested), sizes are bounded before
// anything is allocated, cells must lie inside the grid, and a named `octomap` file must exist
// (relative paths are resolved against the mission file's folder). The parsing and the
// typed getters are util/json_reader's, shared with the plan and update readers.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string_view>

#include "mission/mission.hpp"

namespace uavplan::mission {

/// Size limits the reader enforces (a 10^6 × 10^6 grid is refused with a message, never allocated).
struct MissionLimits {
  static constexpr int max_rows = 2000;     ///< macro rows and columns each
  static constexpr int max_fine = 200;      ///< fine rows and columns each
  static constexpr int max_altitudes = 32;  ///< fine altitude levels
  /// rows·cols·fine.rows·fine.cols·levels: the default fine grid (20 × 20 × 5) over the largest
  /// macro grid (the lazy fine level builds only the cells the search touches; an
  /// eager plan of such a mission needs ~17 KB a macro cell).
  static constexpr std::uint64_t max_voxels = 8'000'000'000;
  static constexpr std::size_t max_zones = 10'000;
  static constexpr std::size_t max_obstacles = 100'000;
  /// Listed in base_stations (a country's towers). Memory per station is bounded
  /// (about 200 bytes in the Mission, `validate` reports it); the JSON text of 10^6 stations is
  /// ~80 MB, hence max_file_bytes.
  static constexpr std::size_t max_base_stations = 1'000'000;
  static constexpr std::size_t max_station_files = 100;
  static constexpr std::size_t max_station_file_towers = 1'000'000;  ///< kept from all files
  static constexpr std::size_t max_name_bytes = 200;
  /// Bounds the parser's memory: 10^6 listed stations or a 2000 × 2000 grid's no-fly cells fit.
  static constexpr std::uintmax_t max_file_bytes = 256u * 1024u * 1024u;
  static constexpr int max_json_depth = 32;  ///< nesting of arrays/objects in the document
};

/// Reads and validates a mission file. Throws InputError for a missing, unreadable or
/// non-regular file, for text that is not JSON and for every invalid field.
Mission read_mission(const std::filesystem::path& file);

/// Parses and validates mission JSON text. `source_name` names the text in error messages and is
/// the base for relative `octomap` paths (its parent folder). Throws InputError only.
Mission parse_mission(std::string_view json_text, const std::filesystem::path& source_name);

}  // namespace uavplan::mission
