// mission/station_file at the size of a real OpenCelliD export: 10^6 generated rows (~80 MB) are
// read with a filter that keeps 1% of them, and the process's peak resident memory may grow by
// a few MiB only (a reader that held the rows would need > 100 MiB). Counts are checked exactly;
// the time is printed, never asserted (bench/ is for speed).
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>

#include "mission/station_file.hpp"
#include "tests/mission/test_support.hpp"

namespace uavplan::mission {
namespace {

long peak_rss_kib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;  // KiB on Linux
}

TEST(StationFileLarge, MillionRowsInBoundedMemory) {
  constexpr int kRows = 1'000'000;
  const testing::TempDir dir;
  const auto path = dir.path() / "cell_towers.csv";
  {
    // Row i: radio cycles GSM, UMTS, LTE, NR, LTE; rows with i % 500 < 5 lie inside the 16 km
    // area, the rest 0.5° further east; rows with i % 1000 == 502 repeat the id of row i − 500
    // (same radio, cell, and net/area derived from the cell): duplicates of a kept tower.
    std::ofstream out(path, std::ios::binary);
    out << "radio,mcc,net,area,cell,unit,lon,lat,range,samples,changeable,created,updated,"
           "averageSignal\n";
    static const char* radios[] = {"GSM", "UMTS", "LTE", "NR", "LTE"};
    char line[200];
    for (int i = 0; i < kRows; ++i) {
      const int cell = i % 1000 == 502 ? i - 500 : i;
      const bool in_area = i % 500 < 5;
      const double lon = 11.45 + (in_area ? 0.001 * (i % 200) : 0.5 + 1e-6 * (i % 1000));
      const double lat = 48.1 + 0.0005 * (i % 280);
      const int n =
          std::snprintf(line, sizeof line,
                        "%s,262,%d,%d,%d,0,%.6f,%.6f,1200,%d,1,1459692397,1600000000,"
                        "-87\n",
                        radios[i % 5], 1 + cell % 3, 4000 + cell % 97, cell, lon, lat, i % 50);
      out.write(line, n);
    }
  }
  const auto bytes = std::filesystem::file_size(path);

  const GeoFrame frame(GeoOrigin{48.1, 11.45, 520.0});
  StationFileFilter filter;
  filter.radios = {"LTE", "NR"};
  filter.inside = [](const Eigen::Vector2d& p) {
    return p.x() >= 0 && p.x() < 16000 && p.y() >= 0 && p.y() < 16000;
  };
  const long before_kib = peak_rss_kib();
  const auto t0 = std::chrono::steady_clock::now();
  const StationFileResult r = read_opencellid(path, frame, filter);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const long growth_kib = peak_rss_kib() - before_kib;

  // Expected counts, by the generator's construction (the reader's order: radio, area, id).
  long other = 0, outside = 0, kept = 0, duplicate = 0;
  for (int i = 0; i < kRows; ++i) {
    if (i % 5 < 2) {
      ++other;
    } else if (i % 500 >= 5) {
      ++outside;
    } else if (i % 1000 == 502) {
      ++duplicate;
    } else {
      ++kept;
    }
  }
  EXPECT_EQ(r.counts.rows, static_cast<std::size_t>(kRows));
  EXPECT_EQ(r.counts.other_radio, static_cast<std::size_t>(other));
  EXPECT_EQ(r.counts.outside, static_cast<std::size_t>(outside));
  EXPECT_EQ(r.counts.duplicate, static_cast<std::size_t>(duplicate));
  EXPECT_EQ(r.counts.kept, static_cast<std::size_t>(kept));
  EXPECT_EQ(r.towers.size(), static_cast<std::size_t>(kept));
  EXPECT_EQ(kept, 5000);
  EXPECT_EQ(duplicate, 1000);
  // 5000 kept towers are < 2 MiB; the 80 MB of rows must not be held.
  EXPECT_LT(growth_kib, 16 * 1024) << "peak RSS grew by " << growth_kib << " KiB";
  std::printf(
      "read %d rows (%.1f MB) in %.2f s (%.0f rows/s); kept %zu; peak RSS grew by %ld KiB\n", kRows,
      static_cast<double>(bytes) / 1e6, seconds, kRows / seconds, r.towers.size(), growth_kib);
}

}  // namespace
}  // namespace uavplan::mission
