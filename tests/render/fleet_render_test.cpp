// Tests of the fleet images: the 3D view with one colour per UAV, the pad timeline (Gantt chart)
// and the battery of every UAV. The PNGs stay in the build tree (tests-render-tmp/fleet/) to be
// looked at.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "render/render.hpp"
#include "tests/render/render_support.hpp"

namespace uavplan::render {
namespace {

namespace fs = std::filesystem;

using test::Png;

fs::path out_dir() {
  const fs::path d = fs::path(UAVPLAN_BINARY_DIR) / "tests-render-tmp" / "fleet";
  fs::create_directories(d);
  return d;
}

Rgb8 tab10_8(int i) {
  static const Rgb8 k[] = {{31, 119, 180}, {255, 127, 14}, {44, 160, 44}};
  return k[i];
}

/// 85 % of a colour over white (the timeline's bars).
Rgb8 over_white(Rgb8 c) {
  const auto f = [](std::uint8_t v) {
    return static_cast<std::uint8_t>(std::lround(255.0 + 0.85 * (v - 255.0)));
  };
  return {f(c.r), f(c.g), f(c.b)};
}

/// 4 × 4 cells of 100 m, power stations (1, 2) and (0, 3); no base stations.
mission::Mission tiny_fleet_mission() {
  mission::Mission m = test::four_by_four("tiny-fleet");
  m.power_stations = {{1, 2}, {0, 3}};
  return m;
}

std::vector<FleetTrack> two_tracks() {
  using E = plan::WaypointEvent;
  FleetTrack a{"u1", {0, 0}, {3, 3}, {}};
  a.trajectory = {{0, {50, 50, 0}, 1.0, E::takeoff},
                  {2, {50, 50, 20}, 0.95, E::none},
                  {20, {250, 150, 20}, 0.6, E::recharge},
                  {40, {350, 350, 20}, 0.7, E::none},
                  {42, {350, 350, 0}, 0.68, E::land}};
  FleetTrack b{"u2", {3, 0}, {0, 3}, {}};
  b.trajectory = {{0, {50, 350, 0}, 1.0, E::takeoff}, {2, {50, 350, 10}, 0.95, E::none},
                  {20, {50, 250, 10}, 0.8, E::none},  {40, {350, 250, 10}, 0.5, E::none},
                  {50, {350, 50, 10}, 0.4, E::none},  {52, {350, 50, 0}, 0.38, E::land}};
  return {a, b};
}

TEST(FleetRender, TopViewDrawsEveryUavInItsColour) {
  const auto m = tiny_fleet_mission();
  const auto tracks = two_tracks();
  RenderOptions o;
  o.width_px = 640;
  o.height_px = 480;
  o.view = View::top;
  o.vertical_exaggeration = 2.0;
  const fs::path f = out_dir() / "fleet_top.png";
  render_fleet_3d(m, tracks, o, f);
  const Png img(f);
  ASSERT_TRUE(img.ok());
  const Camera cam = mission_camera(m, o);
  const auto at = [&](Eigen::Vector3d q) {
    const auto p = cam.project(q);
    return img.at(static_cast<int>(p->x()), static_cast<int>(p->y()));
  };
  EXPECT_TRUE(Png::near(at({150, 100, 20}), tab10_8(0), 12));  // on u1's leg (50,50)→(250,150)
  EXPECT_TRUE(Png::near(at({200, 250, 10}), tab10_8(1), 12));  // on u2's leg (50,250)→(350,250)
  const Palette pal;
  // Both UAVs' start cells are drawn as starts, their destinations as destinations.
  EXPECT_TRUE(Png::near(at({20, 380, 0}), pal.start, 2));        // u2's start (3, 0)
  EXPECT_TRUE(Png::near(at({380, 20, 0}), pal.destination, 2));  // u2's destination (0, 3)
  EXPECT_TRUE(Png::near(at({20, 20, 0}), pal.start, 2));
  EXPECT_TRUE(Png::near(at({380, 380, 0}), pal.destination, 2));
  // The overview renders too.
  o.view = View::overview;
  render_fleet_3d(m, tracks, o, out_dir() / "fleet_overview.png");
  EXPECT_TRUE(Png(out_dir() / "fleet_overview.png").ok());
}

PadTimeline three_holds() {
  PadTimeline t;
  t.rows = {"[1, 2] pad 1", "[0, 3] pad 1"};
  t.uavs = {"u1", "u2", "u3"};
  t.bars = {{0, 0, 0.0, 120.0, {}},
            {0, 1, 120.0, 300.0, {{120.0, 180.0}}},
            {1, 2, 60.0, std::numeric_limits<double>::infinity(), {}}};
  return t;
}

TEST(FleetRender, PadTimelineBarsAndHatching) {
  FigureOptions o;
  o.width_px = 800;
  o.height_px = 400;
  const fs::path f = out_dir() / "pad_timeline.png";
  const PadTimeline t = three_holds();
  render_pad_timeline(t, o, f);
  const Png img(f);
  ASSERT_TRUE(img.ok());
  EXPECT_EQ(img.width(), 800);
  for (int u = 0; u < 3; ++u) EXPECT_GT(img.count(over_white(tab10_8(u)), 3), 500) << u;
  // Hatching darkens part of u2's bar: with no waits there are fewer dark pixels.
  PadTimeline plain = t;
  plain.bars[1].waits.clear();
  render_pad_timeline(plain, o, out_dir() / "pad_timeline_plain.png");
  const Png flat(out_dir() / "pad_timeline_plain.png");
  EXPECT_LT(img.count(over_white(tab10_8(1)), 3), flat.count(over_white(tab10_8(1)), 3) - 100);
}

TEST(FleetRender, PadTimelineRejectsBadBars) {
  FigureOptions o;
  PadTimeline t = three_holds();
  t.bars[0].row = 2;
  EXPECT_THROW(render_pad_timeline(t, o, out_dir() / "bad.png"), std::invalid_argument);
  t = three_holds();
  t.bars[0].to_s = -1.0;
  EXPECT_THROW(render_pad_timeline(t, o, out_dir() / "bad.png"), std::invalid_argument);
  t = three_holds();
  t.bars[0].uav = 3;
  EXPECT_THROW(render_pad_timeline(t, o, out_dir() / "bad.png"), std::invalid_argument);
  EXPECT_THROW(render_pad_timeline(PadTimeline{}, o, out_dir() / "bad.png"), std::invalid_argument);
  EXPECT_FALSE(fs::exists(out_dir() / "bad.png"));
}

TEST(FleetRender, BatteryOfEveryUav) {
  std::vector<BatterySeries> s(3);
  s[0] = {"u1", {{0, 1.0}, {600, 0.3}, {600, 1.0}, {1200, 0.4}}, {{600, 0.3}}};
  s[1] = {"u2", {{0, 1.0}, {300, 0.8}, {500, 0.8}, {1100, 0.2}}, {}};  // waits on the ground
  s[2] = {"u3", {{60, 1.0}, {400, 0.5}, {460, 0.4}, {900, 0.1}}, {}};  // hovers 60 s
  FigureOptions o;
  o.width_px = 800;
  o.height_px = 600;
  const fs::path f = out_dir() / "battery_fleet.png";
  render_fleet_battery(s, 0.1, o, f);
  const Png img(f);
  ASSERT_TRUE(img.ok());
  for (int u = 0; u < 3; ++u) EXPECT_GT(img.count(tab10_8(u), 15), 150) << u;
  EXPECT_THROW(render_fleet_battery({}, 0.0, o, out_dir() / "bad2.png"), std::invalid_argument);
}

}  // namespace
}  // namespace uavplan::render
