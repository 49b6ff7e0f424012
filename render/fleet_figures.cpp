// The figures of a fleet plan: the pad timeline (a Gantt chart of pads × time) and the battery
// curves of every UAV in one figure (render_pad_timeline, render_fleet_battery).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/detail/canvas.hpp"
#include "render/detail/figure.hpp"
#include "render/render.hpp"

namespace uavplan::render {

using detail::Axes;
using detail::Canvas;
using detail::fig_scale;
using detail::LegendEntry;
using detail::LegendKind;

namespace {

/// Diagonal hatching over the pixel box (x, y, w, h): dark lines 45° apart by step_px.
void hatch(const Canvas& c, double x, double y, double w, double h, double step_px) {
  cairo_t* cr = c.cr();
  cairo_save(cr);
  cairo_rectangle(cr, x, y, w, h);
  cairo_clip(cr);
  cairo_new_path(cr);
  for (double u = x - h; u < x + w; u += step_px) {
    cairo_move_to(cr, u, y + h);
    cairo_line_to(cr, u + h, y);
  }
  c.set_color({0.05, 0.05, 0.05, 0.75});
  cairo_set_line_width(cr, std::max(1.0, step_px / 5.0));
  cairo_stroke(cr);
  cairo_restore(cr);
}

/// The time axis: seconds for a mission shorter than 5 minutes, minutes otherwise.
struct TimeAxis {
  double unit_s;
  const char* label;
  static TimeAxis for_span(double span_s) {
    return span_s < 300.0 ? TimeAxis{1.0, "time (s)"} : TimeAxis{60.0, "time (min)"};
  }
};

constexpr const char* kForeverNote[] = {"arrow: landed, holds", "the pad for good"};

void check_series_time(double v, const char* what) {
  if (!std::isfinite(v)) throw std::invalid_argument(std::string(what) + ": times must be finite");
}

}  // namespace

void render_pad_timeline(const PadTimeline& tl, const FigureOptions& o,
                         const std::filesystem::path& png) {
  detail::check_size(o.width_px, o.height_px, "render_pad_timeline");
  if (tl.rows.empty()) throw std::invalid_argument("render_pad_timeline: no rows");
  double t_end = 0.0;
  for (const PadBar& b : tl.bars) {
    if (b.row < 0 || b.row >= static_cast<int>(tl.rows.size()) || b.uav < 0 ||
        b.uav >= static_cast<int>(tl.uavs.size())) {
      throw std::invalid_argument("render_pad_timeline: a bar's row or UAV is out of range");
    }
    check_series_time(b.from_s, "render_pad_timeline");
    if (!(b.to_s >= b.from_s)) {
      throw std::invalid_argument("render_pad_timeline: a bar ends before it starts");
    }
    t_end = std::max(t_end, std::isfinite(b.to_s) ? b.to_s : b.from_s);
    for (const auto& w : b.waits) {
      check_series_time(w.first, "render_pad_timeline");
      if (std::isfinite(w.second)) t_end = std::max(t_end, w.second);
    }
  }
  const Palette& p = o.palette;
  const double s = fig_scale(o);
  Canvas c(o.width_px, o.height_px);
  c.fill_background(p.paper);
  // 1. Layout: row labels on the left, the legend on the right.
  const double fs = 13.0 * s;
  c.font(fs);
  double label_w = 0.0;
  for (const auto& r : tl.rows) label_w = std::max(label_w, c.text_width(r));
  double legend_w = 0.0;
  for (const auto& u : tl.uavs) legend_w = std::max(legend_w, c.text_width(u));
  legend_w = std::max(legend_w, c.text_width("waiting (hatched)")) + 4.2 * fs;
  c.font(fs * 0.85);
  for (const char* note : kForeverNote) legend_w = std::max(legend_w, c.text_width(note));
  Axes a = detail::standard_axes(o);
  a.right = o.width_px - 20.0 * s - legend_w - 10.0 * s;
  a.left = std::max(a.left, label_w + 24.0 * s);
  const TimeAxis ta = TimeAxis::for_span(t_end);
  const double span = std::max(t_end / ta.unit_s, 1.0 / ta.unit_s);
  a.xmin = 0.0;
  a.xmax = span * 1.04;  // room for the arrows of holds that last for good
  const auto n = static_cast<double>(tl.rows.size());
  a.ymin = 0.0;
  a.ymax = n;
  a.decorate(c, ta.label, "", detail::nice_ticks(0, span, 8), {});
  cairo_t* cr = c.cr();
  // 2. Row labels and separators (row 0 on top).
  const double row_h = (a.bottom - a.top) / n;
  c.font(std::min(fs, 0.8 * row_h));
  for (std::size_t i = 0; i < tl.rows.size(); ++i) {
    const double yc = a.top + (static_cast<double>(i) + 0.5) * row_h;
    c.set_color(p.text);
    c.text(tl.rows[i], a.left - 8.0 * s, yc, 1.0, 0.5);
    if (i > 0) {
      c.line(a.left, a.top + static_cast<double>(i) * row_h, a.right,
             a.top + static_cast<double>(i) * row_h);
      c.stroke({0.85, 0.85, 0.85, 1}, 1.0);
    }
  }
  // 3. Bars: one per hold, the UAV's colour, waits hatched, the UAV's id inside when it fits;
  //    a hold for good runs to the right edge and ends in an arrow.
  cairo_save(cr);
  a.clip(c);
  const double bar_h = std::min(0.62 * row_h, 40.0 * s);
  for (const PadBar& b : tl.bars) {
    const double y = a.top + (b.row + 0.5) * row_h - 0.5 * bar_h;
    const double x0 = a.px(b.from_s / ta.unit_s);
    const bool forever = !std::isfinite(b.to_s);
    const double x1 = forever ? a.right : std::max(a.px(b.to_s / ta.unit_s), x0 + 1.0);
    const Color col = detail::tab10(b.uav);
    c.rect(x0, y, x1 - x0, bar_h);
    c.fill(col.with_alpha(0.85));
    for (const auto& w : b.waits) {
      const double w0 = std::max(x0, a.px(w.first / ta.unit_s));
      const double w1 =
          std::min(x1, std::isfinite(w.second) ? a.px(w.second / ta.unit_s) : a.right);
      if (w1 > w0) hatch(c, w0, y, w1 - w0, bar_h, 7.0 * s);
    }
    c.rect(x0, y, x1 - x0, bar_h);
    c.stroke(p.ink, 1.0);
    if (forever) {
      const double ax = a.right - 2.0 * s, ay = y + 0.5 * bar_h, r = 0.32 * bar_h;
      c.polygon({{ax, ay}, {ax - 1.6 * r, ay - r}, {ax - 1.6 * r, ay + r}});
      c.fill_and_stroke(p.paper, p.ink, 1.0);
    }
    const std::string& id = tl.uavs[static_cast<std::size_t>(b.uav)];
    c.font(std::min(fs * 0.9, 0.7 * bar_h), true);
    if (c.text_width(id) + 6.0 * s < x1 - x0) {
      c.set_color(p.paper);
      c.text(id, 0.5 * (x0 + std::min(x1, a.right - 4.0 * s)), y + 0.5 * bar_h, 0.5, 0.5);
    }
  }
  cairo_restore(cr);
  // 4. Legend: the UAVs' colours, then a hatched key for waits.
  std::vector<LegendEntry> e;
  for (std::size_t i = 0; i < tl.uavs.size(); ++i) {
    e.push_back({tl.uavs[i], detail::tab10(static_cast<int>(i)).with_alpha(0.85), LegendKind::patch,
                 p.ink});
  }
  e.push_back({"waiting (hatched)", p.paper, LegendKind::patch, p.ink});
  const double lx = a.right + 10.0 * s, ly = a.top;
  const double lh = detail::draw_legend(c, e, lx, ly, 0.0, fs);
  {
    // The last entry's swatch, hatched (draw_legend's geometry: pad 0.6·fs, rows 1.55·fs, a
    // 2·fs × 0.9·fs swatch centred on its row).
    const double row = 1.55 * fs;
    const double yy = ly + 0.6 * fs + row * (static_cast<double>(e.size()) - 0.5);
    hatch(c, lx + 0.6 * fs, yy - 0.45 * fs, 2.0 * fs, 0.9 * fs, 5.0 * s);
  }
  c.font(fs * 0.85);
  c.set_color(p.text);
  const bool any_forever = std::any_of(tl.bars.begin(), tl.bars.end(),
                                       [](const PadBar& b) { return !std::isfinite(b.to_s); });
  if (any_forever) {
    c.text(kForeverNote[0], lx, ly + lh + 14.0 * s, 0.0, 0.5);
    c.text(kForeverNote[1], lx, ly + lh + 14.0 * s + 1.3 * fs, 0.0, 0.5);
  }
  std::string title = o.title.empty() ? std::string("pad timeline") : o.title;
  detail::draw_title(c, title, 28.0 * s, 18.0 * s);
  c.write_png(png);
}

void render_fleet_battery(std::span<const BatterySeries> series, double min_battery,
                          const FigureOptions& o, const std::filesystem::path& png) {
  detail::check_size(o.width_px, o.height_px, "render_fleet_battery");
  if (series.empty()) throw std::invalid_argument("render_fleet_battery: no series");
  double xmax = 0.0;
  for (const auto& b : series) {
    for (const auto& q : b.points) {
      check_series_time(q.first, "render_fleet_battery");
      xmax = std::max(xmax, q.first);
    }
  }
  const TimeAxis ta = TimeAxis::for_span(xmax);
  xmax /= ta.unit_s;
  if (xmax <= 0) xmax = 1;
  const Palette& p = o.palette;
  const double s = fig_scale(o);
  Canvas c(o.width_px, o.height_px);
  c.fill_background(p.paper);
  // The legend sits right of the axes: with several UAVs no corner of the plot stays empty.
  const double fs = 13.0 * s;
  c.font(fs);
  double legend_w = c.text_width("recharge (arrival battery)");
  for (const auto& b : series) legend_w = std::max(legend_w, c.text_width(b.label));
  legend_w += 4.2 * fs;
  Axes a = detail::standard_axes(o);
  a.right = o.width_px - 20.0 * s - legend_w - 10.0 * s;
  a.xmin = -0.012 * xmax;
  a.xmax = xmax * 1.02;
  a.ymin = -0.02;
  a.ymax = 1.05;
  a.decorate(c, ta.label, "battery (fraction of full)", detail::nice_ticks(0, xmax, 8),
             {0, 0.2, 0.4, 0.6, 0.8, 1.0});
  cairo_t* cr = c.cr();
  cairo_save(cr);
  a.clip(c);
  const Color red = detail::tab10(3);
  c.dash(7.0, 4.0);
  c.line(a.left, a.py(min_battery), a.right, a.py(min_battery));
  c.stroke(red, 1.6);
  c.solid();
  for (std::size_t i = 0; i < series.size(); ++i) {
    const Color col = detail::tab10(static_cast<int>(i));
    std::vector<detail::Point> pts;
    for (const auto& q : series[i].points)
      pts.push_back({a.px(q.first / ta.unit_s), a.py(q.second)});
    c.polyline(pts);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    c.stroke(col, 2.0);
    for (const auto& q : series[i].recharges) {
      c.circle(a.px(q.first / ta.unit_s), a.py(q.second), 4.5 * s);
      c.fill_and_stroke(col, p.ink, 1.0);
    }
  }
  cairo_restore(cr);
  std::vector<LegendEntry> e;
  for (std::size_t i = 0; i < series.size(); ++i) {
    e.push_back({series[i].label, detail::tab10(static_cast<int>(i)), LegendKind::line});
  }
  e.push_back({"recharge (arrival battery)", {0.6, 0.6, 0.6, 1}, LegendKind::marker, p.ink});
  e.push_back({detail::fmt("min battery %.2f", min_battery), red, LegendKind::dashed_line});
  detail::draw_legend(c, e, a.right + 10.0 * s, a.top, 0.0, fs);
  std::string title = o.title.empty() ? std::string("battery of every UAV") : o.title;
  detail::draw_title(c, title, 28.0 * s, 18.0 * s);
  c.write_png(png);
}

}  // namespace uavplan::render
