// The policy map (paper Fig. 2): render_policy_map and policy_map_cell_px.
#include <algorithm>
#include <cmath>
#include <cstdint>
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
  // A large mission's map fits the figure (cells below 2 px; drawn as one raster, no letters).
  const double fit = std::min(avail_w / m.grid.cols, avail_h / m.grid.rows);
  const double cell = mission::large_mission(m) ? fit : std::max(2.0, fit);
  return {left + c.col * cell, top + c.row * cell, cell, cell};
}

namespace {

/// The drawing state of one policy map: canvas, palette, scale and the cell lattice.
struct PolicyMap {
  const mission::Mission& m;
  std::span<const std::string> policy;
  std::span<const plan::RouteStep> route;
  const Palette& p;
  Canvas& c;
  double s, left, top, cell;
  bool large;  ///< mission::large_mission: the raster drawing
  double cx(int col) const { return left + col * cell; }
  double cy(int row) const { return top + row * cell; }  // row 0 at the top, as in Fig. 2
  char letter(int r, int col) const {
    return policy[static_cast<std::size_t>(r)][static_cast<std::size_t>(col)];
  }

  /// Cells filled by kind, then the white borders. Returns whether any cell is impassable: 'X'
  /// in the policy but not in the mission's no_fly_cells (no covered voxel, impassable at the
  /// fine level), shown apart from the paper's red cells.
  bool draw_cells() const {
    if (large) return draw_cells_raster();
    const int rows = m.grid.rows, cols = m.grid.cols;
    bool any_impassable = false;
    for (int r = 0; r < rows; ++r) {
      for (int col = 0; col < cols; ++col) {
        const geometry::MacroCell mc{r, col};
        Rgb8 fill = p.policy_cell;
        if (m.is_power_station(mc)) fill = p.power_station;
        const bool x = !policy.empty() && letter(r, col) == 'X';
        if (x && !m.is_no_fly_cell(mc) && mc != m.destination) {
          fill = p.impassable;
          any_impassable = true;
        }
        if (m.is_no_fly_cell(mc)) fill = p.no_fly;
        if (mc == m.destination) fill = p.destination;
        c.rect(cx(col), cy(r), cell, cell);
        c.fill(Color::of(fill));
      }
    }
    for (int r = 0; r <= rows; ++r) c.line(cx(0), cy(r), cx(cols), cy(r));
    for (int col = 0; col <= cols; ++col) c.line(cx(col), cy(0), cx(col), cy(rows));
    c.stroke(p.paper, std::max(1.0, cell / 30.0));
    return any_impassable;
  }

  /// A large mission's cells: one pixel of an image per cell (scaled into the map box), kinds
  /// from per-cell flags; no borders (they would be wider than the cells).
  bool draw_cells_raster() const {
    const int rows = m.grid.rows, cols = m.grid.cols;
    std::vector<std::uint8_t> kind(m.grid.macro_count(), 0);  // 1 power station, 2 no-fly
    for (const auto& mc : m.power_stations) kind[geometry::macro_index(m.grid, mc)] = 1;
    kind[geometry::macro_index(m.grid, m.start)] = 1;
    for (const auto& mc : m.no_fly_cells) kind[geometry::macro_index(m.grid, mc)] = 2;
    const auto packed = [](const Rgb8& c8) {
      return (static_cast<std::uint32_t>(c8.r) << 16) | (static_cast<std::uint32_t>(c8.g) << 8) |
             c8.b;
    };
    bool any_impassable = false;
    std::vector<std::uint32_t> rgb(kind.size());
    for (int r = 0; r < rows; ++r) {
      for (int col = 0; col < cols; ++col) {
        const std::size_t k = static_cast<std::size_t>(r) * cols + col;
        const geometry::MacroCell mc{r, col};
        Rgb8 fill = kind[k] == 1 ? p.power_station : p.policy_cell;
        if (kind[k] != 2 && mc != m.destination && !policy.empty() && letter(r, col) == 'X') {
          fill = p.impassable;
          any_impassable = true;
        }
        if (kind[k] == 2) fill = p.no_fly;
        if (mc == m.destination) fill = p.destination;
        rgb[k] = packed(fill);
      }
    }
    c.image(rgb, cols, rows, cx(0), cy(0), cols * cell, rows * cell);
    return any_impassable;
  }

  /// The route: its cells outlined, a line through their centres (a large mission: the line).
  void draw_route() const {
    if (route.empty()) return;
    cairo_t* cr = c.cr();
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    if (large) {
      std::vector<detail::Point> centres;
      for (const auto& st : route) {
        centres.push_back({cx(st.cell.col) + 0.5 * cell, cy(st.cell.row) + 0.5 * cell});
      }
      c.polyline(centres);
      c.stroke(p.route, 2.5 * std::max(s, 0.6));
      return;
    }
    for (const auto& st : route) {
      c.rect(cx(st.cell.col) + 1.5, cy(st.cell.row) + 1.5, cell - 3.0, cell - 3.0);
    }
    c.stroke(p.route, std::clamp(cell / 9.0, 2.0, 4.0 * std::max(s, 0.6)));
    std::vector<detail::Point> centres;
    for (const auto& st : route) {
      centres.push_back({cx(st.cell.col) + 0.5 * cell, cy(st.cell.row) + 0.5 * cell});
    }
    c.polyline(centres);
    c.stroke(p.route_line, std::clamp(cell / 14.0, 1.5, 3.0 * std::max(s, 0.6)));
  }

  /// The policy letters; dark on the destination's gold, light elsewhere.
  void draw_letters() const {
    if (policy.empty() || large) return;  // a large mission's cells are too small for letters
    c.font(std::min(0.48 * cell, 22.0 * std::max(s, 0.6)), true);
    for (int r = 0; r < m.grid.rows; ++r) {
      for (int col = 0; col < m.grid.cols; ++col) {
        const bool dark = geometry::MacroCell{r, col} == m.destination;
        c.set_color(dark ? p.text : p.paper);
        c.text(std::string(1, letter(r, col)), cx(col) + 0.5 * cell, cy(r) + 0.5 * cell, 0.5, 0.5);
      }
    }
  }

  /// Recharge stops (a light dot with a green rim in the cell's top-right corner) and the start
  /// (a thick dark frame).
  void draw_stops() const {
    if (large) {
      // Dots on the route line and a frame around the start, of a readable size.
      const double r = 3.0 * std::max(s, 0.6);
      for (const auto& st : route) {
        if (!st.recharge) continue;
        c.circle(cx(st.cell.col) + 0.5 * cell, cy(st.cell.row) + 0.5 * cell, r);
        c.fill_and_stroke(p.paper, p.recharge_edge, 1.0);
      }
      c.rect(cx(m.start.col) + 0.5 * cell - 2 * r, cy(m.start.row) + 0.5 * cell - 2 * r, 4 * r,
             4 * r);
      c.stroke(p.ink, 2.0);
      return;
    }
    for (const auto& st : route) {
      if (!st.recharge) continue;
      c.circle(cx(st.cell.col) + 0.8 * cell, cy(st.cell.row) + 0.2 * cell,
               std::min(0.13 * cell, 6.0 * std::max(s, 0.6)));
      c.fill_and_stroke(p.paper, p.recharge_edge, std::max(1.0, cell / 25.0));
    }
    c.rect(cx(m.start.col) + 1, cy(m.start.row) + 1, cell - 2, cell - 2);
    c.stroke(p.ink, std::clamp(cell / 10.0, 2.0, 4.0 * std::max(s, 0.6)));
  }

  /// Row and column indices with their axis names.
  void draw_indices() const {
    const int rows = m.grid.rows, cols = m.grid.cols;
    int step = rows > 30 || cols > 30 ? 5 : 1;
    if (large) {
      // Labels at least ~50 px apart: a 1-2-5 step of cells.
      for (int k : {1, 2, 5, 10, 20, 50, 100, 200, 500, 1000}) {
        step = k;
        if (k * cell >= 50.0 * s) break;
      }
    }
    c.font(std::clamp(0.38 * cell, 8.0, 14.0 * s));
    c.set_color(p.text);
    for (int col = 0; col < cols; col += step) {
      c.text(std::to_string(col), cx(col) + 0.5 * cell, cy(0) - 6.0 * s, 0.5, 1.0);
    }
    for (int r = 0; r < rows; r += step) {
      c.text(std::to_string(r), cx(0) - 6.0 * s, cy(r) + 0.5 * cell, 1.0, 0.5);
    }
    c.font(13.0 * s);
    c.text("column", cx(0) + 0.5 * cols * cell, cy(0) - 26.0 * s, 0.5, 1.0);
    c.text("row", cx(0) - 34.0 * s, cy(0) + 0.5 * rows * cell, 0.5, 1.0, -M_PI / 2);
  }

  /// The legend column right of the map, and the key to the letters under it.
  void draw_legend(bool any_impassable) const {
    const Color edge = p.legend_edge;
    std::vector<LegendEntry> e{
        {"power station", Color::of(p.power_station), LegendKind::patch, edge},
        {"no-fly cell", Color::of(p.no_fly), LegendKind::patch, edge},
        {"regular cell", Color::of(p.policy_cell), LegendKind::patch, edge},
        {"destination", Color::of(p.destination), LegendKind::patch, edge},
        {"start (framed)", p.paper, LegendKind::patch, p.ink},
    };
    if (any_impassable) {
      e.insert(e.begin() + 2,
               {"no-fly: no coverage /", Color::of(p.impassable), LegendKind::patch, edge});
      // A second line of the same entry: an invisible patch.
      e.insert(e.begin() + 3, {"  impassable (planner)", p.paper.with_alpha(0), LegendKind::patch,
                               p.paper.with_alpha(0)});
    }
    if (!route.empty()) {
      e.push_back({"route", p.route, LegendKind::patch, edge});
      e.push_back({"recharge stop", p.paper, LegendKind::marker, p.recharge_edge});
    }
    const double lx = cx(m.grid.cols) + 18.0 * s;
    const double lh = detail::draw_legend(c, e, lx, top, 0.0, 13.0 * s);
    c.font(12.0 * s);
    c.set_color(p.text);
    double ty = top + lh + 20.0 * s;
    if (large) {
      // Say what was left out, and why.
      const std::string size = std::to_string(m.grid.rows) + " x " + std::to_string(m.grid.cols);
      for (const std::string& line :
           {size + " cells, one pixel", std::string("each (scaled): letters,"),
            std::string("cell borders omitted")}) {
        c.text(line, lx, ty, 0.0, 0.5);
        ty += 18.0 * s;
      }
      return;
    }
    for (const char* line : {"letters: learned action", "U row−1   D row+1", "L col−1   R col+1",
                             "X no-fly   * destination"}) {
      c.text(line, lx, ty, 0.0, 0.5);
      ty += 18.0 * s;
    }
  }
};

void check_policy_map_input(const mission::Mission& m, std::span<const std::string> policy,
                            std::span<const plan::RouteStep> route) {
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
}

}  // namespace

void render_policy_map(const mission::Mission& m, std::span<const std::string> policy,
                       std::span<const plan::RouteStep> route, const FigureOptions& o,
                       const std::filesystem::path& png) {
  detail::check_size(o.width_px, o.height_px, "render_policy_map");
  check_policy_map_input(m, policy, route);
  const double s = fig_scale(o);
  Canvas c(o.width_px, o.height_px);
  c.fill_background(o.palette.paper);
  const PixelBox b00 = policy_map_cell_px(m, o, {0, 0});
  const PolicyMap map{m, policy, route, o.palette, c,
                      s, b00.x,  b00.y, b00.w,     mission::large_mission(m)};
  const bool any_impassable = map.draw_cells();
  map.draw_route();
  map.draw_letters();
  map.draw_stops();
  map.draw_indices();
  detail::draw_title(
      c, o.title.empty() ? m.name + " — coarse policy and route (cf. paper Fig. 2)" : o.title,
      22.0 * s, 18.0 * s);
  map.draw_legend(any_impassable);
  c.write_png(png);
}

}  // namespace uavplan::render
