// Claim: coverage queries under the 3GPP aerial models (TR 36.777, coverage probability) and with
// sector antennas stay fast enough to classify every fine voxel of a mission: the same setup as
// bench_channel_coverage (400×400 points at 80 m, 40 m spacing, × 20 stations on 16 km, seed 1),
// CoverageField::covered_batch per model next to the paper's free space, SNR-only and with the
// SINR constraint, isotropic and with 8-element sector antennas (10° downtilt, random azimuth),
// plus the reference best_server(). Prints the median of 5 runs and queries/s.
//
// What a query costs: free space isotropic is eq. 1 in the linear domain (no logarithm). A 3GPP
// query pays the height terms once (two log10, two exp) and per station visited a hypot, a norm,
// one log10, one exp (P_LoS) and one or two erfc; an antenna adds atan2 ×2, a cos, and two sines.
// SNR-only queries visit only the stations of the point's bucket (the reach bound of
// reach_bound_m) and stop at the first that covers; with SINR every station is evaluated.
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
  std::uniform_real_distribution<double> xy(0.0, 16000.0), az(0.0, 360.0);
  std::vector<BaseStation> stations;
  for (int i = 0; i < 20; ++i) {
    const bool aerial = i % 5 == 4;
    std::string id = std::to_string(i);  // (GCC 12 warns falsely on "s" + to_string: -Wrestrict)
    stations.push_back({id,
                        aerial ? StationType::aerial : StationType::ground,
                        {xy(rng), xy(rng), aerial ? 300.0 : 25.0},
                        20.0});
  }
  std::vector<BaseStation> sectors = stations;
  for (auto& s : sectors) s.antenna = SectorAntenna{az(rng), 10.0, 8};
  std::vector<Eigen::Vector3d> points;
  for (int r = 0; r < 400; ++r)
    for (int c = 0; c < 400; ++c) points.emplace_back((c + 0.5) * 40.0, (r + 0.5) * 40.0, 80.0);
  std::vector<std::uint8_t> out(points.size());
  const double n = static_cast<double>(points.size());

  std::printf(
      "coverage queries per model: %zu points x %zu stations at 80 m, min_snr 10 dB, "
      "p >= 0.9\n",
      points.size(), stations.size());
  std::printf("  %-12s %-9s %-5s %8s %9s %10s %8s\n", "model", "antennas", "sinr", "ms", "Mq/s",
              "covered%", "pruned");
  double t_free = 0.0;
  for (RadioModel model :
       {RadioModel::free_space, RadioModel::uma_av, RadioModel::umi_av, RadioModel::rma_av}) {
    for (bool sector : {false, true}) {
      for (bool sinr : {false, true}) {
        RadioParams radio;
        radio.model = model;
        if (sinr) radio.min_sinr_db = 0.0;
        const CoverageField field(sector ? sectors : stations, radio);
        const double t = median_seconds(5, [&] { field.covered_batch(points, out); });
        std::size_t covered = 0;
        for (auto v : out) covered += v;
        if (model == RadioModel::free_space && !sector && !sinr) t_free = t;
        std::printf("  %-12s %-9s %-5s %8.2f %9.2f %10.1f %8s   (%.1fx free space)\n",
                    to_string(model), sector ? "sector" : "isotropic", sinr ? "yes" : "no", t * 1e3,
                    n / t / 1e6, 100.0 * static_cast<double>(covered) / n,
                    field.prunes() ? "buckets" : "all", t / t_free);
      }
    }
  }
  std::printf("reference best_server (every station, dB domain), isotropic, SNR only:\n");
  for (RadioModel model :
       {RadioModel::free_space, RadioModel::uma_av, RadioModel::umi_av, RadioModel::rma_av}) {
    RadioParams radio;
    radio.model = model;
    const double t = median_seconds(3, [&] {
      for (std::size_t i = 0; i < points.size(); ++i)
        out[i] = best_server(stations, points[i], radio).covered;
    });
    std::printf("  %-12s %8.2f ms %9.2f Mq/s\n", to_string(model), t * 1e3, n / t / 1e6);
  }
  return 0;
}
