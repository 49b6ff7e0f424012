// The battery along the trajectory (or the coarse route): render_battery.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "render/detail/canvas.hpp"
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
using detail::standard_axes;

namespace {

/// The battery line: (x, battery) with recharges as vertical jumps (after recharge_s on a
/// trajectory), the recharge stops (arrival battery) and the take-off / landing points.
struct BatteryLine {
  std::vector<std::pair<double, double>> line, recharges;
  std::optional<std::pair<double, double>> takeoff, land;
};

BatteryLine battery_line(const mission::Mission& m, const plan::Plan& plan) {
  BatteryLine b;
  if (!plan.trajectory.empty()) {
    for (const auto& w : plan.trajectory) {
      const double t = w.t_s / 60.0;
      b.line.emplace_back(t, w.battery);
      if (w.event == plan::WaypointEvent::recharge) {
        b.recharges.emplace_back(t, w.battery);
        b.line.emplace_back(t + m.uav.recharge_s / 60.0, 1.0);
      }
      if (w.event == plan::WaypointEvent::takeoff) b.takeoff = std::make_pair(t, w.battery);
      if (w.event == plan::WaypointEvent::land) b.land = std::make_pair(t, w.battery);
    }
  } else {
    for (std::size_t i = 0; i < plan.route.size(); ++i) {
      const auto x = static_cast<double>(i);
      b.line.emplace_back(x, plan.route[i].battery);
      if (plan.route[i].recharge) {
        b.recharges.emplace_back(x, plan.route[i].battery);
        b.line.emplace_back(x, 1.0);
      }
    }
  }
  return b;
}

}  // namespace

void render_battery(const mission::Mission& m, const plan::Plan& plan, const FigureOptions& o,
                    const std::filesystem::path& png) {
  detail::check_size(o.width_px, o.height_px, "render_battery");
  if (plan.trajectory.empty() && plan.route.empty()) {
    throw std::invalid_argument("render_battery: the plan has neither trajectory nor route");
  }
  const Palette& p = o.palette;
  const double s = fig_scale(o);
  Canvas c(o.width_px, o.height_px);
  c.fill_background(p.paper);
  Axes a = standard_axes(o);
  const bool traj = !plan.trajectory.empty();
  const BatteryLine b = battery_line(m, plan);
  double xmax = 0;
  for (const auto& q : b.line) xmax = std::max(xmax, q.first);
  if (xmax <= 0) xmax = 1;
  a.xmin = -0.012 * xmax;  // room for the take-off glyph at t = 0
  a.xmax = xmax * 1.02;
  a.ymin = -0.02;
  a.ymax = 1.05;
  a.decorate(c, traj ? "time (min)" : "macro step", "battery (fraction of full)",
             detail::nice_ticks(0, xmax, 8), {0, 0.2, 0.4, 0.6, 0.8, 1.0});
  cairo_t* cr = c.cr();
  cairo_save(cr);
  a.clip(c);
  // min_battery line and the forbidden band below it.
  const Color red = detail::tab10(3);
  if (m.uav.min_battery > 0) {
    c.rect(a.left, a.py(m.uav.min_battery), a.right - a.left, a.bottom - a.py(m.uav.min_battery));
    c.fill(red.with_alpha(0.08));
  }
  c.dash(7.0, 4.0);
  c.line(a.left, a.py(m.uav.min_battery), a.right, a.py(m.uav.min_battery));
  c.stroke(red, 1.6);
  c.solid();
  // Battery.
  std::vector<detail::Point> pts;
  for (const auto& q : b.line) pts.push_back({a.px(q.first), a.py(q.second)});
  c.polyline(pts);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  c.stroke(detail::tab10(0), 2.2);
  for (const auto& q : b.recharges) {
    c.circle(a.px(q.first), a.py(q.second), 5.0 * s);
    c.fill_and_stroke(p.recharge, p.ink, 1.0);
  }
  // Take-off (pointing up) and landing (pointing down): light triangles at their points.
  auto tri = [&](std::pair<double, double> q, bool up) {
    const double x = a.px(q.first), y = a.py(q.second), r = 6.0 * s, d = up ? -1.0 : 1.0;
    c.polygon({{x, y + d * r}, {x - 0.9 * r, y - d * 0.6 * r}, {x + 0.9 * r, y - d * 0.6 * r}});
    c.fill_and_stroke(p.paper, p.ink, 1.2);
  };
  if (b.takeoff) tri(*b.takeoff, true);
  if (b.land) tri(*b.land, false);
  cairo_restore(cr);

  std::vector<LegendEntry> e{
      {traj ? "battery along the trajectory" : "battery on arrival (coarse estimate)",
       detail::tab10(0), LegendKind::line},
      {"recharge (arrival battery)", p.recharge, LegendKind::marker},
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

}  // namespace uavplan::render
