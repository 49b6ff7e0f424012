// planner/macro_costs — the coarse level's costs from the fine level (the paper's centre-to-centre
// macro move, §II, priced by fine shortest paths): per macro cell its hub and the least fine energy
// from the hub to every face voxel and from every face voxel to the hub; a macro move costs
// hub → face → neighbour's hub, as HPA*'s entrances abstract a grid.
// Units: energy in full batteries, time in seconds, metres.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "fine/fine_mdp.hpp"
#include "fine/fine_planner.hpp"
#include "fine/voxel_map.hpp"
#include "geometry/grid.hpp"
#include "mission/mission.hpp"

namespace uavplan::planner {

// ---------------------------------------------------------------------------------------------
// Hub fields: least fine energy from a cell's hub to every voxel (forward) and from every voxel
// to the hub (backward), with the time along the least-energy path. A macro move's coarse cost
// is hub → face → neighbour's hub: the paper's centre-to-centre macro move (§II), priced by the
// fine level.

// The hub of a macro cell: its free pad-column voxels (the paper's cell centre); where the whole
// pad column is blocked, the free voxels horizontally nearest to the centre.
std::vector<geometry::Voxel> hub_voxels(const fine::FineVoxelMap& map);

// A field's values on the four faces of the cell only: a macro move prices hub → face →
// neighbour's hub, so nothing else is ever read, and keeping whole fields for every cell would
// cost 64 KB a cell (640 MB on a 100 × 100 grid). Slot of a face voxel: level · face length +
// the coordinate along the face.
struct FaceField {
  std::array<std::vector<double>, 4> energy, time_s;  // indexed by int(Move) U D L R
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

FaceField on_faces(const fine::EnergyField& f, const geometry::GridSpec& g);

struct CellFields {
  std::vector<geometry::Voxel> hub;
  std::vector<geometry::Voxel> pad_free;  // free pad-column voxels (where a recharge can happen)
  FaceField from_hub;                     // start cell: from the take-off instead
  FaceField to_hub;                       // destination: to the landing instead
  bool takeoff_ok{true};                  // start only
  bool landing_ok{true};                  // destination only
};

// `air`: re-planning mid-air — whether the UAV flies (no take-off anywhere) and, for its current
// cell, the entry voxel seed (energy and time of the straight segment from its position).
CellFields compute_fields(const fine::FineVoxelMap& map, const mission::Mission& m, bool airborne,
                          const std::optional<fine::FieldSeed>& air_entry);

// What the fine level knows about the whole grid, computed once per plan.
struct FineWorld {
  std::vector<fine::FineVoxelMap> maps;  // macro_index order
  std::vector<CellFields> fields;
};

const fine::FineVoxelMap& map_of(const FineWorld& fw, const geometry::GridSpec& g,
                                 const geometry::MacroCell& c);

}  // namespace uavplan::planner
