// libFuzzer target over the OpenCelliD station-file reader: any bytes must give towers and
// counts or a mission::StationFileError — never a crash, a hang, a sanitizer report or another
// exception type. Also checks the counts' invariant rows = kept + skipped.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "mission/station_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const uavplan::mission::GeoFrame frame({48.1, 11.45, 520.0});
  uavplan::mission::StationFileFilter filter;
  filter.radios = {"LTE", "NR"};
  filter.inside = [](const Eigen::Vector2d& p) {
    return p.x() >= 0 && p.x() < 16000 && p.y() >= 0 && p.y() < 16000;
  };
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size),  // NOLINT
                        std::ios::binary);
  try {
    const auto r = uavplan::mission::read_opencellid(in, "fuzz.csv", frame, filter);
    const auto& c = r.counts;
    if (c.rows != c.kept + c.other_radio + c.outside + c.duplicate || r.towers.size() != c.kept)
      __builtin_trap();
  } catch (const uavplan::mission::StationFileError& e) {
    const std::string what = e.what();
    if (what.find('\n') != std::string::npos || e.message().empty() || !e.pointer().empty())
      __builtin_trap();
  }
  return 0;
}
