// Cost of one clearance query (World::sphere_collides, FCL collide() of a 2 m sphere) against
// 200 boxes binned per macro cell, and against an OctoMap of the same boxes at 1 m (a .bt
// written to a temp dir), median of 5 runs of 200 000 queries near the boxes, 16 km area.
//   build-fine/bench/geometry/bench_geometry_clearance
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <random>
#include <vector>

#include "geometry/world.hpp"

int main() {
  using namespace uavplan::geometry;
  GridSpec g;  // 20×20 × 800 m
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Box> boxes;
  for (int i = 0; i < 200; ++i) {
    const double x = 16000 * u(rng), y = 16000 * u(rng);
    boxes.push_back(
        {Eigen::Vector3d(x, y, 0),
         Eigen::Vector3d(x + 10 + 30 * u(rng), y + 10 + 30 * u(rng), 15 + 60 * u(rng))});
  }
  // Queries near the boxes (within 60 m) so that the narrow phase is exercised.
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 200000; ++i) {
    const Box& b = boxes[static_cast<std::size_t>(u(rng) * 199.0)];
    pts.emplace_back(b.min_m.x() - 30 + 90 * u(rng), b.min_m.y() - 30 + 90 * u(rng), 100 * u(rng));
  }
  const auto time_world = [&](const World& w, const char* label) {
    std::vector<double> ns;
    std::size_t hits = 0;
    for (int run = 0; run < 5; ++run) {
      hits = 0;
      const auto t0 = std::chrono::steady_clock::now();
      for (const auto& p : pts) hits += w.sphere_collides(p, 2.0) ? 1 : 0;
      ns.push_back(
          std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() /
          static_cast<double>(pts.size()));
    }
    std::sort(ns.begin(), ns.end());
    std::printf("  %-28s median %.0f ns/query (%zu of %zu queries collide)\n", label, ns[2], hits,
                pts.size());
  };
  std::printf("clearance queries, 2 m sphere, 200 boxes over 16 km x 16 km\n");
  time_world(World(g, boxes, {}), "FCL boxes, per-cell bins");
  const auto dir = std::filesystem::temp_directory_path() / "uavplan-clearance-bench";
  std::filesystem::create_directories(dir);
  write_boxes_octomap(dir / "boxes.bt", boxes, 1.0);
  const World wo(g, {}, {}, dir / "boxes.bt");
  std::printf("  (octree: %zu occupied leaves at %.2f m)\n", wo.octomap_occupied_leaves(),
              wo.octomap_resolution_m());
  time_world(wo, "FCL OcTree from .bt (1 m)");
  std::filesystem::remove_all(dir);
  return 0;
}
