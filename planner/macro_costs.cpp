#include "planner/macro_costs.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "mission/uav_model.hpp"

namespace uavplan::planner {

using geometry::GridSpec;
using geometry::MacroCell;
using geometry::Move;
using geometry::Voxel;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

// The hub of a macro cell: its free pad-column voxels (the paper's cell centre); where the whole
// pad column is blocked, the free voxels horizontally nearest to the centre.
std::vector<Voxel> hub_voxels(const fine::FineVoxelMap& map) {
  std::vector<Voxel> hub;
  for (const Voxel& v : fine::pad_column(map.grid)) {
    if (map.free(v)) hub.push_back(v);
  }
  if (!hub.empty()) return hub;
  const GridSpec& g = map.grid;
  const double cx = g.fine_cols / 2.0, cy = g.fine_rows / 2.0;
  double best = kInf;
  for (std::size_t i = 0; i < map.voxel_count(); ++i) {
    if (map.reasons[i] != 0) continue;
    const Voxel v = geometry::voxel_from_index(g, i);
    const double d = std::hypot(v.col + 0.5 - cx, v.row + 0.5 - cy);
    if (d < best - 1e-12) {
      best = d;
      hub.clear();
    }
    if (d <= best + 1e-12) hub.push_back(v);
  }
  std::sort(hub.begin(), hub.end());
  return hub;
}

FaceField on_faces(const fine::EnergyField& f, const GridSpec& g) {
  FaceField out;
  if (f.energy.empty()) return out;
  for (Move face : {Move::U, Move::D, Move::L, Move::R}) {
    const auto k = static_cast<std::size_t>(face);
    const std::vector<Voxel> voxels = fine::face_voxels(g, face);
    out.energy[k].assign(voxels.size(), kInf);
    out.time_s[k].assign(voxels.size(), kInf);
    for (const Voxel& v : voxels) {
      const std::size_t i = geometry::voxel_index(g, v);
      out.energy[k][FaceField::slot(g, face, v)] = f.energy[i];
      out.time_s[k][FaceField::slot(g, face, v)] = f.time_s[i];
    }
  }
  return out;
}

// `air`: re-planning mid-air — whether the UAV flies (no take-off anywhere) and, for its current
// cell, the entry voxel seed (energy and time of the straight segment from its position).
CellFields compute_fields(const fine::FineVoxelMap& map, const mission::Mission& m, bool airborne,
                          const std::optional<fine::FieldSeed>& air_entry) {
  CellFields cf;
  cf.hub = hub_voxels(map);
  for (const Voxel& v : fine::pad_column(map.grid)) {
    if (map.free(v)) cf.pad_free.push_back(v);
  }
  const GridSpec& g = map.grid;
  if (air_entry) {
    // The current cell's outgoing costs start where the UAV joins the voxel grid.
    const Voxel e = geometry::voxel_from_index(g, air_entry->state);
    const fine::FineQuery qa{.start = {e}, .takeoff = false, .goal = {e}, .land = false};
    const fine::FineMdp mdp(map, qa, m.uav);
    cf.from_hub = on_faces(
        fine::energy_field(mdp, std::span(&*air_entry, 1), fine::FieldDirection::forward), g);
  }
  if (cf.hub.empty()) return cf;
  const bool is_start = !airborne && map.cell == m.start, is_dest = map.cell == m.destination;

  fine::FineQuery q{.start = cf.hub, .takeoff = false, .goal = cf.hub, .land = false};
  std::vector<fine::FieldSeed> hub_seeds;
  for (const Voxel& v : cf.hub) hub_seeds.push_back({geometry::voxel_index(g, v), 0.0, 0.0});

  if (is_start) {
    fine::FineQuery qt = q;
    qt.takeoff = true;
    const fine::FineMdp mdp(map, qt, m.uav);
    std::vector<fine::FieldSeed> seeds;
    const double t_takeoff = mission::takeoff_time_s(m.uav, g.altitudes_m.front());
    for (const auto& [s, e] : mdp.sources()) seeds.push_back({s, e, t_takeoff});
    cf.takeoff_ok = !seeds.empty();
    cf.from_hub = on_faces(fine::energy_field(mdp, seeds, fine::FieldDirection::forward), g);
  }
  if (is_dest) {
    fine::FineQuery ql = q;
    ql.land = true;
    const fine::FineMdp mdp(map, ql, m.uav);
    std::vector<fine::FieldSeed> seeds;
    const double t_land = mission::landing_time_s(m.uav, g.altitudes_m.front());
    for (std::size_t s = 0; s < mdp.num_states(); ++s) {
      if (const auto c = mdp.terminal_cost(s)) seeds.push_back({s, *c, t_land});
    }
    cf.landing_ok = !seeds.empty();
    cf.to_hub = on_faces(fine::energy_field(mdp, seeds, fine::FieldDirection::backward), g);
  }
  const fine::FineMdp mdp(map, q, m.uav);
  if (!is_start && !air_entry)
    cf.from_hub = on_faces(fine::energy_field(mdp, hub_seeds, fine::FieldDirection::forward), g);
  if (!is_dest)
    cf.to_hub = on_faces(fine::energy_field(mdp, hub_seeds, fine::FieldDirection::backward), g);
  return cf;
}

const fine::FineVoxelMap& map_of(const FineWorld& fw, const GridSpec& g, const MacroCell& c) {
  return fw.maps[geometry::macro_index(g, c)];
}

}  // namespace uavplan::planner
