// planner/macro_costs — the coarse map derived from the fine one, as HPA* abstracts a grid by
// the entrances between its clusters: a macro move c → n is open when some entrance of the shared
// face (fine/voxel_map.hpp: both voxels free, the crossing segment free) connects c's hub to n's,
// and it costs the least fine energy hub → face → neighbour's hub, with the time along it (the
// paper's centre-to-centre macro move, §II, priced by the fine level). A cell's hub is its free
// pad column (the paper's cell centre); the start cell's costs begin with the take-off, the
// destination's end with the landing, and a mid-air start's cell begins where the UAV joins the
// voxel grid.
// Units: energy in full batteries, time in seconds, metres, world frame.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "coarse/macro_map.hpp"
#include "fine/fine_planner.hpp"
#include "fine/free_space.hpp"
#include "fine/voxel_map.hpp"
#include "geometry/grid.hpp"
#include "mission/mission.hpp"
#include "planner/planner.hpp"

namespace uavplan::planner {

/// Where a UAV already in the air (PlannerOptions::airborne) joins the voxel grid of its macro
/// cell: a free voxel that a straight free segment from its position reaches, and what that
/// segment costs.
struct AirEntry {
  geometry::MacroCell cell;
  geometry::Voxel voxel;
  Eigen::Vector3d position_m;  ///< the UAV's position (world frame)
  double energy{0.0};          ///< of the segment, full batteries
  double time_s{0.0};
};

/// A field's values on the four faces of a cell only: a macro move prices hub → face →
/// neighbour's hub, so nothing else is ever read, and keeping whole fields for every cell would
/// cost 64 KB a cell (640 MB on a 100 × 100 grid). Slot of a face voxel: level · face length +
/// the coordinate along the face. Empty when the field was not computed.
struct FaceField {
  std::array<std::vector<double>, 4> energy, time_s;  ///< indexed by int(Move) U D L R
  bool empty() const { return energy[0].empty(); }
  static std::size_t slot(const geometry::GridSpec& g, geometry::Move face,
                          const geometry::Voxel& v) {
    return face == geometry::Move::U || face == geometry::Move::D
               ? static_cast<std::size_t>(v.level) * g.fine_cols + v.col
               : static_cast<std::size_t>(v.level) * g.fine_rows + v.row;
  }
  double energy_at(const geometry::GridSpec& g, geometry::Move face,
                   const geometry::Voxel& v) const {
    return energy[static_cast<std::size_t>(face)][slot(g, face, v)];
  }
  double time_at(const geometry::GridSpec& g, geometry::Move face, const geometry::Voxel& v) const {
    return time_s[static_cast<std::size_t>(face)][slot(g, face, v)];
  }
};

/// The field's values on the faces of the cell.
FaceField on_faces(const fine::EnergyField& f, const geometry::GridSpec& g);

/// What the fine level knows about one macro cell.
struct CellFields {
  std::vector<geometry::Voxel> hub;
  /// Free pad-column voxels (where a recharge can happen); with uav.land_to_recharge only those
  /// of the first level with a free ground segment (where the UAV lands from and climbs back to).
  std::vector<geometry::Voxel> pad_free;
  FaceField from_hub;     ///< start cell: from the take-off; mid-air cell: from the entry voxel
  FaceField to_hub;       ///< destination: to the landing instead
  bool takeoff_ok{true};  ///< start only: some pad's ground link is free
  bool landing_ok{true};  ///< destination only
};

/// What the fine level knows about the whole grid, computed once per plan (or, for the lazy
/// planner, about the cells of one route: see `slot`).
struct FineWorld {
  geometry::GridSpec grid;
  std::vector<fine::FineVoxelMap> maps;  ///< macro_index order (sparse: slot order)
  std::vector<CellFields> fields;        ///< macro_index order (compute_hub_fields)
  std::optional<AirEntry> air;           ///< a mid-air start's entry (find_air_entry)
  /// Empty: maps and fields hold every cell in macro_index order. Otherwise a sparse world (the
  /// lazy planner's route cells): slot[macro_index] is the position of the cell's map and fields,
  /// −1 for a cell that is not held (asking for it is a bug: asserted).
  std::vector<std::int32_t> slot;

  std::size_t position(const geometry::MacroCell& c) const {
    const std::size_t i = geometry::macro_index(grid, c);
    if (slot.empty()) return i;
    assert(slot[i] >= 0);
    return static_cast<std::size_t>(slot[i]);
  }
  const fine::FineVoxelMap& map(const geometry::MacroCell& c) const { return maps[position(c)]; }
  const CellFields& fields_of(const geometry::MacroCell& c) const { return fields[position(c)]; }
};

/// The hub of a macro cell: its free pad-column voxels (the paper's cell centre); where the whole
/// pad column is blocked, the free voxels horizontally nearest to the centre. Empty when no voxel
/// of the cell is free.
std::vector<geometry::Voxel> hub_voxels(const fine::FineVoxelMap& map);

/// The hub fields of one cell. `airborne`: the UAV flies already (no take-off anywhere);
/// `air_entry`: the entry when this is the mid-air start's cell.
CellFields compute_fields(const fine::FineVoxelMap& map, const mission::Mission& m, bool airborne,
                          const std::optional<AirEntry>& air_entry);

/// The hub fields of every cell of `fw.maps` into `fw.fields`, with fw.air's entry, on `threads`
/// worker threads (0 = hardware concurrency; the result does not depend on it).
void compute_hub_fields(FineWorld& fw, const mission::Mission& m, unsigned threads);

/// The entry of a mid-air start into `cell_map` (its macro cell's voxel map): the nearest free
/// voxel centre (among the kAirEntryCandidates nearest) that a straight segment free by `space`
/// reaches (sampled like every other segment), priced by `uav`. std::nullopt when there is none;
/// no_air_entry_reason() then says why.
inline constexpr std::size_t kAirEntryCandidates = 64;  ///< bounds the segment checks
std::optional<AirEntry> find_air_entry(const fine::FineVoxelMap& cell_map,
                                       const fine::FreeSpace& space, const AirborneStart& air,
                                       const mission::UavParams& uav);
std::string no_air_entry_reason(const fine::FreeSpace& space, const AirborneStart& air,
                                const geometry::MacroCell& cell);

/// Why no plan can begin or end: no take-off at the start pad (unless the UAV is in the air) or
/// no landing at the destination pad; std::nullopt when both are possible.
std::optional<std::string> pad_failure(const FineWorld& fw, const mission::Mission& m);
/// The same from the start's and the destination's fields alone (the lazy planner).
std::optional<std::string> pad_failure(const CellFields& start, const CellFields& destination,
                                       bool airborne, const mission::Mission& m);

/// What the fine level makes of a macro cell's kind (derive_macro_map's rule, cell by cell):
/// a cell without a hub is no-fly (except the endpoints and the mid-air cell) — because no
/// voxel is covered, or for other reasons —, a power station other than the start without a
/// usable pad voxel is regular.
enum class CellVerdict : std::uint8_t { keep, no_fly_uncovered, no_fly_blocked, pad_unusable };
CellVerdict fine_verdict(const fine::FineVoxelMap& map, const CellFields& f,
                         const mission::Mission& m, bool air_cell, bool power_station);
/// Applies a verdict to the coarse map with its note. Coverage-only no-fly cells are collected
/// in `uncovered_list` / `uncovered_count` when given (one note for all), else noted one by one.
void apply_verdict(CellVerdict v, const fine::FineVoxelMap& map, const mission::Mission& m,
                   coarse::MacroMap& coarse_map, std::vector<std::string>& notes,
                   std::string* uncovered_list = nullptr, int* uncovered_count = nullptr);

/// The least hub → face → neighbour's hub energy of the macro move from map_c's cell across
/// `face` into its neighbour map_n's cell, with the time along it; +inf energy when no entrance
/// connects the two hubs. `c_is_air_cell`: c is the mid-air start's cell (its costs begin at the
/// entry voxel).
std::pair<double, double> macro_move_cost(const geometry::GridSpec& g,
                                          const mission::UavParams& uav,
                                          const fine::FineVoxelMap& map_c, const CellFields& fc,
                                          bool c_is_air_cell, const fine::FineVoxelMap& map_n,
                                          const CellFields& fn, geometry::Move face);
/// Writes a macro_move_cost into the coarse map: energy and time (at least 1e-9 s), or closed.
void set_move_cost(coarse::MacroMap& map, const geometry::MacroCell& c, geometry::Move face,
                   std::pair<double, double> cost);

/// The coarse map of the mission priced by the fine level: the mission's kinds
/// (mission_kinds_map); a cell without a hub becomes no-fly (except the endpoints and the mid-air
/// cell), a power station whose pad column is all blocked becomes regular, each with a note;
/// every in-grid move is open with its least hub → face → neighbour's hub energy and time, or
/// closed when no entrance connects the hubs. Notes are appended to `notes` when given.
coarse::MacroMap derive_macro_map(const FineWorld& fw, const mission::Mission& m,
                                  std::vector<std::string>* notes = nullptr);

}  // namespace uavplan::planner
