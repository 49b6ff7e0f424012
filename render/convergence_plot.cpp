// Convergence of coarse Q-learning (paper Fig. 3): render_convergence.
#include <algorithm>
#include <cmath>
#include <functional>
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

/// Log-scale y limits (whole decades) and ticks (at most ~8) for the positive finite deltas.
void convergence_axes(std::span<const double> deltas, Axes& a, std::vector<double>& yticks) {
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
  a.xmax = static_cast<double>(deltas.size());
  const double decades = std::log10(a.ymax / a.ymin);
  const int every = std::max(1, static_cast<int>(std::ceil(decades / 8.0)));
  for (double e = std::log10(a.ymin); e <= std::log10(a.ymax) + 1e-9; e += every) {
    yticks.push_back(std::pow(10.0, e));
  }
}

/// More episodes than pixel columns: per column the min–max band of its bucket of episodes and
/// a line through the buckets' medians.
void draw_bands(const Canvas& c, const Axes& a, std::span<const double> deltas, int columns,
                const Color& color, const std::function<double(double)>& value) {
  const auto n = static_cast<double>(deltas.size());
  std::vector<detail::Point> med(static_cast<std::size_t>(columns));
  std::vector<double> bucket;
  for (int k = 0; k < columns; ++k) {
    const auto i0 = static_cast<std::size_t>(k * n / columns);
    const auto i1 = std::max(i0 + 1, static_cast<std::size_t>((k + 1) * n / columns));
    bucket.assign(deltas.begin() + static_cast<std::ptrdiff_t>(i0),
                  deltas.begin() + static_cast<std::ptrdiff_t>(std::min(i1, deltas.size())));
    for (auto& v : bucket) v = value(v);
    std::sort(bucket.begin(), bucket.end());
    const double x = a.left + k + 0.5;
    c.line(x, a.py(bucket.front()), x, a.py(bucket.back()));
    med[static_cast<std::size_t>(k)] = {x, a.py(bucket[bucket.size() / 2])};
  }
  c.stroke(color.with_alpha(0.28), 1.0);
  c.polyline(med);
  c.stroke(color, 1.6);
}

}  // namespace

void render_convergence(std::span<const double> deltas,
                        std::optional<std::int64_t> convergence_episode, const FigureOptions& o,
                        const std::filesystem::path& png) {
  detail::check_size(o.width_px, o.height_px, "render_convergence");
  if (deltas.empty()) throw std::invalid_argument("render_convergence: no episodes");
  const double s = fig_scale(o);
  Canvas c(o.width_px, o.height_px);
  c.fill_background(o.palette.paper);
  Axes a = standard_axes(o);
  std::vector<double> yt;
  convergence_axes(deltas, a, yt);
  a.decorate(c, "episode", "largest |ΔQ| in the episode",
             detail::nice_ticks(0, static_cast<double>(deltas.size()), 6), yt);

  cairo_save(c.cr());
  a.clip(c);
  const Color blue = detail::tab10(0);
  const int columns = static_cast<int>(a.right - a.left);
  const bool banded = deltas.size() > static_cast<std::size_t>(columns);
  auto value = [&](double d) { return d > 0 && std::isfinite(d) ? d : a.ymin; };
  if (!banded) {
    std::vector<detail::Point> pts;
    for (std::size_t i = 0; i < deltas.size(); ++i) {
      pts.push_back({a.px(static_cast<double>(i) + 0.5), a.py(value(deltas[i]))});
    }
    c.polyline(pts);
    c.stroke(blue, 1.5);
  } else {
    draw_bands(c, a, deltas, columns, blue, value);
  }
  if (convergence_episode) {
    const double x = a.px(static_cast<double>(*convergence_episode));
    c.dash(6.0, 4.0);
    c.line(x, a.top, x, a.bottom);
    c.stroke(detail::tab10(3), 1.8);
    c.solid();
  }
  cairo_restore(c.cr());

  std::vector<LegendEntry> e{
      {banded ? "median per pixel column (band: min–max)" : "largest |ΔQ| per episode", blue,
       banded ? LegendKind::band_line : LegendKind::line}};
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
