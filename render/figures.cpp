// The 2D figures (cairo): policy map (paper Fig. 2), convergence (Fig. 3), sweep (Fig. 4),
// battery along the trajectory, coverage heat map; and render_all.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "channel/channel.hpp"
#include "render/detail/canvas.hpp"
#include "render/render.hpp"

namespace uavplan::render {

using detail::Axes;
using detail::Canvas;
using detail::Color;
using detail::LegendEntry;
using detail::LegendKind;

namespace {

double fig_scale(const FigureOptions& o) {
  return std::min(o.width_px / 1000.0, o.height_px / 750.0);
}

/// Standard axes box: room for tick labels and axis labels left/bottom, title on top.
Axes standard_axes(const FigureOptions& o, double right_extra = 0.0) {
  const double s = fig_scale(o);
  Axes a;
  a.left = 95.0 * s;
  a.right = o.width_px - (30.0 + right_extra) * s;
  a.top = 62.0 * s;
  a.bottom = o.height_px - 78.0 * s;
  return a;
}

const Color kText{0.1, 0.1, 0.1, 1};

std::string fmt(const char* f, double v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

}  // namespace

// ---------------------------------------------------------------------------------- Fig. 2 --

PixelBox policy_map_cell_px(const mission::Mission& m, const FigureOptions& o,
                            const geometry::MacroCell& c) {
  // Square cells, as large as fit beside a legend column on the right.
  const double s = fig_scale(o);
  const double legend_w = 200.0 * s;
  const double left = 60.0 * s, top = 84.0 * s;
  const double avail_w = o.width_px - left - legend_w - 20.0 * s;
  const double avail_h = o.height_px - top - 30.0 * s;
  const double cell = std::max(2.0, std::min(avail_w / m.grid.cols, avail_h / m.grid.rows));
  return {left + c.col * cell, top + c.row * cell, cell, cell};
}

void render_policy_map(const mission::Mission& m, std::span<const std::string> policy,
                       std::span<const plan::RouteStep> route, const FigureOptions& o,
                       const std::filesystem::path& png) {
  detail::check_size(o.width_px, o.height_px, "render_policy_map");
  const int rows = m.grid.rows, cols = m.grid.cols;
  if (!policy.empty()) {
    if (policy.size() != static_cast<std::size_t>(rows)) {
      throw std::invalid_argument("render_policy_map: policy has " + std::to_string(policy.size()) +
                                  " rows, grid has " + std::to_string(rows));
    }
    for (const auto& row : policy) {
      if (row.size() != static_cast<std::size_t>(cols)) {
        throw std::invalid_argument("render_policy_map: a policy row has " +
                                    std::to_string(row.size()) + " letters, grid has " +
                                    std::to_string(cols) + " columns");
      }
    }
  }
  for (const auto& st : route) {
    if (!geometry::contains(m.grid, st.cell)) {
      throw std::invalid_argument("render_policy_map: route cell outside the grid");
    }
  }
  const Palette& p = o.palette;
  const double s = fig_scale(o);
  Canvas c(o.width_px, o.height_px);
  c.fill_background({1, 1, 1, 1});
  cairo_t* cr = c.cr();

  const PixelBox b00 = policy_map_cell_px(m, o, {0, 0});
  const double left = b00.x, top = b00.y, cell = b00.w;
  auto cx = [&](int col) { return left + col * cell; };
  auto cy = [&](int row) { return top + row * cell; };  // row 0 at the top, as in Fig. 2

  const Rgb8 regular_blue{52, 101, 164};
  // Cells the planner made no-fly itself (no covered voxel, impassable at the fine level): 'X'
  // in the policy but not in the mission's no_fly_cells. Shown apart from the paper's red cells.
  const Rgb8 impassable_grey{150, 120, 120};
  bool any_impassable = false;
  for (int r = 0; r < rows; ++r) {
    for (int col = 0; col < cols; ++col) {
      const geometry::MacroCell mc{r, col};
      Rgb8 fill = regular_blue;
      if (m.is_power_station(mc)) fill = p.power_station;
      const bool x = !policy.empty() &&
                     policy[static_cast<std::size_t>(r)][static_cast<std::size_t>(col)] == 'X';
      if (x && !m.is_no_fly_cell(mc) && mc != m.destination) {
        fill = impassable_grey;
        any_impassable = true;
      }
      if (m.is_no_fly_cell(mc)) fill = p.no_fly;
      if (mc == m.destination) fill = p.destination;
      cairo_rectangle(cr, cx(col), cy(r), cell, cell);
      c.set_color(Color::of(fill));
      cairo_fill(cr);
    }
  }
  // Cell borders.
  c.set_color({1, 1, 1, 1});
  cairo_set_line_width(cr, std::max(1.0, cell / 30.0));
  for (int r = 0; r <= rows; ++r) {
    cairo_move_to(cr, cx(0), cy(r));
    cairo_line_to(cr, cx(cols), cy(r));
  }
  for (int col = 0; col <= cols; ++col) {
    cairo_move_to(cr, cx(col), cy(0));
    cairo_line_to(cr, cx(col), cy(rows));
  }
  cairo_stroke(cr);

  // The route: a line through the cell centres, its cells outlined, recharge stops marked.
  const Color route_col{1.0, 0.93, 0.25, 1};
  if (!route.empty()) {
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    for (const auto& st : route) {
      cairo_rectangle(cr, cx(st.cell.col) + 1.5, cy(st.cell.row) + 1.5, cell - 3.0, cell - 3.0);
    }
    c.set_color(route_col);
    cairo_set_line_width(cr, std::clamp(cell / 9.0, 2.0, 4.0 * std::max(s, 0.6)));
    cairo_stroke(cr);
    for (std::size_t i = 0; i < route.size(); ++i) {
      const double x = cx(route[i].cell.col) + 0.5 * cell, y = cy(route[i].cell.row) + 0.5 * cell;
      if (i == 0) {
        cairo_move_to(cr, x, y);
      } else {
        cairo_line_to(cr, x, y);
      }
    }
    c.set_color({0.1, 0.1, 0.1, 0.55});
    cairo_set_line_width(cr, std::clamp(cell / 14.0, 1.5, 3.0 * std::max(s, 0.6)));
    cairo_stroke(cr);
  }

  // Letters.
  if (!policy.empty()) {
    c.font(std::min(0.48 * cell, 22.0 * std::max(s, 0.6)), true);
    for (int r = 0; r < rows; ++r) {
      for (int col = 0; col < cols; ++col) {
        const char ch = policy[static_cast<std::size_t>(r)][static_cast<std::size_t>(col)];
        const std::string letter(1, ch);
        const bool dark = geometry::MacroCell{r, col} == m.destination;
        c.set_color(dark ? Color{0.1, 0.1, 0.1, 1} : Color{1, 1, 1, 1});
        c.text(letter, cx(col) + 0.5 * cell, cy(r) + 0.5 * cell, 0.5, 0.5);
      }
    }
  }
  // Recharge stops: a small green-edged white dot in the cell's top-right corner.
  for (const auto& st : route) {
    if (!st.recharge) continue;
    cairo_arc(cr, cx(st.cell.col) + 0.8 * cell, cy(st.cell.row) + 0.2 * cell,
              std::min(0.13 * cell, 6.0 * std::max(s, 0.6)), 0, 2 * M_PI);
    c.set_color({1, 1, 1, 1});
    cairo_fill_preserve(cr);
    c.set_color({0.05, 0.35, 0.1, 1});
    cairo_set_line_width(cr, std::max(1.0, cell / 25.0));
    cairo_stroke(cr);
  }
  // Start: a thick dark frame and "S" tag in the corner.
  cairo_rectangle(cr, cx(m.start.col) + 1, cy(m.start.row) + 1, cell - 2, cell - 2);
  c.set_color({0.05, 0.05, 0.05, 1});
  cairo_set_line_width(cr, std::clamp(cell / 10.0, 2.0, 4.0 * std::max(s, 0.6)));
  cairo_stroke(cr);

  // Row / column indices.
  const int step = rows > 30 || cols > 30 ? 5 : 1;
  c.font(std::clamp(0.38 * cell, 8.0, 14.0 * s));
  c.set_color(kText);
  for (int col = 0; col < cols; col += step) {
    c.text(std::to_string(col), cx(col) + 0.5 * cell, cy(0) - 6.0 * s, 0.5, 1.0);
  }
  for (int r = 0; r < rows; r += step) {
    c.text(std::to_string(r), cx(0) - 6.0 * s, cy(r) + 0.5 * cell, 1.0, 0.5);
  }
  c.font(13.0 * s);
  c.text("column", cx(0) + 0.5 * cols * cell, cy(0) - 26.0 * s, 0.5, 1.0);
  c.text("row", cx(0) - 34.0 * s, cy(0) + 0.5 * rows * cell, 0.5, 1.0, -M_PI / 2);

  detail::draw_title(
      c, o.title.empty() ? m.name + " — coarse policy and route (cf. paper Fig. 2)" : o.title,
      22.0 * s, 18.0 * s);
  const Color edge{0.3, 0.3, 0.3, 1};
  std::vector<LegendEntry> e{
      {"power station", Color::of(p.power_station), LegendKind::patch, edge},
      {"no-fly cell", Color::of(p.no_fly), LegendKind::patch, edge},
      {"regular cell", Color::of(regular_blue), LegendKind::patch, edge},
      {"destination", Color::of(p.destination), LegendKind::patch, edge},
      {"start (framed)", {1, 1, 1, 1}, LegendKind::patch, {0.05, 0.05, 0.05, 1}},
  };
  if (any_impassable) {
    e.insert(e.begin() + 2,
             {"no-fly: no coverage /", Color::of(impassable_grey), LegendKind::patch, edge});
    e.insert(e.begin() + 3,
             {"  impassable (planner)", {1, 1, 1, 0}, LegendKind::patch, {1, 1, 1, 0}});
  }
  if (!route.empty()) {
    e.push_back({"route", route_col, LegendKind::patch, edge});
    e.push_back({"recharge stop", {1, 1, 1, 1}, LegendKind::marker, {0.05, 0.35, 0.1, 1}});
  }
  const double lx = cx(cols) + 18.0 * s;
  const double lh = detail::draw_legend(c, e, lx, top, 0.0, 13.0 * s);
  c.font(12.0 * s);
  c.set_color(kText);
  double ty = top + lh + 20.0 * s;
  for (const char* line : {"letters: learned action", "U row−1   D row+1", "L col−1   R col+1",
                           "X no-fly   * destination"}) {
    c.text(line, lx, ty, 0.0, 0.5);
    ty += 18.0 * s;
  }
  c.write_png(png);
}

// ---------------------------------------------------------------------------------- Fig. 3 --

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

// ---------------------------------------------------------------------------------- Fig. 4 --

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

// ----------------------------------------------------------------------------------- battery --

void render_battery(const mission::Mission& m, const plan::Plan& plan, const FigureOptions& o,
                    const std::filesystem::path& png) {
  detail::check_size(o.width_px, o.height_px, "render_battery");
  if (plan.trajectory.empty() && plan.route.empty()) {
    throw std::invalid_argument("render_battery: the plan has neither trajectory nor route");
  }
  const double s = fig_scale(o);
  Canvas c(o.width_px, o.height_px);
  c.fill_background({1, 1, 1, 1});
  cairo_t* cr = c.cr();
  Axes a = standard_axes(o);
  const bool traj = !plan.trajectory.empty();
  // Points (x, battery) with recharges as vertical jumps.
  std::vector<std::pair<double, double>> line;
  std::vector<std::pair<double, double>> recharges;
  std::optional<std::pair<double, double>> takeoff, land;
  if (traj) {
    for (const auto& w : plan.trajectory) {
      const double t = w.t_s / 60.0;
      line.emplace_back(t, w.battery);
      if (w.event == plan::WaypointEvent::recharge) {
        recharges.emplace_back(t, w.battery);
        line.emplace_back(t + m.uav.recharge_s / 60.0, 1.0);
      }
      if (w.event == plan::WaypointEvent::takeoff) takeoff = std::make_pair(t, w.battery);
      if (w.event == plan::WaypointEvent::land) land = std::make_pair(t, w.battery);
    }
  } else {
    for (std::size_t i = 0; i < plan.route.size(); ++i) {
      const auto x = static_cast<double>(i);
      line.emplace_back(x, plan.route[i].battery);
      if (plan.route[i].recharge) {
        recharges.emplace_back(x, plan.route[i].battery);
        line.emplace_back(x, 1.0);
      }
    }
  }
  double xmax = 0;
  for (const auto& q : line) xmax = std::max(xmax, q.first);
  if (xmax <= 0) xmax = 1;
  a.xmin = -0.012 * xmax;  // room for the take-off glyph at t = 0
  a.xmax = xmax * 1.02;
  a.ymin = -0.02;
  a.ymax = 1.05;
  a.decorate(c, traj ? "time (min)" : "macro step", "battery (fraction of full)",
             detail::nice_ticks(0, xmax, 8), {0, 0.2, 0.4, 0.6, 0.8, 1.0});
  cairo_save(cr);
  a.clip(c);
  // min_battery line and the forbidden band below it.
  const Color red = detail::tab10(3);
  if (m.uav.min_battery > 0) {
    cairo_rectangle(cr, a.left, a.py(m.uav.min_battery), a.right - a.left,
                    a.bottom - a.py(m.uav.min_battery));
    c.set_color(red.with_alpha(0.08));
    cairo_fill(cr);
  }
  const double dash[] = {7.0, 4.0};
  cairo_set_dash(cr, dash, 2, 0);
  cairo_move_to(cr, a.left, a.py(m.uav.min_battery));
  cairo_line_to(cr, a.right, a.py(m.uav.min_battery));
  c.set_color(red);
  cairo_set_line_width(cr, 1.6);
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0);
  // Battery.
  for (std::size_t i = 0; i < line.size(); ++i) {
    const double x = a.px(line[i].first), y = a.py(line[i].second);
    if (i == 0)
      cairo_move_to(cr, x, y);
    else
      cairo_line_to(cr, x, y);
  }
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  c.set_color(detail::tab10(0));
  cairo_set_line_width(cr, 2.2);
  cairo_stroke(cr);
  for (const auto& q : recharges) {
    cairo_arc(cr, a.px(q.first), a.py(q.second), 5.0 * s, 0, 2 * M_PI);
    c.set_color({0.18, 0.65, 0.25, 1});
    cairo_fill_preserve(cr);
    c.set_color({0.05, 0.05, 0.05, 1});
    cairo_set_line_width(cr, 1.0);
    cairo_stroke(cr);
  }
  auto tri = [&](std::pair<double, double> q, bool up) {
    const double x = a.px(q.first), y = a.py(q.second), r = 6.0 * s, d = up ? -1.0 : 1.0;
    cairo_move_to(cr, x, y + d * r);
    cairo_line_to(cr, x - 0.9 * r, y - d * 0.6 * r);
    cairo_line_to(cr, x + 0.9 * r, y - d * 0.6 * r);
    cairo_close_path(cr);
    c.set_color({1, 1, 1, 1});
    cairo_fill_preserve(cr);
    c.set_color({0.05, 0.05, 0.05, 1});
    cairo_set_line_width(cr, 1.2);
    cairo_stroke(cr);
  };
  if (takeoff) tri(*takeoff, true);
  if (land) tri(*land, false);
  cairo_restore(cr);

  std::vector<LegendEntry> e{
      {traj ? "battery along the trajectory" : "battery on arrival (coarse estimate)",
       detail::tab10(0), LegendKind::line},
      {"recharge (arrival battery)", {0.18, 0.65, 0.25, 1}, LegendKind::marker},
      {fmt("min battery %.2f", m.uav.min_battery), red, LegendKind::dashed_line}};
  detail::draw_legend(c, e, a.right - 10 * s, a.bottom - 10 * s - 4.0 * 1.55 * 13.0 * s, 1.0,
                      13.0 * s);
  std::string title = o.title;
  if (title.empty()) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "%s — battery (%d recharge%s, min %.0f%%)", m.name.c_str(),
                  plan.summary.recharges, plan.summary.recharges == 1 ? "" : "s",
                  100.0 * plan.summary.min_battery);
    title = buf;
  }
  detail::draw_title(c, title, 28.0 * s, 18.0 * s);
  c.write_png(png);
}

// ------------------------------------------------------------------------------ coverage map --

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
    for (int j = 0; j + 1 < ny; ++j) {
      for (int i = 0; i + 1 < nx; ++i) {
        auto at = [&](int di, int dj) {
          return cov[static_cast<std::size_t>(j + dj) * nx + i + di] != 0;
        };
        const int code =
            (at(0, 0) ? 1 : 0) | (at(1, 0) ? 2 : 0) | (at(1, 1) ? 4 : 0) | (at(0, 1) ? 8 : 0);
        if (code == 0 || code == 15) continue;
        // Edge midpoints: top (0), right (1), bottom (2), left (3).
        const double ex[4] = {X(i + 0.5), X(i + 1), X(i + 0.5), X(i)};
        const double ey[4] = {Y(j), Y(j + 0.5), Y(j + 1), Y(j + 0.5)};
        auto seg = [&](int e0, int e1) {
          cairo_move_to(cr, ex[e0], ey[e0]);
          cairo_line_to(cr, ex[e1], ey[e1]);
        };
        switch (code) {
          case 1:
          case 14:
            seg(3, 0);
            break;
          case 2:
          case 13:
            seg(0, 1);
            break;
          case 3:
          case 12:
            seg(3, 1);
            break;
          case 4:
          case 11:
            seg(1, 2);
            break;
          case 6:
          case 9:
            seg(0, 2);
            break;
          case 7:
          case 8:
            seg(3, 2);
            break;
          case 5:
            seg(3, 0);
            seg(1, 2);
            break;
          case 10:
            seg(0, 1);
            seg(3, 2);
            break;
          default:
            break;
        }
      }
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

// -------------------------------------------------------------------------------- render_all --

std::vector<std::filesystem::path> render_all(const mission::Mission& m, const plan::Plan& plan,
                                              const std::filesystem::path& dir,
                                              const RenderAllOptions& o) {
  std::filesystem::create_directories(dir);
  std::vector<std::filesystem::path> out;
  RenderOptions v = o.view3d;
  v.view = View::overview;
  out.push_back(dir / "3d_overview.png");
  render_mission_3d(m, &plan, v, out.back());
  v.view = View::top;
  out.push_back(dir / "3d_top.png");
  render_mission_3d(m, &plan, v, out.back());
  out.push_back(dir / "policy.png");
  FigureOptions sq = o.figures;
  sq.height_px = std::max(sq.height_px, sq.width_px * 4 / 5);
  render_policy_map(m, plan.policy, plan.route, sq, out.back());
  if (!plan.trajectory.empty() || !plan.route.empty()) {
    out.push_back(dir / "battery.png");
    render_battery(m, plan, o.figures, out.back());
  }
  if (!m.base_stations.empty()) {
    const auto& alts = m.grid.altitudes_m;
    const double alt = o.coverage_altitude_m.value_or(alts.empty() ? 100.0 : alts[alts.size() / 2]);
    out.push_back(dir / "coverage.png");
    render_coverage_map(m, alt, o.figures, out.back());
  }
  if (!o.deltas.empty()) {
    out.push_back(dir / "convergence.png");
    render_convergence(o.deltas, o.convergence_episode, o.figures, out.back());
  }
  return out;
}

}  // namespace uavplan::render
