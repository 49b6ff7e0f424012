// planner/lazy_world — the fine level on demand: a macro cell's voxel map and hub
// fields are built only when the coarse search needs one of its moves, and kept in a bounded
// least-recently-used cache; the coarse map starts as admissible lower bounds that need no voxel
// map (LazyMacroCosts::bounds_map, proof there) and each move gets its true price
// (macro_move_cost, the eager planner's very function) when the lazy exact search
// (coarse/lazy_exact.hpp) pops it. The planning cost then grows with the part of the map the
// search touches — a corridor around the route — instead of the area.
// Units: energy in full batteries, time in seconds, metres, world frame.
#pragma once

#include <cstddef>
#include <cstdint>
#include <list>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "coarse/lazy_exact.hpp"
#include "coarse/macro_map.hpp"
#include "fine/free_space.hpp"
#include "fine/voxel_map.hpp"
#include "geometry/grid.hpp"
#include "mission/mission.hpp"
#include "planner/macro_costs.hpp"
#include "planner/planner.hpp"

namespace uavplan::planner {

/// One macro cell as the fine level knows it.
struct BuiltCell {
  fine::FineVoxelMap map;
  CellFields fields;
  /// Heap bytes held (vectors' capacities), for the cache's report.
  std::size_t bytes() const;
};

/// Voxel maps and hub fields of macro cells, built when first asked for. At most
/// `capacity_cells` stay cached (least recently used evicted first); an evicted cell asked for
/// again is rebuilt — identically, building is deterministic — and counted as a rebuild.
class LazyFineWorld {
 public:
  /// `airborne`: the UAV is in the air (no take-off anywhere, as compute_fields). Keeps
  /// references to `m` and `space`. Throws std::invalid_argument for capacity_cells = 0.
  LazyFineWorld(const mission::Mission& m, const fine::FreeSpace& space, bool airborne,
                std::size_t capacity_cells);

  /// A mid-air start in `cell`: its entry (find_air_entry on the cell's map), from which the
  /// cell's fields are then computed; std::nullopt when there is none.
  std::optional<AirEntry> set_air(const AirborneStart& air, const geometry::MacroCell& cell);
  const std::optional<AirEntry>& air() const { return air_; }

  /// The cell's map and fields (built now if not cached). The pointer stays valid after later
  /// calls evict the cell.
  std::shared_ptr<const BuiltCell> get(const geometry::MacroCell& c);

  /// A sparse FineWorld (FineWorld::slot) holding these cells, for RouteRefiner.
  FineWorld route_world(const std::vector<geometry::MacroCell>& cells);

  const LazyFineStats& stats() const { return stats_; }
  LazyFineStats& stats() { return stats_; }
  const fine::FreeSpace& space() const { return space_; }
  bool airborne() const { return airborne_; }
  /// Wall time spent building cells so far.
  double build_s() const { return build_s_; }

 private:
  void insert(std::size_t index, std::shared_ptr<const BuiltCell> cell);

  const mission::Mission& m_;
  const fine::FreeSpace& space_;
  bool airborne_;
  std::optional<AirEntry> air_;
  std::size_t capacity_;
  struct Slot {
    std::shared_ptr<const BuiltCell> cell;
    std::list<std::size_t>::iterator lru;
  };
  std::unordered_map<std::size_t, Slot> cache_;  // by macro_index; never iterated for output
  std::list<std::size_t> lru_;                   // most recently used first
  std::vector<std::uint8_t> ever_built_;
  std::size_t bytes_{0};
  LazyFineStats stats_;
  double build_s_{0.0};
};

/// The coarse map's true values from a LazyFineWorld, move by move (coarse::LazyMoves).
class LazyMacroCosts final : public coarse::LazyMoves {
 public:
  LazyMacroCosts(LazyFineWorld& world, const mission::Mission& m);

  /// The lower-bound map: the mission's kinds (mission_kinds_map), every in-grid move open with
  /// a bound on its energy and time that no voxel map can undercut (proof in the .cpp). Probes
  /// the pad column of every cell (a few voxel centres each) on `threads` threads.
  coarse::MacroMap bounds_map(unsigned threads);

  /// Gives cell c its true kind in `map` (fine_verdict; builds the cell), once.
  void resolve(coarse::MacroMap& map, const geometry::MacroCell& c);
  bool resolved(const geometry::MacroCell& c) const;

  bool evaluated(coarse::Cell from, coarse::Move m) const override;
  void evaluate(coarse::MacroMap& map, coarse::Cell from, coarse::Move m) override;

  /// Notes of the cells resolved so far (made no-fly, power stations unusable), then cleared.
  std::vector<std::string> take_notes();
  std::int64_t moves_evaluated() const { return moves_evaluated_; }

 private:
  LazyFineWorld& world_;
  const mission::Mission& m_;
  std::vector<std::uint8_t> evaluated_;  // per (macro_index, move)
  std::vector<std::uint8_t> resolved_;   // per macro_index
  std::vector<std::string> notes_;
  std::int64_t moves_evaluated_{0};
};

}  // namespace uavplan::planner
