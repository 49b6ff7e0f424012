#include "planner/planner.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <queue>
#include <sstream>
#include <stdexcept>

#include "channel/channel.hpp"
#include "fine/fine_mdp.hpp"
#include "fine/fine_planner.hpp"
#include "fine/free_space.hpp"
#include "fine/smoothing.hpp"
#include "fine/voxel_map.hpp"
#include "geometry/grid.hpp"
#include "planner/detail/parallel.hpp"

namespace uavplan::planner {
namespace {

using geometry::GridSpec;
using geometry::MacroCell;
using geometry::Move;
using geometry::Voxel;
using Clock = std::chrono::steady_clock;

constexpr double kInf = std::numeric_limits<double>::infinity();

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

coarse::Cell to_coarse(const MacroCell& c) { return {c.row, c.col}; }
MacroCell to_geometry(const coarse::Cell& c) { return {c.row, c.col}; }
// coarse::Move and geometry::Move share the order U D L R (coarse/macro_map.hpp).
Move to_geometry(coarse::Move m) { return static_cast<Move>(static_cast<int>(m)); }
coarse::Move to_coarse(Move m) { return static_cast<coarse::Move>(static_cast<int>(m)); }

// The move that leads from a to its 4-neighbour b.
Move move_between(const MacroCell& a, const MacroCell& b) {
  if (b.row == a.row - 1) return Move::U;
  if (b.row == a.row + 1) return Move::D;
  if (b.col == a.col - 1) return Move::L;
  return Move::R;
}

// splitmix64: independent, well-mixed seeds for every fine query (deterministic).
std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t a, std::uint64_t b) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (a + 1) + 0xBF58476D1CE4E5B9ULL * (b + 7);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

// ---------------------------------------------------------------------------------------------
// Hub fields: least fine energy from a cell's hub to every voxel (forward) and from every voxel
// to the hub (backward), with the time along the least-energy path. A macro move's coarse cost
// is hub → face → neighbour's hub: the paper's centre-to-centre macro move (§II), priced by the
// fine level.

struct Field {
  std::vector<double> energy;
  std::vector<double> time_s;
};

struct Seed {
  std::size_t state;
  double energy;
  double time_s;
};

double move_time_s(const GridSpec& g, const Voxel& a, const Voxel& b,
                   const mission::UavParams& uav) {
  return (geometry::voxel_center_M(g, a) - geometry::voxel_center_M(g, b)).norm() / uav.speed_mps;
}

// Dijkstra over the allowed moves of the MDP, forward from seeds or backward to them.
Field energy_field(const fine::FineMdp& mdp, const std::vector<Seed>& seeds, bool backward,
                   const mission::UavParams& uav) {
  const GridSpec& g = mdp.map().grid;
  const std::size_t n = mdp.num_states();
  Field f{std::vector<double>(n, kInf), std::vector<double>(n, kInf)};
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  for (const Seed& s : seeds) {
    if (s.energy < f.energy[s.state]) {
      f.energy[s.state] = s.energy;
      f.time_s[s.state] = s.time_s;
      open.push({s.energy, s.state});
    }
  }
  while (!open.empty()) {
    const auto [e, s] = open.top();
    open.pop();
    if (e > f.energy[s]) continue;
    const Voxel vs = geometry::voxel_from_index(g, s);
    for (int a = 0; a < 6; ++a) {
      const auto m = static_cast<Move>(a);
      std::size_t p;
      double c;
      if (!backward) {
        if (!mdp.allowed(s, a)) continue;
        p = mdp.next(s, a);
        c = mdp.cost(s, a);
      } else {
        // p --m--> s: p is one step against m.
        const Voxel vp = geometry::neighbour(vs, fine::opposite(m));
        if (!geometry::contains(g, vp)) continue;
        p = geometry::voxel_index(g, vp);
        if (!mdp.allowed(p, a)) continue;
        c = mdp.cost(p, a);
      }
      const double e1 = e + c;
      if (e1 < f.energy[p]) {
        f.energy[p] = e1;
        f.time_s[p] = f.time_s[s] + move_time_s(g, vs, geometry::voxel_from_index(g, p), uav);
        open.push({e1, p});
      }
    }
  }
  return f;
}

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

// A field's values on the four faces of the cell only: a macro move prices hub → face →
// neighbour's hub, so nothing else is ever read, and keeping whole fields for every cell would
// cost 64 KB a cell (640 MB on a 100 × 100 grid). Slot of a face voxel: level · face length +
// the coordinate along the face.
struct FaceField {
  std::array<std::vector<double>, 4> energy, time_s;  // indexed by int(Move) U D L R
  bool empty() const { return energy[0].empty(); }
  static std::size_t slot(const GridSpec& g, Move face, const Voxel& v) {
    return face == Move::U || face == Move::D
               ? static_cast<std::size_t>(v.level) * g.fine_cols + v.col
               : static_cast<std::size_t>(v.level) * g.fine_rows + v.row;
  }
  double energy_at(const GridSpec& g, Move face, const Voxel& v) const {
    return energy[static_cast<std::size_t>(face)][slot(g, face, v)];
  }
  double time_at(const GridSpec& g, Move face, const Voxel& v) const {
    return time_s[static_cast<std::size_t>(face)][slot(g, face, v)];
  }
};

FaceField on_faces(const Field& f, const GridSpec& g) {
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

struct CellFields {
  std::vector<Voxel> hub;
  std::vector<Voxel> pad_free;  // free pad-column voxels (where a recharge can happen)
  FaceField from_hub;           // start cell: from the take-off instead
  FaceField to_hub;             // destination: to the landing instead
  bool takeoff_ok{true};        // start only
  bool landing_ok{true};        // destination only
};

// `air`: re-planning mid-air — whether the UAV flies (no take-off anywhere) and, for its current
// cell, the entry voxel seed (energy and time of the straight segment from its position).
CellFields compute_fields(const fine::FineVoxelMap& map, const mission::Mission& m, bool airborne,
                          const std::optional<Seed>& air_entry) {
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
    cf.from_hub = on_faces(energy_field(mdp, {*air_entry}, false, m.uav), g);
  }
  if (cf.hub.empty()) return cf;
  const bool is_start = !airborne && map.cell == m.start, is_dest = map.cell == m.destination;

  fine::FineQuery q{.start = cf.hub, .takeoff = false, .goal = cf.hub, .land = false};
  std::vector<Seed> hub_seeds;
  for (const Voxel& v : cf.hub) hub_seeds.push_back({geometry::voxel_index(g, v), 0.0, 0.0});

  if (is_start) {
    fine::FineQuery qt = q;
    qt.takeoff = true;
    const fine::FineMdp mdp(map, qt, m.uav);
    std::vector<Seed> seeds;
    const double t_takeoff = g.altitudes_m.front() / m.uav.speed_mps;
    for (const auto& [s, e] : mdp.sources()) seeds.push_back({s, e, t_takeoff});
    cf.takeoff_ok = !seeds.empty();
    cf.from_hub = on_faces(energy_field(mdp, seeds, false, m.uav), g);
  }
  if (is_dest) {
    fine::FineQuery ql = q;
    ql.land = true;
    const fine::FineMdp mdp(map, ql, m.uav);
    std::vector<Seed> seeds;
    const double t_land = g.altitudes_m.front() / m.uav.speed_mps;
    for (std::size_t s = 0; s < mdp.num_states(); ++s) {
      if (const auto c = mdp.terminal_cost(s)) seeds.push_back({s, *c, t_land});
    }
    cf.landing_ok = !seeds.empty();
    cf.to_hub = on_faces(energy_field(mdp, seeds, true, m.uav), g);
  }
  const fine::FineMdp mdp(map, q, m.uav);
  if (!is_start && !air_entry)
    cf.from_hub = on_faces(energy_field(mdp, hub_seeds, false, m.uav), g);
  if (!is_dest) cf.to_hub = on_faces(energy_field(mdp, hub_seeds, true, m.uav), g);
  return cf;
}

// What the fine level knows about the whole grid, computed once per plan.
struct FineWorld {
  std::vector<fine::FineVoxelMap> maps;  // macro_index order
  std::vector<CellFields> fields;
};

const fine::FineVoxelMap& map_of(const FineWorld& fw, const GridSpec& g, const MacroCell& c) {
  return fw.maps[geometry::macro_index(g, c)];
}

// ---------------------------------------------------------------------------------------------
// Refinement of one coarse route.

struct Piece {
  MacroCell cell;
  int route_index{0};
  std::vector<Eigen::Vector3d> points;  // world frame
  bool ends_in_recharge{false};
};

enum class RefineFailure { none, move_blocked, takeoff, landing };

struct Refinement {
  RefineFailure failure{RefineFailure::none};
  int failed_index{-1};  // route index whose outgoing move must be closed (move_blocked)
  std::string reason;
  std::vector<Piece> pieces;
  int fallbacks{0};
};

std::vector<Voxel> voxels_where(const GridSpec& g, const std::vector<std::uint8_t>& flags) {
  std::vector<Voxel> out;
  for (std::size_t i = 0; i < flags.size(); ++i) {
    if (flags[i]) out.push_back(geometry::voxel_from_index(g, i));
  }
  return out;
}

std::vector<std::uint8_t> reach_set(const fine::FineVoxelMap& map, const std::vector<Voxel>& goal,
                                    bool land, const mission::UavParams& uav) {
  fine::FineQuery q;
  q.start = {Voxel{0, 0, 0}};  // unused by the flood fill
  q.goal = goal;
  q.land = land;
  if (!land && goal.empty()) return std::vector<std::uint8_t>(map.voxel_count(), 0);
  return fine::FineMdp(map, q, uav).can_reach_goal();
}

class RouteRefiner {
 public:
  RouteRefiner(const mission::Mission& m, const FineWorld& fw, const PlannerOptions& opt)
      : m_(m), fw_(fw), opt_(opt), g_(m.grid) {}

  // first_entry: re-planning mid-air, the voxel where the UAV joins the grid in cells[0].
  Refinement refine(const std::vector<MacroCell>& cells, const std::vector<bool>& recharge,
                    const std::optional<Voxel>& first_entry = std::nullopt) {
    Refinement out;
    const std::size_t k = cells.size() - 1;
    // 1. Backward pass: per route position the voxels from which the rest of the route refines
    //    (entry sets), so that the forward pass can never walk into a dead end.
    std::vector<std::vector<std::uint8_t>> valid_entry(cells.size());
    std::vector<std::vector<Voxel>> exits(cells.size()), valid_pad(cells.size());
    for (std::size_t i = k + 1; i-- > 0;) {
      const fine::FineVoxelMap& map = map_of(fw_, g_, cells[i]);
      std::vector<std::uint8_t> reach;
      if (i == k) {
        reach = reach_set(map, {}, true, m_.uav);
      } else {
        const Move face = move_between(cells[i], cells[i + 1]);
        for (const fine::Entrance& e : fine::entrances(map, map_of(fw_, g_, cells[i + 1]), face)) {
          if (valid_entry[i + 1][geometry::voxel_index(g_, e.to)]) exits[i].push_back(e.from);
        }
        if (exits[i].empty()) {
          out.failure = RefineFailure::move_blocked;
          out.failed_index = static_cast<int>(i);
          out.reason = "no fine crossing from " + geometry::to_string(cells[i]) + " into " +
                       geometry::to_string(cells[i + 1]) + " connects to the rest of the route";
          return out;
        }
        reach = reach_set(map, exits[i], false, m_.uav);
      }
      if (recharge[i]) {
        for (const Voxel& v : fw_.fields[geometry::macro_index(g_, cells[i])].pad_free) {
          if (reach[geometry::voxel_index(g_, v)]) valid_pad[i].push_back(v);
        }
        if (valid_pad[i].empty()) {
          out.failure = i == k ? RefineFailure::landing : RefineFailure::move_blocked;
          out.failed_index = static_cast<int>(i);
          out.reason = "the pad of power station " + geometry::to_string(cells[i]) +
                       " does not connect to the way on";
          return out;
        }
        reach = reach_set(map, valid_pad[i], false, m_.uav);
      }
      valid_entry[i] = std::move(reach);
      if (i == k && voxels_where(g_, valid_entry[i]).empty()) {
        out.failure = RefineFailure::landing;
        out.reason =
            "no landing is possible at the destination pad " + geometry::to_string(cells[i]);
        return out;
      }
    }
    // 2. Forward pass: fly each cell from where the previous one left off.
    std::optional<Voxel> entry = first_entry;
    for (std::size_t i = 0; i <= k; ++i) {
      const fine::FineVoxelMap& map = map_of(fw_, g_, cells[i]);
      fine::FineQuery q;
      if (entry) {
        q.start = {*entry};
      } else {
        q.takeoff = true;
      }
      std::uint64_t part = 0;
      if (recharge[i]) {
        q.goal = valid_pad[i];
        fine::FinePath to_pad = solve(map, q, i, part++);
        if (to_pad.status != fine::FineStatus::found) {
          out.failure = entry ? RefineFailure::move_blocked : RefineFailure::takeoff;
          out.failed_index = static_cast<int>(i) - 1;
          out.reason = "cannot reach the pad of " + geometry::to_string(cells[i]);
          return out;
        }
        out.pieces.push_back({cells[i], static_cast<int>(i), to_pad.waypoints_W, true});
        q = fine::FineQuery{};
        q.start = {to_pad.voxels.back()};
      }
      if (i == k) {
        q.land = true;
        q.goal.clear();
      } else {
        q.goal = exits[i];
      }
      fine::FinePath path = solve(map, q, i, part);
      if (path.status != fine::FineStatus::found) {
        out.failure = !entry && !recharge[i] ? RefineFailure::takeoff : RefineFailure::move_blocked;
        out.failed_index = static_cast<int>(i) - 1;
        out.reason = "the fine level finds no way through " + geometry::to_string(cells[i]);
        if (out.failed_index < 0) {
          out.reason =
              first_entry
                  ? "no way on from the UAV's position in " + geometry::to_string(cells[i])
                  : "no take-off from the start pad " + geometry::to_string(cells[i]) + " leads on";
        }
        return out;
      }
      out.pieces.push_back({cells[i], static_cast<int>(i), path.waypoints_W, false});
      if (i < k) entry = fine::across(g_, path.voxels.back(), move_between(cells[i], cells[i + 1]));
    }
    out.fallbacks = fallbacks_;
    return out;
  }

 private:
  fine::FinePath solve(const fine::FineVoxelMap& map, const fine::FineQuery& q, std::size_t i,
                       std::uint64_t part) {
    fine::FinePath p = fine::solve_fine(map, q, m_.uav, opt_.fine_method, fine::FineQParams{},
                                        mix_seed(opt_.seed, i, part));
    if (opt_.fine_method == mission::FineMethod::q && !p.converged) {
      // The learner ran out of budget: take the reference answer and count it (reported).
      ++fallbacks_;
      p = fine::solve_exact(map, q, m_.uav);
    }
    return p;
  }

  const mission::Mission& m_;
  const FineWorld& fw_;
  const PlannerOptions& opt_;
  const GridSpec& g_;
  int fallbacks_{0};
};

// ---------------------------------------------------------------------------------------------
// Stitching and the battery along the real trajectory (SPEC energy model).

struct Stitched {
  std::vector<plan::Waypoint> waypoints;
  std::vector<int> waypoint_route_index;  // route index of the piece each waypoint ends
  // For every leg (between recharges) the energy drawn and whether the battery broke min.
  double min_battery{1.0};
  int first_violation_route_index{-1};
  double distance_m{0.0}, energy{0.0};
};

// battery0 / t0 / airborne: re-planning from a mid-air state (no take-off event).
Stitched stitch(const std::vector<Piece>& pieces, const mission::Mission& m,
                const std::optional<AirborneStart>& air = std::nullopt) {
  Stitched st;
  double battery = air ? air->battery : 1.0, t = air ? air->t_s : 0.0;
  st.min_battery = battery;
  for (std::size_t p = 0; p < pieces.size(); ++p) {
    const Piece& piece = pieces[p];
    for (std::size_t j = 0; j < piece.points.size(); ++j) {
      const Eigen::Vector3d& x = piece.points[j];
      if (!st.waypoints.empty()) {
        const Eigen::Vector3d& prev = st.waypoints.back().position_m;
        if ((x - prev).norm() < 1e-9) {
          // The same point ends one piece and starts the next (the pad at a recharge stop).
          continue;
        }
        const double e = fine::segment_energy(prev, x, m.uav);
        const double len = (x - prev).norm();
        battery -= e;
        t += fine::segment_time_s(prev, x, m.uav);
        st.distance_m += len;
        st.energy += e;
      }
      plan::Waypoint w;
      w.t_s = t;
      w.position_m = x;
      w.battery = battery;
      st.waypoints.push_back(w);
      st.waypoint_route_index.push_back(piece.route_index);
      st.min_battery = std::min(st.min_battery, battery);
      if (battery < m.uav.min_battery - 1e-12 && st.first_violation_route_index < 0) {
        st.first_violation_route_index = piece.route_index;
      }
    }
    if (piece.ends_in_recharge && !st.waypoints.empty()) {
      st.waypoints.back().event = plan::WaypointEvent::recharge;
      battery = 1.0;
      t += m.uav.recharge_s;
    }
  }
  if (!st.waypoints.empty()) {
    if (!air) st.waypoints.front().event = plan::WaypointEvent::takeoff;
    st.waypoints.back().event = plan::WaypointEvent::land;
  }
  return st;
}

plan::Plan base_plan(const mission::Mission& m, const PlannerOptions& opt) {
  plan::Plan p;
  p.mission = m.name;
  p.coarse_method = mission::to_string(opt.coarse_method);
  p.fine_method = mission::to_string(opt.fine_method);
  p.seed = opt.seed;
  p.coarse_only = opt.coarse_only;
  return p;
}

void fill_route(plan::Plan& p, const coarse::CoarseResult& cr) {
  p.route.clear();
  for (const auto& s : cr.route.steps) {
    p.route.push_back({to_geometry(s.cell), s.battery, s.recharge});
  }
  // The mission ends with the landing at the destination: no recharge is planned there even when
  // it is a power station.
  if (!p.route.empty()) p.route.back().recharge = false;
  p.policy = cr.policy;
}

// Macro cells whose voxel centres are uncovered at every altitude (issue #3 §1).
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
  coarse::MacroMap map(g.rows, g.cols,
                       coarse::UniformCosts{g.cell_m, m.uav.speed_mps, m.uav.endurance_s});
  map.set_endpoints(to_coarse(m.start), to_coarse(m.destination));
  for (const MacroCell& c : m.power_stations) {
    if (c != m.destination && c != m.start)
      map.set_kind(to_coarse(c), coarse::CellKind::power_station);
  }
  for (const MacroCell& c : m.no_fly_cells) map.set_kind(to_coarse(c), coarse::CellKind::no_fly);
  map.set_recharge_s(m.uav.recharge_s);
  map.set_min_battery(m.uav.min_battery);
  return map;
}

bool endpoint(const mission::Mission& m, const MacroCell& c) {
  return c == m.start || c == m.destination;
}

}  // namespace

PlannerOptions options_from_mission(const mission::Mission& m) {
  PlannerOptions o;
  o.coarse_method = m.coarse.method;
  o.fine_method = m.fine.method;
  o.seed = m.seed;
  return o;
}

coarse::CoarseParams coarse_params(const mission::Mission& m, mission::CoarseMethod method,
                                   std::uint64_t seed) {
  coarse::CoarseParams p;
  switch (method) {
    case mission::CoarseMethod::paper:
      p.method = coarse::Method::paper;
      break;
    case mission::CoarseMethod::energy:
      p.method = coarse::Method::energy;
      break;
    case mission::CoarseMethod::exact:
      p.method = coarse::Method::exact;
      break;
  }
  p.paper.rewards = {m.coarse.rewards.power_station, m.coarse.rewards.regular,
                     m.coarse.rewards.destination, m.coarse.rewards.no_fly};
  p.paper.learning.episodes = m.coarse.episodes;
  p.paper.learning.gamma = m.coarse.gamma;
  p.paper.learning.alpha = m.coarse.alpha;
  p.paper.learning.seed = seed;
  p.energy.learning.seed = seed;
  return p;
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

PlannerResult plan_mission(const mission::Mission& m, const PlannerOptions& opt) {
  PlannerResult res;
  res.plan = base_plan(m, opt);
  const GridSpec& g = m.grid;
  const auto progress = [&](std::string_view stage, double f) {
    if (opt.progress) opt.progress(stage, f);
  };

  const bool air = opt.airborne.has_value();
  if (air && (opt.coarse_only || opt.coarse_method == mission::CoarseMethod::paper)) {
    throw std::invalid_argument(
        "planner::plan_mission: a mid-air start needs a full plan with the energy or exact coarse "
        "method (the paper learner always starts at the mission's start)");
  }
  MacroCell cur = m.start;  // the coarse start: the UAV's macro cell when mid-air
  if (air) {
    const Eigen::Vector3d& p = opt.airborne->position_m;
    const auto c = geometry::macro_cell_of_checked(g, p.head<2>());
    if (!c || !p.allFinite() || !(opt.airborne->battery >= 0.0 && opt.airborne->battery <= 1.0)) {
      throw std::invalid_argument(
          "planner::plan_mission: the mid-air start must lie in the area with a battery in [0, 1]");
    }
    cur = *c;
  }
  const auto coarse_params_now = [&](const std::vector<double>& warm) {
    coarse::CoarseParams p = coarse_params(m, opt.coarse_method, opt.seed);
    p.energy.model.quantum = opt.coarse_energy_quantum;
    p.energy.warm_q = warm;
    if (air) {
      p.start_cell = to_coarse(cur);
      p.start_battery = opt.airborne->battery;
    }
    return p;
  };
  // A learner's "no route" says little about why: ask the exact solver on the same map, so that
  // the reason names the constraint (walled off vs a gap wider than the battery range).
  const auto infeasible_reason = [&](const coarse::MacroMap& map, const coarse::Route& r) {
    std::string why = r.reason.empty() ? "the coarse method found no feasible route" : r.reason;
    if (opt.coarse_method == mission::CoarseMethod::exact) return why;
    coarse::CoarseParams ep = coarse_params_now({});
    ep.method = coarse::Method::exact;
    ep.exact_policy = false;
    const coarse::Route ex = coarse::plan_coarse(map, ep).route;
    why = std::string(mission::to_string(opt.coarse_method)) + ": " + why;
    why += ex.feasible ? "; the exact solver finds a route of " + std::to_string(ex.moves()) +
                             " moves (the learner missed it)"
                       : "; exact solver: " + ex.reason;
    return why;
  };

  // --- Coarse only: the paper's accounting on the mission's own map. ---------------------------
  if (opt.coarse_only) {
    auto t0 = Clock::now();
    coarse::MacroMap map = coarse_only_map(m, &res.stats.notes);
    if (!m.base_stations.empty()) {
      for (const MacroCell& c : {m.start, m.destination}) {
        if (uncovered_cells(m)[geometry::macro_index(g, c)]) {
          res.plan.feasible = false;
          res.plan.reason = "cell " + geometry::to_string(c) + " (" +
                            (c == m.start ? "start" : "destination") +
                            ") has no covered voxel at any altitude";
          return res;
        }
      }
    }
    res.stats.coarse_map_s = seconds_since(t0);
    progress("coarse", 0.0);
    t0 = Clock::now();
    res.coarse = coarse::plan_coarse(map, coarse_params_now(opt.coarse_warm_q));
    res.stats.coarse_episodes = res.coarse.episodes_run;
    res.stats.coarse_s = seconds_since(t0);
    progress("coarse", 1.0);
    fill_route(res.plan, res.coarse);
    const coarse::Route& r = res.coarse.route;
    res.plan.feasible = r.feasible;
    res.plan.reason = r.feasible ? "" : infeasible_reason(map, r);
    res.plan.summary.time_s = r.time_s;
    res.plan.summary.distance_m = r.moves() * g.cell_m;
    // Uniform costs (SPEC --coarse-only accounting): every macro move draws the same energy.
    res.plan.summary.energy = r.moves() * (g.cell_m / (m.uav.speed_mps * m.uav.endurance_s));
    res.plan.summary.min_battery = r.min_battery;
    res.plan.summary.recharges =
        static_cast<int>(std::count_if(res.plan.route.begin(), res.plan.route.end(),
                                       [](const plan::RouteStep& s) { return s.recharge; }));
    res.plan.summary.coarse_steps = r.moves();
    return res;
  }

  // --- 1. Fine world: voxel maps of every macro cell and their hub fields. ---------------------
  auto t0 = Clock::now();
  progress("voxel maps", 0.0);
  const fine::FreeSpace space(m, fine::make_world(m), fine::make_coverage(m));
  FineWorld fw;
  fw.maps = fine::build_all_voxel_maps(space, opt.threads);
  res.stats.voxel_maps_s = seconds_since(t0);
  progress("voxel maps", 1.0);

  t0 = Clock::now();
  // Mid-air: the UAV joins the voxel grid of its cell at the nearest free voxel centre that a
  // free straight segment reaches (sampled like every other segment, fine::FreeSpace).
  std::optional<Seed> air_entry;
  if (air) {
    const Eigen::Vector3d& p = opt.airborne->position_m;
    const fine::FineVoxelMap& cm = fw.maps[geometry::macro_index(g, cur)];
    std::vector<std::pair<double, std::size_t>> cand;
    for (std::size_t v = 0; v < cm.voxel_count(); ++v) {
      if (cm.reasons[v] != 0) continue;
      const Eigen::Vector3d c = geometry::voxel_center_W(g, cur, geometry::voxel_from_index(g, v));
      cand.push_back({(c - p).norm(), v});
    }
    std::sort(cand.begin(), cand.end());
    constexpr std::size_t kMaxCandidates = 64;  // bounds the segment checks (nearest first)
    for (std::size_t k = 0; k < cand.size() && k < kMaxCandidates; ++k) {
      const Eigen::Vector3d c =
          geometry::voxel_center_W(g, cur, geometry::voxel_from_index(g, cand[k].second));
      if (space.segment_free(p, c)) {
        air_entry = Seed{cand[k].second, fine::segment_energy(p, c, m.uav),
                         fine::segment_time_s(p, c, m.uav)};
        break;
      }
    }
    if (!air_entry) {
      std::ostringstream why;
      why << "at t = " << opt.airborne->t_s << " s the UAV at (" << p.x() << ", " << p.y() << ", "
          << p.z() << ") m in cell " << geometry::to_string(cur)
          << " reaches no free voxel of its cell in a straight free segment";
      if (const std::uint8_t r = space.point_reasons(p); r != 0) {
        why << " (its position is no longer free: reasons 0x" << std::hex << int{r} << std::dec
            << ")";
      }
      res.plan.reason = why.str();
      return res;
    }
  }
  fw.fields.resize(fw.maps.size());
  detail::parallel_for(fw.maps.size(), opt.threads, [&](std::size_t i) {
    const bool here = air && i == geometry::macro_index(g, cur);
    fw.fields[i] = compute_fields(fw.maps[i], m, air, here ? air_entry : std::nullopt);
  });

  // --- 2. Coarse map from the fine one. ---------------------------------------------------------
  coarse::MacroMap map = mission_kinds_map(m);
  const CellFields& start_f = fw.fields[geometry::macro_index(g, m.start)];
  const CellFields& dest_f = fw.fields[geometry::macro_index(g, m.destination)];
  if (!air && (start_f.hub.empty() || !start_f.takeoff_ok)) {
    res.plan.reason = "no take-off is possible at the start pad " + geometry::to_string(m.start) +
                      " (blocked or uncovered from the ground to the first altitude)";
    return res;
  }
  if (dest_f.hub.empty() || !dest_f.landing_ok) {
    res.plan.reason = "no landing is possible at the destination pad " +
                      geometry::to_string(m.destination) +
                      " (blocked or uncovered from the first altitude to the ground)";
    return res;
  }
  std::string uncovered_list;  // cells blocked by coverage alone: one note, not one per cell
  int uncovered_count = 0;
  for (std::size_t i = 0; i < fw.maps.size(); ++i) {
    const MacroCell c = geometry::macro_from_index(g, i);
    const coarse::Cell cc = to_coarse(c);
    if (m.is_no_fly_cell(c)) continue;
    if (fw.fields[i].hub.empty() && !endpoint(m, c) && !(air && c == cur)) {
      map.set_kind(cc, coarse::CellKind::no_fly);
      const bool coverage_only = std::all_of(fw.maps[i].reasons.begin(), fw.maps[i].reasons.end(),
                                             [](std::uint8_t r) { return r == fine::kUncovered; });
      if (coverage_only) {
        ++uncovered_count;
        uncovered_list += (uncovered_list.empty() ? "" : " ") + geometry::to_string(c);
      } else {
        res.stats.notes.push_back("cell " + geometry::to_string(c) +
                                  " is impassable: " + fine::summary(fw.maps[i]));
      }
      continue;
    }
    if (map.is_power_station(cc) && c != m.start && fw.fields[i].pad_free.empty()) {
      map.set_kind(cc, coarse::CellKind::regular);
      res.stats.notes.push_back("power station " + geometry::to_string(c) +
                                " is unusable: every voxel over its pad is no-fly");
    }
  }
  if (uncovered_count > 0) {
    res.stats.notes.insert(
        res.stats.notes.begin(),
        std::to_string(uncovered_count) +
            " cells are no-fly for the coarse level: no voxel is covered: " + uncovered_list);
  }
  for (std::size_t i = 0; i < fw.maps.size(); ++i) {
    const MacroCell c = geometry::macro_from_index(g, i);
    for (coarse::Move cm : coarse::kAllMoves) {
      const Move face = to_geometry(cm);
      const MacroCell n = geometry::neighbour(c, face);
      if (!geometry::contains(g, n)) continue;
      const CellFields& fc = fw.fields[i];
      const CellFields& fn = fw.fields[geometry::macro_index(g, n)];
      double best_e = kInf, best_t = kInf;
      const bool from_ok = (air && c == cur) ? !fc.from_hub.empty() : !fc.hub.empty();
      const Move back = fine::opposite(face);  // the neighbour's face we arrive through
      if (from_ok && !fn.hub.empty()) {
        for (const fine::Entrance& e : fine::entrances(fw.maps[i], map_of(fw, g, n), face)) {
          const Eigen::Vector3d a = geometry::voxel_center_W(g, c, e.from);
          const Eigen::Vector3d b = geometry::voxel_center_W(g, n, e.to);
          const double en = fc.from_hub.energy_at(g, face, e.from) +
                            fine::segment_energy(a, b, m.uav) + fn.to_hub.energy_at(g, back, e.to);
          if (en < best_e) {
            best_e = en;
            best_t = fc.from_hub.time_at(g, face, e.from) + fine::segment_time_s(a, b, m.uav) +
                     fn.to_hub.time_at(g, back, e.to);
          }
        }
      }
      if (std::isfinite(best_e)) {
        map.set_energy(to_coarse(c), cm, best_e);
        map.set_time_s(to_coarse(c), cm, std::max(best_t, 1e-9));
      } else {
        map.set_open(to_coarse(c), cm, false);
      }
    }
  }
  res.stats.coarse_map_s = seconds_since(t0);

  // --- 3. Coarse route, refinement, feedback. ---------------------------------------------------
  RouteRefiner refiner(m, fw, opt);
  std::vector<double> warm = opt.coarse_warm_q;
  const bool warm_energy = !warm.empty() && opt.coarse_method == mission::CoarseMethod::energy;
  for (int attempt = 0;; ++attempt) {
    t0 = Clock::now();
    progress("coarse", 0.0);
    res.coarse =
        coarse::plan_coarse(map, coarse_params_now(warm_energy ? warm : std::vector<double>{}));
    res.stats.coarse_episodes += res.coarse.episodes_run;
    // A feedback re-plan changes a few moves of the map: the last table is a warm start too.
    if (warm_energy) warm = res.coarse.q;
    res.stats.coarse_s += seconds_since(t0);
    progress("coarse", 1.0);
    fill_route(res.plan, res.coarse);
    res.plan.summary.coarse_steps = res.coarse.route.moves();
    if (!res.coarse.route.feasible) {
      res.plan.feasible = false;
      res.plan.reason = infeasible_reason(map, res.coarse.route);
      if (attempt > 0) {
        res.plan.reason += " (after " + std::to_string(attempt) +
                           " re-plan(s) with costs refined by the fine level)";
      }
      return res;
    }
    std::vector<MacroCell> cells;
    std::vector<bool> recharge;
    for (const auto& s : res.coarse.route.steps) {
      cells.push_back(to_geometry(s.cell));
      recharge.push_back(s.recharge);
    }
    recharge.back() = false;  // landing at the destination ends the mission

    t0 = Clock::now();
    progress("refine", 0.0);
    std::optional<Voxel> first_entry;
    if (air_entry) first_entry = geometry::voxel_from_index(g, air_entry->state);
    Refinement ref = refiner.refine(cells, recharge, first_entry);
    if (ref.failure == RefineFailure::none && air_entry) {
      // The straight segment from the UAV's position to its entry voxel (never smoothed).
      const Eigen::Vector3d e = geometry::voxel_center_W(g, cur, *first_entry);
      ref.pieces.insert(ref.pieces.begin(), Piece{cur, 0, {opt.airborne->position_m, e}, false});
    }
    res.stats.refine_s += seconds_since(t0);
    res.stats.fine_fallbacks = ref.fallbacks;
    if (ref.failure == RefineFailure::takeoff || ref.failure == RefineFailure::landing) {
      res.plan.feasible = false;
      res.plan.reason = ref.reason;
      return res;
    }
    if (ref.failure == RefineFailure::move_blocked) {
      if (attempt >= opt.max_replans || ref.failed_index < 0) {
        res.plan.feasible = false;
        res.plan.reason = ref.reason + "; gave up after " + std::to_string(attempt) + " re-plan(s)";
        return res;
      }
      const std::size_t i = static_cast<std::size_t>(ref.failed_index);
      map.set_open(to_coarse(cells[i]), to_coarse(move_between(cells[i], cells[i + 1])), false);
      res.stats.notes.push_back("re-plan " + std::to_string(attempt + 1) + ": " + ref.reason +
                                "; move closed");
      ++res.stats.replans;
      continue;
    }
    progress("refine", 1.0);

    // Smoothing: every piece on its own (endpoints fixed), in parallel, deterministic.
    t0 = Clock::now();
    std::vector<fine::SmoothResult> smoothed(ref.pieces.size());
    const double top_m = g.altitudes_m.back();
    res.stats.energy_before_smoothing = stitch(ref.pieces, m, opt.airborne).energy;
    if (opt.smooth) {
      progress("smooth", 0.0);
      detail::parallel_for(ref.pieces.size(), opt.threads, [&](std::size_t p) {
        if (ref.pieces[p].points.size() < 3) return;
        smoothed[p] = fine::smooth_path(ref.pieces[p].points, space, m.uav, fine::SmoothParams{},
                                        fine::macro_bounds_W(g, ref.pieces[p].cell, top_m));
      });
      for (std::size_t p = 0; p < ref.pieces.size(); ++p) {
        if (!smoothed[p].waypoints_W.empty()) ref.pieces[p].points = smoothed[p].waypoints_W;
      }
      progress("smooth", 1.0);
    }
    res.stats.smooth_s += seconds_since(t0);
    res.stats.refined_cells = static_cast<int>(cells.size());

    Stitched st = stitch(ref.pieces, m, opt.airborne);
    res.stats.energy_after_smoothing = st.energy;
    if (st.first_violation_route_index >= 0) {
      // The fine level needs more energy than the coarse level assumed on this leg: raise the
      // leg's move energies by the measured ratio and re-plan (DESIGN "feed the true cost back").
      const int v = st.first_violation_route_index;
      int a = std::max(v - 1, 0);  // the leg starts at the last recharge (or take-off) before v
      while (a > 0 && !recharge[static_cast<std::size_t>(a)]) --a;
      double estimate = 0.0;
      for (int i = a; i < v; ++i) {
        estimate += map.energy(to_coarse(cells[static_cast<std::size_t>(i)]),
                               to_coarse(move_between(cells[static_cast<std::size_t>(i)],
                                                      cells[static_cast<std::size_t>(i) + 1])));
      }
      double real = 0.0;
      for (std::size_t w = 1; w < st.waypoints.size(); ++w) {
        const int ri = st.waypoint_route_index[w];
        if (ri > a && ri <= v) {
          real += fine::segment_energy(st.waypoints[w - 1].position_m, st.waypoints[w].position_m,
                                       m.uav);
        }
      }
      if (attempt >= opt.max_replans || v == 0) {
        res.plan.feasible = false;
        res.plan.reason = "the refined trajectory empties the battery before " +
                          geometry::to_string(cells[static_cast<std::size_t>(v)]) + " (minimum " +
                          std::to_string(st.min_battery) + " < " +
                          std::to_string(m.uav.min_battery) + ") after " + std::to_string(attempt) +
                          " re-plan(s)";
        return res;
      }
      const double ratio = std::max(1.05, 1.02 * real / std::max(estimate, 1e-12));
      for (int i = a; i < v; ++i) {
        const coarse::Cell c = to_coarse(cells[static_cast<std::size_t>(i)]);
        const coarse::Move mv = to_coarse(move_between(cells[static_cast<std::size_t>(i)],
                                                       cells[static_cast<std::size_t>(i) + 1]));
        map.set_energy(c, mv, map.energy(c, mv) * ratio);
      }
      std::ostringstream note;
      note << "re-plan " << attempt + 1 << ": leg "
           << geometry::to_string(cells[static_cast<std::size_t>(a)]) << " -> "
           << geometry::to_string(cells[static_cast<std::size_t>(v)]) << " needs " << real
           << " of a battery, the coarse level assumed " << estimate << "; costs raised x" << ratio;
      res.stats.notes.push_back(note.str());
      ++res.stats.replans;
      continue;
    }

    res.plan.trajectory = std::move(st.waypoints);
    res.plan.feasible = true;
    res.plan.reason.clear();
    plan::PlanSummary& s = res.plan.summary;
    s.time_s = res.plan.trajectory.back().t_s;
    s.distance_m = st.distance_m;
    s.energy = st.energy;
    s.min_battery = st.min_battery;
    s.recharges = static_cast<int>(std::count_if(
        res.plan.trajectory.begin(), res.plan.trajectory.end(),
        [](const plan::Waypoint& w) { return w.event == plan::WaypointEvent::recharge; }));
    s.coarse_steps = res.coarse.route.moves();
    return res;
  }
}

}  // namespace uavplan::planner
