// mission/station_file — base stations from a cell-tower file in OpenCelliD's CSV layout (SPEC
// "Geo-referencing, station files"), read as a stream: memory grows with the towers kept, not
// with the rows (real exports hold 10^4–10^6 rows).
//
// Layout (OpenCelliD's cell_towers.csv), one tower per row, header row optional:
//   radio,mcc,net,area,cell,unit,lon,lat,range,samples,changeable,created,updated,averageSignal
// Parsing is RFC 4180 (libcsv in strict mode: quoted fields, "" escapes, LF or CRLF line ends,
// a leading UTF-8 BOM skipped, empty lines ignored). Every row is checked column by column; the
// ranges accepted are listed in docs/stations.md and at kColumns in station_file.cpp. A row of
// another radio, or outside the area, is skipped and counted; an id `RADIO-mcc-net-area-cell`
// seen before among the kept rows is a duplicate: the first row is kept, the later ones counted.
// Anything malformed is a StationFileError naming file, line and column:
//   towers.csv:3: lat: expected a number in [-90, 90], got "forty-eight"
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <istream>
#include <string>
#include <vector>

#include "mission/geo.hpp"
#include "mission/mission.hpp"

namespace uavplan::mission {

/// The radios OpenCelliD lists (column `radio`).
inline constexpr const char* kOpenCellIdRadios[] = {"GSM", "UMTS", "CDMA", "LTE", "NR"};

/// One tower row that was kept.
struct CellTower {
  std::string id;     ///< RADIO-mcc-net-area-cell, e.g. "LTE-262-1-4711-123456"
  std::string radio;  ///< GSM | UMTS | CDMA | LTE | NR
  int mcc{0};
  int net{0};
  std::int64_t area{0};
  std::int64_t cell{0};
  double lon_deg{0.0};
  double lat_deg{0.0};
  Eigen::Vector2d position_m{0.0, 0.0};  ///< world-frame x, y (GeoFrame::horizontal_m)
  std::int64_t range_m{0};               ///< OpenCelliD's coverage estimate; informative only
  std::int64_t samples{0};
  std::size_t line{0};  ///< line of the row in the file (1-based), for messages
};

/// What to keep.
struct StationFileFilter {
  /// Radios to keep (names from kOpenCellIdRadios); empty keeps every radio.
  std::vector<std::string> radios;
  /// The area: true when a tower at world-frame x, y is inside. Empty keeps every position.
  std::function<bool(const Eigen::Vector2d& position_m)> inside;
};

/// Row counts (StationFileCounts) are in mission.hpp: the Mission value keeps them.

/// The towers kept, in file order, and the counts.
struct StationFileResult {
  std::vector<CellTower> towers;
  StationFileCounts counts;
};

/// A malformed station file: what() is `FILE:LINE: COLUMN: expected …, got "…"` (or
/// `FILE:LINE: expected …` when no single column is at fault, `FILE: …` for the whole file).
/// It is a mission::InputError, so the CLI reports it like every other bad input (exit 2):
/// file() = "FILE:LINE", pointer() = "" (a CSV has no JSON pointer), message() = "COLUMN: …".
class StationFileError : public InputError {
 public:
  StationFileError(const std::string& file, std::size_t line, std::string column,
                   const std::string& message);
  const std::string& path() const { return path_; }      ///< the file as named in the message
  std::size_t line() const { return line_; }             ///< 1-based; 0 when no line applies
  const std::string& column() const { return column_; }  ///< "" when no single column

 private:
  std::string path_;
  std::size_t line_;
  std::string column_;
};

/// Reads an OpenCelliD file. `display_name` names it in messages (default: file as given).
/// Throws StationFileError for an unreadable file or any malformed row, and
/// std::invalid_argument for a radio name in the filter that OpenCelliD does not use.
StationFileResult read_opencellid(const std::filesystem::path& file, const GeoFrame& frame,
                                  const StationFileFilter& filter, std::string display_name = {});

/// The same from a stream (binary mode), read in blocks of 64 KiB.
StationFileResult read_opencellid(std::istream& in, const std::string& display_name,
                                  const GeoFrame& frame, const StationFileFilter& filter);

/// One line for `validate`: "412 rows: 180 kept inside the area, 232 skipped: other radio 100,
/// outside 120, duplicate 12" (the skipped part reads "0 skipped" when nothing was skipped).
std::string summary_line(const StationFileCounts& counts);

}  // namespace uavplan::mission
