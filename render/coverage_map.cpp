// The coverage heat map (best SNR, paper eqs. 1–2, at one altitude): render_coverage_map and
// coverage_map_px.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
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
  c.fill_background({1, 1, 1, 1});
  cairo_t* cr = c.cr();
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
  const channel::CoverageField field(m.base_stations, m.radio);
  const int nx = std::clamp(static_cast<int>(a.right - a.left), 2, 1200);
  const int ny = std::clamp(static_cast<int>(a.bottom - a.top), 2, 1200);
  std::vector<double> snr(static_cast<std::size_t>(nx) * ny);
  std::vector<std::uint8_t> cov(snr.size());
  double vmax = -1e300;
  for (int j = 0; j < ny; ++j) {
    const double y = H - (j + 0.5) * H / ny;  // image row 0 = north edge
    for (int i = 0; i < nx; ++i) {
      const Eigen::Vector3d q((i + 0.5) * W / nx, y, altitude_m);
      const auto k = static_cast<std::size_t>(j) * nx + i;
      snr[k] = field.best_snr_db(q);
      cov[k] = field.covered(q) ? 1 : 0;
      vmax = std::max(vmax, snr[k]);
    }
  }
  const double thr = m.radio.min_snr_db;
  const double vmin = std::floor((thr - 20.0) / 5.0) * 5.0;
  vmax = std::max(vmin + 10.0, std::ceil(std::min(vmax, thr + 60.0) / 5.0) * 5.0);
  auto cmap = [&](double t) { return viridis(t); };
  {
    cairo_surface_t* img = cairo_image_surface_create(CAIRO_FORMAT_RGB24, nx, ny);
    unsigned char* data = cairo_image_surface_get_data(img);
    const int stride = cairo_image_surface_get_stride(img);
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        const auto k = static_cast<std::size_t>(j) * nx + i;
        Rgb8 col = cmap((snr[k] - vmin) / (vmax - vmin));
        if (!cov[k]) {  // uncovered: dimmed toward grey
          col = {static_cast<std::uint8_t>((col.r + 2 * 200) / 3),
                 static_cast<std::uint8_t>((col.g + 2 * 200) / 3),
                 static_cast<std::uint8_t>((col.b + 2 * 200) / 3)};
        }
        const std::uint32_t w = (static_cast<std::uint32_t>(col.r) << 16) |
                                (static_cast<std::uint32_t>(col.g) << 8) | col.b;
        std::memcpy(data + static_cast<std::ptrdiff_t>(j) * stride + 4 * i, &w, 4);
      }
    }
    cairo_surface_mark_dirty(img);
    cairo_save(cr);
    cairo_translate(cr, a.left, a.top);
    cairo_scale(cr, (a.right - a.left) / nx, (a.bottom - a.top) / ny);
    cairo_set_source_surface(cr, img, 0, 0);
    cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
    cairo_paint(cr);
    cairo_restore(cr);
    cairo_surface_destroy(img);
  }
  cairo_save(cr);
  a.clip(c);
  // Coverage boundary: marching squares on the covered mask, one segment per crossing cell.
  {
    auto X = [&](double i) { return a.left + (i + 0.5) * (a.right - a.left) / nx; };
    auto Y = [&](double j) { return a.top + (j + 0.5) * (a.bottom - a.top) / ny; };
    for (const detail::ContourSegment& e : detail::marching_squares(cov, nx, ny)) {
      cairo_move_to(cr, X(e.x0), Y(e.y0));
      cairo_line_to(cr, X(e.x1), Y(e.y1));
    }
    c.set_color({1, 1, 1, 0.95});
    cairo_set_line_width(cr, 1.6 * std::max(1.0, s));
    cairo_stroke(cr);
  }
  // Macro grid.
  c.set_color({1, 1, 1, 0.18});
  cairo_set_line_width(cr, 1.0);
  for (int r = 0; r <= m.grid.rows; ++r) {
    const double y = a.bottom - r * m.grid.cell_m * scale;
    cairo_move_to(cr, a.left, y);
    cairo_line_to(cr, a.right, y);
  }
  for (int col = 0; col <= m.grid.cols; ++col) {
    const double x = a.left + col * m.grid.cell_m * scale;
    cairo_move_to(cr, x, a.top);
    cairo_line_to(cr, x, a.bottom);
  }
  cairo_stroke(cr);
  // No-fly cells (hatched red) and zones (red circles).
  const Color nf = Color::of(p.no_fly);
  for (const auto& cell : m.no_fly_cells) {
    const double x0 = a.left + cell.col * m.grid.cell_m * scale;
    const double y1 = a.bottom - cell.row * m.grid.cell_m * scale;
    const double sz = m.grid.cell_m * scale;
    cairo_rectangle(cr, x0, y1 - sz, sz, sz);
    c.set_color(nf.with_alpha(0.45));
    cairo_fill_preserve(cr);
    c.set_color(nf);
    cairo_set_line_width(cr, 1.5);
    cairo_stroke(cr);
  }
  for (const auto& z : m.no_fly_zones) {
    cairo_arc(cr, a.left + z.center_m.x() * scale, a.bottom - z.center_m.y() * scale,
              z.radius_m * scale, 0, 2 * M_PI);
    c.set_color(nf.with_alpha(0.35));
    cairo_fill_preserve(cr);
    c.set_color(nf);
    cairo_set_line_width(cr, 1.8);
    cairo_stroke(cr);
  }
  // Power stations: green squares at the cell centres.
  std::vector<geometry::MacroCell> ps = m.power_stations;
  ps.push_back(m.start);
  for (const auto& cell : ps) {
    const Eigen::Vector2d q = geometry::macro_center_W(m.grid, cell);
    const double r = std::max(3.0, 0.18 * m.grid.cell_m * scale);
    cairo_rectangle(cr, a.left + q.x() * scale - r, a.bottom - q.y() * scale - r, 2 * r, 2 * r);
    c.set_color(Color::of(p.power_station));
    cairo_fill_preserve(cr);
    c.set_color({1, 1, 1, 1});
    cairo_set_line_width(cr, 1.2);
    cairo_stroke(cr);
  }
  {  // Destination: a gold star-ish diamond.
    const Eigen::Vector2d q = geometry::macro_center_W(m.grid, m.destination);
    const double x = a.left + q.x() * scale, y = a.bottom - q.y() * scale;
    const double r = std::max(4.0, 0.3 * m.grid.cell_m * scale);
    cairo_move_to(cr, x, y - r);
    cairo_line_to(cr, x + r, y);
    cairo_line_to(cr, x, y + r);
    cairo_line_to(cr, x - r, y);
    cairo_close_path(cr);
    c.set_color(Color::of(p.destination));
    cairo_fill_preserve(cr);
    c.set_color({0.1, 0.1, 0.1, 1});
    cairo_set_line_width(cr, 1.2);
    cairo_stroke(cr);
  }
  // Base stations: triangles (ground) and diamonds (aerial) with their ids.
  c.font(12.0 * s, true);
  for (const auto& st : m.base_stations) {
    const double x = a.left + st.position_m.x() * scale, y = a.bottom - st.position_m.y() * scale;
    const double r = 8.0 * s;
    if (st.type == channel::StationType::ground) {
      cairo_move_to(cr, x, y - r);
      cairo_line_to(cr, x + 0.87 * r, y + 0.5 * r);
      cairo_line_to(cr, x - 0.87 * r, y + 0.5 * r);
    } else {
      cairo_move_to(cr, x, y - r);
      cairo_line_to(cr, x + 0.75 * r, y);
      cairo_line_to(cr, x, y + r);
      cairo_line_to(cr, x - 0.75 * r, y);
    }
    cairo_close_path(cr);
    c.set_color(st.type == channel::StationType::ground ? Color{1, 1, 1, 1} : Color::of(p.aerial));
    cairo_fill_preserve(cr);
    c.set_color({0.05, 0.05, 0.05, 1});
    cairo_set_line_width(cr, 1.4);
    cairo_stroke(cr);
    c.set_color({1, 1, 1, 1});
    c.text(st.id, x + r + 3, y - 2, 0.0, 1.0);
  }
  cairo_restore(cr);
  a.decorate(c, "x (km, east)", "y (km, north)", detail::nice_ticks(0, W / 1000.0, 8),
             detail::nice_ticks(0, H / 1000.0, 8));
  // Colour bar with the threshold marked.
  const double cb_l = a.right + 22.0 * s, cb_w = 20.0 * s;
  detail::draw_colorbar(c, cb_l, a.top, cb_w, a.bottom - a.top, vmin, vmax, cmap, "best SNR (dB)",
                        12.0 * s, detail::nice_ticks(vmin, vmax, 8));
  {
    const double y = a.top + (a.bottom - a.top) * (1.0 - (thr - vmin) / (vmax - vmin));
    cairo_move_to(cr, cb_l - 4, y);
    cairo_line_to(cr, cb_l + cb_w + 4, y);
    c.set_color({1, 1, 1, 1});
    cairo_set_line_width(cr, 3.0);
    cairo_stroke_preserve(cr);
    c.set_color({0.8, 0.1, 0.1, 1});
    cairo_set_line_width(cr, 1.5);
    cairo_stroke(cr);
  }
  // Legend under the title line, outside the map.
  std::vector<LegendEntry> e{
      {fmt("coverage edge (SNR = %.0f dB)", thr), {0.6, 0.6, 0.6, 1}, LegendKind::line},
      {"not covered (dimmed)", {0.8, 0.8, 0.8, 1}, LegendKind::patch, {0.4, 0.4, 0.4, 1}},
      {"no-fly cell / zone", nf.with_alpha(0.6), LegendKind::patch, nf},
      {"power station", Color::of(p.power_station), LegendKind::patch, {0.3, 0.3, 0.3, 1}},
      {"destination", Color::of(p.destination), LegendKind::patch, {0.3, 0.3, 0.3, 1}},
      {"ground / aerial BS", {1, 1, 1, 1}, LegendKind::marker}};
  detail::draw_legend(c, e, o.width_px - 8.0 * s, a.bottom - 6.0 * 1.55 * 11.0 * s - 12.0 * s, 1.0,
                      11.0 * s);
  std::string title = o.title;
  if (title.empty()) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "%s — best SNR at %.0f m (paper eqs. 1–2)", m.name.c_str(),
                  altitude_m);
    title = buf;
  }
  detail::draw_title(c, title, 28.0 * s, 18.0 * s);
  c.write_png(png);
}

}  // namespace uavplan::render
