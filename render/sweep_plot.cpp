// Success probability against extra power stations (paper Fig. 4): render_sweep.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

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
using detail::standard_axes;

namespace {

/// One line of the figure: a field of SweepPoint, its CI fields (none for the reference lines).
struct Series {
  const char* label;
  double SweepPoint::*v;
  double SweepPoint::*lo;
  double SweepPoint::*hi;
  Color color;
  bool dashed;
};

/// The CI band of a series (filled between the upper and lower ends) and its error bars.
void draw_band(const Canvas& c, const Axes& a, std::span<const SweepPoint> pts, const Series& se,
               double s) {
  std::vector<detail::Point> upper, lower;
  for (const auto& q : pts) {
    if (std::isfinite(q.*se.lo) && std::isfinite(q.*se.hi)) {
      upper.push_back({a.px(q.extra_ps), a.py(q.*se.hi)});
      lower.push_back({a.px(q.extra_ps), a.py(q.*se.lo)});
    }
  }
  if (!upper.empty()) {
    std::vector<detail::Point> band = upper;
    band.insert(band.end(), lower.rbegin(), lower.rend());
    c.polygon(band);
    c.fill(se.color.with_alpha(0.16));
  }
  for (std::size_t i = 0; i < upper.size(); ++i) {
    c.line(upper[i].x, upper[i].y, lower[i].x, lower[i].y);
    c.line(upper[i].x - 3 * s, upper[i].y, upper[i].x + 3 * s, upper[i].y);
    c.line(lower[i].x - 3 * s, lower[i].y, lower[i].x + 3 * s, lower[i].y);
  }
  c.stroke(se.color, 1.2);
}

/// The series' line through its finite values (broken at NaN), dots at the values of the
/// methods' lines. Returns whether it drew anything.
bool draw_line(const Canvas& c, const Axes& a, std::span<const SweepPoint> pts, const Series& se,
               double s) {
  bool any = false;
  std::vector<detail::Point> piece;
  for (const auto& q : pts) {
    const double v = q.*se.v;
    if (!std::isfinite(v)) {
      c.polyline(piece);
      piece.clear();
      continue;
    }
    any = true;
    piece.push_back({a.px(q.extra_ps), a.py(v)});
  }
  c.polyline(piece);
  if (se.dashed) c.dash(6.0, 4.0);
  c.stroke(se.color, se.dashed ? 1.6 : 2.2);
  c.solid();
  if (!se.dashed) {
    for (const auto& q : pts) {
      if (!std::isfinite(q.*se.v)) continue;
      c.circle(a.px(q.extra_ps), a.py(q.*se.v), 3.5 * s);
      c.fill(se.color);
    }
  }
  return any;
}

}  // namespace

void render_sweep(std::span<const SweepPoint> pts, const FigureOptions& o,
                  const std::filesystem::path& png) {
  detail::check_size(o.width_px, o.height_px, "render_sweep");
  if (pts.empty()) throw std::invalid_argument("render_sweep: no points");
  const Palette& p = o.palette;
  const double s = fig_scale(o);
  Canvas c(o.width_px, o.height_px);
  c.fill_background(p.paper);
  Axes a = standard_axes(o);
  double xlo = pts.front().extra_ps, xhi = xlo;
  for (const auto& q : pts) {
    xlo = std::min<double>(xlo, q.extra_ps);
    xhi = std::max<double>(xhi, q.extra_ps);
  }
  if (xhi <= xlo) {
    xlo -= 1;
    xhi += 1;
  }
  const double pad = 0.03 * (xhi - xlo);
  a.xmin = xlo - pad;
  a.xmax = xhi + pad;
  a.ymin = -0.03;
  a.ymax = 1.03;
  a.decorate(c, "number of extra power stations", "success probability",
             detail::nice_ticks(xlo, xhi, 8), {0, 0.2, 0.4, 0.6, 0.8, 1.0});

  const Series series[] = {
      {"exact (reference)", &SweepPoint::exact, &SweepPoint::exact_lo, &SweepPoint::exact_hi,
       detail::tab10(0), false},
      {"energy Q-learning", &SweepPoint::energy, &SweepPoint::energy_lo, &SweepPoint::energy_hi,
       detail::tab10(1), false},
      {"paper Q-learning (Alg. 1)", &SweepPoint::paper, &SweepPoint::paper_lo,
       &SweepPoint::paper_hi, detail::tab10(2), false},
      {"free cells that reach D (mean fraction)", &SweepPoint::reachable_fraction, nullptr, nullptr,
       p.reachable, true},
      {"every free cell reaches D (trials)", &SweepPoint::all_reachable, nullptr, nullptr,
       p.all_reachable, true},
  };
  std::vector<LegendEntry> legend;
  cairo_save(c.cr());
  a.clip(c);
  for (const auto& se : series) {
    if (se.lo != nullptr) draw_band(c, a, pts, se, s);
    if (draw_line(c, a, pts, se, s)) {
      legend.push_back({se.label, se.color,
                        se.dashed ? LegendKind::dashed_line
                                  : (se.lo ? LegendKind::band_line : LegendKind::line)});
    }
  }
  cairo_restore(c.cr());
  detail::draw_legend(
      c, legend, a.right - 12 * s,
      a.bottom - 12 * s - (1.55 * 13.0 * s) * static_cast<double>(legend.size()) - 14 * s, 1.0,
      13.0 * s);
  detail::draw_title(
      c,
      o.title.empty() ? "Success probability vs extra power stations (cf. paper Fig. 4)" : o.title,
      28.0 * s, 18.0 * s);
  c.write_png(png);
}

}  // namespace uavplan::render
