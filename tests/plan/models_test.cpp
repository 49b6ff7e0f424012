// Cross-checks of the verifier's own model implementations (plan/detail/models.hpp) against
// channel/, geometry/ and the planner's UAV model (mission/uav_model.hpp), on seeded random
// cases, plus hand-computed values.
#include "plan/detail/models.hpp"

#include <gtest/gtest.h>

#include <random>

#include "channel/channel.hpp"
#include "geometry/grid.hpp"
#include "geometry/shapes.hpp"
#include "mission/uav_model.hpp"

namespace uavplan::plan::detail {
namespace {

TEST(VerifyModels, PathLossHandValues) {
  // 20·log10(1000) + 20·log10(2e9) − 147.55 = 60 + 186.0206 − 147.55 = 98.4706 dB.
  EXPECT_NEAR(path_loss_db(1000.0, 2.0e9), 98.4706, 1e-4);
  EXPECT_DOUBLE_EQ(path_loss_db(0.2, 2.0e9), path_loss_db(1.0, 2.0e9));  // clamp to 1 m
}

TEST(VerifyModels, CoverageMatchesChannelBestServer) {
  std::mt19937_64 rng(20261212);
  std::uniform_real_distribution<double> xy(0.0, 4000.0), z(0.0, 300.0), power(0.0, 40.0),
      snr(0.0, 25.0), sinr(-5.0, 10.0);
  std::uniform_int_distribution<int> count(1, 6), coin(0, 1);
  int checked = 0, covered = 0;
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<channel::BaseStation> stations;
    const int n = count(rng);
    for (int i = 0; i < n; ++i) {
      stations.push_back({std::string("s").append(std::to_string(i)),
                          coin(rng) ? channel::StationType::ground : channel::StationType::aerial,
                          {xy(rng), xy(rng), z(rng)},
                          power(rng)});
    }
    channel::RadioParams radio;
    radio.min_snr_db = snr(rng);
    if (coin(rng)) radio.min_sinr_db = sinr(rng);
    for (int k = 0; k < 50; ++k) {
      const Eigen::Vector3d p(xy(rng), xy(rng), z(rng));
      const Link mine = link_at(stations, radio, p);
      const channel::LinkQuality ref = channel::best_server(stations, p, radio);
      ASSERT_EQ(mine.best, ref.best_station) << "trial " << trial << " point " << k;
      ASSERT_NEAR(mine.snr_db, ref.snr_db, 1e-9);
      ASSERT_NEAR(mine.sinr_db, ref.sinr_db, 1e-9);
      // Verdicts agree except within rounding of a threshold (none expected at random).
      ASSERT_EQ(mine.covered, ref.covered) << "snr " << mine.snr_db << " sinr " << mine.sinr_db;
      ++checked;
      covered += mine.covered ? 1 : 0;
    }
  }
  // The random cases exercise both verdicts.
  EXPECT_GT(covered, checked / 10);
  EXPECT_LT(covered, checked - checked / 10);
}

TEST(VerifyModels, NoStationsMeansCovered) {
  EXPECT_TRUE(link_at({}, channel::RadioParams{}, {1, 2, 3}).covered);
}

TEST(VerifyModels, BoxDistanceMatchesGeometry) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-50.0, 50.0), size(0.0, 30.0);
  for (int i = 0; i < 2000; ++i) {
    geometry::Box b;
    b.min_m = {u(rng), u(rng), u(rng)};
    b.max_m = b.min_m + Eigen::Vector3d(size(rng), size(rng), size(rng));
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    ASSERT_NEAR(box_distance_m(b.min_m, b.max_m, p), geometry::distance_to_box_m(b, p), 1e-12);
  }
  // Hand value: 3-4-5 from an edge.
  EXPECT_DOUBLE_EQ(box_distance_m({0, 0, 0}, {1, 1, 1}, {4, 5, 0.5}), 5.0);
}

TEST(VerifyModels, SegmentBoxApproachHandValues) {
  const Eigen::Vector3d lo(0, 0, 0), hi(10, 10, 50);
  // The 1.8 m corner pass: diagonally past the vertical edge (10, 10), closest at the middle.
  const Eigen::Vector3d n = Eigen::Vector3d(1, 1, 0).normalized();
  const Eigen::Vector3d u = Eigen::Vector3d(1, -1, 0).normalized();
  const Eigen::Vector3d c = Eigen::Vector3d(10, 10, 30) + 1.8 * n;
  const Approach corner = segment_box_approach(lo, hi, c - 11.0 * u, c + 11.0 * u);
  EXPECT_NEAR(corner.distance_m, 1.8, 1e-12);
  EXPECT_NEAR(corner.t, 0.5, 1e-12);
  // Parallel to the face x = 10 at 3 m, over it: 3 m (at an end or an edge crossing).
  EXPECT_DOUBLE_EQ(segment_box_approach(lo, hi, {13, 2, 5}, {13, 8, 45}).distance_m, 3.0);
  // Parallel to the face but beyond its edge y = 0: the end nearest the edge, t = 1.
  const Approach beyond = segment_box_approach(lo, hi, {13, -20, 5}, {13, -4, 5});
  EXPECT_DOUBLE_EQ(beyond.distance_m, 5.0);
  EXPECT_DOUBLE_EQ(beyond.t, 1.0);
  // Through the box: 0, at the entry point (x = 0 of the way from x = −5 to 15: t = 0.25).
  const Approach through = segment_box_approach(lo, hi, {-5, 5, 20}, {15, 5, 20});
  EXPECT_DOUBLE_EQ(through.distance_m, 0.0);
  EXPECT_DOUBLE_EQ(through.t, 0.25);
  // An end inside: 0 at t = 0; both ends inside or on the surface: 0.
  EXPECT_DOUBLE_EQ(segment_box_approach(lo, hi, {5, 5, 20}, {500, -300, 90}).distance_m, 0.0);
  EXPECT_DOUBLE_EQ(segment_box_approach(lo, hi, {10, 0, 0}, {10, 10, 50}).distance_m, 0.0);
  // A degenerate segment is its point (3-4-12 → 13 from the corner (10, 10, 50)).
  EXPECT_DOUBLE_EQ(segment_box_approach(lo, hi, {13, 14, 62}, {13, 14, 62}).distance_m, 13.0);
}

TEST(VerifyModels, SegmentBoxApproachMatchesGeometryAndBruteForce) {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int near = 0;
  for (int i = 0; i < 3000; ++i) {
    const Eigen::Vector3d lo(40 * u(rng), 40 * u(rng), 40 * u(rng));
    Eigen::Vector3d size(1 + 20 * u(rng), 1 + 20 * u(rng), 1 + 20 * u(rng));
    if (i % 3 == 0) size[i % 9 / 3] = 0.0;  // a flat box
    const geometry::Box b{lo, lo + size};
    const Eigen::Vector3d p0(-20 + 100 * u(rng), -20 + 100 * u(rng), -20 + 100 * u(rng));
    Eigen::Vector3d p1(-20 + 100 * u(rng), -20 + 100 * u(rng), -20 + 100 * u(rng));
    if (i % 5 == 0) p1[i % 3] = p0[i % 3];  // parallel to a pair of faces
    if (i % 7 == 0) p1 = p0;                // degenerate
    const Approach mine = segment_box_approach(b.min_m, b.max_m, p0, p1);
    // The oracle: geometry's independent implementation (piecewise-quadratic minimisation).
    ASSERT_NEAR(mine.distance_m, geometry::segment_box_distance_m(b, p0, p1), 1e-9) << i;
    // The reported place is where that distance is attained.
    ASSERT_NEAR(box_distance_m(b.min_m, b.max_m, p0 + mine.t * (p1 - p0)), mine.distance_m, 1e-9);
    // Brute force: 20 000 samples can only overestimate, by at most half a spacing.
    double brute = box_distance_m(b.min_m, b.max_m, p0);
    for (int k = 1; k <= 20000; ++k) {
      brute = std::min(brute, box_distance_m(b.min_m, b.max_m, p0 + (k / 20000.0) * (p1 - p0)));
    }
    ASSERT_LE(mine.distance_m, brute + 1e-9) << i;
    ASSERT_GE(mine.distance_m, brute - 0.5 * (p1 - p0).norm() / 20000 - 1e-9) << i;
    near += mine.distance_m < 5.0 ? 1 : 0;
  }
  EXPECT_GT(near, 200);
}

TEST(VerifyModels, ZoneMatchesGeometry) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 100.0), r(0.0, 40.0);
  for (int i = 0; i < 2000; ++i) {
    const geometry::NoFlyZone z{{u(rng), u(rng)}, r(rng), u(rng)};
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    ASSERT_EQ(in_zone(z, p), geometry::inside_zone(z, p));
  }
}

TEST(VerifyModels, PadMatchesGeometryIsPad) {
  std::mt19937_64 rng(5);
  for (int fine : {1, 3, 4, 5, 20}) {
    geometry::GridSpec g;
    g.rows = 4;
    g.cols = 5;
    g.cell_m = 800.0;
    g.fine_rows = fine;
    g.fine_cols = fine == 20 ? 7 : fine;
    std::uniform_real_distribution<double> x(0.0, g.width_m()), y(0.0, g.height_m());
    int pads = 0;
    for (int i = 0; i < 20000; ++i) {
      const Eigen::Vector2d p(x(rng), y(rng));
      const geometry::MacroCell m = geometry::macro_cell_of(g, p);
      const Eigen::Vector2d p_M = p - geometry::macro_origin_W(g, m);
      const geometry::FineCell f = geometry::fine_cell_of_M(g, p_M);
      const bool mine = over_pad(g, m, p.x(), p.y());
      ASSERT_EQ(mine, geometry::is_pad(g, f)) << "fine " << fine << " at " << p.transpose();
      pads += mine ? 1 : 0;
    }
    EXPECT_GT(pads, 0) << fine;
  }
  // Hand values: 100 m cells, 4 fine → pad [25, 75); 3 fine → [33.3, 66.7).
  geometry::GridSpec g;
  g.rows = g.cols = 3;
  g.cell_m = 100.0;
  g.fine_rows = g.fine_cols = 4;
  EXPECT_TRUE(over_pad(g, {1, 2}, 225.0, 125.0));
  EXPECT_TRUE(over_pad(g, {1, 2}, 274.99, 174.99));
  EXPECT_FALSE(over_pad(g, {1, 2}, 275.0, 150.0));
  EXPECT_FALSE(over_pad(g, {1, 1}, 250.0, 150.0));  // that point is in cell [1, 2]
  g.fine_rows = g.fine_cols = 3;
  EXPECT_TRUE(over_pad(g, {0, 0}, 50.0, 50.0));
  EXPECT_FALSE(over_pad(g, {0, 0}, 30.0, 50.0));
}

TEST(VerifyModels, SegmentEnergyHandValues) {
  // 100 m level at 10 m/s, 100 s endurance: 10 s → 0.1.
  EXPECT_DOUBLE_EQ(segment_energy({0, 0, 10}, {100, 0, 10}, 10.0, 0.05, 100.0), 0.1);
  // Climb 10 m: (1 s + 10·0.05 s)/100 = 0.015; descending costs only its length: 0.01.
  EXPECT_DOUBLE_EQ(segment_energy({0, 0, 0}, {0, 0, 10}, 10.0, 0.05, 100.0), 0.015);
  EXPECT_DOUBLE_EQ(segment_energy({0, 0, 10}, {0, 0, 0}, 10.0, 0.05, 100.0), 0.01);
  // SPEC example: 40 m climb at 13.333 m/s, 600 s: (3 + 2)/600 = 0.008333.
  EXPECT_NEAR(segment_energy({0, 0, 0}, {0, 0, 40}, 40.0 / 3.0, 0.05, 600.0), 5.0 / 600.0, 1e-15);
}

TEST(VerifyModels, SegmentEnergyMatchesThePlannersUavModel) {
  // The verifier's energy model is its own code; the planner's is mission/uav_model.hpp. They
  // must agree on every segment, or verify would reject (or pass) plans for the wrong reason.
  std::mt19937_64 rng(20260301);
  std::uniform_real_distribution<double> xy(0.0, 16000.0), z(0.0, 300.0), speed(1.0, 40.0),
      endurance(60.0, 3600.0), climb(0.0, 0.2);
  for (int trial = 0; trial < 1000; ++trial) {
    mission::UavParams u;
    u.speed_mps = speed(rng);
    u.endurance_s = endurance(rng);
    u.climb_s_per_m = climb(rng);
    const Eigen::Vector3d a(xy(rng), xy(rng), z(rng)), b(xy(rng), xy(rng), z(rng));
    const double planner = mission::segment_energy(u, a, b);
    const double verifier = segment_energy(a, b, u.speed_mps, u.climb_s_per_m, u.endurance_s);
    ASSERT_NEAR(planner, verifier, 1e-15 * (1.0 + planner)) << trial;
  }
}

TEST(VerifyModels, MacroCellOfPoint) {
  geometry::GridSpec g;
  g.rows = 2;
  g.cols = 3;
  g.cell_m = 10.0;
  EXPECT_EQ(macro_cell_at(g, 0.0, 0.0), (geometry::MacroCell{0, 0}));
  EXPECT_EQ(macro_cell_at(g, 29.999, 19.999), (geometry::MacroCell{1, 2}));
  EXPECT_FALSE(macro_cell_at(g, 30.0, 5.0).has_value());
  EXPECT_FALSE(macro_cell_at(g, -0.001, 5.0).has_value());
  EXPECT_FALSE(macro_cell_at(g, std::nan(""), 5.0).has_value());
}

}  // namespace
}  // namespace uavplan::plan::detail
