// Tests of render/: decode the PNGs that the renderer writes and look at the pixels where the
// camera (or the figure layout) says things must be. Small images so that the suite is quick.
#include "render/render.hpp"

#include <gtest/gtest.h>
#include <octomap/OcTree.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>

#include "render/detail/scene.hpp"
#include "tests/render/render_support.hpp"

namespace uavplan::render {
namespace {

namespace fs = std::filesystem;

using test::Png;

::testing::AssertionResult ColorNear(Rgb8 got, Rgb8 want, int tol) {
  if (Png::near(got, want, tol)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "got (" << int(got.r) << "," << int(got.g) << "," << int(got.b) << "), want ("
         << int(want.r) << "," << int(want.g) << "," << int(want.b) << ") ±" << tol;
}

Rgb8 to8(const detail::Rgba& c) {
  auto q = [](float v) { return static_cast<std::uint8_t>(std::lround(v * 255.0f)); };
  return {q(c.r), q(c.g), q(c.b)};
}

std::string bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class RenderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("uavplan_render_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

/// 4 × 4 cells of 100 m: start (0,0), power station (1,2), no-fly (2,1), destination (3,3),
/// one box in cell (3,0). No base stations: nothing translucent covers the pixels we test.
mission::Mission tiny_mission() {
  mission::Mission m = test::four_by_four("tiny");
  m.power_stations = {{1, 2}};
  m.no_fly_cells = {{2, 1}};
  m.obstacles = {{{20.0, 320.0, 0.0}, {80.0, 380.0, 30.0}}};
  return m;
}

plan::Plan tiny_plan() {
  plan::Plan p;
  p.mission = "tiny";
  p.feasible = true;
  using E = plan::WaypointEvent;
  p.trajectory = {{0.0, {50, 50, 0}, 1.0, E::takeoff},   {2.0, {50, 50, 20}, 0.95, E::none},
                  {10.0, {150, 50, 20}, 0.80, E::none},  {20.0, {250, 150, 20}, 0.55, E::recharge},
                  {30.0, {350, 250, 20}, 0.75, E::none}, {35.0, {350, 350, 20}, 0.65, E::none},
                  {37.0, {350, 350, 0}, 0.62, E::land}};
  p.route = {{{0, 0}, 1.0, false}, {{0, 1}, 0.8, false}, {{1, 1}, 0.7, false}, {{1, 2}, 0.55, true},
             {{2, 2}, 0.8, false}, {{2, 3}, 0.7, false}, {{3, 3}, 0.6, false}};
  p.policy = {"RRDD", "RRDD", "RXDD", "RRR*"};
  p.summary = {37.0, 600.0, 0.6, 0.55, 1, 6};
  return p;
}

RenderOptions small(View v) {
  RenderOptions o;
  o.width_px = 320;
  o.height_px = 240;
  o.view = v;
  o.vertical_exaggeration = 2.0;
  return o;
}

// The camera maps the area into the top view's layout box with north up and equal scales.
TEST(Camera, TopViewIsNorthUpAndEqualScale) {
  const auto m = tiny_mission();
  const Camera cam = mission_camera(m, small(View::top));
  const auto sw = cam.project({0, 0, 0}), ne = cam.project({400, 400, 0});
  const auto up = cam.project({0, 0, 30});
  ASSERT_TRUE(sw && ne && up);
  EXPECT_LT(ne->y(), sw->y());  // north is up (smaller pixel y)
  EXPECT_GT(ne->x(), sw->x());
  EXPECT_NEAR(ne->x() - sw->x(), sw->y() - ne->y(), 1e-6);  // square area stays square
  EXPECT_NEAR(up->x(), sw->x(), 1e-9);  // looking straight down: height moves nothing
  EXPECT_NEAR(up->y(), sw->y(), 1e-9);
  EXPECT_LT(up->z(), sw->z());  // but it is nearer
  for (const auto& p : {*sw, *ne}) {
    EXPECT_GE(p.x(), 0);
    EXPECT_LE(p.x(), 320);
    EXPECT_GE(p.y(), 0);
    EXPECT_LE(p.y(), 240);
  }
}

// The vertical exaggeration scales heights in the projection as in the picture.
TEST(Camera, ExaggerationScalesHeight) {
  const auto m = tiny_mission();
  RenderOptions a = small(View::overview), b = a;
  b.vertical_exaggeration = 4.0;
  const Camera ca = mission_camera(m, a), cb = mission_camera(m, b);
  const Eigen::Vector4d pa = ca.model() * Eigen::Vector4d(10, 20, 30, 1);
  EXPECT_DOUBLE_EQ(pa.z(), 60.0);
  EXPECT_DOUBLE_EQ(cb.model()(2, 2), 4.0);
  EXPECT_DOUBLE_EQ(pa.x(), 10.0);
}

TEST(Camera, RejectsBadOptions) {
  const auto m = tiny_mission();
  RenderOptions o = small(View::top);
  o.vertical_exaggeration = 0.0;
  EXPECT_THROW(mission_camera(m, o), std::invalid_argument);
  o = small(View::top);
  o.width_px = 4;
  EXPECT_THROW(mission_camera(m, o), std::invalid_argument);
  o = small(View::top);
  o.supersample = 9;
  EXPECT_THROW(mission_camera(m, o), std::invalid_argument);
  o = small(View::top);
  o.width_px = 5000;  // × 2 supersampling > 8192: refused before any allocation
  EXPECT_THROW(mission_camera(m, o), std::invalid_argument);
}

// Size, background at the corners, ground tints, the trajectory's battery colour at a waypoint
// and the obstacle's shaded top face where the camera projects them.
TEST_F(RenderTest, TopViewPixelsWhereTheCameraSays) {
  const auto m = tiny_mission();
  const auto p = tiny_plan();
  RenderOptions o = small(View::top);
  o.width_px = 640;  // room for the overlay beside the map (9 px minimum font)
  o.height_px = 480;
  const fs::path f = dir_ / "top.png";
  render_mission_3d(m, &p, o, f);
  const Png img(f);
  ASSERT_TRUE(img.ok());
  EXPECT_EQ(img.width(), 640);
  EXPECT_EQ(img.height(), 480);
  const Palette pal;
  for (auto [x, y] : {std::pair{0, 0}, {639, 0}, {0, 479}, {639, 479}}) {
    EXPECT_TRUE(ColorNear(img.at(x, y), pal.background, 0)) << x << "," << y;
  }
  const Camera cam = mission_camera(m, o);
  auto px = [&](Eigen::Vector3d q) { return cam.project(q)->head<2>().eval(); };
  // Ground: the no-fly cell (2,1) and the power station (1,2), away from lines and the path.
  EXPECT_TRUE(ColorNear(img.at(px({130, 270, 0})), pal.no_fly, 2));
  EXPECT_TRUE(ColorNear(img.at(px({280, 120, 0})), pal.power_station, 2));
  EXPECT_TRUE(ColorNear(img.at(px({380, 320, 0})), pal.destination, 2));
  // Trajectory: waypoint 2 (150, 50, 20) has battery 0.80; waypoint 4 has 0.75.
  EXPECT_TRUE(ColorNear(img.at(px({150, 50, 20})), battery_color(0.80), 10));
  EXPECT_TRUE(ColorNear(img.at(px({350, 250, 20})), battery_color(0.75), 10));
  // Obstacle top face (flat-shaded, pointing up).
  const Rgb8 top = to8(detail::shade(detail::Rgba::of(pal.obstacle), {0, 0, 1}));
  EXPECT_TRUE(ColorNear(img.at(px({50, 350, 30})), top, 3));
  EXPECT_TRUE(ColorNear(img.at(px({25, 325, 30})), top, 3));
}

TEST_F(RenderTest, CoarseOnlyPlanDrawsItsRouteCentreToCentre) {
  // No trajectory: the route is drawn through the macro-cell centres with its battery estimate.
  const auto m = tiny_mission();
  auto p = tiny_plan();
  p.trajectory.clear();
  p.coarse_only = true;
  RenderOptions o = small(View::top);
  o.width_px = 640;
  o.height_px = 480;
  const fs::path f = dir_ / "coarse_top.png";
  render_mission_3d(m, &p, o, f);
  const Png img(f);
  ASSERT_TRUE(img.ok());
  const Camera cam = mission_camera(m, o);
  auto px = [&](Eigen::Vector3d q) { return cam.project(q)->head<2>().eval(); };
  // Route cell [0, 1] (centre 150, 50) arrives with 0.8, [1, 1] (150, 150) with 0.7.
  EXPECT_TRUE(ColorNear(img.at(px({150, 50, 20})), battery_color(0.80), 10));
  EXPECT_TRUE(ColorNear(img.at(px({150, 150, 20})), battery_color(0.70), 10));
  // Without a route nothing is drawn there: the ground tint of the regular cell shows.
  p.route.clear();
  render_mission_3d(m, &p, o, f);
  const Png bare(f);
  EXPECT_FALSE(ColorNear(bare.at(px({150, 50, 20})), battery_color(0.80), 10));
}

TEST_F(RenderTest, OverviewPixelsWhereTheCameraSays) {
  const auto m = tiny_mission();
  const auto p = tiny_plan();
  RenderOptions o = small(View::overview);
  o.overlay = false;
  const fs::path f = dir_ / "overview.png";
  render_mission_3d(m, &p, o, f);
  const Png img(f);
  ASSERT_TRUE(img.ok());
  EXPECT_EQ(img.width(), 320);
  EXPECT_EQ(img.height(), 240);
  const Palette pal;
  EXPECT_TRUE(ColorNear(img.at(0, 0), pal.background, 0));
  EXPECT_TRUE(ColorNear(img.at(319, 239), pal.background, 0));
  const Camera cam = mission_camera(m, o);
  auto px = [&](Eigen::Vector3d q) { return cam.project(q)->head<2>().eval(); };
  EXPECT_TRUE(ColorNear(img.at(px({150, 50, 20})), battery_color(0.80), 10));
  EXPECT_TRUE(ColorNear(img.at(px({350, 250, 20})), battery_color(0.75), 10));
  const Rgb8 top = to8(detail::shade(detail::Rgba::of(pal.obstacle), {0, 0, 1}));
  EXPECT_TRUE(ColorNear(img.at(px({50, 350, 30})), top, 3));
  // A side of the box faces the south-south-west camera: its shade, not the top's, below the top.
  const Rgb8 south = to8(detail::shade(detail::Rgba::of(pal.obstacle), {0, -1, 0}));
  EXPECT_TRUE(ColorNear(img.at(px({50, 320, 10})), south, 3));
}

// Same input → same bytes (llvmpipe with LP_NUM_THREADS=1, cairo, libpng: no timestamps).
TEST_F(RenderTest, SameInputSameBytes) {
  const auto m = tiny_mission();
  const auto p = tiny_plan();
  for (View v : {View::overview, View::top}) {
    render_mission_3d(m, &p, small(v), dir_ / "a.png");
    render_mission_3d(m, &p, small(v), dir_ / "b.png");
    const std::string a = bytes(dir_ / "a.png"), b = bytes(dir_ / "b.png");
    EXPECT_GT(a.size(), 1000u);
    EXPECT_EQ(a, b);
  }
}

// Without a plan: the mission alone; without ss the trajectory colour is still at the vertex.
TEST_F(RenderTest, NoPlanAndNoSupersampling) {
  const auto m = tiny_mission();
  RenderOptions o = small(View::top);
  o.supersample = 1;
  render_mission_3d(m, nullptr, o, dir_ / "m.png");
  const Png img(dir_ / "m.png");
  ASSERT_TRUE(img.ok());
  const Camera cam = mission_camera(m, o);
  // Where the trajectory would be there is ground now.
  EXPECT_TRUE(ColorNear(img.at(cam.project({150, 40, 20})->head<2>()), Palette{}.regular, 2));
}

// Coverage layer: with a station, the covered ground is tinted toward the coverage colour, and
// the ground far outside its eq. 1 disc is not.
TEST_F(RenderTest, CoverageLayerTintsCoveredGroundOnly) {
  auto m = tiny_mission();
  channel::BaseStation s;
  s.id = "g";
  s.position_m = {50, 250, 10};
  s.tx_power_dbm = -10.0;  // a weak station: a disc of ~59 m
  m.base_stations = {s};
  const auto r = channel::coverage_radius_m(s, 20.0, m.radio);
  ASSERT_TRUE(r.has_value());
  ASSERT_LT(*r, 150.0);
  ASSERT_GT(*r, 30.0);
  RenderOptions o = small(View::top);
  o.coverage_altitude_m = 20.0;
  render_mission_3d(m, nullptr, o, dir_ / "c.png");
  const Png img(dir_ / "c.png");
  ASSERT_TRUE(img.ok());
  const Camera cam = mission_camera(m, o);
  const Palette pal;
  const Rgb8 covered_ground = img.at(cam.project({80, 230, 0})->head<2>());  // inside, cell (2,0)
  const Rgb8 far_ground = img.at(cam.project({280, 20, 0})->head<2>());      // cell (0,2)
  EXPECT_TRUE(ColorNear(far_ground, pal.regular, 2));
  EXPECT_FALSE(ColorNear(covered_ground, pal.regular, 6));
  EXPECT_GT(covered_ground.b, covered_ground.r);  // tinted toward blue
}

// The blue edge of the coverage layer is eq. 1's ring only under the paper's model: with a 3GPP
// model (p ≥ min_coverage_probability, no closed-form range) the ring's pixels stay unringed and
// the edge drawn is the covered raster's outline, well inside eq. 1's disc here.
TEST_F(RenderTest, CoverageEdgeIsEqOnesRingOnlyUnderFreeSpace) {
  auto m = tiny_mission();
  channel::BaseStation s;
  s.id = "a";
  s.type = channel::StationType::aerial;
  s.position_m = {200, 200, 60};
  s.tx_power_dbm = 0.0;
  m.base_stations = {s};
  const double alt_m = 20.0;
  const auto r = channel::coverage_radius_m(s, alt_m, m.radio);
  ASSERT_TRUE(r.has_value());
  ASSERT_GT(*r, 100.0);
  ASSERT_LT(*r, 190.0);  // the whole ring inside the 400 m area
  RenderOptions o = small(View::top);
  o.width_px = 640;
  o.height_px = 480;
  o.overlay = false;  // no legend over the map (its coverage entries are blue too)
  o.coverage_altitude_m = alt_m;
  const Camera cam = mission_camera(m, o);
  const Palette pal;
  // The points of 12 around a circle of radius_m about the station whose pixel (or one within
  // tol_px) has the ring colour (alpha 0.9 over the ground), as "0 1 2 ...".
  const auto ringed = [&](const fs::path& f, double radius_m, int tol_px) {
    const Png img(f);
    EXPECT_TRUE(img.ok());
    std::string hits;
    for (int k = 0; k < 12; ++k) {
      const double a = 2.0 * M_PI * k / 12.0;  // off the diagonals: the start cell is blue
      const Eigen::Vector3d q{200 + radius_m * std::cos(a), 200 + radius_m * std::sin(a), alt_m};
      const Eigen::Vector2d px = cam.project(q)->head<2>();
      bool hit = false;
      for (int dy = -tol_px; dy <= tol_px; ++dy) {
        for (int dx = -tol_px; dx <= tol_px; ++dx) {
          hit =
              hit || ColorNear(img.at(Eigen::Vector2d(px.x() + dx, px.y() + dy)), pal.coverage, 40);
        }
      }
      if (hit) hits += std::to_string(k) + " ";
    }
    return hits;
  };
  const std::string all = "0 1 2 3 4 5 6 7 8 9 10 11 ";
  render_mission_3d(m, nullptr, o, dir_ / "ring-free-space.png");
  EXPECT_EQ(ringed(dir_ / "ring-free-space.png", *r, 1), all);
  m.radio.model = channel::RadioModel::uma_av;
  // Under UMa-AV the station covers a smaller disc at 20 m (p ≥ 0.9 needs a shadowing margin).
  const channel::CoverageField field(m.base_stations, m.radio);
  ASSERT_TRUE(field.covered({200, 200 + 0.3 * *r, alt_m}));
  ASSERT_FALSE(field.covered({200, 200 + 0.9 * *r, alt_m}));
  render_mission_3d(m, nullptr, o, dir_ / "ring-3gpp.png");
  EXPECT_EQ(ringed(dir_ / "ring-3gpp.png", *r, 1), "");
  // ... and its own edge is drawn: ring-coloured pixels on the covered raster's outline.
  double edge_m = 0.3 * *r;
  while (field.covered({200, 200 + edge_m, alt_m})) edge_m += 1.0;
  EXPECT_EQ(ringed(dir_ / "ring-3gpp.png", edge_m, 2), all)
      << "edge at " << edge_m << " m, eq. 1 ring at " << *r << " m";
}

// Policy map: power-station green, no-fly red, destination gold and the regular blue at the
// cells' pixels (corner region away from letters, route outline and markers).
TEST_F(RenderTest, PolicyMapCellsHaveTheirColours) {
  const auto m = tiny_mission();
  const auto p = tiny_plan();
  FigureOptions o;
  o.width_px = 400;
  o.height_px = 300;
  const fs::path f = dir_ / "policy.png";
  render_policy_map(m, p.policy, p.route, o, f);
  const Png img(f);
  ASSERT_TRUE(img.ok());
  EXPECT_EQ(img.width(), 400);
  EXPECT_EQ(img.height(), 300);
  auto probe = [&](geometry::MacroCell c) {
    const PixelBox b = policy_map_cell_px(m, o, c);
    EXPECT_GT(b.w, 10.0);
    return img.at(Eigen::Vector2d(b.x + 0.25 * b.w, b.y + 0.8 * b.h));
  };
  const Palette pal;
  EXPECT_TRUE(ColorNear(probe({1, 2}), pal.power_station, 2));
  EXPECT_TRUE(ColorNear(probe({0, 0}), pal.power_station, 2));  // the start is a PS
  EXPECT_TRUE(ColorNear(probe({2, 1}), pal.no_fly, 2));
  EXPECT_TRUE(ColorNear(probe({3, 3}), pal.destination, 2));
  EXPECT_TRUE(ColorNear(probe({3, 0}), Rgb8{52, 101, 164}, 2));
  // Row 0 is at the top (paper Fig. 2): cell (1, 0) is below (0, 0).
  EXPECT_GT(policy_map_cell_px(m, o, {1, 0}).y, policy_map_cell_px(m, o, {0, 0}).y);
  // The letter of a cell is white on its colour: some white pixels at the centre of (0, 1).
  const PixelBox b = policy_map_cell_px(m, o, {3, 0});
  int white = 0;
  for (int dy = -4; dy <= 4; ++dy) {
    for (int dx = -4; dx <= 4; ++dx) {
      white += Png::near(img.at(Eigen::Vector2d(b.x + 0.5 * b.w + dx, b.y + 0.5 * b.h + dy)),
                         {255, 255, 255}, 30);
    }
  }
  EXPECT_GT(white, 3);
}

TEST_F(RenderTest, LargePolicyMapIsOneRasterThatFits) {
  // 600 × 600 cells (mission::large_mission): one pixel per cell scaled into the map box, no
  // 2 px floor, so the whole grid fits; kinds come from the cell lists. Blocks of 50 × 50 no-fly
  // and power-station cells are a few pixels wide: their centres show their colours.
  mission::Mission m;
  m.name = "large";
  m.grid.rows = 600;
  m.grid.cols = 600;
  m.start = {1, 1};
  m.destination = {598, 598};
  for (int r = 100; r < 150; ++r) {
    for (int c = 200; c < 250; ++c) m.no_fly_cells.push_back({r, c});
  }
  for (int r = 300; r < 350; ++r) {
    for (int c = 300; c < 350; ++c) m.power_stations.push_back({r, c});
  }
  ASSERT_TRUE(mission::large_mission(m));
  FigureOptions o;
  o.width_px = 900;
  o.height_px = 700;
  const fs::path f = dir_ / "policy-large.png";
  render_policy_map(m, {}, {}, o, f);
  const Png img(f);
  ASSERT_TRUE(img.ok());
  const PixelBox last = policy_map_cell_px(m, o, {599, 599});
  EXPECT_LT(last.x + last.w, o.width_px);
  EXPECT_LT(last.y + last.h, o.height_px);
  const auto centre = [&](geometry::MacroCell c) {
    const PixelBox b = policy_map_cell_px(m, o, c);
    return img.at(Eigen::Vector2d(b.x + 0.5 * b.w, b.y + 0.5 * b.h));
  };
  const Palette pal;
  EXPECT_TRUE(ColorNear(centre({125, 225}), pal.no_fly, 3));
  EXPECT_TRUE(ColorNear(centre({325, 325}), pal.power_station, 3));
  EXPECT_TRUE(ColorNear(centre({450, 100}), pal.policy_cell, 3));
}

TEST_F(RenderTest, PolicyMapRejectsWrongShape) {
  const auto m = tiny_mission();
  const std::vector<std::string> bad{"RRDD", "RRD"};
  try {
    render_policy_map(m, bad, {}, FigureOptions{}, dir_ / "x.png");
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("2 rows, grid has 4"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir_ / "x.png"));
}

// Coverage map: high SNR next to the station, uncovered ground dimmed far from it, no-fly red.
TEST_F(RenderTest, CoverageMapShowsSnrAndNoFly) {
  auto m = tiny_mission();
  channel::BaseStation s;
  s.id = "g";
  s.position_m = {50, 250, 10};
  s.tx_power_dbm = -10.0;
  m.base_stations = {s};
  FigureOptions o;
  o.width_px = 500;
  o.height_px = 375;
  const fs::path f = dir_ / "cov.png";
  render_coverage_map(m, 20.0, o, f);
  const Png img(f);
  ASSERT_TRUE(img.ok());
  EXPECT_EQ(img.width(), 500);
  EXPECT_EQ(img.height(), 375);
  // Near the station (but off its marker): bright end of viridis (yellow-green: r, g high).
  const Rgb8 nearby = img.at(coverage_map_px(m, o, {90, 250}));
  EXPECT_GT(nearby.g, 150);
  // Far corner, uncovered: dimmed toward grey (channels close together, light).
  const Rgb8 far = img.at(coverage_map_px(m, o, {390, 10}));
  EXPECT_LT(std::abs(far.r - far.b), 60);
  EXPECT_GT(far.r, 120);
  // No-fly cell (2,1) overlaid red: red dominates.
  const Rgb8 nf = img.at(coverage_map_px(m, o, {120, 280}));
  EXPECT_GT(nf.r, nf.g + 40);
  EXPECT_THROW(render_coverage_map(tiny_mission(), 20.0, o, dir_ / "none.png"),
               std::invalid_argument);
}

// Convergence: the data colour is drawn; the convergence marker only when given.
TEST_F(RenderTest, ConvergenceDrawsDataAndMarker) {
  std::vector<double> d(5000);
  for (std::size_t i = 0; i < d.size(); ++i) d[i] = 10.0 * std::exp(-double(i) / 500.0);
  FigureOptions o;
  o.width_px = 500;
  o.height_px = 375;
  render_convergence(d, 2500, o, dir_ / "c1.png");
  render_convergence(d, std::nullopt, o, dir_ / "c2.png");
  const Png a(dir_ / "c1.png"), b(dir_ / "c2.png");
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a.width(), 500);
  const Rgb8 blue{31, 119, 180}, red{214, 39, 40};
  EXPECT_GT(a.count(blue, 20), 100);
  EXPECT_GT(a.count(red, 20), 50);
  EXPECT_LT(b.count(red, 20), 5);
  EXPECT_THROW(render_convergence({}, std::nullopt, o, dir_ / "e.png"), std::invalid_argument);
}

// Sweep: the three series' colours appear; a series of NaN does not.
TEST_F(RenderTest, SweepDrawsFiniteSeriesOnly) {
  std::vector<SweepPoint> pts;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int k = 0; k <= 10; ++k) {
    const double p = k / 10.0;
    pts.push_back({k * 4, p, p - 0.05, p + 0.05, 0.9 * p, 0.9 * p - 0.05, 0.9 * p + 0.05, nan, nan,
                   nan, std::min(1.0, p + 0.1), p * p});
  }
  FigureOptions o;
  o.width_px = 500;
  o.height_px = 375;
  render_sweep(pts, o, dir_ / "s.png");
  const Png img(dir_ / "s.png");
  ASSERT_TRUE(img.ok());
  EXPECT_GT(img.count({31, 119, 180}, 15), 80);  // exact
  EXPECT_GT(img.count({255, 127, 14}, 15), 80);  // energy
  EXPECT_LT(img.count({44, 160, 44}, 15), 3);    // paper: all NaN
}

// Battery: the line, the min-battery line, a recharge marker; coarse-only plans use the route.
TEST_F(RenderTest, BatteryFigure) {
  auto m = tiny_mission();
  m.uav.min_battery = 0.3;
  const auto p = tiny_plan();
  FigureOptions o;
  o.width_px = 500;
  o.height_px = 375;
  render_battery(m, p, o, dir_ / "b.png");
  const Png img(dir_ / "b.png");
  ASSERT_TRUE(img.ok());
  EXPECT_EQ(img.height(), 375);
  EXPECT_GT(img.count({31, 119, 180}, 15), 100);  // battery line
  EXPECT_GT(img.count({214, 39, 40}, 20), 40);    // min_battery line
  EXPECT_GT(img.count({46, 166, 64}, 15), 10);    // recharge marker (and its legend glyph)
  plan::Plan coarse = p;
  coarse.trajectory.clear();
  render_battery(m, coarse, o, dir_ / "b2.png");
  EXPECT_TRUE(Png(dir_ / "b2.png").ok());
  plan::Plan empty;
  EXPECT_THROW(render_battery(m, empty, o, dir_ / "b3.png"), std::invalid_argument);
}

// render_all writes the standard set; coverage only with stations, convergence only with deltas.
TEST_F(RenderTest, RenderAllWritesTheStandardSet) {
  auto m = tiny_mission();
  const auto p = tiny_plan();
  RenderAllOptions o;
  o.view3d.width_px = 240;
  o.view3d.height_px = 180;
  o.view3d.supersample = 1;
  o.figures.width_px = 300;
  o.figures.height_px = 225;
  auto names = [](const std::vector<fs::path>& v) {
    std::vector<std::string> n;
    for (const auto& f : v) n.push_back(f.filename().string());
    return n;
  };
  const auto a = render_all(m, p, dir_ / "a", o);
  EXPECT_EQ(names(a), (std::vector<std::string>{"3d_overview.png", "3d_top.png", "policy.png",
                                                "battery.png", "legs.png"}));
  channel::BaseStation s;
  s.id = "g";
  s.position_m = {200, 200, 10};
  m.base_stations = {s};
  const std::vector<double> d{1.0, 0.5, 0.25, 0.0};
  o.deltas = d;
  const auto b = render_all(m, p, dir_ / "b", o);
  EXPECT_EQ(names(b),
            (std::vector<std::string>{"3d_overview.png", "3d_top.png", "policy.png", "battery.png",
                                      "coverage.png", "convergence.png", "legs.png"}));
  for (const auto& f : b) {
    EXPECT_TRUE(Png(f).ok()) << f;
  }
  // Nothing but the PNGs (no temporary files left behind).
  int files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir_ / "b")) ++files;
  EXPECT_EQ(files, 7);
}

// The leg map: each leg in its own colour, cells by kind under them, north up.
TEST_F(RenderTest, LegMapDrawsEachLegInItsColourOverTheCells) {
  const auto m = tiny_mission();
  const auto p = tiny_plan();
  FigureOptions o;  // 1000 × 750: 400 m of area over ~665 px
  const fs::path f = dir_ / "legs.png";
  render_leg_map(m, p, o, f);
  const Png img(f);
  ASSERT_TRUE(img.ok());
  auto px = [&](double x, double y) { return leg_map_px(m, o, {x, y}); };
  // Somewhere in the 5 × 5 pixels around the point, the colour (lines are anti-aliased).
  auto near_has = [&](const Eigen::Vector2d& q, Rgb8 want) {
    for (int dy = -2; dy <= 2; ++dy)
      for (int dx = -2; dx <= 2; ++dx)
        if (Png::near(img.at(Eigen::Vector2d(q.x() + dx, q.y() + dy)), want, 3)) return true;
    return false;
  };
  auto rgb = [](const Color& c) {
    return Rgb8{static_cast<std::uint8_t>(std::lround(c.r * 255)),
                static_cast<std::uint8_t>(std::lround(c.g * 255)),
                static_cast<std::uint8_t>(std::lround(c.b * 255))};
  };
  // Leg 1 (take-off to the recharge at (250, 150)) and leg 2 (on to the landing).
  EXPECT_TRUE(near_has(px(100, 50), rgb(leg_color(0))));
  EXPECT_TRUE(near_has(px(350, 300), rgb(leg_color(1))));
  EXPECT_FALSE(near_has(px(100, 50), rgb(leg_color(1))));
  EXPECT_NE(rgb(leg_color(0)), rgb(leg_color(1)));
  // North up: y grows upward in the world, downward in the image.
  EXPECT_LT(px(0, 400).y(), px(0, 0).y());
  EXPECT_LT(px(0, 0).x(), px(400, 0).x());
  // Cells by kind (alpha over the regular ground): no-fly (2, 1), power station (1, 2).
  const Palette pal;
  auto over = [](Rgb8 top, double a, Rgb8 under) {
    auto ch = [&](int t, int u) {
      return static_cast<std::uint8_t>(std::lround(a * t + (1 - a) * u));
    };
    return Rgb8{ch(top.r, under.r), ch(top.g, under.g), ch(top.b, under.b)};
  };
  EXPECT_TRUE(ColorNear(img.at(px(150, 250)), over(pal.no_fly, 0.8, pal.regular), 3));
  EXPECT_TRUE(ColorNear(img.at(px(280, 120)), over(pal.power_station, 0.55, pal.regular), 3));
  EXPECT_TRUE(ColorNear(img.at(px(50, 250)), pal.regular, 2));
  // Same input, same bytes; no trajectory, no legs.
  render_leg_map(m, p, o, dir_ / "legs2.png");
  EXPECT_EQ(bytes(f), bytes(dir_ / "legs2.png"));
  plan::Plan coarse = p;
  coarse.trajectory.clear();
  EXPECT_THROW(render_leg_map(m, coarse, o, dir_ / "legs3.png"), std::invalid_argument);
}

TEST(Colormaps, EndsAndClamping) {
  EXPECT_EQ(battery_color(0.0), (Rgb8{13, 8, 135}));
  EXPECT_EQ(battery_color(1.0), (Rgb8{240, 249, 33}));
  EXPECT_EQ(battery_color(2.0), battery_color(1.0));
  EXPECT_EQ(viridis(-1.0), (Rgb8{68, 1, 84}));
  EXPECT_EQ(viridis(0.5), (Rgb8{33, 145, 140}));
  // Halfway between two control points: the rounded mean.
  EXPECT_EQ(viridis(0.05), (Rgb8{70, 19, 101}));
}

}  // namespace
}  // namespace uavplan::render

namespace uavplan::render {
namespace {

// OctoMap voxels are drawn as obstacles: a block of occupied voxels shows the obstacle's top
// shade where its top projects.
TEST_F(RenderTest, OctomapVoxelsAreDrawn) {
  octomap::OcTree tree(5.0);
  for (double x = 252.5; x < 300; x += 5) {
    for (double y = 52.5; y < 100; y += 5) {
      for (double z = 2.5; z < 25; z += 5)
        tree.updateNode(octomap::point3d(float(x), float(y), float(z)), true);
    }
  }
  const fs::path bt = dir_ / "w.bt";
  ASSERT_TRUE(tree.writeBinary(bt.string()));
  auto m = tiny_mission();
  m.octomap_path = bt;
  RenderOptions o = small(View::top);
  o.width_px = 640;
  o.height_px = 480;
  render_mission_3d(m, nullptr, o, dir_ / "o.png");
  const Png img(dir_ / "o.png");
  ASSERT_TRUE(img.ok());
  const Camera cam = mission_camera(m, o);
  const Rgb8 top = to8(detail::shade(detail::Rgba::of(Palette{}.obstacle), {0, 0, 1}));
  EXPECT_TRUE(ColorNear(img.at(cam.project({276, 76, 25})->head<2>()), top, 3));
  // Without the map the same pixel is ground.
  o.show_octomap = false;
  render_mission_3d(m, nullptr, o, dir_ / "n.png");
  EXPECT_TRUE(ColorNear(Png(dir_ / "n.png").at(cam.project({276, 76, 0})->head<2>()),
                        Palette{}.regular, 2));
  m.octomap_path = dir_ / "missing.bt";
  o.show_octomap = true;
  EXPECT_THROW(render_mission_3d(m, nullptr, o, dir_ / "x.png"), std::runtime_error);
  EXPECT_FALSE(fs::exists(dir_ / "x.png"));
}

}  // namespace
}  // namespace uavplan::render
