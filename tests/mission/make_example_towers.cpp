// Generates data/towers-example.csv: a small cell-tower file in OpenCelliD's layout for the
// default mission's area (data/default.json) geo-referenced at SPEC's example origin
// (48.1° N, 11.45° E, 520 m). Deterministic (mt19937_64 with a fixed seed, raw outputs mapped by
// hand: the standard distributions differ between libraries). Written to stdout:
//   build/tests/mission/make_example_towers data/default.json > data/towers-example.csv
// ctest Data.TowersExampleUpToDate checks that the committed file is this program's output.
//
// Rows (300, after the header):
// - the mission's 10 ground stations as LTE towers (net 1) at their positions: with
//   radio [LTE, NR] and the area filter they are the only towers kept, so a geo-referenced copy
//   of the default mission that reads this file has the default mission's ground stations
//   (to the 6 decimals OpenCelliD writes, < 0.1 m);
// - 20 later rows repeating those ids a few metres away (duplicates: the first row is kept);
// - 120 GSM / UMTS / CDMA towers inside the area (other radio);
// - 150 LTE / NR towers around the area, 50 m to 8 km outside it (outside).
#include <cstdint>
#include <cstdio>
#include <exception>
#include <random>
#include <string>
#include <vector>

#include "mission/geo.hpp"
#include "mission/mission_io.hpp"

namespace {

using uavplan::mission::GeoFrame;
using uavplan::mission::GeoOrigin;

struct Rng {
  std::mt19937_64 gen{20240611};
  double uniform(double lo, double hi) {  // 53 random bits → [lo, hi)
    return lo + (hi - lo) * static_cast<double>(gen() >> 11) * 0x1.0p-53;
  }
  long integer(long lo, long hi) {  // [lo, hi]
    return lo + static_cast<long>(gen() % static_cast<std::uint64_t>(hi - lo + 1));
  }
};

void row(const GeoFrame& f, Rng& rng, const char* radio, long net, long area, long cell, double x_m,
         double y_m) {
  const auto g = f.to_wgs84({x_m, y_m, 0.0});
  const long created = rng.integer(1451606400, 1609459199);  // 2016–2020
  const long updated = created + rng.integer(0, 126230400);  // up to 4 years later
  const long signal = rng.integer(0, 3) == 0 ? 0 : -rng.integer(60, 110);
  std::printf("%s,262,%ld,%ld,%ld,%ld,%.6f,%.6f,%ld,%ld,1,%ld,%ld,%ld\n", radio, net, area, cell,
              rng.integer(0, 503), g.lon_deg, g.lat_deg, rng.integer(300, 6000),
              rng.integer(1, 250), created, updated, signal);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_example_towers data/default.json > towers-example.csv\n");
    return 2;
  }
  try {
    const auto m = uavplan::mission::read_mission(argv[1]);
    const GeoFrame f(GeoOrigin{48.1, 11.45, 520.0});
    const double w = m.grid.width_m(), h = m.grid.height_m();
    Rng rng;
    std::printf(
        "radio,mcc,net,area,cell,unit,lon,lat,range,samples,changeable,created,updated,"
        "averageSignal\n");
    struct Kept {
      long area, cell;
      double x, y;
    };
    std::vector<Kept> kept;
    long enb = 20100;
    for (const auto& b : m.base_stations) {
      if (b.type != uavplan::channel::StationType::ground) continue;
      const Kept k{rng.integer(40000, 40999), ++enb * 256 + rng.integer(1, 3), b.position_m.x(),
                   b.position_m.y()};
      row(f, rng, "LTE", 1, k.area, k.cell, k.x, k.y);
      kept.push_back(k);
    }
    const char* other[] = {"GSM", "UMTS", "CDMA"};
    for (int i = 0; i < 120; ++i) {
      const char* radio = other[rng.integer(0, 2)];
      const long cell = radio[0] == 'U' ? rng.integer(1000000, 9999999) : rng.integer(1, 65535);
      row(f, rng, radio, rng.integer(1, 3), rng.integer(100, 65000), cell,
          rng.uniform(100, w - 100), rng.uniform(100, h - 100));
    }
    for (int i = 0; i < 150; ++i) {
      double x = 0, y = 0;
      do {
        x = rng.uniform(-8000, w + 8000);
        y = rng.uniform(-8000, h + 8000);
      } while (x > -50 && x < w + 50 && y > -50 && y < h + 50);
      const bool nr = rng.integer(0, 3) == 0;
      row(f, rng, nr ? "NR" : "LTE", rng.integer(1, 3), rng.integer(40000, 40999),
          nr ? rng.integer(1, 68719476735) : rng.integer(256, 268435455), x, y);
    }
    for (int i = 0; i < 20; ++i) {
      const Kept& k = kept[static_cast<std::size_t>(i) % kept.size()];
      row(f, rng, "LTE", 1, k.area, k.cell, k.x + rng.uniform(-30, 30), k.y + rng.uniform(-30, 30));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_example_towers: %s\n", e.what());
    return 1;
  }
  return 0;
}
