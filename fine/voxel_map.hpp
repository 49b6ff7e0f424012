// fine/voxel_map — the fine grid of one macro cell: fine.rows × fine.cols × altitudes voxels
// with SPEC's no-fly rule per voxel centre (coverage by eqs. 1–2, no-fly zones and cells,
// clearance), the reason it is blocked, and which of the six moves U D L R A W from each voxel
// are flyable: a move is allowed when both voxel centres are free and the straight segment
// between them is free (FreeSpace::segment_free), so that every voxel path is a valid trajectory.
// Moves across a face are stored too (segment into the neighbour cell free); whether the voxel
// on the other side is free is in the neighbour's map — see entrances().
// Take-off and landing: the vertical segment from the ground (z = 0) at a pad fine cell's centre
// up to altitude level 0 is checked like any other segment (clearance + coverage + zones +
// no-fly cells); when it is blocked, that pad cannot be used to take off or land (a recharge in
// the air over the pad is still possible).
// Units: metres; indices as in geometry/grid.hpp.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "fine/free_space.hpp"
#include "geometry/grid.hpp"

namespace uavplan::fine {

/// One macro cell's voxel map. Arrays are indexed by geometry::voxel_index().
struct FineVoxelMap {
  geometry::GridSpec grid;
  geometry::MacroCell cell;
  std::vector<std::uint8_t> reasons;  ///< BlockReason bitmask per voxel, 0 = free
  std::vector<std::uint8_t> moves;    ///< bit (1 << int(Move)) set when that move is flyable
  std::vector<std::uint8_t> ground;   ///< per fine cell (row·fine_cols + col): 1 when it is a pad
                                      ///< and the take-off/landing segment is free

  bool free(const geometry::Voxel& v) const { return reasons[geometry::voxel_index(grid, v)] == 0; }
  std::uint8_t reason(const geometry::Voxel& v) const {
    return reasons[geometry::voxel_index(grid, v)];
  }
  /// True when the move from v is flyable (inside the cell, or across a face for an edge voxel).
  bool can_move(const geometry::Voxel& v, geometry::Move m) const {
    return (moves[geometry::voxel_index(grid, v)] >> static_cast<int>(m)) & 1U;
  }
  /// True when f is a pad cell whose ground segment (z = 0 → altitudes_m[0]) is free.
  bool ground_link(const geometry::FineCell& f) const {
    return ground[static_cast<std::size_t>(f.row) * grid.fine_cols + f.col] != 0;
  }
  std::size_t free_count() const;
  std::size_t voxel_count() const { return reasons.size(); }
};

/// Build the map of one macro cell (throws std::invalid_argument for a cell outside the grid).
FineVoxelMap build_voxel_map(const FreeSpace& space, const geometry::MacroCell& cell);

/// Build the maps of many cells on `threads` worker threads (0 = hardware concurrency);
/// out[i] is the map of cells[i], identical to build_voxel_map() whatever the thread count.
std::vector<FineVoxelMap> build_voxel_maps(const FreeSpace& space,
                                           std::span<const geometry::MacroCell> cells,
                                           unsigned threads = 0);
/// Maps of every macro cell of the grid, in macro_index order.
std::vector<FineVoxelMap> build_all_voxel_maps(const FreeSpace& space, unsigned threads = 0);

/// The voxels on the face of a macro cell toward the neighbour `face` (U: row 0, D: last row,
/// L: col 0, R: last col), every altitude level, sorted by voxel_index. A/W throw.
std::vector<geometry::Voxel> face_voxels(const geometry::GridSpec& grid, geometry::Move face);
/// The voxel reached in the neighbour cell when an edge voxel moves across `face`
/// (e.g. R: [fr, fine_cols−1, k] → [fr, 0, k]). Throws std::invalid_argument when v is not on
/// that face or face is A/W.
geometry::Voxel across(const geometry::GridSpec& grid, const geometry::Voxel& v,
                       geometry::Move face);
/// The move that undoes m (U↔D, L↔R, A↔W).
geometry::Move opposite(geometry::Move m);

/// A face crossing usable in both directions: `from` in the first cell, `to` in its neighbour.
struct Entrance {
  geometry::Voxel from;
  geometry::Voxel to;
  friend bool operator==(const Entrance&, const Entrance&) = default;
};
/// Face crossings from `from` toward its neighbour `to` across `face`: both voxels free and the
/// crossing segment free. `to.cell` must be neighbour(from.cell, face) (std::invalid_argument).
std::vector<Entrance> entrances(const FineVoxelMap& from, const FineVoxelMap& to,
                                geometry::Move face);

/// Every voxel of the pad column (all pad fine cells, every level), sorted by voxel_index.
std::vector<geometry::Voxel> pad_column(const geometry::GridSpec& grid);

/// One line for logs: the cell, free voxels and blocked voxels by reason.
std::string summary(const FineVoxelMap& map);

}  // namespace uavplan::fine
