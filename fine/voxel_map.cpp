#include "fine/voxel_map.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "util/parallel.hpp"

namespace uavplan::fine {

using geometry::FineCell;
using geometry::GridSpec;
using geometry::MacroCell;
using geometry::Move;
using geometry::Voxel;

namespace {

constexpr std::uint8_t bit(Move m) { return static_cast<std::uint8_t>(1U << static_cast<int>(m)); }

}  // namespace

std::size_t FineVoxelMap::free_count() const {
  return static_cast<std::size_t>(std::count(reasons.begin(), reasons.end(), std::uint8_t{0}));
}

Move opposite(Move m) {
  switch (m) {
    case Move::U:
      return Move::D;
    case Move::D:
      return Move::U;
    case Move::L:
      return Move::R;
    case Move::R:
      return Move::L;
    case Move::A:
      return Move::W;
    case Move::W:
      return Move::A;
  }
  return m;
}

FineVoxelMap build_voxel_map(const FreeSpace& space, const MacroCell& cell) {
  const GridSpec& g = space.grid();
  if (!geometry::contains(g, cell)) {
    throw std::invalid_argument("build_voxel_map: macro cell [" + std::to_string(cell.row) + ", " +
                                std::to_string(cell.col) + "] is outside the grid");
  }
  FineVoxelMap map;
  map.grid = g;
  map.cell = cell;
  const std::size_t n = g.voxels_per_macro();
  map.reasons.assign(n, 0);
  map.moves.assign(n, 0);
  map.ground.assign(static_cast<std::size_t>(g.fine_rows) * g.fine_cols, 0);

  // 1. The SPEC no-fly rule at every voxel centre.
  for (std::size_t i = 0; i < n; ++i) {
    const Voxel v = geometry::voxel_from_index(g, i);
    map.reasons[i] = space.point_reasons(geometry::voxel_center_W(g, cell, v));
  }
  // 2. Moves inside the cell: each undirected edge (R, D, A) checked once, both directions set.
  //    segment_free() samples both ends, so a free segment implies two free voxels.
  for (std::size_t i = 0; i < n; ++i) {
    if (map.reasons[i] != 0) continue;
    const Voxel v = geometry::voxel_from_index(g, i);
    const Eigen::Vector3d a = geometry::voxel_center_W(g, cell, v);
    for (Move m : {Move::R, Move::D, Move::A}) {
      const Voxel t = geometry::neighbour(v, m);
      if (!geometry::contains(g, t)) continue;
      const std::size_t j = geometry::voxel_index(g, t);
      if (map.reasons[j] != 0) continue;
      if (space.segment_free(a, geometry::voxel_center_W(g, cell, t))) {
        map.moves[i] |= bit(m);
        map.moves[j] |= bit(opposite(m));
      }
    }
    // 3. Moves across a face into the neighbour cell (its voxel centre is checked as the
    //    segment's end sample).
    for (Move m : {Move::U, Move::D, Move::L, Move::R}) {
      const Voxel t = geometry::neighbour(v, m);
      if (geometry::contains(g, t)) continue;
      const MacroCell nb = geometry::neighbour(cell, m);
      if (!geometry::contains(g, nb)) continue;
      const Voxel t_nb = across(g, v, m);
      if (space.segment_free(a, geometry::voxel_center_W(g, nb, t_nb))) map.moves[i] |= bit(m);
    }
  }
  // 4. Take-off / landing segments of the pad cells: ground → altitude level 0.
  for (int r = 0; r < g.fine_rows; ++r) {
    for (int c = 0; c < g.fine_cols; ++c) {
      if (!geometry::is_pad(g, FineCell{r, c})) continue;
      const Eigen::Vector3d top = geometry::voxel_center_W(g, cell, Voxel{r, c, 0});
      const Eigen::Vector3d ground(top.x(), top.y(), 0.0);
      if (space.segment_free(ground, top)) {
        map.ground[static_cast<std::size_t>(r) * g.fine_cols + c] = 1;
      }
    }
  }
  return map;
}

std::vector<FineVoxelMap> build_voxel_maps(const FreeSpace& space, std::span<const MacroCell> cells,
                                           unsigned threads) {
  for (const MacroCell& c : cells) {
    if (!geometry::contains(space.grid(), c)) {
      throw std::invalid_argument("build_voxel_maps: a macro cell is outside the grid");
    }
  }
  std::vector<FineVoxelMap> out(cells.size());
  // Each map depends only on its cell: any work split gives the same result.
  util::parallel_for(cells.size(), threads,
                     [&](std::size_t i) { out[i] = build_voxel_map(space, cells[i]); });
  return out;
}

std::vector<FineVoxelMap> build_all_voxel_maps(const FreeSpace& space, unsigned threads) {
  const GridSpec& g = space.grid();
  std::vector<MacroCell> cells;
  cells.reserve(g.macro_count());
  for (std::size_t i = 0; i < g.macro_count(); ++i)
    cells.push_back(geometry::macro_from_index(g, i));
  return build_voxel_maps(space, cells, threads);
}

std::vector<Voxel> face_voxels(const GridSpec& g, Move face) {
  std::vector<Voxel> out;
  for (int k = 0; k < g.levels(); ++k) {
    switch (face) {
      case Move::U:
        for (int c = 0; c < g.fine_cols; ++c) out.push_back({0, c, k});
        break;
      case Move::D:
        for (int c = 0; c < g.fine_cols; ++c) out.push_back({g.fine_rows - 1, c, k});
        break;
      case Move::L:
        for (int r = 0; r < g.fine_rows; ++r) out.push_back({r, 0, k});
        break;
      case Move::R:
        for (int r = 0; r < g.fine_rows; ++r) out.push_back({r, g.fine_cols - 1, k});
        break;
      case Move::A:
      case Move::W:
        throw std::invalid_argument("face_voxels: a face is U, D, L or R");
    }
  }
  std::sort(out.begin(), out.end(), [&](const Voxel& a, const Voxel& b) {
    return geometry::voxel_index(g, a) < geometry::voxel_index(g, b);
  });
  return out;
}

Voxel across(const GridSpec& g, const Voxel& v, Move face) {
  if (!geometry::contains(g, v)) throw std::invalid_argument("across: voxel outside the grid");
  switch (face) {
    case Move::U:
      if (v.row == 0) return {g.fine_rows - 1, v.col, v.level};
      break;
    case Move::D:
      if (v.row == g.fine_rows - 1) return {0, v.col, v.level};
      break;
    case Move::L:
      if (v.col == 0) return {v.row, g.fine_cols - 1, v.level};
      break;
    case Move::R:
      if (v.col == g.fine_cols - 1) return {v.row, 0, v.level};
      break;
    case Move::A:
    case Move::W:
      throw std::invalid_argument("across: a face is U, D, L or R");
  }
  throw std::invalid_argument("across: the voxel is not on that face");
}

std::vector<Entrance> entrances(const FineVoxelMap& from, const FineVoxelMap& to, Move face) {
  if (to.cell != geometry::neighbour(from.cell, face) || face == Move::A || face == Move::W) {
    throw std::invalid_argument("entrances: `to` must be the neighbour of `from` across face");
  }
  std::vector<Entrance> out;
  for (const Voxel& v : face_voxels(from.grid, face)) {
    const Voxel t = across(from.grid, v, face);
    if (from.free(v) && from.can_move(v, face) && to.free(t)) out.push_back({v, t});
  }
  return out;
}

std::vector<Voxel> pad_column(const GridSpec& g) {
  std::vector<Voxel> out;
  for (int k = 0; k < g.levels(); ++k) {
    for (int r = 0; r < g.fine_rows; ++r) {
      for (int c = 0; c < g.fine_cols; ++c) {
        if (geometry::is_pad(g, FineCell{r, c})) out.push_back({r, c, k});
      }
    }
  }
  return out;
}

std::string summary(const FineVoxelMap& map) {
  std::size_t by[5] = {0, 0, 0, 0, 0};
  for (std::uint8_t r : map.reasons) {
    for (int b = 0; b < 5; ++b) by[b] += (r >> b) & 1U;
  }
  std::ostringstream os;
  os << "cell [" << map.cell.row << ", " << map.cell.col << "]: " << map.free_count() << "/"
     << map.voxel_count() << " free; blocked by coverage " << by[0] << ", zone " << by[1]
     << ", no-fly cell " << by[2] << ", obstacle " << by[3] << ", outside " << by[4];
  return os.str();
}

}  // namespace uavplan::fine
