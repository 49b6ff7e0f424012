// The 3D mission image: scene construction from a mission and plan, the two cameras, the GL
// pass (detail/scene) and the cairo overlay (title, legend, colour bar, event markers).
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "geometry/world.hpp"
#include "render/detail/canvas.hpp"
#include "render/detail/contour.hpp"
#include "render/detail/figure.hpp"
#include "render/detail/gl_context.hpp"
#include "render/detail/scene.hpp"
#include "render/render.hpp"

namespace uavplan::render {

using detail::Canvas;
using detail::Color;
using detail::Rgba;
using detail::Scene;
using detail::Vertex;

namespace {

/// Height (m) up to which no-fly zones are drawn: above the flight altitudes they matter no more,
/// and a 500 m cylinder ×10 would hide the scene.
double zone_draw_top_m(const mission::Mission& m, const geometry::NoFlyZone& z) {
  const double top_alt = m.grid.altitudes_m.empty() ? 120.0 : m.grid.altitudes_m.back();
  return std::min(z.top_m, 1.25 * top_alt);
}

double scene_top_m(const mission::Mission& m) {
  double top = m.grid.altitudes_m.empty() ? 120.0 : m.grid.altitudes_m.back();
  for (const auto& b : m.obstacles) top = std::max(top, b.max_m.z());
  for (const auto& s : m.base_stations) top = std::max(top, s.position_m.z());
  for (const auto& z : m.no_fly_zones) top = std::max(top, zone_draw_top_m(m, z));
  return top;
}

double middle_altitude_m(const mission::Mission& m) {
  const auto& a = m.grid.altitudes_m;
  return a.empty() ? 100.0 : a[a.size() / 2];
}

Eigen::Matrix4d look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                        const Eigen::Vector3d& up) {
  const Eigen::Vector3d f = (target - eye).normalized();
  const Eigen::Vector3d s = f.cross(up).normalized();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

Eigen::Matrix4d perspective(double fovy_rad, double aspect, double near, double far) {
  const double f = 1.0 / std::tan(0.5 * fovy_rad);
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = f / aspect;
  p(1, 1) = f;
  p(2, 2) = (far + near) / (near - far);
  p(2, 3) = 2.0 * far * near / (near - far);
  p(3, 2) = -1.0;
  return p;
}

Eigen::Matrix4d ortho(double l, double r, double b, double t, double n, double f) {
  Eigen::Matrix4d p = Eigen::Matrix4d::Identity();
  p(0, 0) = 2.0 / (r - l);
  p(1, 1) = 2.0 / (t - b);
  p(2, 2) = -2.0 / (f - n);
  p(0, 3) = -(r + l) / (r - l);
  p(1, 3) = -(t + b) / (t - b);
  p(2, 3) = -(f + n) / (f - n);
  return p;
}

/// Pixel layout of the top view: space for the title above, the legend on the left and the
/// colour bar on the right, so that the overlay never covers the area.
struct TopLayout {
  double left, right, top, bottom;
};
/// Unit of the overlay's layout: 1 at 1280 × 960, never so small that the 9 px minimum font
/// would overflow the space reserved for it.
double overlay_unit(int w, int h) { return std::max(9.0 / 14.0, std::min(w / 1280.0, h / 960.0)); }

TopLayout top_layout(int w, int h) {
  const double u = overlay_unit(w, h);
  return {250.0 * u, w - 170.0 * u, 60.0 * u, h - 24.0 * u};
}

void check_options(const RenderOptions& o) {
  detail::check_size(o.width_px, o.height_px, "render_mission_3d");
  if (!(o.vertical_exaggeration > 0.0) || !std::isfinite(o.vertical_exaggeration)) {
    throw std::invalid_argument("render: vertical_exaggeration must be > 0");
  }
  if (o.supersample < 1 || o.supersample > 4) {
    throw std::invalid_argument("render: supersample must be in [1, 4]");
  }
  if (static_cast<long>(o.width_px) * o.supersample > 8192 ||
      static_cast<long>(o.height_px) * o.supersample > 8192) {
    throw std::invalid_argument("render: width/height × supersample must be ≤ 8192 px");
  }
  if (!(o.trajectory_width_px > 0.0)) {
    throw std::invalid_argument("render: trajectory_width_px must be > 0");
  }
}

/// The cells drawn as starts and destinations: the mission's, or every UAV's of a fleet.
struct Ends {
  std::vector<geometry::MacroCell> starts, destinations;
  static Ends of(const mission::Mission& m) { return {{m.start}, {m.destination}}; }
};

Rgb8 cell_color(const mission::Mission& m, const Ends& ends, const geometry::MacroCell& c,
                const Palette& p) {
  const auto in = [&c](const std::vector<geometry::MacroCell>& v) {
    return std::find(v.begin(), v.end(), c) != v.end();
  };
  if (in(ends.starts)) return p.start;
  if (in(ends.destinations)) return p.destination;
  if (m.is_no_fly_cell(c)) return p.no_fly;
  if (m.is_power_station(c)) return p.power_station;
  return p.regular;
}

/// 1, or for a large mission the step that draws at most kMaxStationsDrawn of its stations.
std::size_t station_draw_step(const mission::Mission& m) {
  constexpr std::size_t kMaxStationsDrawn = 1'000;
  if (!mission::large_mission(m)) return 1;
  return std::max<std::size_t>(
      1, (m.base_stations.size() + kMaxStationsDrawn - 1) / kMaxStationsDrawn);
}

/// A large mission's ground: one quad per block × block cells, in the mean colour of its cells
/// (kinds from per-cell flags, not the mission's lists).
void add_ground_blocks(const mission::Mission& m, const Palette& p, int block, Scene& scene) {
  const auto& g = m.grid;
  std::vector<std::uint8_t> kind(g.macro_count(), 0);  // 0 regular, 1 power station, 2 no-fly
  for (const auto& c : m.power_stations) kind[geometry::macro_index(g, c)] = 1;
  for (const auto& c : m.no_fly_cells) kind[geometry::macro_index(g, c)] = 2;
  const auto color_of = [&](int r, int c) {
    const geometry::MacroCell mc{r, c};
    if (mc == m.start) return p.start;
    if (mc == m.destination) return p.destination;
    const std::uint8_t k = kind[geometry::macro_index(g, mc)];
    return k == 2 ? p.no_fly : k == 1 ? p.power_station : p.regular;
  };
  const auto cm = static_cast<float>(g.cell_m);
  for (int r0 = 0; r0 < g.rows; r0 += block) {
    for (int c0 = 0; c0 < g.cols; c0 += block) {
      const int r1 = std::min(g.rows, r0 + block), c1 = std::min(g.cols, c0 + block);
      double sr = 0, sg = 0, sb = 0;
      for (int r = r0; r < r1; ++r) {
        for (int c = c0; c < c1; ++c) {
          const Rgb8 col = color_of(r, c);
          sr += col.r;
          sg += col.g;
          sb += col.b;
        }
      }
      const double n = static_cast<double>((r1 - r0) * (c1 - c0));
      const Rgb8 mean{static_cast<std::uint8_t>(std::lround(sr / n)),
                      static_cast<std::uint8_t>(std::lround(sg / n)),
                      static_cast<std::uint8_t>(std::lround(sb / n))};
      const float x0 = static_cast<float>(c0) * cm, x1 = static_cast<float>(c1) * cm;
      const float y0 = static_cast<float>(r0) * cm, y1 = static_cast<float>(r1) * cm;
      scene.add_quad(scene.ground, {x0, y0, 0}, {x1, y0, 0}, {x1, y1, 0}, {x0, y1, 0},
                     Rgba::of(mean));
    }
  }
}

Eigen::Vector3f model_point(const Eigen::Vector3d& p_W, double exaggeration) {
  return Eigen::Vector3f(static_cast<float>(p_W.x()), static_cast<float>(p_W.y()),
                         static_cast<float>(p_W.z() * exaggeration));
}

void add_octomap(const mission::Mission& m, const RenderOptions& o, Scene& scene) {
  if (!o.show_octomap || !m.octomap_path) return;
  // Read through geometry::World, the project's one OctoMap reader (.bt and .ot).
  const geometry::World world(m.grid, {}, {}, m.octomap_path);
  const Rgba color = Rgba::of(o.palette.obstacle);
  std::size_t drawn = 0;
  for (const geometry::Box& b : world.octomap_occupied_boxes()) {
    if (drawn >= o.max_octomap_voxels) break;
    scene.add_box(scene.opaque, model_point(b.min_m, o.vertical_exaggeration),
                  model_point(b.max_m, o.vertical_exaggeration), color);
    ++drawn;
  }
}

/// The covered part of the area at one altitude as translucent tiles (runs of covered samples
/// along each raster row merged into one quad), from the same CoverageField the planner uses.
void add_coverage_layer(const mission::Mission& m, double altitude_m, double exaggeration,
                        const Palette& p, Scene& scene) {
  const channel::CoverageField field(m.base_stations, m.radio);
  const int n = 200;
  const double dx = m.grid.width_m() / n, dy = m.grid.height_m() / n;
  const float z = static_cast<float>(altitude_m * exaggeration);
  const Rgba color = Rgba::of(p.coverage, 0.13f);
  std::vector<std::uint8_t> mask(static_cast<std::size_t>(n) * n, 0);  // [r·n + c]
  for (int r = 0; r < n; ++r) {
    const double y = (r + 0.5) * dy;
    int run = -1;
    for (int c = 0; c <= n; ++c) {
      const bool cov = c < n && field.covered({(c + 0.5) * dx, y, altitude_m});
      if (cov) mask[static_cast<std::size_t>(r) * n + c] = 1;
      if (cov && run < 0) run = c;
      if (!cov && run >= 0) {
        const auto x0 = static_cast<float>(run * dx), x1 = static_cast<float>(c * dx);
        const auto y0 = static_cast<float>(r * dy), y1 = static_cast<float>((r + 1) * dy);
        scene.add_quad(scene.translucent, {x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z},
                       color);
        run = -1;
      }
    }
  }
  const Rgba ring = Rgba::of(p.coverage, 0.9f);
  // A 3GPP model (coverage is a probability) or a sector antenna has no closed-form range:
  // eq. 1's disc would be wrong there. The edge drawn is then the covered raster's own outline
  // (marching squares between the sample centres), what the mission's model gives.
  if (!detail::paper_radio(m)) {
    for (const detail::ContourSegment& e : detail::marching_squares(mask, n, n)) {
      detail::Strip strip;
      strip.width_px = 1.5f;
      for (const auto& [i, j] : {std::pair{e.x0, e.y0}, std::pair{e.x1, e.y1}}) {
        strip.v.push_back(
            {{static_cast<float>((i + 0.5) * dx), static_cast<float>((j + 0.5) * dy), z}, ring});
      }
      scene.strips.push_back(std::move(strip));
    }
    return;
  }
  // The paper's model: eq. 1 disc edge of every station at this altitude (of a large mission: of
  // the stations drawn), cut where it leaves the area.
  const std::size_t station_step = station_draw_step(m);
  for (std::size_t si = 0; si < m.base_stations.size(); si += station_step) {
    const auto& s = m.base_stations[si];
    const auto radius = channel::coverage_radius_m(s, altitude_m, m.radio);
    if (!radius) continue;
    detail::Strip strip;
    strip.width_px = 1.5f;
    const int sides = 180;
    for (int i = 0; i <= sides; ++i) {
      const double a = 2.0 * M_PI * i / sides;
      const double x = s.position_m.x() + *radius * std::cos(a);
      const double y = s.position_m.y() + *radius * std::sin(a);
      const bool inside = x >= 0 && y >= 0 && x <= m.grid.width_m() && y <= m.grid.height_m();
      if (inside) {
        strip.v.push_back({{static_cast<float>(x), static_cast<float>(y), z}, ring});
      } else if (!strip.v.empty()) {
        if (strip.v.size() > 1) scene.strips.push_back(strip);
        strip.v.clear();
      }
    }
    if (strip.v.size() > 1) scene.strips.push_back(strip);
  }
}

/// A trajectory to draw and how: coloured by battery (one plan) or in one colour (a fleet's UAV).
struct Shown {
  const std::vector<plan::Waypoint>* trajectory{nullptr};
  std::optional<Rgba> color;  ///< none: by battery, jumping to full at a recharge
};

Scene build_scene(const mission::Mission& m, const Ends& ends, std::span<const Shown> shown,
                  const RenderOptions& o) {
  const Palette& p = o.palette;
  const double ex = o.vertical_exaggeration;
  const double span_m = std::max(m.grid.width_m(), m.grid.height_m());
  Scene scene;
  scene.background = Rgba::of(p.background);

  // Ground: one tinted quad per macro cell, grid lines on top. A large mission
  // (mission::large_mission) is downsampled: one quad per block of k × k cells (at most 250
  // blocks a side) in the blocks' mean colour, a grid line every 10 blocks.
  const bool large = mission::large_mission(m);
  const int block = large ? (std::max(m.grid.rows, m.grid.cols) + 249) / 250 : 1;
  if (!large) {
    for (int r = 0; r < m.grid.rows; ++r) {
      for (int c = 0; c < m.grid.cols; ++c) {
        const Eigen::Vector2f o0 = geometry::macro_origin_W(m.grid, {r, c}).cast<float>();
        const auto cm = static_cast<float>(m.grid.cell_m);
        scene.add_quad(scene.ground, {o0.x(), o0.y(), 0}, {o0.x() + cm, o0.y(), 0},
                       {o0.x() + cm, o0.y() + cm, 0}, {o0.x(), o0.y() + cm, 0},
                       Rgba::of(cell_color(m, ends, {r, c}, p)));
      }
    }
  } else {
    add_ground_blocks(m, p, block, scene);
  }
  const Rgba line = Rgba::of(p.grid_line);
  const auto W = static_cast<float>(m.grid.width_m()), H = static_cast<float>(m.grid.height_m());
  const int line_step = large ? 10 * block : 1;
  for (int r = 0; r <= m.grid.rows; r += line_step) {
    const auto y = static_cast<float>(r * m.grid.cell_m);
    scene.ground_lines.push_back({{0, y, 0}, line});
    scene.ground_lines.push_back({{W, y, 0}, line});
  }
  for (int c = 0; c <= m.grid.cols; c += line_step) {
    const auto x = static_cast<float>(c * m.grid.cell_m);
    scene.ground_lines.push_back({{x, 0, 0}, line});
    scene.ground_lines.push_back({{x, H, 0}, line});
  }

  // Obstacles.
  for (const auto& b : m.obstacles) {
    scene.add_box(scene.opaque, model_point(b.min_m, ex), model_point(b.max_m, ex),
                  Rgba::of(p.obstacle));
  }
  add_octomap(m, o, scene);

  // Base stations: ground ones as masts with a head, aerial ones as markers on a thin tether
  // line down to the ground (a height cue).
  // A large mission's masts are thinner: a thousand of them must not hide the ground.
  const auto mast_half = static_cast<float>(span_m / (mission::large_mission(m) ? 1600.0 : 320.0));
  // A large mission draws every k-th station only (at most kMaxStationsDrawn).
  const std::size_t station_step = station_draw_step(m);
  for (std::size_t si = 0; si < m.base_stations.size(); si += station_step) {
    const auto& s = m.base_stations[si];
    const Eigen::Vector3f top = model_point(s.position_m, ex);
    if (s.type == channel::StationType::ground) {
      scene.add_box(scene.opaque, {top.x() - mast_half, top.y() - mast_half, 0},
                    {top.x() + mast_half, top.y() + mast_half, top.z()}, Rgba::of(p.mast));
      scene.add_octahedron(scene.opaque, top, 3.0f * mast_half, 3.0f * mast_half, Rgba::of(p.mast));
    } else {
      scene.add_octahedron(scene.opaque, top, 5.0f * mast_half, 5.0f * mast_half,
                           Rgba::of(p.aerial));
      detail::Strip tether;
      tether.width_px = 1.5f;
      tether.v = {{{top.x(), top.y(), 0}, Rgba::of(p.aerial, 0.8f)},
                  {top, Rgba::of(p.aerial, 0.8f)}};
      scene.strips.push_back(tether);
    }
  }

  // No-fly zones: translucent cylinders.
  for (const auto& z : m.no_fly_zones) {
    const auto top = static_cast<float>(zone_draw_top_m(m, z) * ex);
    scene.add_cylinder(scene.translucent, z.center_m.cast<float>(), static_cast<float>(z.radius_m),
                       0.0f, top, 64, Rgba::of(p.no_fly, 0.30f));
  }

  if (o.show_coverage && !m.base_stations.empty()) {
    add_coverage_layer(m, o.coverage_altitude_m.value_or(middle_altitude_m(m)), ex, p, scene);
  }

  // Trajectories coloured by battery (at a recharge the colour jumps to full: a repeated vertex)
  // or each in its UAV's colour.
  for (const Shown& sh : shown) {
    if (sh.trajectory == nullptr || sh.trajectory->size() < 2) continue;
    detail::Strip t;
    t.width_px = static_cast<float>(o.trajectory_width_px);
    t.outline_px = 2.0f;
    for (const auto& w : *sh.trajectory) {
      t.v.push_back(
          {model_point(w.position_m, ex), sh.color.value_or(Rgba::of(battery_color(w.battery)))});
      if (w.event == plan::WaypointEvent::recharge && !sh.color) {
        t.v.push_back({model_point(w.position_m, ex), Rgba::of(battery_color(1.0))});
      }
    }
    scene.strips.push_back(std::move(t));
  }
  // Their shadows straight below on the ground: where the UAV is, whatever the height.
  for (const Shown& sh : shown) {
    if (sh.trajectory == nullptr || sh.trajectory->size() < 2) continue;
    detail::Strip shadow;
    shadow.width_px = 2.0f;
    for (const auto& w : *sh.trajectory) {
      shadow.v.push_back({model_point({w.position_m.x(), w.position_m.y(), 0.0}, ex),
                          {0.15f, 0.15f, 0.18f, 0.55f}});
    }
    scene.ground_strips.push_back(std::move(shadow));
  }
  return scene;
}

// A filled disc of radius r with the markers' dark outline.
void outlined_disc(const Canvas& c, const Eigen::Vector3d& px, double r, const Color& fill) {
  cairo_t* cr = c.cr();
  cairo_new_path(cr);
  cairo_arc(cr, px.x(), px.y(), r, 0, 2 * M_PI);
  c.set_color(fill);
  cairo_fill_preserve(cr);
  c.set_color({0.05, 0.05, 0.05, 1});
  cairo_set_line_width(cr, std::max(1.0, r / 5));
  cairo_stroke(cr);
}

void marker(const Canvas& c, const Eigen::Vector3d& px, double r, int kind) {
  cairo_t* cr = c.cr();
  if (kind == 0) {  // recharge: green disc with a white plus
    outlined_disc(c, px, r, {0.18, 0.65, 0.25, 1});
    c.set_color({1, 1, 1, 1});
    cairo_set_line_width(cr, std::max(1.5, r / 3));
    cairo_move_to(cr, px.x() - 0.55 * r, px.y());
    cairo_line_to(cr, px.x() + 0.55 * r, px.y());
    cairo_move_to(cr, px.x(), px.y() - 0.55 * r);
    cairo_line_to(cr, px.x(), px.y() + 0.55 * r);
    cairo_stroke(cr);
    return;
  }
  if (kind == 3) {  // wait (fleets): white disc with a dark pause sign
    outlined_disc(c, px, r, {1, 1, 1, 1});
    cairo_set_line_width(cr, std::max(1.5, r / 3.5));
    for (double dx : {-0.3 * r, 0.3 * r}) {
      cairo_move_to(cr, px.x() + dx, px.y() - 0.5 * r);
      cairo_line_to(cr, px.x() + dx, px.y() + 0.5 * r);
    }
    cairo_stroke(cr);
    return;
  }
  // take-off (1): white triangle up; landing (2): white triangle down.
  const double s = kind == 1 ? -1.0 : 1.0;
  cairo_new_path(cr);
  cairo_move_to(cr, px.x(), px.y() + s * r);
  cairo_line_to(cr, px.x() - 0.9 * r, px.y() - s * 0.6 * r);
  cairo_line_to(cr, px.x() + 0.9 * r, px.y() - s * 0.6 * r);
  cairo_close_path(cr);
  c.set_color({1, 1, 1, 1});
  cairo_fill_preserve(cr);
  c.set_color({0.05, 0.05, 0.05, 1});
  cairo_set_line_width(cr, std::max(1.0, r / 5));
  cairo_stroke(cr);
}

void draw_station_labels(const Canvas& c, const mission::Mission& m, double s, const Camera& cam) {
  c.font(14.0 * s * 0.9, true);
  // A large mission's thousands of ids: none.
  const bool large = mission::large_mission(m);
  for (const auto& st : large ? std::span<const channel::BaseStation>{} : m.base_stations) {
    const Eigen::Vector3d head = st.position_m;
    if (const auto q = cam.project(head)) {
      c.set_color({0.1, 0.1, 0.1, 1});
      c.text(st.id, q->x() + 8 * s, q->y() - 8 * s, 0.0, 1.0);
    }
  }
}

void draw_events(const Canvas& c, const std::vector<plan::Waypoint>& trajectory, double s,
                 const Camera& cam) {
  for (const auto& w : trajectory) {
    int kind = -1;
    if (w.event == plan::WaypointEvent::recharge) kind = 0;
    if (w.event == plan::WaypointEvent::takeoff) kind = 1;
    if (w.event == plan::WaypointEvent::land) kind = 2;
    if (w.event == plan::WaypointEvent::wait) kind = 3;
    if (kind < 0) continue;
    if (const auto q = cam.project(w.position_m)) marker(c, *q, 8.0 * s, kind);
  }
}

/// The legend rows of the mission itself: cells, obstacles, zones, stations, coverage.
std::vector<detail::LegendEntry> mission_legend(const mission::Mission& m, const RenderOptions& o) {
  const Palette& p = o.palette;
  const double cov_alt = o.coverage_altitude_m.value_or(middle_altitude_m(m));
  std::vector<detail::LegendEntry> e;
  const Color edge{0.3, 0.3, 0.3, 1};
  e.push_back({"start (power station)", Color::of(p.start), detail::LegendKind::patch, edge});
  e.push_back({"power station", Color::of(p.power_station), detail::LegendKind::patch, edge});
  e.push_back({"destination", Color::of(p.destination), detail::LegendKind::patch, edge});
  e.push_back({"no-fly cell", Color::of(p.no_fly), detail::LegendKind::patch, edge});
  e.push_back({"regular cell", Color::of(p.regular), detail::LegendKind::patch, edge});
  if (!m.obstacles.empty() || m.octomap_path) {
    e.push_back({"obstacle", Color::of(p.obstacle), detail::LegendKind::patch, edge});
  }
  if (!m.no_fly_zones.empty()) {
    e.push_back({"no-fly zone", Color::of(p.no_fly, 0.35), detail::LegendKind::patch, edge});
  }
  bool ground = false, aerial = false;
  for (const auto& st : m.base_stations) {
    (st.type == channel::StationType::ground ? ground : aerial) = true;
  }
  if (ground) e.push_back({"ground base station", Color::of(p.mast), detail::LegendKind::marker});
  if (aerial) e.push_back({"aerial base station", Color::of(p.aerial), detail::LegendKind::marker});
  if (o.show_coverage && !m.base_stations.empty()) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "covered at %.0f m", cov_alt);
    e.push_back(
        {buf, Color::of(p.coverage, 0.3), detail::LegendKind::patch, Color::of(p.coverage)});
    if (!detail::paper_radio(m)) {
      // Say why there are no per-station rings (docs/render.md).
      const bool gpp = m.radio.model != channel::RadioModel::free_space;
      if (gpp) {
        std::snprintf(buf, sizeof buf, "coverage edge (p = %.2f, %s)",
                      m.radio.min_coverage_probability, channel::to_string(m.radio.model));
      } else {
        std::snprintf(buf, sizeof buf, "coverage edge (SNR = %.0f dB)", m.radio.min_snr_db);
      }
      e.push_back({buf, Color::of(p.coverage, 0.9), detail::LegendKind::line});
      const std::string why =
          gpp ? "no eq. 1 rings: no closed-form range" : "no eq. 1 rings: sector antennas";
      e.push_back({why, Color{1, 1, 1, 0}, detail::LegendKind::patch, Color{1, 1, 1, 0}});
    }
  }
  if (mission::large_mission(m)) {
    // What the downsampling left out (mission::large_mission), as two lines of text.
    const int block = (std::max(m.grid.rows, m.grid.cols) + 249) / 250;
    const std::string tiles =
        "downsampled: " + std::to_string(block) + " x " + std::to_string(block) + " cells a tile,";
    const std::string shown =
        "1 of " + std::to_string(station_draw_step(m)) + " stations drawn, no ids";
    for (const std::string& t : {tiles, shown}) {
      e.push_back({t, Color{1, 1, 1, 0}, detail::LegendKind::patch, Color{1, 1, 1, 0}});
    }
  }
  return e;
}

/// Take-off / landing glyphs under the legend (they are not plain discs).
void draw_takeoff_landing_key(const Canvas& c, double y, double s) {
  const double fs = 14.0 * s;
  marker(c, {24.0 * s, y, 0}, 7.0 * s, 1);
  c.font(fs * 0.95);
  c.set_color({0.1, 0.1, 0.1, 1});
  c.text("take-off", 38.0 * s, y, 0.0, 0.5);
  marker(c, {120.0 * s, y, 0}, 7.0 * s, 2);
  c.set_color({0.1, 0.1, 0.1, 1});
  c.text("landing", 134.0 * s, y, 0.0, 0.5);
}

/// How to read heights, at the bottom left.
void draw_scale_note(const Canvas& c, const mission::Mission& m, const RenderOptions& o, double s) {
  c.font(14.0 * s * 0.85);
  c.set_color({0.25, 0.25, 0.25, 1});
  char note[160];
  if (o.view == View::overview) {
    std::snprintf(note, sizeof note, "%.3g × %.3g km, cells %.0f m, heights ×%g",
                  m.grid.width_m() / 1000.0, m.grid.height_m() / 1000.0, m.grid.cell_m,
                  o.vertical_exaggeration);
  } else {
    std::snprintf(note, sizeof note, "%.3g × %.3g km, cells %.0f m, north up",
                  m.grid.width_m() / 1000.0, m.grid.height_m() / 1000.0, m.grid.cell_m);
  }
  c.text(note, 14.0 * s, o.height_px - 12.0 * s, 0.0, 1.0);
}

void draw_overlay(const Canvas& c, const mission::Mission& m, const plan::Plan* plan,
                  const RenderOptions& o, const Camera& cam) {
  const double s = overlay_unit(o.width_px, o.height_px);
  const double fs = 14.0 * s;

  // Station labels next to their markers, then the events along the trajectory.
  draw_station_labels(c, m, s, cam);
  if (plan != nullptr) draw_events(c, plan->trajectory, s, cam);

  // Title.
  std::string title = o.title;
  if (title.empty()) {
    title = m.name + (o.view == View::top ? " — top view" : " — overview");
    if (plan != nullptr && !plan->trajectory.empty()) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "  (%.1f min, %.1f km, %d recharge%s, min battery %.0f%%)",
                    plan->summary.time_s / 60.0, plan->summary.distance_m / 1000.0,
                    plan->summary.recharges, plan->summary.recharges == 1 ? "" : "s",
                    100.0 * plan->summary.min_battery);
      title += buf;
    }
  }
  detail::draw_title(c, title, 28.0 * s, fs * 1.35);

  // Legend.
  std::vector<detail::LegendEntry> e = mission_legend(m, o);
  const bool has_traj = plan != nullptr && plan->trajectory.size() >= 2;
  if (has_traj) {
    e.push_back(
        {plan->coarse_only ? "coarse route (colour: battery)" : "trajectory (colour: battery)",
         Color::of(battery_color(0.5)), detail::LegendKind::line});
    e.push_back({"recharge stop", {0.18, 0.65, 0.25, 1}, detail::LegendKind::marker});
  }
  const double ly = 58.0 * s;
  const double legend_h = detail::draw_legend(c, e, 14.0 * s, ly, 0.0, fs * 0.95);
  if (has_traj) draw_takeoff_landing_key(c, ly + legend_h + 16.0 * s, s);

  // Battery colour bar.
  if (has_traj) {
    detail::draw_colorbar(c, o.width_px - 120.0 * s, 90.0 * s, 20.0 * s, 0.42 * o.height_px, 0.0,
                          1.0, battery_color, "battery (fraction of full)", fs * 0.9,
                          {0.0, 0.2, 0.4, 0.6, 0.8, 1.0});
  }
  draw_scale_note(c, m, o, s);
}

void draw_fleet_overlay(const Canvas& c, const mission::Mission& m,
                        std::span<const FleetTrack> tracks, const RenderOptions& o,
                        const Camera& cam) {
  const double s = overlay_unit(o.width_px, o.height_px);
  const double fs = 14.0 * s;
  draw_station_labels(c, m, s, cam);
  for (const FleetTrack& t : tracks) draw_events(c, t.trajectory, s, cam);
  std::string title = o.title;
  if (title.empty()) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "  (fleet of %zu UAV%s)", tracks.size(),
                  tracks.size() == 1 ? "" : "s");
    title = m.name + (o.view == View::top ? " — top view" : " — overview") + buf;
  }
  detail::draw_title(c, title, 28.0 * s, fs * 1.35);
  std::vector<detail::LegendEntry> e = mission_legend(m, o);
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    e.push_back({tracks[i].id, detail::tab10(static_cast<int>(i)), detail::LegendKind::line});
  }
  e.push_back({"recharge stop", {0.18, 0.65, 0.25, 1}, detail::LegendKind::marker});
  const double ly = 58.0 * s;
  const double legend_h = detail::draw_legend(c, e, 14.0 * s, ly, 0.0, fs * 0.95);
  const double y = ly + legend_h + 16.0 * s;
  draw_takeoff_landing_key(c, y, s);
  marker(c, {24.0 * s, y + 20.0 * s, 0}, 7.0 * s, 3);
  c.font(fs * 0.95);
  c.set_color({0.1, 0.1, 0.1, 1});
  c.text("wait (hover)", 38.0 * s, y + 20.0 * s, 0.0, 0.5);
  draw_scale_note(c, m, o, s);
}

}  // namespace

Eigen::Matrix4d Camera::model() const {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(2, 2) = vertical_exaggeration;
  return m;
}

Eigen::Matrix4d Camera::world_to_clip() const { return projection * view * model(); }

std::optional<Eigen::Vector3d> Camera::project(const Eigen::Vector3d& p_W) const {
  const Eigen::Vector4d clip = world_to_clip() * p_W.homogeneous();
  if (!(clip.w() > 0.0)) return std::nullopt;
  const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
  return Eigen::Vector3d(0.5 * (ndc.x() + 1.0) * width_px, 0.5 * (1.0 - ndc.y()) * height_px,
                         ndc.z());
}

Camera mission_camera(const mission::Mission& m, const RenderOptions& o) {
  check_options(o);
  Camera cam;
  cam.width_px = o.width_px;
  cam.height_px = o.height_px;
  cam.vertical_exaggeration = o.vertical_exaggeration;
  const double W = m.grid.width_m(), H = m.grid.height_m();
  const double top = scene_top_m(m) * o.vertical_exaggeration;
  const double aspect = static_cast<double>(o.width_px) / o.height_px;
  if (o.view == View::top) {
    const TopLayout L = top_layout(o.width_px, o.height_px);
    const double scale = std::min((L.right - L.left) / W, (L.bottom - L.top) / H);  // px per m
    const double pcx = 0.5 * (L.left + L.right), pcy = 0.5 * (L.top + L.bottom);
    const double cx = 0.5 * W, cy = 0.5 * H;
    const double height = top + 1000.0;
    cam.view = Eigen::Matrix4d::Identity();
    cam.view(2, 3) = -height;  // eye above the area looking down −z, x east, y north
    cam.projection = ortho(cx - pcx / scale, cx + (o.width_px - pcx) / scale,
                           cy - (o.height_px - pcy) / scale, cy + pcy / scale, 1.0, height + 10.0);
    return cam;
  }
  // Perspective from the south-south-west, 40° above the horizon, so that the whole area (and the
  // tallest thing drawn) fits in the narrower field of view.
  const Eigen::Vector3d target(0.5 * W, 0.5 * H, 0.15 * top);
  const double radius = 0.5 * std::sqrt(W * W + H * H + top * top);
  const double fovy = 32.0 * M_PI / 180.0;
  const double fov_min = std::min(fovy, 2.0 * std::atan(std::tan(0.5 * fovy) * aspect));
  const double dist = 0.80 * radius / std::sin(0.5 * fov_min);
  const double az = 250.0 * M_PI / 180.0, el = 40.0 * M_PI / 180.0;
  const Eigen::Vector3d dir(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  const Eigen::Vector3d eye = target + dist * dir;
  cam.view = look_at(eye, target, Eigen::Vector3d::UnitZ());
  cam.projection =
      perspective(fovy, aspect, std::max(1.0, dist - 2.0 * radius), dist + 2.0 * radius);
  return cam;
}

namespace {

// A coarse-only plan has no trajectory: draw its route as the paper's macro moves, centre to
// centre at the middle flight altitude, with the route's battery estimate and recharge stops.
plan::Plan with_route_as_trajectory(const mission::Mission& m, const plan::Plan& p) {
  plan::Plan shown = p;
  const double z = middle_altitude_m(m);
  for (std::size_t i = 0; i < p.route.size(); ++i) {
    const Eigen::Vector2d c = geometry::macro_center_W(m.grid, p.route[i].cell);
    plan::Waypoint w;
    w.position_m = {c.x(), c.y(), z};
    w.battery = p.route[i].battery;
    if (p.route[i].recharge) w.event = plan::WaypointEvent::recharge;
    shown.trajectory.push_back(w);
  }
  return shown;
}

}  // namespace

namespace {

/// The scene drawn by GL at supersample × the size, box-filtered down into cairo's ARGB32
/// (opaque, so premultiplication is the identity; a native-endian 32-bit word A R G B).
std::vector<unsigned char> draw_frame(const Scene& scene, const Camera& cam,
                                      const RenderOptions& o) {
  const int ss = o.supersample;
  const int gw = o.width_px * ss, gh = o.height_px * ss;
  std::vector<std::uint8_t> rgba;
  {
    detail::GlContext gl(gw, gh);
    // The scene is built in model space already (heights scaled): only the view here.
    detail::draw_scene(scene, cam.projection, cam.view, gw, gh, static_cast<float>(ss));
    rgba = gl.read_rgba_top_down();
  }
  std::vector<unsigned char> argb(static_cast<std::size_t>(o.width_px) * o.height_px * 4);
  const int n = ss * ss;
  for (int y = 0; y < o.height_px; ++y) {
    for (int x = 0; x < o.width_px; ++x) {
      int acc[3] = {0, 0, 0};
      for (int dy = 0; dy < ss; ++dy) {
        const std::uint8_t* row =
            rgba.data() + (static_cast<std::size_t>(y * ss + dy) * gw + x * ss) * 4;
        for (int dx = 0; dx < ss; ++dx) {
          for (int k = 0; k < 3; ++k) acc[k] += row[dx * 4 + k];
        }
      }
      const std::uint32_t word = 0xff000000u |
                                 (static_cast<std::uint32_t>((acc[0] + n / 2) / n) << 16) |
                                 (static_cast<std::uint32_t>((acc[1] + n / 2) / n) << 8) |
                                 static_cast<std::uint32_t>((acc[2] + n / 2) / n);
      std::memcpy(argb.data() + (static_cast<std::size_t>(y) * o.width_px + x) * 4, &word, 4);
    }
  }
  return argb;
}

}  // namespace

void render_mission_3d(const mission::Mission& m, const plan::Plan* plan, const RenderOptions& o,
                       const std::filesystem::path& png) {
  const Camera cam = mission_camera(m, o);  // checks the options
  plan::Plan route_shown;
  if (plan != nullptr && plan->trajectory.empty() && plan->route.size() >= 2) {
    route_shown = with_route_as_trajectory(m, *plan);
    plan = &route_shown;
  }
  const std::vector<Shown> shown{{plan != nullptr ? &plan->trajectory : nullptr, std::nullopt}};
  const Scene scene = build_scene(m, Ends::of(m), shown, o);
  std::vector<unsigned char> argb = draw_frame(scene, cam, o);
  Canvas canvas(argb.data(), o.width_px, o.height_px);
  if (o.overlay) draw_overlay(canvas, m, plan, o, cam);
  canvas.write_png(png);
}

void render_fleet_3d(const mission::Mission& m, std::span<const FleetTrack> tracks,
                     const RenderOptions& o, const std::filesystem::path& png) {
  const Camera cam = mission_camera(m, o);  // checks the options
  Ends ends;
  std::vector<Shown> shown;
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    ends.starts.push_back(tracks[i].start);
    ends.destinations.push_back(tracks[i].destination);
    const Color c = detail::tab10(static_cast<int>(i));
    shown.push_back(
        {&tracks[i].trajectory, detail::Rgba{static_cast<float>(c.r), static_cast<float>(c.g),
                                             static_cast<float>(c.b), 1.0f}});
  }
  const Scene scene = build_scene(m, ends, shown, o);
  std::vector<unsigned char> argb = draw_frame(scene, cam, o);
  Canvas canvas(argb.data(), o.width_px, o.height_px);
  if (o.overlay) draw_fleet_overlay(canvas, m, tracks, o, cam);
  canvas.write_png(png);
}

}  // namespace uavplan::render
