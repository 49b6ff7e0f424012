// The coverage heat map at one altitude: the best SNR (paper eqs. 1–2) for free space with
// isotropic stations, the best station's coverage probability p otherwise (TR 36.777, sector
// antennas with their boresight drawn); render_coverage_map and coverage_map_px.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <numbers>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "channel/channel.hpp"
#include "render/detail/canvas.hpp"
#include "render/detail/contour.hpp"
#include "render/detail/figure.hpp"
#include "render/render.hpp"

namespace uavplan::render {

using detail::Axes;
using detail::Canvas;
using detail::Color;
using detail::fig_scale;
using detail::fmt;
using detail::LegendEntry;
using detail::LegendKind;
using detail::paper_radio;

Eigen::Vector2d coverage_map_px(const mission::Mission& m, const FigureOptions& o,
                                const Eigen::Vector2d& p_W) {
  // Equal-aspect map box, room for the colour bar and legend on the right.
  const double s = fig_scale(o);
  const double W = m.grid.width_m(), H = m.grid.height_m();
  const double box_l = 85.0 * s, box_t = 60.0 * s;
  const double box_w = o.width_px - box_l - 230.0 * s, box_h = o.height_px - box_t - 75.0 * s;
  const double scale = std::min(box_w / W, box_h / H);
  return {box_l + p_W.x() * scale, box_t + (H - p_W.y()) * scale};
}

namespace {

/// Best SNR and coverage on an nx × ny raster of the area at one altitude, one sample at the
/// centre of each raster cell, row 0 at the north edge.
struct SnrRaster {
  int nx{0}, ny{0};
  std::vector<double> snr_db;
  std::vector<std::uint8_t> covered;
  double max_db{-1e300};
};

SnrRaster snr_raster(const mission::Mission& m, double altitude_m, int nx, int ny) {
  const channel::CoverageField field(m.base_stations, m.radio);
  const bool paper = paper_radio(m);
  const double W = m.grid.width_m(), H = m.grid.height_m();
  SnrRaster r;
  r.nx = nx;
  r.ny = ny;
  r.snr_db.resize(static_cast<std::size_t>(nx) * ny);
  r.covered.resize(r.snr_db.size());
  for (int j = 0; j < ny; ++j) {
    const double y = H - (j + 0.5) * H / ny;  // image row 0 = north edge
    for (int i = 0; i < nx; ++i) {
      const Eigen::Vector3d q((i + 0.5) * W / nx, y, altitude_m);
      const auto k = static_cast<std::size_t>(j) * nx + i;
      // snr_db holds p in [0, 1] for the probabilistic models (the raster's value, whatever it is).
      r.snr_db[k] = paper ? field.best_snr_db(q) : field.best_coverage_probability(q);
      r.covered[k] = field.covered(q) ? 1 : 0;
      r.max_db = std::max(r.max_db, r.snr_db[k]);
    }
  }
  return r;
}

/// The raster as an image stretched over the map box: viridis of the SNR between vmin and
/// vmax, uncovered cells dimmed toward the palette's grey.
void paint_raster(const Canvas& c, const Axes& a, const SnrRaster& r, double vmin, double vmax,
                  const Palette& p) {
  std::vector<std::uint32_t> rgb(r.snr_db.size());
  for (std::size_t k = 0; k < rgb.size(); ++k) {
    Rgb8 col = viridis((r.snr_db[k] - vmin) / (vmax - vmin));
    if (!r.covered[k]) {
      col = {static_cast<std::uint8_t>((col.r + 2 * p.uncovered.r) / 3),
             static_cast<std::uint8_t>((col.g + 2 * p.uncovered.g) / 3),
             static_cast<std::uint8_t>((col.b + 2 * p.uncovered.b) / 3)};
    }
    rgb[k] = (static_cast<std::uint32_t>(col.r) << 16) | (static_cast<std::uint32_t>(col.g) << 8) |
             col.b;
  }
  c.image(rgb, r.nx, r.ny, a.left, a.top, a.right - a.left, a.bottom - a.top);
}

/// Everything drawn over the heat map, inside the map box (world metres → pixels by scale).
struct MapOverlay {
  const mission::Mission& m;
  const Palette& p;
  const Canvas& c;
  const Axes& a;
  double scale, s;
  double x(double x_m) const { return a.left + x_m * scale; }
  double y(double y_m) const { return a.bottom - y_m * scale; }

  /// The coverage boundary: marching squares on the covered mask, one segment per crossing
  /// raster square, at the samples' pixel centres.
  void contour(const SnrRaster& r) const {
    auto X = [&](double i) { return a.left + (i + 0.5) * (a.right - a.left) / r.nx; };
    auto Y = [&](double j) { return a.top + (j + 0.5) * (a.bottom - a.top) / r.ny; };
    for (const detail::ContourSegment& e : detail::marching_squares(r.covered, r.nx, r.ny)) {
      c.line(X(e.x0), Y(e.y0), X(e.x1), Y(e.y1));
    }
    c.stroke(p.contour, (large() ? 0.8 : 1.6) * std::max(1.0, s));
  }

  /// A large mission (mission::large_mission): lines every `step` cells, at least ~25 px apart;
  /// its cells, pads and stations are drawn as one filled path each, without outlines or ids.
  bool large() const { return mission::large_mission(m); }
  int grid_step() const {
    if (!large()) return 1;
    int step = 1;
    for (int k : {1, 2, 5, 10, 20, 50, 100, 200, 500, 1000}) {
      step = k;
      if (k * m.grid.cell_m * scale >= 25.0 * std::max(s, 1.0)) break;
    }
    return step;
  }

  void macro_grid() const {
    const int step = grid_step();
    for (int row = 0; row <= m.grid.rows; row += step) {
      const double yy = a.bottom - row * m.grid.cell_m * scale;
      c.line(a.left, yy, a.right, yy);
    }
    for (int col = 0; col <= m.grid.cols; col += step) {
      const double xx = a.left + col * m.grid.cell_m * scale;
      c.line(xx, a.top, xx, a.bottom);
    }
    c.stroke(p.macro_grid, 1.0);
  }

  /// No-fly cells (translucent red squares) and zones (translucent red discs), outlined.
  void no_fly() const {
    const Color nf = Color::of(p.no_fly);
    if (large()) {
      const double sz = m.grid.cell_m * scale;
      for (const auto& cell : m.no_fly_cells) {
        c.rect(a.left + cell.col * sz, a.bottom - cell.row * sz - sz, sz, sz);
      }
      c.fill(nf.with_alpha(0.6));
    }
    for (const auto& cell : large() ? std::span<const geometry::MacroCell>{} : m.no_fly_cells) {
      const double sz = m.grid.cell_m * scale;
      c.rect(a.left + cell.col * m.grid.cell_m * scale,
             a.bottom - cell.row * m.grid.cell_m * scale - sz, sz, sz);
      c.fill_and_stroke(nf.with_alpha(0.45), nf, 1.5);
    }
    for (const auto& z : m.no_fly_zones) {
      c.circle(x(z.center_m.x()), y(z.center_m.y()), z.radius_m * scale);
      c.fill_and_stroke(nf.with_alpha(0.35), nf, 1.8);
    }
  }

  /// Power stations (the start too) as green squares, the destination as a gold diamond.
  void pads() const {
    std::vector<geometry::MacroCell> ps = m.power_stations;
    ps.push_back(m.start);
    if (large()) {
      const double r = std::max(1.0, 0.18 * m.grid.cell_m * scale);
      for (const auto& cell : ps) {
        const Eigen::Vector2d q = geometry::macro_center_W(m.grid, cell);
        c.rect(x(q.x()) - r, y(q.y()) - r, 2 * r, 2 * r);
      }
      c.fill(Color::of(p.power_station));
      ps.clear();
    }
    for (const auto& cell : ps) {
      const Eigen::Vector2d q = geometry::macro_center_W(m.grid, cell);
      const double r = std::max(3.0, 0.18 * m.grid.cell_m * scale);
      c.rect(x(q.x()) - r, y(q.y()) - r, 2 * r, 2 * r);
      c.fill_and_stroke(Color::of(p.power_station), p.paper, 1.2);
    }
    const Eigen::Vector2d q = geometry::macro_center_W(m.grid, m.destination);
    const double xx = x(q.x()), yy = y(q.y());
    const double r = std::max(4.0, 0.3 * m.grid.cell_m * scale);
    c.polygon({{xx, yy - r}, {xx + r, yy}, {xx, yy + r}, {xx - r, yy}});
    c.fill_and_stroke(Color::of(p.destination), p.text, 1.2);
  }

  /// Base stations: light triangles (ground) and purple diamonds (aerial) with their ids.
  void stations() const {
    if (large()) {
      // Dots of 2 px (one path), no ids: thousands of labels would overlap. More stations than
      // one per 100 px² of map would only darken it: none then (the raster shows their reach).
      const double map_px2 = (a.right - a.left) * (a.bottom - a.top);
      if (static_cast<double>(m.base_stations.size()) > map_px2 / 100.0) return;
      for (const auto& st : m.base_stations) {
        c.rect(x(st.position_m.x()) - 1.0, y(st.position_m.y()) - 1.0, 2.0, 2.0);
      }
      c.fill(p.ink);
      return;
    }
    c.font(12.0 * s, true);
    for (const auto& st : m.base_stations) {
      const double xx = x(st.position_m.x()), yy = y(st.position_m.y());
      const double r = 8.0 * s;
      const bool ground = st.type == channel::StationType::ground;
      if (ground) {
        c.polygon({{xx, yy - r}, {xx + 0.87 * r, yy + 0.5 * r}, {xx - 0.87 * r, yy + 0.5 * r}});
      } else {
        c.polygon({{xx, yy - r}, {xx + 0.75 * r, yy}, {xx, yy + r}, {xx - 0.75 * r, yy}});
      }
      c.fill_and_stroke(ground ? p.paper : Color::of(p.aerial), p.ink, 1.4);
      if (st.antenna) {
        // The sector's boresight (azimuth clockwise from north), 600 m long on the map.
        const double az = st.antenna->azimuth_deg * std::numbers::pi / 180.0;
        const double len = 600.0 * scale;
        c.line(xx, yy, xx + len * std::sin(az), yy - len * std::cos(az));
        c.stroke(p.ink, 2.0 * std::max(1.0, s));
      }
      c.set_color(p.paper);
      c.text(st.id, xx + r + 3, yy - 2, 0.0, 1.0);
    }
  }
};

}  // namespace

void render_coverage_map(const mission::Mission& m, double altitude_m, const FigureOptions& o,
                         const std::filesystem::path& png) {
  detail::check_size(o.width_px, o.height_px, "render_coverage_map");
  if (m.base_stations.empty()) {
    throw std::invalid_argument("render_coverage_map: the mission has no base stations");
  }
  if (!std::isfinite(altitude_m)) throw std::invalid_argument("render_coverage_map: altitude");
  const Palette& p = o.palette;
  const double s = fig_scale(o);
  Canvas c(o.width_px, o.height_px);
  c.fill_background(p.paper);
  const double W = m.grid.width_m(), H = m.grid.height_m();
  const Eigen::Vector2d corner_nw = coverage_map_px(m, o, {0.0, H});
  const Eigen::Vector2d corner_se = coverage_map_px(m, o, {W, 0.0});
  const double scale = (corner_se.x() - corner_nw.x()) / W;
  Axes a;
  a.left = corner_nw.x();
  a.top = corner_nw.y();
  a.right = corner_se.x();
  a.bottom = corner_se.y();
  a.xmin = 0;
  a.xmax = W / 1000.0;
  a.ymin = 0;
  a.ymax = H / 1000.0;

  // Raster of the best SNR, one sample per output pixel (capped), at the sample centre.
  const SnrRaster raster =
      snr_raster(m, altitude_m, std::clamp(static_cast<int>(a.right - a.left), 2, 1200),
                 std::clamp(static_cast<int>(a.bottom - a.top), 2, 1200));
  const bool paper = paper_radio(m);
  const double thr = paper ? m.radio.min_snr_db : m.radio.min_coverage_probability;
  const double vmin = paper ? std::floor((thr - 20.0) / 5.0) * 5.0 : 0.0;
  const double vmax =
      paper ? std::max(vmin + 10.0, std::ceil(std::min(raster.max_db, thr + 60.0) / 5.0) * 5.0)
            : 1.0;
  paint_raster(c, a, raster, vmin, vmax, p);
  cairo_save(c.cr());
  a.clip(c);
  const MapOverlay overlay{m, p, c, a, scale, s};
  overlay.contour(raster);
  overlay.macro_grid();
  overlay.no_fly();
  overlay.pads();
  overlay.stations();
  cairo_restore(c.cr());
  a.decorate(c, "x (km, east)", "y (km, north)", detail::nice_ticks(0, W / 1000.0, 8),
             detail::nice_ticks(0, H / 1000.0, 8));
  // Colour bar with the threshold marked: a dark red tick on a light halo.
  const double cb_l = a.right + 22.0 * s, cb_w = 20.0 * s;
  detail::draw_colorbar(
      c, cb_l, a.top, cb_w, a.bottom - a.top, vmin, vmax, [](double t) { return viridis(t); },
      paper ? "best SNR (dB)" : "best coverage probability p", 12.0 * s,
      detail::nice_ticks(vmin, vmax, 8));
  {
    const double y = a.top + (a.bottom - a.top) * (1.0 - (thr - vmin) / (vmax - vmin));
    c.line(cb_l - 4, y, cb_l + cb_w + 4, y);
    c.stroke(p.paper, 3.0, true);
    c.stroke(p.threshold, 1.5);
  }
  // Legend under the title line, outside the map.
  const Color nf = Color::of(p.no_fly);
  std::vector<LegendEntry> e{
      {paper ? fmt("coverage edge (SNR = %.0f dB)", thr) : fmt("coverage edge (p = %.2f)", thr),
       p.contour_key, LegendKind::line},
      {"not covered (dimmed)", p.uncovered_key, LegendKind::patch, p.uncovered_key_edge},
      {"no-fly cell / zone", nf.with_alpha(0.6), LegendKind::patch, nf},
      {"power station", Color::of(p.power_station), LegendKind::patch, p.legend_edge},
      {"destination", Color::of(p.destination), LegendKind::patch, p.legend_edge},
      {"ground / aerial BS", p.paper, LegendKind::marker}};
  detail::draw_legend(c, e, o.width_px - 8.0 * s, a.bottom - 6.0 * 1.55 * 11.0 * s - 12.0 * s, 1.0,
                      11.0 * s);
  std::string title = o.title;
  if (title.empty()) {
    char buf[200];
    if (paper) {
      std::snprintf(buf, sizeof buf, "%s — best SNR at %.0f m (paper eqs. 1–2)", m.name.c_str(),
                    altitude_m);
    } else {
      std::snprintf(buf, sizeof buf, "%s — coverage probability at %.0f m (%s)", m.name.c_str(),
                    altitude_m, channel::to_string(m.radio.model));
    }
    title = buf;
  }
  detail::draw_title(c, title, 28.0 * s, 18.0 * s);
  c.write_png(png);
}

}  // namespace uavplan::render
