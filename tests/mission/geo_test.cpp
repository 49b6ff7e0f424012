// mission/geo: WGS84 ↔ world frame round trips over a 20 km area, the frame's directions, the
// curvature the world frame removes, and geodesic lengths against published WGS84 values.
#include "mission/geo.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace uavplan::mission {
namespace {

const GeoOrigin kOrigin{48.1, 11.45, 520.0};

TEST(Geo, OriginIsTheWorldCorner) {
  const GeoFrame f(kOrigin);
  const Eigen::Vector3d p = f.to_world({kOrigin.lat_deg, kOrigin.lon_deg, kOrigin.alt_m});
  EXPECT_LT(p.norm(), 1e-9);
  const GeoPoint g = f.to_wgs84({0, 0, 0});
  EXPECT_NEAR(g.lat_deg, kOrigin.lat_deg, 1e-12);
  EXPECT_NEAR(g.lon_deg, kOrigin.lon_deg, 1e-12);
  EXPECT_NEAR(g.alt_m, kOrigin.alt_m, 1e-9);
}

TEST(Geo, WorldRoundTripWithinAMillimetreOver20Km) {
  const GeoFrame f(kOrigin);
  double worst_m = 0.0;
  for (double x = -2000; x <= 20000; x += 2000)
    for (double y = -2000; y <= 20000; y += 2000)
      for (double z : {0.0, 40.0, 120.0, 500.0}) {
        const Eigen::Vector3d p(x, y, z);
        worst_m = std::max(worst_m, (f.to_world(f.to_wgs84(p)) - p).norm());
      }
  EXPECT_LT(worst_m, 1e-3);
  EXPECT_LT(worst_m, 1e-6);  // in fact far below a millimetre
}

TEST(Geo, EnuRoundTripWithinAMillimetreOver20Km) {
  const GeoFrame f(kOrigin);
  for (double x = 0; x <= 20000; x += 5000)
    for (double y = 0; y <= 20000; y += 5000) {
      const Eigen::Vector3d p(x, y, 100.0);
      EXPECT_LT((f.wgs84_to_enu(f.enu_to_wgs84(p)) - p).norm(), 1e-3) << x << " " << y;
    }
}

TEST(Geo, XIsEastYIsNorthZIsHeightAboveTheLevelGround) {
  const GeoFrame f(kOrigin);
  const GeoPoint east = f.to_wgs84({1000, 0, 0});
  const GeoPoint north = f.to_wgs84({0, 1000, 0});
  EXPECT_GT(east.lon_deg, kOrigin.lon_deg);
  EXPECT_NEAR(east.lat_deg, kOrigin.lat_deg, 1e-6);
  EXPECT_GT(north.lat_deg, kOrigin.lat_deg);
  EXPECT_NEAR(north.lon_deg, kOrigin.lon_deg, 1e-12);
  // A climb keeps latitude and longitude and adds exactly its height, anywhere in the area.
  const GeoPoint low = f.to_wgs84({15600, 15600, 0});
  const GeoPoint high = f.to_wgs84({15600, 15600, 120});
  EXPECT_EQ(low.lat_deg, high.lat_deg);
  EXPECT_EQ(low.lon_deg, high.lon_deg);
  EXPECT_DOUBLE_EQ(high.alt_m - low.alt_m, 120.0);
  EXPECT_DOUBLE_EQ(low.alt_m, kOrigin.alt_m);
}

TEST(Geo, TangentPlaneRisesAboveTheGroundByDSquaredOver2R) {
  // The reason the world frame measures z from the level ground: at (16 km, 16 km) the ENU
  // plane is d²/2R ≈ 40 m above it (d = 22.6 km, R ≈ 6.38e6 m).
  const GeoFrame f(kOrigin);
  const Eigen::Vector3d ground_enu = f.wgs84_to_enu(f.to_wgs84({16000, 16000, 0}));
  const double d = std::hypot(16000.0, 16000.0);
  EXPECT_NEAR(-ground_enu.z(), d * d / (2 * 6.38e6), 0.3);
  EXPECT_NEAR(ground_enu.x(), 16000.0, 0.2);
  EXPECT_NEAR(ground_enu.y(), 16000.0, 0.2);
}

TEST(Geo, GeodesicMatchesPlaneDistancesInTheArea) {
  // The world frame's horizontal plane lies at the origin's height h = 520 m, a geodesic on the
  // ellipsoid itself: lengths differ by the factor R / (R + h) (8e-5 here; R = 6371 km, the
  // local radii of curvature differ from it by < 0.3 %, i.e. < 3e-7 relative in the factor).
  const GeoFrame f(kOrigin);
  const double to_ground = 6371000.0 / (6371000.0 + kOrigin.alt_m);
  EXPECT_NEAR(geodesic_distance_m(f.to_wgs84({0, 0, 0}), f.to_wgs84({1000, 0, 0})),
              1000.0 * to_ground, 1e-3);
  EXPECT_NEAR(geodesic_distance_m(f.to_wgs84({2000, 3000, 0}), f.to_wgs84({2000, 3800, 0})),
              800.0 * to_ground, 1e-3);
  // Across the whole 16 km area the plane's own curvature and orthographic scale add < 1e-5.
  const double diag = std::hypot(16000.0, 16000.0);
  EXPECT_NEAR(geodesic_distance_m(f.to_wgs84({0, 0, 0}), f.to_wgs84({16000, 16000, 120})),
              diag * to_ground, diag * 1e-5);
  // At sea level the factor is 1.
  const GeoFrame sea({48.1, 11.45, 0.0});
  EXPECT_NEAR(geodesic_distance_m(sea.to_wgs84({0, 0, 0}), sea.to_wgs84({1000, 0, 0})), 1000.0,
              1e-3);
}

TEST(Geo, GeodesicKnownWgs84Lengths) {
  // One degree of the equator is a·π/180 with a = 6378137 m (the equator is a geodesic).
  EXPECT_NEAR(geodesic_distance_m({0, 0, 0}, {0, 1, 0}), 6378137.0 * std::numbers::pi / 180.0,
              1e-6);
  // The WGS84 quarter meridian, 10 001 965.729 m (NIMA TR8350.2 / Karney 2013).
  EXPECT_NEAR(geodesic_distance_m({0, 0, 0}, {90, 0, 0}), 10001965.729, 1e-3);
  // Heights do not change a geodesic.
  EXPECT_EQ(geodesic_distance_m({10, 10, 0}, {10.5, 10.5, 0}),
            geodesic_distance_m({10, 10, 3000}, {10.5, 10.5, -50}));
}

TEST(Geo, RejectsAnOriginOutOfRange) {
  EXPECT_THROW(GeoFrame({91, 0, 0}), std::invalid_argument);
  EXPECT_THROW(GeoFrame({0, 181, 0}), std::invalid_argument);
  EXPECT_THROW(GeoFrame({0, 0, std::nan("")}), std::invalid_argument);
  EXPECT_THROW(GeoFrame({std::nan(""), 0, 0}), std::invalid_argument);
  EXPECT_NO_THROW(GeoFrame({-90, 180, -100}));
}

}  // namespace
}  // namespace uavplan::mission
