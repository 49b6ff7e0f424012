// geometry/grid — the two grids of the hierarchy and the conversions between discrete indices
// and metric points.
//
// Macro cell [r, c] covers x ∈ [c·cell_m, (c+1)·cell_m), y ∈ [r·cell_m, (r+1)·cell_m) (SPEC
// "Conventions"); inside it a fine grid of fine_rows × fine_cols cells × altitudes. Discrete and
// metric coordinates are different types, converted only through the named functions below: a
// fast one that assumes valid input and a `_checked` twin that returns std::nullopt instead.
// Frames: p_W world (corner of the area at the origin), p_M local to one macro cell (its
// south-west corner at the origin).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace uavplan::geometry {

/// A macro cell of the coarse grid: 0-based row (north, +y) and column (east, +x).
struct MacroCell {
  int row{0};
  int col{0};
  friend bool operator==(const MacroCell&, const MacroCell&) = default;
  friend auto operator<=>(const MacroCell&, const MacroCell&) = default;
};

/// A fine cell inside one macro cell (0-based row/col of the fine grid).
struct FineCell {
  int row{0};
  int col{0};
  friend bool operator==(const FineCell&, const FineCell&) = default;
  friend auto operator<=>(const FineCell&, const FineCell&) = default;
};

/// A fine voxel inside one macro cell: fine cell plus altitude level (index into altitudes_m).
struct Voxel {
  int row{0};
  int col{0};
  int level{0};
  friend bool operator==(const Voxel&, const Voxel&) = default;
  friend auto operator<=>(const Voxel&, const Voxel&) = default;
};

/// The paper's moves U D L R (row −1 / +1, col −1 / +1) plus the fine level's A (ascend one
/// altitude level) and W (descend one level).
enum class Move { U, D, L, R, A, W };

/// The SPEC letter of a move.
char to_letter(Move m);
/// The move of a SPEC letter; std::nullopt for anything else.
std::optional<Move> move_from_letter(char letter);

/// Both grids' dimensions (SPEC mission `grid`).
struct GridSpec {
  int rows{20};
  int cols{20};
  double cell_m{800.0};
  int fine_rows{20};
  int fine_cols{20};
  std::vector<double> altitudes_m{40.0, 60.0, 80.0, 100.0, 120.0};

  int levels() const { return static_cast<int>(altitudes_m.size()); }
  double fine_cell_x_m() const { return cell_m / fine_cols; }  ///< east-west size of a fine cell
  double fine_cell_y_m() const { return cell_m / fine_rows; }  ///< north-south size
  double width_m() const { return cols * cell_m; }
  double height_m() const { return rows * cell_m; }
  std::size_t macro_count() const { return static_cast<std::size_t>(rows) * cols; }
  std::size_t voxels_per_macro() const {
    return static_cast<std::size_t>(fine_rows) * fine_cols * altitudes_m.size();
  }
};

/// "[row, col]", as SPEC writes cells and every message of the project prints them.
std::string to_string(const MacroCell& c);

// The small queries below are inline: the fine level calls them per voxel and per segment
// sample, millions of times a plan.
inline bool contains(const GridSpec& g, const MacroCell& c) {
  return c.row >= 0 && c.row < g.rows && c.col >= 0 && c.col < g.cols;
}
inline bool contains(const GridSpec& g, const Voxel& v) {
  return v.row >= 0 && v.row < g.fine_rows && v.col >= 0 && v.col < g.fine_cols && v.level >= 0 &&
         v.level < g.levels();
}

/// Row-major index of a macro cell, r·cols + c.
inline std::size_t macro_index(const GridSpec& g, const MacroCell& c) {
  return static_cast<std::size_t>(c.row) * g.cols + c.col;
}
inline MacroCell macro_from_index(const GridSpec& g, std::size_t i) {
  return {static_cast<int>(i / g.cols), static_cast<int>(i % g.cols)};
}
/// Index of a voxel within its macro cell: (level·fine_rows + row)·fine_cols + col.
inline std::size_t voxel_index(const GridSpec& g, const Voxel& v) {
  return (static_cast<std::size_t>(v.level) * g.fine_rows + v.row) * g.fine_cols + v.col;
}
inline Voxel voxel_from_index(const GridSpec& g, std::size_t i) {
  const std::size_t per_level = static_cast<std::size_t>(g.fine_rows) * g.fine_cols;
  const auto level = static_cast<int>(i / per_level);
  const std::size_t rest = i % per_level;
  return {static_cast<int>(rest / g.fine_cols), static_cast<int>(rest % g.fine_cols), level};
}

/// The neighbour of a macro cell one move away (A/W leave it unchanged); may be off-grid.
MacroCell neighbour(const MacroCell& c, Move m);
/// The voxel one move away in the same macro cell's index space (U/D: row ∓1, L/R: col ∓1,
/// A/W: level ±1); may lie outside the cell's range (check with contains()).
/// A template only so that a braced call such as neighbour({3, 3}, m) still means the macro cell
/// (a braced list cannot deduce V); called with a Voxel it is an ordinary function.
template <std::same_as<Voxel> V>
Voxel neighbour(const V& v, Move m) {
  switch (m) {
    case Move::U:
      return {v.row - 1, v.col, v.level};
    case Move::D:
      return {v.row + 1, v.col, v.level};
    case Move::L:
      return {v.row, v.col - 1, v.level};
    case Move::R:
      return {v.row, v.col + 1, v.level};
    case Move::A:
      return {v.row, v.col, v.level + 1};
    case Move::W:
      return {v.row, v.col, v.level - 1};
  }
  return v;
}

/// World-frame corner (x, y) of a macro cell's south-west (min) corner.
inline Eigen::Vector2d macro_origin_W(const GridSpec& g, const MacroCell& c) {
  return {c.col * g.cell_m, c.row * g.cell_m};
}
/// World-frame centre of a macro cell, ((c+½)·cell_m, (r+½)·cell_m).
Eigen::Vector2d macro_center_W(const GridSpec& g, const MacroCell& c);
/// The macro cell holding p_W (fast: no range check, floor of the coordinates).
inline MacroCell macro_cell_of(const GridSpec& g, const Eigen::Vector2d& p_W) {
  return {static_cast<int>(std::floor(p_W.y() / g.cell_m)),
          static_cast<int>(std::floor(p_W.x() / g.cell_m))};
}
/// The macro cell holding p_W, or std::nullopt outside the area.
inline std::optional<MacroCell> macro_cell_of_checked(const GridSpec& g,
                                                      const Eigen::Vector2d& p_W) {
  if (!std::isfinite(p_W.x()) || !std::isfinite(p_W.y())) return std::nullopt;
  if (p_W.x() < 0.0 || p_W.y() < 0.0 || p_W.x() >= g.width_m() || p_W.y() >= g.height_m()) {
    return std::nullopt;
  }
  MacroCell c = macro_cell_of(g, p_W);
  if (!contains(g, c)) return std::nullopt;  // rounding at the far edge
  return c;
}

/// World-frame centre of a fine voxel of a macro cell (its fine cell's centre at
/// altitude_m[level]).
/// Centre of a voxel in its macro cell's local frame.
inline Eigen::Vector3d voxel_center_M(const GridSpec& g, const Voxel& v) {
  return {(v.col + 0.5) * g.fine_cell_x_m(), (v.row + 0.5) * g.fine_cell_y_m(),
          g.altitudes_m[static_cast<std::size_t>(v.level)]};
}
inline Eigen::Vector3d voxel_center_W(const GridSpec& g, const MacroCell& m, const Voxel& v) {
  const Eigen::Vector2d o = macro_origin_W(g, m);
  return voxel_center_M(g, v) + Eigen::Vector3d(o.x(), o.y(), 0.0);
}
/// The fine cell holding a point given in a macro cell's local frame (fast, unchecked).
FineCell fine_cell_of_M(const GridSpec& g, const Eigen::Vector2d& p_M);
std::optional<FineCell> fine_cell_of_M_checked(const GridSpec& g, const Eigen::Vector2d& p_M);

/// The pad of a macro cell (SPEC): the fine cell holding its centre. With an even fine count
/// four fine cells meet there; this returns the one with the larger row and column (the centre
/// lies on its south-west corner), and is_pad() accepts all of them.
FineCell pad_cell(const GridSpec& g);
/// True when the fine cell holds (or, with even counts, touches) the macro cell's centre.
bool is_pad(const GridSpec& g, const FineCell& f);

}  // namespace uavplan::geometry

template <>
struct std::hash<uavplan::geometry::MacroCell> {
  std::size_t operator()(const uavplan::geometry::MacroCell& c) const noexcept {
    return std::hash<long long>{}((static_cast<long long>(c.row) << 32) ^ c.col);
  }
};
template <>
struct std::hash<uavplan::geometry::Voxel> {
  std::size_t operator()(const uavplan::geometry::Voxel& v) const noexcept {
    return std::hash<long long>{}((static_cast<long long>(v.row) << 40) ^
                                  (static_cast<long long>(v.col) << 20) ^ v.level);
  }
};
