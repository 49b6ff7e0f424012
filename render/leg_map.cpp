// The leg map: the plan's battery legs (take-off → recharge pad → … → destination) drawn over
// the area, north up, so that an operator sees what each exported QGroundControl leg flies
// before loading it (export/export.hpp splits legs the same way: battery_legs).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "export/export.hpp"
#include "render/detail/canvas.hpp"
#include "render/detail/figure.hpp"
#include "render/render.hpp"

namespace uavplan::render {

using detail::Axes;
using detail::Canvas;
using detail::Color;
using detail::fig_scale;
using detail::LegendEntry;
using detail::LegendKind;

namespace {

/// The map box: equal aspect, the per-leg legend on the right.
struct LegMapLayout {
  double left, top, scale, height_m;
  Eigen::Vector2d px(const Eigen::Vector2d& p_W) const {
    return {left + p_W.x() * scale, top + (height_m - p_W.y()) * scale};
  }
};

LegMapLayout leg_map_layout(const mission::Mission& m, const FigureOptions& o) {
  const double s = fig_scale(o);
  const double W = m.grid.width_m(), H = m.grid.height_m();
  const double box_l = 85.0 * s, box_t = 60.0 * s;
  const double box_w = o.width_px - box_l - 250.0 * s, box_h = o.height_px - box_t - 75.0 * s;
  return {box_l, box_t, std::min(box_w / W, box_h / H), H};
}

/// Horizontal length of a leg (metres): what the operator compares with the UAV's range.
double leg_length_m(const plan::Plan& p, const exporter::LegSpan& leg) {
  double d = 0.0;
  for (std::size_t i = leg.first + 1; i <= leg.last; ++i) {
    d += (p.trajectory[i].position_m - p.trajectory[i - 1].position_m).head<2>().norm();
  }
  return d;
}

/// The point halfway along a leg's horizontal path, where its number is drawn.
Eigen::Vector2d leg_midpoint_W(const plan::Plan& p, const exporter::LegSpan& leg) {
  const double half = 0.5 * leg_length_m(p, leg);
  double d = 0.0;
  for (std::size_t i = leg.first + 1; i <= leg.last; ++i) {
    const Eigen::Vector2d a = p.trajectory[i - 1].position_m.head<2>();
    const Eigen::Vector2d b = p.trajectory[i].position_m.head<2>();
    const double l = (b - a).norm();
    if (l > 0.0 && d + l >= half) return a + (b - a) * ((half - d) / l);
    d += l;
  }
  return p.trajectory[leg.first].position_m.head<2>();
}

/// The battery when the leg ends: on arrival over its last pad, before any recharge there.
double leg_end_battery(const plan::Plan& p, const exporter::LegSpan& leg) {
  return p.trajectory[leg.last].battery;
}

void draw_cells(const mission::Mission& m, const Palette& pal, const Canvas& c,
                const LegMapLayout& L) {
  const double cell_px = m.grid.cell_m * L.scale;
  auto cell_rect = [&](const geometry::MacroCell& mc) {
    const Eigen::Vector2d sw = L.px(geometry::macro_origin_W(m.grid, mc));
    c.rect(sw.x(), sw.y() - cell_px, cell_px, cell_px);
  };
  // Regular ground in one rectangle; only the few special cells one by one (large grids).
  const Eigen::Vector2d nw = L.px({0.0, m.grid.height_m()});
  c.rect(nw.x(), nw.y(), m.grid.width_m() * L.scale, m.grid.height_m() * L.scale);
  c.fill(Color::of(pal.regular));
  for (const auto& ps : m.power_stations) {
    cell_rect(ps);
    c.fill(Color::of(pal.power_station, 0.55));
  }
  cell_rect(m.start);
  c.fill(Color::of(pal.start, 0.45));
  cell_rect(m.destination);
  c.fill(Color::of(pal.destination, 0.6));
  for (const auto& nf : m.no_fly_cells) {
    cell_rect(nf);
    c.fill(Color::of(pal.no_fly, 0.8));
  }
  for (const auto& z : m.no_fly_zones) {
    const Eigen::Vector2d ctr = L.px(z.center_m);
    c.circle(ctr.x(), ctr.y(), z.radius_m * L.scale);
    c.fill_and_stroke(Color::of(pal.no_fly, 0.35), Color::of(pal.no_fly), 1.0);
  }
  // Macro-grid lines while cells are large enough to tell apart.
  if (cell_px >= 4.0) {
    for (int r = 0; r <= m.grid.rows; ++r) {
      const double y = L.px({0.0, r * m.grid.cell_m}).y();
      c.line(nw.x(), y, nw.x() + m.grid.width_m() * L.scale, y);
    }
    for (int col = 0; col <= m.grid.cols; ++col) {
      const double x = L.px({col * m.grid.cell_m, 0.0}).x();
      c.line(x, nw.y(), x, nw.y() + m.grid.height_m() * L.scale);
    }
    c.stroke(Color::of(pal.grid_line, 0.5), 0.8);
  }
}

/// A number in a white disc with a coloured rim.
void draw_badge(const Canvas& c, const std::string& label, const Eigen::Vector2d& at_px,
                const Color& rim, double s) {
  const double r = 11.0 * s;
  c.circle(at_px.x(), at_px.y(), r);
  c.fill_and_stroke(Color{1, 1, 1, 0.95}, rim, 2.5 * s);
  c.font(12.0 * s, true);
  c.set_color(Color{0.1, 0.1, 0.1, 1});
  c.text(label, at_px.x(), at_px.y(), 0.5, 0.5);
}

}  // namespace

Eigen::Vector2d leg_map_px(const mission::Mission& m, const FigureOptions& o,
                           const Eigen::Vector2d& p_W) {
  return leg_map_layout(m, o).px(p_W);
}

Color leg_color(int leg_index) { return detail::tab10(leg_index); }

void render_leg_map(const mission::Mission& m, const plan::Plan& p, const FigureOptions& o,
                    const std::filesystem::path& png) {
  detail::check_size(o.width_px, o.height_px, "render_leg_map");
  if (p.trajectory.empty()) {
    throw std::invalid_argument(
        "render_leg_map: the plan has no trajectory (coarse-only or "
        "infeasible): there are no legs to draw");
  }
  const auto legs = exporter::battery_legs(p);
  const double s = fig_scale(o);
  const Palette& pal = o.palette;
  const LegMapLayout L = leg_map_layout(m, o);
  Canvas c(o.width_px, o.height_px);
  c.fill_background(pal.paper);

  Axes a;
  a.left = L.left;
  a.top = L.top;
  a.right = L.left + m.grid.width_m() * L.scale;
  a.bottom = L.top + m.grid.height_m() * L.scale;
  a.xmin = 0.0;
  a.xmax = m.grid.width_m() / 1000.0;
  a.ymin = 0.0;
  a.ymax = m.grid.height_m() / 1000.0;
  cairo_save(c.cr());
  a.clip(c);
  draw_cells(m, pal, c, L);

  // The legs: one colour each, a white casing underneath so that crossings stay readable.
  cairo_set_line_join(c.cr(), CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(c.cr(), CAIRO_LINE_CAP_ROUND);
  for (std::size_t k = 0; k < legs.size(); ++k) {
    std::vector<detail::Point> pts;
    for (std::size_t i = legs[k].first; i <= legs[k].last; ++i) {
      const Eigen::Vector2d q = L.px(p.trajectory[i].position_m.head<2>());
      pts.push_back({q.x(), q.y()});
    }
    c.polyline(pts);
    c.stroke(Color{1, 1, 1, 0.9}, 6.5 * s, true);
    c.stroke(leg_color(static_cast<int>(k)), 3.5 * s);
  }
  // Pads where a leg ends by recharging: a green-rimmed square; take-off and destination apart.
  for (std::size_t k = 0; k + 1 < legs.size(); ++k) {
    const Eigen::Vector2d q = L.px(p.trajectory[legs[k].last].position_m.head<2>());
    const double h = 7.0 * s;
    c.rect(q.x() - h, q.y() - h, 2 * h, 2 * h);
    c.fill_and_stroke(pal.paper, pal.recharge_edge, 3.0 * s);
  }
  {
    const Eigen::Vector2d q0 = L.px(p.trajectory.front().position_m.head<2>());
    c.polygon({{q0.x(), q0.y() - 9 * s},
               {q0.x() - 8 * s, q0.y() + 6 * s},
               {q0.x() + 8 * s, q0.y() + 6 * s}});
    c.fill_and_stroke(Color::of(pal.start), pal.ink, 1.5 * s);
    const Eigen::Vector2d q1 = L.px(p.trajectory.back().position_m.head<2>());
    c.polygon({{q1.x(), q1.y() + 9 * s},
               {q1.x() - 8 * s, q1.y() - 6 * s},
               {q1.x() + 8 * s, q1.y() - 6 * s}});
    c.fill_and_stroke(Color::of(pal.destination), pal.ink, 1.5 * s);
  }
  for (std::size_t k = 0; k < legs.size(); ++k) {
    draw_badge(c, std::to_string(k + 1), L.px(leg_midpoint_W(p, legs[k])),
               leg_color(static_cast<int>(k)), s);
  }
  cairo_restore(c.cr());
  a.decorate(c, "x (km, east)", "y (km, north)", detail::nice_ticks(0, a.xmax, 8),
             detail::nice_ticks(0, a.ymax, 8));

  // Right column: one line per leg (length, duration, battery at its end), then the key.
  const double lx = a.right + 22.0 * s;
  double ty = a.top + 8.0 * s;
  c.font(13.0 * s, true);
  c.set_color(pal.text);
  c.text("leg  km   min  battery at end", lx, ty, 0.0, 0.5);
  ty += 22.0 * s;
  const std::size_t shown = std::min<std::size_t>(legs.size(), 16);
  c.font(12.0 * s);
  for (std::size_t k = 0; k < shown; ++k) {
    c.rect(lx, ty - 5.0 * s, 16.0 * s, 10.0 * s);
    c.fill(leg_color(static_cast<int>(k)));
    char buf[96];
    const double minutes =
        (p.trajectory[legs[k].last].t_s - p.trajectory[legs[k].first].t_s) / 60.0;
    std::snprintf(buf, sizeof buf, "%2zu  %5.1f  %4.1f  %3.0f %%", k + 1,
                  leg_length_m(p, legs[k]) / 1000.0, minutes, 100.0 * leg_end_battery(p, legs[k]));
    c.set_color(pal.text);
    c.text(buf, lx + 22.0 * s, ty, 0.0, 0.5);
    ty += 18.0 * s;
  }
  if (shown < legs.size()) {
    c.text("… " + std::to_string(legs.size() - shown) + " more legs", lx, ty, 0.0, 0.5);
    ty += 18.0 * s;
  }
  const Color edge = pal.legend_edge;
  const std::vector<LegendEntry> e{
      {"recharge pad (leg ends)", pal.paper, LegendKind::patch, pal.recharge_edge},
      {"power station", Color::of(pal.power_station, 0.55), LegendKind::patch, edge},
      {"no-fly cell / zone", Color::of(pal.no_fly, 0.8), LegendKind::patch, edge},
      {"start (take-off)", Color::of(pal.start), LegendKind::patch, edge},
      {"destination", Color::of(pal.destination), LegendKind::patch, edge}};
  detail::draw_legend(c, e, lx, ty + 14.0 * s, 0.0, 12.0 * s);

  std::string title = o.title;
  if (title.empty()) {
    title = m.name + " — " + std::to_string(legs.size()) + (legs.size() == 1 ? " leg" : " legs") +
            ", " + std::to_string(legs.size() - 1) + " recharges";
  }
  detail::draw_title(c, title, 28.0 * s, 18.0 * s);
  c.write_png(png);
}

}  // namespace uavplan::render
