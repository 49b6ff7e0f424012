#include "planner/macro_costs.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <sstream>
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

constexpr double kInf = std::numeric_limits<double>::infinity();
/// The coarse map needs positive move times; a move priced at no time (never in practice: every
/// move crosses a face) gets this instead.
constexpr double kMinMoveTimeS = 1e-9;

// Cells without a hub become no-fly, power stations without a free pad voxel regular.
void mark_unusable_cells(const FineWorld& fw, const mission::Mission& m, coarse::MacroMap& map,
                         std::vector<std::string>& notes) {
  const GridSpec& g = fw.grid;
  std::string uncovered_list;  // cells blocked by coverage alone: one note, not one per cell
  int uncovered_count = 0;
  for (std::size_t i = 0; i < fw.maps.size(); ++i) {
    const MacroCell c = geometry::macro_from_index(g, i);
    if (m.is_no_fly_cell(c)) continue;
    const bool air_cell = fw.air && c == fw.air->cell;
    const CellVerdict v =
        fine_verdict(fw.maps[i], fw.fields[i], m, air_cell, map.is_power_station(to_coarse(c)));
    apply_verdict(v, fw.maps[i], m, map, notes, &uncovered_list, &uncovered_count);
  }
  if (uncovered_count > 0) {
    notes.insert(
        notes.begin(),
        std::to_string(uncovered_count) +
            " cells are no-fly for the coarse level: no voxel is covered: " + uncovered_list);
  }
}

}  // namespace

CellVerdict fine_verdict(const fine::FineVoxelMap& map, const CellFields& f,
                         const mission::Mission& m, bool air_cell, bool power_station) {
  const MacroCell c = map.cell;
  if (f.hub.empty() && !endpoint(m, c) && !air_cell) {
    const bool coverage_only = std::all_of(map.reasons.begin(), map.reasons.end(),
                                           [](std::uint8_t r) { return r == fine::kUncovered; });
    return coverage_only ? CellVerdict::no_fly_uncovered : CellVerdict::no_fly_blocked;
  }
  if (power_station && c != m.start && f.pad_free.empty()) return CellVerdict::pad_unusable;
  return CellVerdict::keep;
}

void apply_verdict(CellVerdict v, const fine::FineVoxelMap& map, const mission::Mission& m,
                   coarse::MacroMap& coarse_map, std::vector<std::string>& notes,
                   std::string* uncovered_list, int* uncovered_count) {
  const MacroCell c = map.cell;
  const coarse::Cell cc = to_coarse(c);
  switch (v) {
    case CellVerdict::keep:
      return;
    case CellVerdict::no_fly_uncovered:
      coarse_map.set_kind(cc, coarse::CellKind::no_fly);
      if (uncovered_list != nullptr && uncovered_count != nullptr) {
        ++*uncovered_count;
        if (!uncovered_list->empty()) *uncovered_list += ' ';
        *uncovered_list += geometry::to_string(c);
      } else {
        notes.push_back("cell " + geometry::to_string(c) +
                        " is no-fly for the coarse level: no voxel is covered");
      }
      return;
    case CellVerdict::no_fly_blocked:
      coarse_map.set_kind(cc, coarse::CellKind::no_fly);
      notes.push_back("cell " + geometry::to_string(c) + " is impassable: " + fine::summary(map));
      return;
    case CellVerdict::pad_unusable:
      coarse_map.set_kind(cc, coarse::CellKind::regular);
      notes.push_back("power station " + geometry::to_string(c) + " is unusable: " +
                      (m.uav.land_to_recharge
                           ? "no landing to recharge is possible on its pad (blocked or "
                             "uncovered from the first altitude to the ground)"
                           : "every voxel over its pad is no-fly"));
      return;
  }
}

std::pair<double, double> macro_move_cost(const GridSpec& g, const mission::UavParams& uav,
                                          const fine::FineVoxelMap& map_c, const CellFields& fc,
                                          bool c_is_air_cell, const fine::FineVoxelMap& map_n,
                                          const CellFields& fn, Move face) {
  const MacroCell& c = map_c.cell;
  const MacroCell& n = map_n.cell;
  const bool from_ok = c_is_air_cell ? !fc.from_hub.empty() : !fc.hub.empty();
  double best_e = kInf, best_t = kInf;
  if (!from_ok || fn.hub.empty()) return {best_e, best_t};
  const Move back = fine::opposite(face);  // the neighbour's face we arrive through
  for (const fine::Entrance& e : fine::entrances(map_c, map_n, face)) {
    const Eigen::Vector3d a = geometry::voxel_center_W(g, c, e.from);
    const Eigen::Vector3d b = geometry::voxel_center_W(g, n, e.to);
    const double en = fc.from_hub.energy_at(g, face, e.from) + mission::segment_energy(uav, a, b) +
                      fn.to_hub.energy_at(g, back, e.to);
    if (en < best_e) {
      best_e = en;
      best_t = fc.from_hub.time_at(g, face, e.from) + mission::segment_time_s(uav, a, b) +
               fn.to_hub.time_at(g, back, e.to);
    }
  }
  return {best_e, best_t};
}

void set_move_cost(coarse::MacroMap& map, const MacroCell& c, Move face,
                   std::pair<double, double> cost) {
  const coarse::Move cm = to_coarse(face);
  if (std::isfinite(cost.first)) {
    map.set_energy(to_coarse(c), cm, cost.first);
    map.set_time_s(to_coarse(c), cm, std::max(cost.second, kMinMoveTimeS));
  } else {
    map.set_open(to_coarse(c), cm, false);
  }
}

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

CellFields compute_fields(const fine::FineVoxelMap& map, const mission::Mission& m, bool airborne,
                          const std::optional<AirEntry>& air_entry) {
  CellFields cf;
  cf.hub = hub_voxels(map);
  for (const Voxel& v : fine::pad_column(map.grid)) {
    // Landing to recharge (SPEC uav.land_to_recharge): only the first level over a pad whose
    // ground segment is free, the voxel the UAV descends from and climbs back to.
    const bool landing_ok = v.level == 0 && map.ground_link({v.row, v.col});
    if (map.free(v) && (!m.uav.land_to_recharge || landing_ok)) cf.pad_free.push_back(v);
  }
  const GridSpec& g = map.grid;
  if (air_entry) {
    // The current cell's outgoing costs start where the UAV joins the voxel grid.
    const Voxel e = air_entry->voxel;
    const fine::FineQuery qa{.start = {e}, .takeoff = false, .goal = {e}, .land = false};
    const fine::FineMdp mdp(map, qa, m.uav);
    const fine::FieldSeed seed{geometry::voxel_index(g, e), air_entry->energy, air_entry->time_s};
    cf.from_hub =
        on_faces(fine::energy_field(mdp, std::span(&seed, 1), fine::FieldDirection::forward), g);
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

void compute_hub_fields(FineWorld& fw, const mission::Mission& m, unsigned threads) {
  fw.fields.assign(fw.maps.size(), CellFields{});
  const bool airborne = fw.air.has_value();
  util::parallel_for(fw.maps.size(), threads, [&](std::size_t i) {
    const bool here = airborne && fw.maps[i].cell == fw.air->cell;
    fw.fields[i] = compute_fields(fw.maps[i], m, airborne, here ? fw.air : std::nullopt);
  });
}

std::optional<AirEntry> find_air_entry(const fine::FineVoxelMap& cell_map,
                                       const fine::FreeSpace& space, const AirborneStart& air,
                                       const mission::UavParams& uav) {
  const GridSpec& g = cell_map.grid;
  const MacroCell cell = cell_map.cell;
  const Eigen::Vector3d& p = air.position_m;
  std::vector<std::pair<double, std::size_t>> cand;  // (distance, voxel index), nearest first
  for (std::size_t v = 0; v < cell_map.voxel_count(); ++v) {
    if (cell_map.reasons[v] != 0) continue;
    const Eigen::Vector3d c = geometry::voxel_center_W(g, cell, geometry::voxel_from_index(g, v));
    cand.push_back({(c - p).norm(), v});
  }
  std::sort(cand.begin(), cand.end());
  for (std::size_t k = 0; k < cand.size() && k < kAirEntryCandidates; ++k) {
    const Voxel v = geometry::voxel_from_index(g, cand[k].second);
    const Eigen::Vector3d c = geometry::voxel_center_W(g, cell, v);
    if (space.segment_free(p, c)) {
      return AirEntry{cell, v, p, mission::segment_energy(uav, p, c),
                      mission::segment_time_s(uav, p, c)};
    }
  }
  return std::nullopt;
}

std::string no_air_entry_reason(const fine::FreeSpace& space, const AirborneStart& air,
                                const MacroCell& cell) {
  const Eigen::Vector3d& p = air.position_m;
  std::ostringstream why;
  why << "at t = " << air.t_s << " s the UAV at (" << p.x() << ", " << p.y() << ", " << p.z()
      << ") m in cell " << geometry::to_string(cell)
      << " reaches no free voxel of its cell in a straight free segment";
  if (const std::uint8_t r = space.point_reasons(p); r != 0) {
    why << " (its position is no longer free: reasons 0x" << std::hex << int{r} << std::dec << ")";
  }
  return why.str();
}

std::optional<std::string> pad_failure(const FineWorld& fw, const mission::Mission& m) {
  return pad_failure(fw.fields_of(m.start), fw.fields_of(m.destination), fw.air.has_value(), m);
}

std::optional<std::string> pad_failure(const CellFields& start_f, const CellFields& dest_f,
                                       bool airborne, const mission::Mission& m) {
  if (!airborne && (start_f.hub.empty() || !start_f.takeoff_ok)) {
    return "no take-off is possible at the start pad " + geometry::to_string(m.start) +
           " (blocked or uncovered from the ground to the first altitude)";
  }
  if (dest_f.hub.empty() || !dest_f.landing_ok) {
    return "no landing is possible at the destination pad " + geometry::to_string(m.destination) +
           " (blocked or uncovered from the first altitude to the ground)";
  }
  return std::nullopt;
}

coarse::MacroMap derive_macro_map(const FineWorld& fw, const mission::Mission& m,
                                  std::vector<std::string>* notes) {
  coarse::MacroMap map = mission_kinds_map(m);
  std::vector<std::string> cell_notes;
  mark_unusable_cells(fw, m, map, cell_notes);
  if (notes) notes->insert(notes->end(), cell_notes.begin(), cell_notes.end());
  const GridSpec& g = fw.grid;
  for (std::size_t i = 0; i < fw.maps.size(); ++i) {
    const MacroCell c = geometry::macro_from_index(g, i);
    for (coarse::Move cm : coarse::kAllMoves) {
      if (!geometry::contains(g, geometry::neighbour(c, to_geometry(cm)))) continue;
      const MacroCell n = geometry::neighbour(c, to_geometry(cm));
      const bool air_cell = fw.air && c == fw.air->cell;
      set_move_cost(map, c, to_geometry(cm),
                    macro_move_cost(g, m.uav, fw.map(c), fw.fields_of(c), air_cell, fw.map(n),
                                    fw.fields_of(n), to_geometry(cm)));
    }
  }
  return map;
}

}  // namespace uavplan::planner
