#include "planner/lazy_world.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "mission/uav_model.hpp"
#include "planner/coarse_adapter.hpp"
#include "util/parallel.hpp"

namespace uavplan::planner {

using geometry::GridSpec;
using geometry::MacroCell;
using geometry::Move;
using geometry::Voxel;

namespace {

template <class T>
std::size_t vec_bytes(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}

std::size_t face_bytes(const FaceField& f) {
  std::size_t b = 0;
  for (std::size_t k = 0; k < 4; ++k) b += vec_bytes(f.energy[k]) + vec_bytes(f.time_s[k]);
  return b;
}

// A horizontal box (world frame) where a cell's hub — the end of every macro move into it and
// the start of every move out of it — can lie.
struct HubBox {
  double x0, x1, y0, y1;
};

// L1 distance between two boxes (0 when they overlap in both axes).
double l1_gap(const HubBox& a, const HubBox& b) {
  const double gx = std::max({0.0, b.x0 - a.x1, a.x0 - b.x1});
  const double gy = std::max({0.0, b.y0 - a.y1, a.y0 - b.y1});
  return gx + gy;
}

// The box of the fine-cell centres of `cell` for which `take` holds.
template <class Pred>
HubBox box_of(const GridSpec& g, const MacroCell& cell, Pred take) {
  HubBox b{1e300, -1e300, 1e300, -1e300};
  for (int r = 0; r < g.fine_rows; ++r) {
    for (int c = 0; c < g.fine_cols; ++c) {
      if (!take(geometry::FineCell{r, c})) continue;
      const Eigen::Vector3d p = geometry::voxel_center_W(g, cell, Voxel{r, c, 0});
      b.x0 = std::min(b.x0, p.x());
      b.x1 = std::max(b.x1, p.x());
      b.y0 = std::min(b.y0, p.y());
      b.y1 = std::max(b.y1, p.y());
    }
  }
  return b;
}

// A fine cell and its distance from the macro cell's centre in fine cells (hub_voxels' measure).
struct RingCell {
  double d;
  int row, col;
};

// Inclusive fine-cell range of a hub; row1 < 0 = none found.
struct FineRange {
  int row0{0}, row1{-1}, col0{0}, col1{-1};
};

constexpr double kNoDistance = 1e300;

// Every fine cell, nearest to the centre first (ties in row-major order), with hub_voxels' own
// distance expression so that the nearest set is the same.
std::vector<RingCell> cells_by_distance_from_centre(const GridSpec& g) {
  const double cx = g.fine_cols / 2.0, cy = g.fine_rows / 2.0;
  std::vector<RingCell> out;
  out.reserve(static_cast<std::size_t>(g.fine_rows) * g.fine_cols);
  for (int r = 0; r < g.fine_rows; ++r) {
    for (int c = 0; c < g.fine_cols; ++c)
      out.push_back({std::hypot(c + 0.5 - cx, r + 0.5 - cy), r, c});
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const RingCell& a, const RingCell& b) { return a.d < b.d; });
  return out;
}

}  // namespace

std::size_t BuiltCell::bytes() const {
  return sizeof(BuiltCell) + vec_bytes(map.reasons) + vec_bytes(map.moves) + vec_bytes(map.ground) +
         vec_bytes(map.grid.altitudes_m) + vec_bytes(fields.hub) + vec_bytes(fields.pad_free) +
         face_bytes(fields.from_hub) + face_bytes(fields.to_hub);
}

// ---------------------------------------------------------------------------------------------
// LazyFineWorld

LazyFineWorld::LazyFineWorld(const mission::Mission& m, const fine::FreeSpace& space, bool airborne,
                             std::size_t capacity_cells)
    : m_(m), space_(space), airborne_(airborne), capacity_(capacity_cells) {
  if (capacity_cells == 0)
    throw std::invalid_argument("planner::LazyFineWorld: the cache must hold at least one cell");
  ever_built_.assign(m.grid.macro_count(), 0);
  stats_.used = true;
  stats_.cache_capacity_cells = capacity_cells;
}

std::optional<AirEntry> LazyFineWorld::set_air(const AirborneStart& air, const MacroCell& cell) {
  const auto t0 = std::chrono::steady_clock::now();
  auto b = std::make_shared<BuiltCell>();
  b->map = fine::build_voxel_map(space_, cell);
  air_ = find_air_entry(b->map, space_, air, m_.uav);
  if (!air_) return std::nullopt;
  b->fields = compute_fields(b->map, m_, airborne_, air_);
  ++stats_.cells_built;
  ever_built_[geometry::macro_index(m_.grid, cell)] = 1;
  build_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  insert(geometry::macro_index(m_.grid, cell), std::move(b));
  return air_;
}

std::shared_ptr<const BuiltCell> LazyFineWorld::get(const MacroCell& c) {
  const std::size_t i = geometry::macro_index(m_.grid, c);
  if (auto it = cache_.find(i); it != cache_.end()) {
    lru_.splice(lru_.begin(), lru_, it->second.lru);
    return it->second.cell;
  }
  const auto t0 = std::chrono::steady_clock::now();
  auto b = std::make_shared<BuiltCell>();
  b->map = fine::build_voxel_map(space_, c);
  const bool here = air_ && air_->cell == c;
  b->fields = compute_fields(b->map, m_, airborne_, here ? air_ : std::nullopt);
  ++stats_.cells_built;
  if (ever_built_[i] != 0) ++stats_.cells_rebuilt;
  ever_built_[i] = 1;
  build_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::shared_ptr<const BuiltCell> out = b;
  insert(i, std::move(b));
  return out;
}

void LazyFineWorld::insert(std::size_t index, std::shared_ptr<const BuiltCell> cell) {
  bytes_ += cell->bytes();
  lru_.push_front(index);
  cache_[index] = Slot{std::move(cell), lru_.begin()};
  while (cache_.size() > capacity_) {
    const std::size_t victim = lru_.back();
    lru_.pop_back();
    const auto it = cache_.find(victim);
    bytes_ -= it->second.cell->bytes();
    cache_.erase(it);
  }
  stats_.cache_peak_cells = std::max(stats_.cache_peak_cells, cache_.size());
  stats_.cache_peak_bytes = std::max(stats_.cache_peak_bytes, bytes_);
}

FineWorld LazyFineWorld::route_world(const std::vector<MacroCell>& cells) {
  FineWorld fw;
  fw.grid = m_.grid;
  fw.air = air_;
  fw.slot.assign(m_.grid.macro_count(), -1);
  for (const MacroCell& c : cells) {
    std::int32_t& s = fw.slot[geometry::macro_index(m_.grid, c)];
    if (s >= 0) continue;
    const std::shared_ptr<const BuiltCell> b = get(c);
    s = static_cast<std::int32_t>(fw.maps.size());
    fw.maps.push_back(b->map);
    fw.fields.push_back(b->fields);
  }
  return fw;
}

// ---------------------------------------------------------------------------------------------
// LazyMacroCosts

LazyMacroCosts::LazyMacroCosts(LazyFineWorld& world, const mission::Mission& m)
    : world_(world), m_(m) {
  evaluated_.assign(m.grid.macro_count() * coarse::kNumMoves, 0);
  resolved_.assign(m.grid.macro_count(), 0);
}

// Why the bounds are lower bounds (what makes coarse::solve_exact_lazy exact):
//  1. A macro move c → n is priced (macro_move_cost) as a fine path from a hub voxel of c to a
//     hub voxel of n: fine moves U D L R (horizontal, axis-aligned) and A W (vertical), plus
//     the crossing segment of an entrance (axis-aligned too). For the start cell the path begins
//     at a take-off pad voxel, for the destination it ends at a landing pad voxel, for a mid-air
//     start's cell it begins at the entry voxel.
//  2. The path's length is at least its horizontal travel, and that is at least the L1 distance
//     between the horizontal positions of its two ends, since every horizontal piece is axis-
//     aligned.
//  3. Those ends lie in boxes known without the voxel map: a cell whose pad column has a free
//     voxel has exactly those voxels as its hub (hub_voxels), and take-off and landing use pad
//     voxels too, so its end lies in the box of the pad fine cells' centres; a cell whose pad
//     column is blocked has as hub the free voxels nearest (horizontally) to the centre, which
//     the same point queries find in order of that distance, so its end lies in their fine
//     cells' box; the start, the destination and a mid-air start's cell keep the pad box or the
//     whole cell (take-off, landing and the entry are not at the hub). Probing the pad column
//     costs levels × pad cells point queries, a blocked one up to levels × fine cells, never a
//     voxel map.
//  4. Time is length / speed, so time ≥ gap / speed. Energy of the path is a sum of
//     flight_energy(length_i, climb_i) over its segments, linear in length with a positive
//     per-metre coefficient plus a non-negative climb term (SPEC's linear model, and the
//     rotary-wing model's P(V)/V per metre + m·g per metre climbed), so energy ≥
//     flight_energy(gap, 0).
//  5. The start cell's moves begin with the take-off (FineMdp's sources: takeoff_energy and
//     takeoff_time_s of the first level, compute_fields), the destination's end with the
//     landing: both are added exactly.
//  6. Kinds: the fine level can only take options away (a cell without a hub becomes no-fly, a
//     power station without a usable pad regular: fine_verdict), so the mission's kinds are the
//     optimistic ones.
// Every true cost therefore is ≥ its bound, and a bound of 0 is impossible: two boxes of
// neighbouring cells are at least one fine cell apart.
coarse::MacroMap LazyMacroCosts::bounds_map(unsigned threads) {
  const GridSpec& g = m_.grid;
  coarse::MacroMap map = mission_kinds_map(m_);
  // 1. Probe every cell's pad column: is some voxel over the pad free (then the hub is there)?
  const std::vector<Voxel> pad = fine::pad_column(g);
  const fine::FreeSpace& space = world_.space();
  std::vector<std::uint8_t> pad_free(g.macro_count(), 0);
  // Where the pad column is blocked (a coverage hole, a building over the centre), the hub is
  // hub_voxels' second rule: the free voxels horizontally nearest to the centre. The same point
  // queries find them without a voxel map — fine cells in order of that distance, stopping past
  // the first distance with a free voxel — and their fine-cell range is the hub's exact box
  // (without it the bound had to allow the whole cell, and the search built most cells of a map
  // with holes). No free voxel at all: the whole cell (it will turn no-fly when built).
  const std::vector<RingCell> rings = cells_by_distance_from_centre(g);
  std::vector<FineRange> hub_range(g.macro_count(), FineRange{});
  util::parallel_for(g.macro_count(), threads, [&](std::size_t i) {
    const MacroCell c = geometry::macro_from_index(g, i);
    if (map.is_no_fly(to_coarse(c))) return;  // never entered: its bounds do not matter
    for (const Voxel& v : pad) {
      if (space.point_reasons(geometry::voxel_center_W(g, c, v)) == 0) {
        pad_free[i] = 1;
        return;
      }
    }
    double best = kNoDistance;
    FineRange r{g.fine_rows, -1, g.fine_cols, -1};
    for (const RingCell& rc : rings) {
      if (rc.d > best + 1e-12) break;
      for (int level = 0; level < g.levels(); ++level) {
        if (space.point_reasons(geometry::voxel_center_W(g, c, Voxel{rc.row, rc.col, level})) ==
            0) {
          best = std::min(best, rc.d);
          r = FineRange{std::min(r.row0, rc.row), std::max(r.row1, rc.row),
                        std::min(r.col0, rc.col), std::max(r.col1, rc.col)};
          break;
        }
      }
    }
    if (r.row1 >= 0) hub_range[i] = r;
  });
  world_.stats().cells_probed += static_cast<std::int64_t>(g.macro_count());
  // 2. Per cell the box of its hub: the pad's fine-cell centres, or all of them. The boxes are
  //    translates, so two offsets serve every cell.
  const MacroCell origin{0, 0};
  const HubBox pad_box =
      box_of(g, origin, [&](const geometry::FineCell& f) { return geometry::is_pad(g, f); });
  const HubBox any_box = box_of(g, origin, [](const geometry::FineCell&) { return true; });
  const bool has_air = world_.air().has_value();
  const MacroCell air_cell = has_air ? world_.air()->cell : MacroCell{-1, -1};
  auto box = [&](const MacroCell& c) {
    const std::size_t i = geometry::macro_index(g, c);
    const bool special = (has_air && c == air_cell) || c == m_.start || c == m_.destination;
    const bool hub_at_pad = pad_free[i] != 0 && !(has_air && c == air_cell);
    HubBox b = hub_at_pad ? pad_box : any_box;
    // Take-off, landing and the mid-air entry do not start or end at the hub: those cells keep
    // the pad-or-anywhere box.
    if (!hub_at_pad && !special && hub_range[i].row1 >= 0) {
      const FineRange& r = hub_range[i];
      b = box_of(g, origin, [&](const geometry::FineCell& f) {
        return f.row >= r.row0 && f.row <= r.row1 && f.col >= r.col0 && f.col <= r.col1;
      });
    }
    const double dx = c.col * g.cell_m, dy = c.row * g.cell_m;
    return HubBox{b.x0 + dx, b.x1 + dx, b.y0 + dy, b.y1 + dy};
  };
  // 3. Every in-grid move at its bound (kinds stay the mission's: optimistic).
  for (std::size_t i = 0; i < g.macro_count(); ++i) {
    const MacroCell c = geometry::macro_from_index(g, i);
    for (coarse::Move cm : coarse::kAllMoves) {
      const MacroCell n = geometry::neighbour(c, to_geometry(cm));
      if (!geometry::contains(g, n)) continue;
      const double gap_m = l1_gap(box(c), box(n));
      double e = mission::flight_energy(m_.uav, gap_m, 0.0);
      double t = mission::flight_time_s(m_.uav, gap_m);
      if (c == m_.start && !world_.airborne()) {  // every move out of the start takes off first
        e += mission::takeoff_energy(m_.uav, g.altitudes_m.front());
        t += mission::takeoff_time_s(m_.uav, g.altitudes_m.front());
      }
      if (n == m_.destination) {  // ... and every move into the destination ends landed
        e += mission::landing_energy(m_.uav, g.altitudes_m.front());
        t += mission::landing_time_s(m_.uav, g.altitudes_m.front());
      }
      map.set_energy(to_coarse(c), cm, e);
      map.set_time_s(to_coarse(c), cm, std::max(t, 1e-9));
    }
  }
  return map;
}

bool LazyMacroCosts::resolved(const MacroCell& c) const {
  return resolved_[geometry::macro_index(m_.grid, c)] != 0;
}

void LazyMacroCosts::resolve(coarse::MacroMap& map, const MacroCell& c) {
  const std::size_t i = geometry::macro_index(m_.grid, c);
  if (resolved_[i] != 0) return;
  resolved_[i] = 1;
  if (map.is_no_fly(to_coarse(c))) return;  // the mission's no-fly cells stay as they are
  const std::shared_ptr<const BuiltCell> b = world_.get(c);
  const bool air_cell = world_.air() && world_.air()->cell == c;
  const CellVerdict v =
      fine_verdict(b->map, b->fields, m_, air_cell, map.is_power_station(to_coarse(c)));
  apply_verdict(v, b->map, m_, map, notes_);
}

bool LazyMacroCosts::evaluated(coarse::Cell from, coarse::Move m) const {
  return evaluated_[geometry::macro_index(m_.grid, to_geometry(from)) * coarse::kNumMoves +
                    static_cast<std::size_t>(m)] != 0;
}

void LazyMacroCosts::evaluate(coarse::MacroMap& map, coarse::Cell from, coarse::Move m) {
  const MacroCell c = to_geometry(from);
  const Move face = to_geometry(m);
  const MacroCell n = geometry::neighbour(c, face);
  resolve(map, c);
  resolve(map, n);
  const std::shared_ptr<const BuiltCell> bc = world_.get(c);
  const std::shared_ptr<const BuiltCell> bn = world_.get(n);
  const bool air_cell = world_.air() && world_.air()->cell == c;
  set_move_cost(
      map, c, face,
      macro_move_cost(m_.grid, m_.uav, bc->map, bc->fields, air_cell, bn->map, bn->fields, face));
  evaluated_[geometry::macro_index(m_.grid, c) * coarse::kNumMoves + static_cast<std::size_t>(m)] =
      1;
  ++moves_evaluated_;
  ++world_.stats().moves_evaluated;
}

std::vector<std::string> LazyMacroCosts::take_notes() { return std::exchange(notes_, {}); }

}  // namespace uavplan::planner
