#include "planner/coarse_adapter.hpp"

#include "channel/channel.hpp"

namespace uavplan::planner {

using geometry::GridSpec;
using geometry::MacroCell;
using geometry::Move;

Move move_between(const MacroCell& a, const MacroCell& b) {
  if (b.row == a.row - 1) return Move::U;
  if (b.row == a.row + 1) return Move::D;
  if (b.col == a.col - 1) return Move::L;
  return Move::R;
}

coarse::Method to_coarse(mission::CoarseMethod m) {
  switch (m) {
    case mission::CoarseMethod::paper:
      return coarse::Method::paper;
    case mission::CoarseMethod::energy:
      return coarse::Method::energy;
    case mission::CoarseMethod::exact:
      return coarse::Method::exact;
  }
  return coarse::Method::energy;
}

coarse::CoarseParams coarse_params(const mission::Mission& m, mission::CoarseMethod method,
                                   std::uint64_t seed) {
  coarse::CoarseParams p;
  p.method = to_coarse(method);
  p.paper.rewards = {m.coarse.rewards.power_station, m.coarse.rewards.regular,
                     m.coarse.rewards.destination, m.coarse.rewards.no_fly};
  p.paper.learning.episodes = m.coarse.episodes;
  p.paper.learning.gamma = m.coarse.gamma;
  p.paper.learning.alpha = m.coarse.alpha;
  p.paper.learning.seed = seed;
  p.energy.learning.seed = seed;
  return p;
}

RouteCells route_cells(const coarse::Route& route) {
  RouteCells out;
  for (const coarse::RouteStep& s : route.steps) {
    out.cells.push_back(to_geometry(s.cell));
    out.recharge.push_back(s.recharge);
  }
  if (!out.recharge.empty()) out.recharge.back() = false;
  return out;
}

void fill_route(plan::Plan& p, const coarse::CoarseResult& cr) {
  p.route.clear();
  for (const auto& s : cr.route.steps) {
    p.route.push_back({to_geometry(s.cell), s.battery, s.recharge});
  }
  if (!p.route.empty()) p.route.back().recharge = false;
  p.policy = cr.policy;
}

bool endpoint(const mission::Mission& m, const MacroCell& c) {
  return c == m.start || c == m.destination;
}

std::vector<std::uint8_t> uncovered_cells(const mission::Mission& m) {
  std::vector<std::uint8_t> out(m.grid.macro_count(), 0);
  if (m.base_stations.empty()) return out;
  const channel::CoverageField field(m.base_stations, m.radio);
  const GridSpec& g = m.grid;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const MacroCell c = geometry::macro_from_index(g, i);
    bool any = false;
    for (std::size_t v = 0; v < g.voxels_per_macro() && !any; ++v) {
      any = field.covered(geometry::voxel_center_W(g, c, geometry::voxel_from_index(g, v)));
    }
    out[i] = any ? 0 : 1;
  }
  return out;
}

coarse::MacroMap mission_kinds_map(const mission::Mission& m) {
  const GridSpec& g = m.grid;
  coarse::MacroMap map(
      g.rows, g.cols,
      coarse::UniformCosts{g.cell_m, m.uav.speed_mps, mission::cruise_endurance_s(m.uav)});
  map.set_endpoints(to_coarse(m.start), to_coarse(m.destination));
  for (const MacroCell& c : m.power_stations) {
    if (!endpoint(m, c)) map.set_kind(to_coarse(c), coarse::CellKind::power_station);
  }
  for (const MacroCell& c : m.no_fly_cells) map.set_kind(to_coarse(c), coarse::CellKind::no_fly);
  map.set_recharge_s(m.uav.recharge_s);
  map.set_min_battery(m.uav.min_battery);
  return map;
}

coarse::MacroMap coarse_only_map(const mission::Mission& m, std::vector<std::string>* notes) {
  coarse::MacroMap map = mission_kinds_map(m);
  const std::vector<std::uint8_t> uncovered = uncovered_cells(m);
  std::string list;
  int count = 0;
  for (std::size_t i = 0; i < uncovered.size(); ++i) {
    const MacroCell c = geometry::macro_from_index(m.grid, i);
    if (!uncovered[i] || endpoint(m, c) || m.is_no_fly_cell(c)) continue;
    map.set_kind(to_coarse(c), coarse::CellKind::no_fly);
    ++count;
    list += ' ' + geometry::to_string(c);
  }
  if (notes && count > 0) {
    notes->push_back(std::to_string(count) +
                     " cells are no-fly for the coarse level: no voxel centre is covered:" + list);
  }
  return map;
}

}  // namespace uavplan::planner
