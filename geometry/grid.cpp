#include "geometry/grid.hpp"

#include <cmath>

namespace uavplan::geometry {

char to_letter(Move m) {
  switch (m) {
    case Move::U:
      return 'U';
    case Move::D:
      return 'D';
    case Move::L:
      return 'L';
    case Move::R:
      return 'R';
    case Move::A:
      return 'A';
    case Move::W:
      return 'W';
  }
  return '?';
}

std::optional<Move> move_from_letter(char letter) {
  switch (letter) {
    case 'U':
      return Move::U;
    case 'D':
      return Move::D;
    case 'L':
      return Move::L;
    case 'R':
      return Move::R;
    case 'A':
      return Move::A;
    case 'W':
      return Move::W;
    default:
      return std::nullopt;
  }
}

std::string to_string(const MacroCell& c) {
  // Appending (not "[" + to_string(...)) sidesteps a GCC 12 -Wrestrict false positive.
  std::string s("[");
  s += std::to_string(c.row);
  s += ", ";
  s += std::to_string(c.col);
  s += "]";
  return s;
}

bool contains(const GridSpec& g, const MacroCell& c) {
  return c.row >= 0 && c.row < g.rows && c.col >= 0 && c.col < g.cols;
}

bool contains(const GridSpec& g, const Voxel& v) {
  return v.row >= 0 && v.row < g.fine_rows && v.col >= 0 && v.col < g.fine_cols && v.level >= 0 &&
         v.level < g.levels();
}

MacroCell neighbour(const MacroCell& c, Move m) {
  switch (m) {
    case Move::U:
      return {c.row - 1, c.col};
    case Move::D:
      return {c.row + 1, c.col};
    case Move::L:
      return {c.row, c.col - 1};
    case Move::R:
      return {c.row, c.col + 1};
    case Move::A:
    case Move::W:
      return c;
  }
  return c;
}

Eigen::Vector2d macro_origin_W(const GridSpec& g, const MacroCell& c) {
  return {c.col * g.cell_m, c.row * g.cell_m};
}

Eigen::Vector2d macro_center_W(const GridSpec& g, const MacroCell& c) {
  return {(c.col + 0.5) * g.cell_m, (c.row + 0.5) * g.cell_m};
}

MacroCell macro_cell_of(const GridSpec& g, const Eigen::Vector2d& p_W) {
  return {static_cast<int>(std::floor(p_W.y() / g.cell_m)),
          static_cast<int>(std::floor(p_W.x() / g.cell_m))};
}

std::optional<MacroCell> macro_cell_of_checked(const GridSpec& g, const Eigen::Vector2d& p_W) {
  if (!std::isfinite(p_W.x()) || !std::isfinite(p_W.y())) return std::nullopt;
  if (p_W.x() < 0.0 || p_W.y() < 0.0 || p_W.x() >= g.width_m() || p_W.y() >= g.height_m()) {
    return std::nullopt;
  }
  MacroCell c = macro_cell_of(g, p_W);
  if (!contains(g, c)) return std::nullopt;  // rounding at the far edge
  return c;
}

Eigen::Vector3d voxel_center_M(const GridSpec& g, const Voxel& v) {
  return {(v.col + 0.5) * g.fine_cell_x_m(), (v.row + 0.5) * g.fine_cell_y_m(),
          g.altitudes_m[static_cast<std::size_t>(v.level)]};
}

Eigen::Vector3d voxel_center_W(const GridSpec& g, const MacroCell& m, const Voxel& v) {
  const Eigen::Vector2d o = macro_origin_W(g, m);
  return voxel_center_M(g, v) + Eigen::Vector3d(o.x(), o.y(), 0.0);
}

FineCell fine_cell_of_M(const GridSpec& g, const Eigen::Vector2d& p_M) {
  return {static_cast<int>(std::floor(p_M.y() / g.fine_cell_y_m())),
          static_cast<int>(std::floor(p_M.x() / g.fine_cell_x_m()))};
}

std::optional<FineCell> fine_cell_of_M_checked(const GridSpec& g, const Eigen::Vector2d& p_M) {
  if (!std::isfinite(p_M.x()) || !std::isfinite(p_M.y())) return std::nullopt;
  const FineCell f = fine_cell_of_M(g, p_M);
  if (f.row < 0 || f.row >= g.fine_rows || f.col < 0 || f.col >= g.fine_cols) return std::nullopt;
  return f;
}

FineCell pad_cell(const GridSpec& g) { return {g.fine_rows / 2, g.fine_cols / 2}; }

bool is_pad(const GridSpec& g, const FineCell& f) {
  const auto on_axis = [](int i, int n) {
    return n % 2 == 1 ? i == n / 2 : (i == n / 2 || i == n / 2 - 1);
  };
  return on_axis(f.row, g.fine_rows) && on_axis(f.col, g.fine_cols);
}

}  // namespace uavplan::geometry
