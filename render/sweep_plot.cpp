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

void render_sweep(std::span<const SweepPoint> pts, const FigureOptions& o,
                  const std::filesystem::path& png) {
  detail::check_size(o.width_px, o.height_px, "render_sweep");
  if (pts.empty()) throw std::invalid_argument("render_sweep: no points");
  const double s = fig_scale(o);
  Canvas c(o.width_px, o.height_px);
  c.fill_background({1, 1, 1, 1});
  cairo_t* cr = c.cr();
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

  struct Series {
    const char* label;
    double SweepPoint::*v;
    double SweepPoint::*lo;
    double SweepPoint::*hi;
    Color color;
    bool dashed;
  };
  const Series series[] = {
      {"exact (reference)", &SweepPoint::exact, &SweepPoint::exact_lo, &SweepPoint::exact_hi,
       detail::tab10(0), false},
      {"energy Q-learning", &SweepPoint::energy, &SweepPoint::energy_lo, &SweepPoint::energy_hi,
       detail::tab10(1), false},
      {"paper Q-learning (Alg. 1)", &SweepPoint::paper, &SweepPoint::paper_lo,
       &SweepPoint::paper_hi, detail::tab10(2), false},
      {"free cells that reach D (mean fraction)",
       &SweepPoint::reachable_fraction,
       nullptr,
       nullptr,
       {0.35, 0.35, 0.35, 1},
       true},
      {"every free cell reaches D (trials)",
       &SweepPoint::all_reachable,
       nullptr,
       nullptr,
       {0.6, 0.6, 0.6, 1},
       true},
  };
  std::vector<LegendEntry> legend;
  cairo_save(cr);
  a.clip(c);
  for (const auto& se : series) {
    bool any = false;
    // CI band.
    if (se.lo != nullptr) {
      bool open = false;
      std::vector<std::pair<double, double>> upper, lower;
      for (const auto& q : pts) {
        if (std::isfinite(q.*se.lo) && std::isfinite(q.*se.hi)) {
          upper.emplace_back(a.px(q.extra_ps), a.py(q.*se.hi));
          lower.emplace_back(a.px(q.extra_ps), a.py(q.*se.lo));
        }
      }
      for (const auto& u : upper) {
        if (!open) {
          cairo_move_to(cr, u.first, u.second);
          open = true;
        } else
          cairo_line_to(cr, u.first, u.second);
      }
      for (auto it = lower.rbegin(); it != lower.rend(); ++it)
        cairo_line_to(cr, it->first, it->second);
      if (open) {
        cairo_close_path(cr);
        c.set_color(se.color.with_alpha(0.16));
        cairo_fill(cr);
      }
      // Error bars.
      c.set_color(se.color);
      cairo_set_line_width(cr, 1.2);
      for (std::size_t i = 0; i < upper.size(); ++i) {
        cairo_move_to(cr, upper[i].first, upper[i].second);
        cairo_line_to(cr, lower[i].first, lower[i].second);
        cairo_move_to(cr, upper[i].first - 3 * s, upper[i].second);
        cairo_line_to(cr, upper[i].first + 3 * s, upper[i].second);
        cairo_move_to(cr, lower[i].first - 3 * s, lower[i].second);
        cairo_line_to(cr, lower[i].first + 3 * s, lower[i].second);
      }
      cairo_stroke(cr);
    }
    bool started = false;
    for (const auto& q : pts) {
      const double v = q.*se.v;
      if (!std::isfinite(v)) {
        started = false;
        continue;
      }
      any = true;
      if (!started)
        cairo_move_to(cr, a.px(q.extra_ps), a.py(v));
      else
        cairo_line_to(cr, a.px(q.extra_ps), a.py(v));
      started = true;
    }
    if (se.dashed) {
      const double d[] = {6.0, 4.0};
      cairo_set_dash(cr, d, 2, 0);
    }
    c.set_color(se.color);
    cairo_set_line_width(cr, se.dashed ? 1.6 : 2.2);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    if (!se.dashed) {
      for (const auto& q : pts) {
        if (!std::isfinite(q.*se.v)) continue;
        cairo_arc(cr, a.px(q.extra_ps), a.py(q.*se.v), 3.5 * s, 0, 2 * M_PI);
        cairo_fill(cr);
      }
    }
    if (any) {
      legend.push_back({se.label, se.color,
                        se.dashed ? LegendKind::dashed_line
                                  : (se.lo ? LegendKind::band_line : LegendKind::line)});
    }
  }
  cairo_restore(cr);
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
