// Claim: coverage queries are cheap enough to classify every fine voxel of a mission many times
// over. Measures CoverageField::covered_batch on a 400×400 point lattice × 20 stations (the
// paper's 16 km area at 40 m spacing), SNR-only and with the SINR constraint, against the
// log-domain reference best_server(). Prints the median of 7 runs and queries/s.
//
// Physical limit: a full scan is 20 × (3 sub, 3 mul-add, 1 max, 1 div) ≈ 20 × ~10 flops; at
// ~2–4 Gflop/s per core scalar that bounds it near 10–20 M queries/s per core. SNR-only queries
// beat that by visiting only the stations of the point's bucket (stations whose ball reaches it)
// and stopping at the first that covers; with SINR every station interferes and is visited.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <vector>

#include "channel/channel.hpp"

using namespace uavplan::channel;
using Clock = std::chrono::steady_clock;

namespace {
template <class F>
double median_seconds(int runs, F&& f) {
  std::vector<double> t;
  for (int i = 0; i < runs; ++i) {
    const auto t0 = Clock::now();
    f();
    t.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}
}  // namespace

int main() {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> xy(0.0, 16000.0);
  std::vector<BaseStation> stations;
  for (int i = 0; i < 20; ++i) {
    const bool aerial = i % 5 == 4;
    std::string id = std::to_string(i);  // (GCC 12 warns falsely on "s" + to_string: -Wrestrict)
    stations.push_back({id,
                        aerial ? StationType::aerial : StationType::ground,
                        {xy(rng), xy(rng), aerial ? 300.0 : 25.0},
                        20.0});
  }
  std::vector<Eigen::Vector3d> points;
  for (int r = 0; r < 400; ++r)
    for (int c = 0; c < 400; ++c) points.emplace_back((c + 0.5) * 40.0, (r + 0.5) * 40.0, 80.0);
  std::vector<std::uint8_t> out(points.size());

  RadioParams radio;
  radio.min_snr_db = 10.0;  // 20 dBm reaches 1.89 km: a patchy map at 80 m
  const CoverageField snr_only(stations, radio);
  RadioParams radio_sinr = radio;
  radio_sinr.min_sinr_db = 0.0;
  const CoverageField with_sinr(stations, radio_sinr);

  const double n = static_cast<double>(points.size());
  std::size_t covered = 0;
  const double t_snr = median_seconds(7, [&] { snr_only.covered_batch(points, out); });
  for (auto v : out) covered += v;
  const double t_sinr = median_seconds(7, [&] { with_sinr.covered_batch(points, out); });
  const double t_ref = median_seconds(3, [&] {
    for (std::size_t i = 0; i < points.size(); ++i)
      out[i] = best_server(stations, points[i], radio).covered;
  });
  std::printf("coverage queries: %zu points x %zu stations (covered %.1f %%)\n", points.size(),
              stations.size(), 100.0 * static_cast<double>(covered) / n);
  std::printf("  CoverageField SNR only : %8.2f ms  %6.2f M queries/s  (median of 7)\n",
              t_snr * 1e3, n / t_snr / 1e6);
  std::printf("  CoverageField with SINR: %8.2f ms  %6.2f M queries/s  (median of 7)\n",
              t_sinr * 1e3, n / t_sinr / 1e6);
  std::printf("  best_server (log-domain reference): %8.2f ms  %6.2f M queries/s  (median of 3)\n",
              t_ref * 1e3, n / t_ref / 1e6);
  std::printf("  speed-up of the linear-domain field over the reference: %.1fx\n", t_ref / t_snr);
  return 0;
}
