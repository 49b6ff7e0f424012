// The policy map (paper Fig. 2): render_policy_map and policy_map_cell_px.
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

using detail::Canvas;
using detail::Color;
using detail::fig_scale;
using detail::kText;
using detail::LegendEntry;
using detail::LegendKind;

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

}  // namespace uavplan::render
