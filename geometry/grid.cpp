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

Eigen::Vector2d macro_center_W(const GridSpec& g, const MacroCell& c) {
  return {(c.col + 0.5) * g.cell_m, (c.row + 0.5) * g.cell_m};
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
