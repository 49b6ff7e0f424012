// Convergence of coarse Q-learning (paper Fig. 3): render_convergence.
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

void render_convergence(std::span<const double> deltas,
                        std::optional<std::int64_t> convergence_episode, const FigureOptions& o,
                        const std::filesystem::path& png) {
  detail::check_size(o.width_px, o.height_px, "render_convergence");
  if (deltas.empty()) throw std::invalid_argument("render_convergence: no episodes");
  const double s = fig_scale(o);
  Canvas c(o.width_px, o.height_px);
  c.fill_background({1, 1, 1, 1});
  cairo_t* cr = c.cr();
  Axes a = standard_axes(o);
  const auto n = static_cast<double>(deltas.size());
  double lo = std::numeric_limits<double>::infinity(), hi = 0;
  for (double d : deltas) {
    if (d > 0 && std::isfinite(d)) {
      lo = std::min(lo, d);
      hi = std::max(hi, d);
    }
  }
  if (!(hi > 0)) {
    lo = 1e-6;
    hi = 1.0;
  }
  a.log_y = true;
  a.ymin = std::pow(10.0, std::floor(std::log10(lo)));
  a.ymax = std::pow(10.0, std::ceil(std::log10(hi) + 1e-12));
  if (a.ymax <= a.ymin) a.ymax = a.ymin * 10;
  a.xmin = 0;
  a.xmax = n;
  std::vector<double> yt;
  const double decades = std::log10(a.ymax / a.ymin);
  const int every = std::max(1, static_cast<int>(std::ceil(decades / 8.0)));
  for (double e = std::log10(a.ymin); e <= std::log10(a.ymax) + 1e-9; e += every) {
    yt.push_back(std::pow(10.0, e));
  }
  a.decorate(c, "episode", "largest |ΔQ| in the episode", detail::nice_ticks(0, n, 6), yt);

  cairo_save(cr);
  a.clip(c);
  const Color blue = detail::tab10(0);
  const int columns = static_cast<int>(a.right - a.left);
  auto value = [&](double d) { return d > 0 && std::isfinite(d) ? d : a.ymin; };
  if (deltas.size() <= static_cast<std::size_t>(columns)) {
    for (std::size_t i = 0; i < deltas.size(); ++i) {
      const double x = a.px(static_cast<double>(i) + 0.5), y = a.py(value(deltas[i]));
      if (i == 0)
        cairo_move_to(cr, x, y);
      else
        cairo_line_to(cr, x, y);
    }
    c.set_color(blue);
    cairo_set_line_width(cr, 1.5);
    cairo_stroke(cr);
  } else {
    // One pixel column per bucket of episodes: the min–max band and the bucket's median.
    std::vector<double> med(static_cast<std::size_t>(columns));
    std::vector<double> bucket;
    for (int k = 0; k < columns; ++k) {
      const auto i0 = static_cast<std::size_t>(k * n / columns);
      const auto i1 = std::max(i0 + 1, static_cast<std::size_t>((k + 1) * n / columns));
      bucket.assign(deltas.begin() + static_cast<std::ptrdiff_t>(i0),
                    deltas.begin() + static_cast<std::ptrdiff_t>(std::min(i1, deltas.size())));
      for (auto& v : bucket) v = value(v);
      std::sort(bucket.begin(), bucket.end());
      const double x = a.left + k + 0.5;
      cairo_move_to(cr, x, a.py(bucket.front()));
      cairo_line_to(cr, x, a.py(bucket.back()));
      med[static_cast<std::size_t>(k)] = bucket[bucket.size() / 2];
    }
    c.set_color(blue.with_alpha(0.28));
    cairo_set_line_width(cr, 1.0);
    cairo_stroke(cr);
    for (int k = 0; k < columns; ++k) {
      const double x = a.left + k + 0.5, y = a.py(med[static_cast<std::size_t>(k)]);
      if (k == 0)
        cairo_move_to(cr, x, y);
      else
        cairo_line_to(cr, x, y);
    }
    c.set_color(blue);
    cairo_set_line_width(cr, 1.6);
    cairo_stroke(cr);
  }
  if (convergence_episode) {
    const double x = a.px(static_cast<double>(*convergence_episode));
    const double dash[] = {6.0, 4.0};
    cairo_set_dash(cr, dash, 2, 0);
    cairo_move_to(cr, x, a.top);
    cairo_line_to(cr, x, a.bottom);
    c.set_color(detail::tab10(3));
    cairo_set_line_width(cr, 1.8);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
  }
  cairo_restore(cr);

  std::vector<LegendEntry> e{
      {deltas.size() > static_cast<std::size_t>(columns) ? "median per pixel column (band: min–max)"
                                                         : "largest |ΔQ| per episode",
       blue,
       deltas.size() > static_cast<std::size_t>(columns) ? LegendKind::band_line
                                                         : LegendKind::line}};
  if (convergence_episode) {
    e.push_back({"converged at episode " + std::to_string(*convergence_episode), detail::tab10(3),
                 LegendKind::dashed_line});
  }
  detail::draw_legend(c, e, a.right - 10 * s, a.top + 10 * s, 1.0, 13.0 * s);
  detail::draw_title(c,
                     o.title.empty() ? "Coarse Q-learning convergence (cf. paper Fig. 3)" : o.title,
                     28.0 * s, 18.0 * s);
  c.write_png(png);
}

}  // namespace uavplan::render
