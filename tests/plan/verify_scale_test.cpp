// verify_plan at the paper's scale: 20×20 macro cells of 800 m, a serpentine trajectory of
// 31.3 km over two rows with seven recharge stops, 49 ground stations, 300 boxes, 20 zones and
// an OctoMap of 20 000 occupied 1 m voxels (some within 3–20 m of the path). The valid plan must
// pass; a waypoint moved next to a voxel must be found. Prints the time taken (not asserted).
#include <gtest/gtest.h>
#include <octomap/OcTree.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <random>

#include "channel/channel.hpp"
#include "plan/verify.hpp"

namespace uavplan::plan {
namespace {

namespace fs = std::filesystem;

struct Scale {
  mission::Mission m;
  Plan p;
};

Scale build(const fs::path& dir) {
  Scale s;
  mission::Mission& m = s.m;
  m.name = "scale";
  m.grid = geometry::GridSpec{};  // 20×20 × 800 m, fine 20×20 × {40..120} m
  m.uav.speed_mps = 40.0 / 3.0;
  m.uav.endurance_s = 600.0;
  m.uav.recharge_s = 30.0;
  m.start = {0, 0};
  m.destination = {1, 0};
  m.power_stations = {{0, 5}, {0, 10}, {0, 15}, {1, 19}, {1, 14}, {1, 9}, {1, 4}};
  // Ground stations every 3 cells (2.4 km): every point at z ≤ 120 m is within 1.72 km of one,
  // inside the 1.89 km reach of 20 dBm at SNR ≥ 10 dB.
  for (int r = 0; r < 7; ++r) {
    for (int c = 0; c < 7; ++c) {
      m.base_stations.push_back({std::string("g").append(std::to_string(7 * r + c)),
                                 channel::StationType::ground,
                                 {1200.0 + 2400.0 * c, 1200.0 + 2400.0 * r, 25.0},
                                 20.0});
    }
  }
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> x(0.0, 15900.0), far_y(2500.0, 15900.0), size(2.0, 40.0),
      height(5.0, 100.0), near(3.0, 20.0), along(0.0, 15500.0);
  for (int i = 0; i < 300; ++i) {
    geometry::Box b;
    b.min_m = {x(rng), far_y(rng), 0.0};
    b.max_m = b.min_m + Eigen::Vector3d(size(rng), size(rng), height(rng));
    m.obstacles.push_back(b);
  }
  for (int i = 0; i < 20; ++i) m.no_fly_zones.push_back({{x(rng), far_y(rng) + 500}, 100.0, 200.0});
  {
    octomap::OcTree tree(1.0);
    std::bernoulli_distribution side(0.5);
    for (int i = 0; i < 20000; ++i) {
      // Half near the flight lines y = 400 / 1200 at z = 60 (3–20 m off), half far away.
      const double row_y = side(rng) ? 400.0 : 1200.0;
      const double off = near(rng) + 0.5;
      const double px = along(rng);
      const double py = i % 2 == 0 ? row_y + (side(rng) ? off : -off) : far_y(rng);
      tree.updateNode(octomap::point3d(static_cast<float>(px), static_cast<float>(py), 60.5f),
                      true);
    }
    const fs::path bt = dir / "world.bt";
    EXPECT_TRUE(tree.writeBinary(bt.string()));
    m.octomap_path = bt;
  }

  // Trajectory: take off at (400, 400), climb to 60 m, waypoints every fine cell (40 m) east
  // along row 0, north to row 1 at column 19, west along row 1, descend at (400, 1200).
  Plan& p = s.p;
  p.mission = m.name;
  p.feasible = true;
  const auto& uav = m.uav;
  std::vector<Eigen::Vector3d> pts;
  pts.emplace_back(400, 400, 0);
  for (double xx = 400; xx <= 15600; xx += 40) pts.emplace_back(xx, 400, 60);
  for (double yy = 440; yy <= 1200; yy += 40) pts.emplace_back(15600, yy, 60);
  for (double xx = 15560; xx >= 400; xx -= 40) pts.emplace_back(xx, 1200, 60);
  pts.emplace_back(400, 1200, 0);
  double t = 0, b = 1, dist = 0, energy = 0, min_b = 1;
  int recharges = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (i > 0) {
      const double len = (pts[i] - pts[i - 1]).norm();
      const double e =
          (len / uav.speed_mps + std::max(0.0, pts[i].z() - pts[i - 1].z()) * uav.climb_s_per_m) /
          uav.endurance_s;
      t += len / uav.speed_mps;
      b -= e;
      dist += len;
      energy += e;
    }
    Waypoint w{t, pts[i], b, WaypointEvent::none};
    min_b = std::min(min_b, b);
    const geometry::MacroCell c{static_cast<int>(pts[i].y() / 800),
                                static_cast<int>(pts[i].x() / 800)};
    const bool at_centre =
        std::fmod(pts[i].x(), 800.0) == 400.0 && std::fmod(pts[i].y(), 800.0) == 400.0;
    if (i == 0) {
      w.event = WaypointEvent::takeoff;
    } else if (i + 1 == pts.size()) {
      w.event = WaypointEvent::land;
    } else if (at_centre && pts[i].z() > 0 && c != m.start && m.is_power_station(c)) {
      w.event = WaypointEvent::recharge;
      ++recharges;
      b = 1.0;
      t += uav.recharge_s;
    }
    p.trajectory.push_back(w);
  }
  for (int c = 0; c < 20; ++c) p.route.push_back({{0, c}, 1.0, c == 0});
  for (int c = 19; c >= 0; --c) p.route.push_back({{1, c}, 1.0, false});
  p.summary = {p.trajectory.back().t_s,
               dist,
               energy,
               min_b,
               recharges,
               static_cast<int>(p.route.size()) - 1};
  return s;
}

TEST(VerifyScale, ThirtyKilometresPassAndOneTamperIsFound) {
  const fs::path dir =
      fs::path(UAVPLAN_BINARY_DIR) / "tests-plan-tmp" / ("scale." + std::to_string(::getpid()));
  fs::create_directories(dir);
  Scale s = build(dir);
  ASSERT_NEAR(s.p.summary.distance_m, 2 * 15200.0 + 800.0 + 120.0, 1e-6);
  ASSERT_EQ(s.p.summary.recharges, 7);

  const auto t0 = std::chrono::steady_clock::now();
  const VerifyReport r = verify_plan(s.m, s.p);
  const auto t1 = std::chrono::steady_clock::now();
  EXPECT_TRUE(r.ok()) << format_report(r).substr(0, 4000);
  std::printf(
      "verify: %zu waypoints, %zu samples, %zu stations, %zu boxes, OctoMap 20000 voxels: "
      "%.3f s\n",
      r.waypoints, r.samples, s.m.base_stations.size(), s.m.obstacles.size(),
      std::chrono::duration<double>(t1 - t0).count());

  // One more voxel 1 m beside waypoint 100 ((4360, 400, 60)): closer than the 2 m radius.
  {
    octomap::OcTree tree(1.0);
    ASSERT_TRUE(tree.readBinary(s.m.octomap_path->string()));
    tree.updateNode(octomap::point3d(4360.5f, 401.5f, 60.5f), true);  // box y ∈ [401, 402]
    ASSERT_TRUE(tree.writeBinary((dir / "tampered.bt").string()));
  }
  s.m.octomap_path = dir / "tampered.bt";
  const VerifyReport bad = verify_plan(s.m, s.p);
  ASSERT_FALSE(bad.ok());
  bool found = false;
  for (const auto& v : bad.violations) {
    EXPECT_EQ(v.kind, ViolationKind::octomap_clearance) << format_report(bad);
    if (v.waypoint_index == 100) found = true;
  }
  EXPECT_TRUE(found) << format_report(bad);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace uavplan::plan
