#include "planner/planner.hpp"

#include <chrono>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "coarse/lazy_exact.hpp"
#include "fine/free_space.hpp"
#include "fine/smoothing.hpp"
#include "fine/voxel_map.hpp"
#include "geometry/grid.hpp"
#include "planner/coarse_adapter.hpp"
#include "planner/incremental_world.hpp"
#include "planner/lazy_world.hpp"
#include "planner/macro_costs.hpp"
#include "planner/refine.hpp"
#include "planner/trajectory.hpp"
#include "util/parallel.hpp"

namespace uavplan::planner {
namespace {

using geometry::MacroCell;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

plan::Plan base_plan(const mission::Mission& m, const PlannerOptions& opt) {
  plan::Plan p;
  p.mission = m.name;
  p.coarse_method = opt.coarse_method;
  p.fine_method = opt.fine_method;
  p.seed = opt.seed;
  p.coarse_only = opt.coarse_only;
  return p;
}

// The macro cell of a mid-air start (std::nullopt without one); misuse throws.
std::optional<MacroCell> airborne_cell(const mission::Mission& m, const PlannerOptions& opt) {
  if (!opt.airborne) return std::nullopt;
  if (opt.coarse_only || opt.coarse_method == mission::CoarseMethod::paper) {
    throw std::invalid_argument(
        "planner::plan_mission: a mid-air start needs a full plan with the energy or exact coarse "
        "method (the paper learner always starts at the mission's start)");
  }
  const Eigen::Vector3d& p = opt.airborne->position_m;
  const auto c = geometry::macro_cell_of_checked(m.grid, p.head<2>());
  if (!c || !p.allFinite() || !(opt.airborne->battery >= 0.0 && opt.airborne->battery <= 1.0)) {
    throw std::invalid_argument(
        "planner::plan_mission: the mid-air start must lie in the area with a battery in [0, 1]");
  }
  return c;
}

// One plan_mission call: the stages of the two-level loop over shared state.
class TwoLevelPlanning {
 public:
  TwoLevelPlanning(const mission::Mission& m, const PlannerOptions& opt)
      : m_(m),
        opt_(opt),
        air_cell_(airborne_cell(m, opt)),
        warm_(opt.coarse_warm_q),
        lazy_(plans_lazily(opt, m.grid)) {
    res_.plan = base_plan(m, opt);
    if (air_cell_) start_ = coarse::StartState{to_coarse(*air_cell_), opt.airborne->battery};
  }

  /// The fine world once run() has built it (PlannerOptions::keep_world); null before.
  std::shared_ptr<const FineWorld> take_world() {
    if (fw_.maps.empty() || fw_.fields.size() != fw_.maps.size()) return nullptr;
    return std::make_shared<const FineWorld>(std::move(fw_));
  }

  PlannerResult run() {
    if (opt_.coarse_only) {
      plan_coarse_only();
      return std::move(res_);
    }
    // fine world → macro costs → loop { coarse → refine → smooth → stitch → feedback }; the
    // lazy planner builds the fine world along the coarse search instead (planner/lazy_world).
    if (lazy_) {
      if (!build_lazy_world()) return std::move(res_);
    } else if (!build_fine_world() || !derive_macro_costs()) {
      return std::move(res_);
    }
    RouteRefiner refiner(fw_, m_.uav, opt_.fine_method, opt_.seed);
    for (int attempt = 0;; ++attempt) {
      if (!plan_coarse_route(attempt)) return std::move(res_);
      const RouteCells route = route_cells(res_.coarse.route);
      if (lazy_) fw_ = lazy_world_->route_world(route.cells);  // the refiner reads fw_
      Refinement ref = refine(refiner, route);
      if (ref.failure != RefineFailure::none) {
        if (!close_blocked_move(ref, route, attempt)) return std::move(res_);
        continue;
      }
      smooth(ref.pieces);
      res_.stats.refined_cells = static_cast<int>(route.cells.size());
      Stitched st = stitch(ref.pieces, m_.uav, opt_.airborne);
      res_.stats.energy_after_smoothing = st.energy;
      if (st.first_violation_route_index >= 0) {
        if (!raise_overrun_leg(st, route, attempt)) return std::move(res_);
        continue;
      }
      res_.plan.trajectory = std::move(st.waypoints);
      res_.plan.feasible = true;
      res_.plan.reason.clear();
      res_.plan.summary = summarize(res_.plan, m_.uav);
      return std::move(res_);
    }
  }

 private:
  void progress(std::string_view stage, double f) const {
    if (opt_.progress) opt_.progress(stage, f);
  }

  coarse::CoarseParams coarse_params_with(const std::vector<double>& warm_q) const {
    coarse::CoarseParams p = coarse_params(m_, opt_.coarse_method, opt_.seed);
    p.energy.model.quantum = opt_.coarse_energy_quantum;
    p.energy.warm_q = warm_q;
    p.start = start_;
    return p;
  }

  // A learner's "no route" says little about why: ask the exact solver on the same map, so that
  // the reason names the constraint (walled off vs a gap wider than the battery range).
  std::string infeasible_reason(const coarse::MacroMap& map, const coarse::Route& r) const {
    std::string why = r.reason.empty() ? "the coarse method found no feasible route" : r.reason;
    if (opt_.coarse_method == mission::CoarseMethod::exact || lazy_) return why;
    coarse::CoarseParams ep = coarse_params_with({});
    ep.method = coarse::Method::exact;
    ep.exact_policy = false;
    const coarse::Route ex = coarse::plan_coarse(map, ep).route;
    why = std::string(mission::to_string(opt_.coarse_method)) + ": " + why;
    why += ex.feasible ? "; the exact solver finds a route of " + std::to_string(ex.moves()) +
                             " moves (the learner missed it)"
                       : "; exact solver: " + ex.reason;
    return why;
  }

  // SPEC --coarse-only: the paper's accounting on the mission's own map.
  void plan_coarse_only() {
    auto t0 = Clock::now();
    const coarse::MacroMap map = coarse_only_map(m_, &res_.stats.notes);
    const std::vector<std::uint8_t> uncovered = uncovered_cells(m_);
    for (const MacroCell& c : {m_.start, m_.destination}) {
      if (uncovered[geometry::macro_index(m_.grid, c)]) {
        res_.plan.feasible = false;
        res_.plan.reason = "cell " + geometry::to_string(c) + " (" +
                           (c == m_.start ? "start" : "destination") +
                           ") has no covered voxel at any altitude";
        return;
      }
    }
    res_.stats.coarse_map_s = seconds_since(t0);
    progress("coarse", 0.0);
    t0 = Clock::now();
    res_.coarse = coarse::plan_coarse(map, coarse_params_with(opt_.coarse_warm_q));
    res_.stats.coarse_episodes = res_.coarse.episodes_run;
    res_.stats.coarse_s = seconds_since(t0);
    progress("coarse", 1.0);
    fill_route(res_.plan, res_.coarse);
    const coarse::Route& r = res_.coarse.route;
    res_.plan.feasible = r.feasible;
    res_.plan.reason = r.feasible ? "" : infeasible_reason(map, r);
    res_.plan.summary = summarize(r, res_.plan, m_);
  }

  // 1. Fine world: voxel maps of every macro cell, a mid-air start's entry, the hub fields.
  bool build_fine_world() {
    auto t0 = Clock::now();
    progress("voxel maps", 0.0);
    space_.emplace(m_, fine::make_world(m_), fine::make_coverage(m_));
    fw_.grid = m_.grid;
    if (opt_.reuse_world) {
      fw_.maps = reuse_voxel_maps(*opt_.reuse_world, *space_, opt_.threads);
      res_.stats.cells_built = rebuilt_count(*opt_.reuse_world);
    } else {
      fw_.maps = fine::build_all_voxel_maps(*space_, opt_.threads);
      res_.stats.cells_built = fw_.maps.size();
    }
    res_.stats.voxel_maps_s = seconds_since(t0);
    progress("voxel maps", 1.0);
    coarse_map_t0_ = Clock::now();
    if (air_cell_) {
      fw_.air = find_air_entry(fw_.map(*air_cell_), *space_, *opt_.airborne, m_.uav);
      if (!fw_.air) {
        res_.plan.reason = no_air_entry_reason(*space_, *opt_.airborne, *air_cell_);
        return false;
      }
    }
    if (opt_.reuse_world) {
      reuse_hub_fields(fw_, m_, *opt_.reuse_world, opt_.threads);
    } else {
      compute_hub_fields(fw_, m_, opt_.threads);
    }
    return true;
  }

  // 1'. Lazy fine world: the bounds map and heuristic, the endpoints' cells (and a mid-air
  //     start's entry); everything else is built when the coarse search pops one of its moves.
  bool build_lazy_world() {
    auto t0 = Clock::now();
    progress("coarse bounds", 0.0);
    space_.emplace(m_, fine::make_world(m_), fine::make_coverage(m_));
    lazy_world_.emplace(m_, *space_, air_cell_.has_value(), opt_.lazy_cache_cells);
    if (air_cell_ && !lazy_world_->set_air(*opt_.airborne, *air_cell_)) {
      res_.plan.reason = no_air_entry_reason(*space_, *opt_.airborne, *air_cell_);
      return false;
    }
    lazy_costs_.emplace(*lazy_world_, m_);
    map_.emplace(lazy_costs_->bounds_map(opt_.threads));
    heuristic_s_ = coarse::battery_time_to_destination_s(*map_);
    for (const MacroCell& c : {air_cell_.value_or(m_.start), m_.destination})
      lazy_costs_->resolve(*map_, c);
    const bool airborne = air_cell_.has_value();
    const auto start_cell = lazy_world_->get(m_.start);
    const auto dest_cell = lazy_world_->get(m_.destination);
    fw_.air = lazy_world_->air();
    if (auto why = pad_failure(start_cell->fields, dest_cell->fields, airborne, m_)) {
      res_.plan.reason = std::move(*why);
      finish_lazy_stats();
      return false;
    }
    res_.stats.coarse_map_s = seconds_since(t0);
    progress("coarse bounds", 1.0);
    return true;
  }

  // 3a'. The lazy coarse search: exact by lazy A* on the bounds map. The energy learner learns
  //      on the corridor that search evaluated (coarse_on_corridor).
  void plan_coarse_lazily() {
    const double build0 = lazy_world_->build_s();
    const coarse::StartState from = start_.value_or(coarse::StartState{to_coarse(m_.start), 1.0});
    coarse::LazyExactStats st;
    coarse::CoarseResult cr;
    cr.route = coarse::solve_exact_lazy(*map_, *lazy_costs_, heuristic_s_, from, &st);
    res_.stats.lazy.labels_settled += st.labels_settled;
    res_.stats.lazy.labels_pushed += st.labels_pushed;
    res_.stats.lazy.pending_pushed += st.pending_pushed;
    if (opt_.coarse_method == mission::CoarseMethod::energy) {
      cr = learn_on_corridor(cr.route);
      res_.stats.coarse_episodes += cr.episodes_run;
    }
    res_.coarse = std::move(cr);
    for (std::string& n : lazy_costs_->take_notes()) res_.stats.notes.push_back(std::move(n));
    const double built = lazy_world_->build_s() - build0;
    res_.stats.voxel_maps_s += built;
    res_.stats.coarse_s -= built;  // the caller adds the whole wall time of the search
    finish_lazy_stats();
  }

  // The energy learner on the corridor: the cells the lazy exact search resolved, as a map of
  // their bounding rectangle in which every other cell is no-fly and every move between two
  // corridor cells has its true price (evaluated now where the search did not need it; both
  // cells are built). The learner's state space is that rectangle × battery levels, not the
  // grid's; its route is mapped back. `exact`: the lazy exact answer (an infeasible one ends
  // here: outside the corridor there is nothing the learner could use).
  coarse::CoarseResult learn_on_corridor(const coarse::Route& exact) {
    coarse::CoarseResult out;
    if (!exact.feasible) {
      out.route = exact;
      out.route.reason =
          "energy (route policy, learning on the exact search's corridor): " + exact.reason;
      return out;
    }
    const geometry::GridSpec& g = m_.grid;
    int r0 = m_.start.row, r1 = m_.start.row, c0 = m_.start.col, c1 = m_.start.col;
    for (std::size_t i = 0; i < g.macro_count(); ++i) {
      const MacroCell c = geometry::macro_from_index(g, i);
      if (!lazy_costs_->resolved(c)) continue;
      r0 = std::min(r0, c.row), r1 = std::max(r1, c.row);
      c0 = std::min(c0, c.col), c1 = std::max(c1, c.col);
    }
    const int rows = r1 - r0 + 1, cols = c1 - c0 + 1;
    const auto local = [&](const MacroCell& c) { return coarse::Cell{c.row - r0, c.col - c0}; };
    coarse::MacroMap sub(rows, cols);
    sub.set_endpoints(local(m_.start), local(m_.destination));
    sub.set_recharge_s(map_->recharge_s());
    sub.set_min_battery(map_->min_battery());
    for (int r = 0; r < rows; ++r) {
      for (int c = 0; c < cols; ++c) {
        const MacroCell gc{r + r0, c + c0};
        const coarse::Cell lc{r, c};
        const bool in = lazy_costs_->resolved(gc);
        if (lc != sub.start() && lc != sub.destination())
          sub.set_kind(lc, in ? map_->kind(to_coarse(gc)) : coarse::CellKind::no_fly);
        for (coarse::Move mv : coarse::kAllMoves) {
          const MacroCell gn = geometry::neighbour(gc, to_geometry(mv));
          if (!sub.contains(local(gn))) continue;
          if (!in || !lazy_costs_->resolved(gn)) {
            sub.set_open(lc, mv, false);
            continue;
          }
          if (!lazy_costs_->evaluated(to_coarse(gc), mv))
            lazy_costs_->evaluate(*map_, to_coarse(gc), mv);
          const bool open = map_->open(to_coarse(gc), mv);
          sub.set_open(lc, mv, open);
          if (!open) continue;
          sub.set_energy(lc, mv, map_->energy(to_coarse(gc), mv));
          sub.set_time_s(lc, mv, map_->time_s(to_coarse(gc), mv));
        }
      }
    }
    coarse::CoarseParams p = coarse_params_with({});
    if (start_) p.start = coarse::StartState{local(to_geometry(start_->cell)), start_->battery};
    // The battery quantum: an eighth of the least move energy of the whole grid's BOUNDS (the
    // eager learner's rule, coarse::EnergyModelParams::quantum, on a lower bound of the grid's
    // least move): never coarser than the eager learner's, whatever the corridor holds.
    if (p.energy.model.quantum <= 0.0) p.energy.model.quantum = exact_min_energy(*map_) / 8.0;
    // The learner's table is states × 5 doubles: refuse a corridor whose table would not fit
    // the bounded memory this mode promises (the exact method has no such table).
    const double states = static_cast<double>(rows) * cols * (1.0 + 1.0 / p.energy.model.quantum);
    if (states > kMaxCorridorStates) {
      out.route.reason = "energy (route policy): the exact search's corridor spans " +
                         std::to_string(rows) + " x " + std::to_string(cols) + " cells, about " +
                         std::to_string(static_cast<long long>(states)) +
                         " learner states (limit " +
                         std::to_string(static_cast<long long>(kMaxCorridorStates)) +
                         "); plan it with --coarse exact, or --policy full on a smaller area";
      return out;
    }
    out = coarse::plan_coarse(sub, p);
    for (coarse::RouteStep& step : out.route.steps) {
      step.cell.row += r0;
      step.cell.col += c0;
    }
    out.policy.clear();  // the corridor's letters are no Fig. 2 policy of the grid
    out.q.clear();       // ... and its table no warm start for the grid
    if (!out.route.feasible) {
      out.route.reason =
          "energy (route policy, learning on the exact search's corridor): " + out.route.reason +
          "; the exact solver finds a route of " + std::to_string(exact.moves()) +
          " moves (the learner missed it)";
    }
    return out;
  }

  // The least open move energy of a map (the energy learner's quantum is an eighth of it).
  static double exact_min_energy(const coarse::MacroMap& map) {
    double e = 1.0;
    for (int i = 0; i < map.num_cells(); ++i) {
      for (coarse::Move mv : coarse::kAllMoves) {
        if (map.open(map.cell(i), mv)) e = std::min(e, map.energy(map.cell(i), mv));
      }
    }
    return e;
  }

  /// Largest energy-learner state space a route-policy plan accepts (≈ 0.7 GB of Q table).
  static constexpr double kMaxCorridorStates = 16.0 * 1024 * 1024;

  void finish_lazy_stats() {
    const LazyFineStats search = res_.stats.lazy;
    res_.stats.lazy = lazy_world_->stats();
    res_.stats.lazy.labels_settled = search.labels_settled;
    res_.stats.lazy.labels_pushed = search.labels_pushed;
    res_.stats.lazy.pending_pushed = search.pending_pushed;
    res_.stats.cells_built = static_cast<std::size_t>(res_.stats.lazy.cells_built);
  }

  // 2. Macro costs: the coarse map from the fine one.
  bool derive_macro_costs() {
    if (auto why = pad_failure(fw_, m_)) {
      res_.plan.reason = std::move(*why);
      return false;
    }
    map_.emplace(derive_macro_map(fw_, m_, &res_.stats.notes));
    res_.stats.coarse_map_s = seconds_since(coarse_map_t0_);
    return true;
  }

  // 3a. Coarse: route and recharge stops on the current map; false when there is none.
  bool plan_coarse_route(int attempt) {
    const auto t0 = Clock::now();
    progress("coarse", 0.0);
    const bool warm_energy =
        !lazy_ && !warm_.empty() && opt_.coarse_method == mission::CoarseMethod::energy;
    if (lazy_) {
      plan_coarse_lazily();
    } else {
      coarse::CoarseParams p = coarse_params_with(warm_energy ? warm_ : std::vector<double>{});
      p.exact_policy = resolved_policy(opt_, m_.grid) == PolicyScope::full;
      res_.coarse = coarse::plan_coarse(*map_, p);
      if (resolved_policy(opt_, m_.grid) != PolicyScope::full) res_.coarse.policy.clear();
    }
    res_.stats.coarse_episodes += res_.coarse.episodes_run;
    // A feedback re-plan changes a few moves of the map: the last table is a warm start too.
    if (warm_energy) warm_ = res_.coarse.q;
    res_.stats.coarse_s += seconds_since(t0);
    progress("coarse", 1.0);
    fill_route(res_.plan, res_.coarse);
    res_.plan.summary.coarse_steps = res_.coarse.route.moves();
    if (res_.coarse.route.feasible) return true;
    res_.plan.feasible = false;
    res_.plan.reason = infeasible_reason(*map_, res_.coarse.route);
    if (attempt > 0) {
      res_.plan.reason += " (after " + std::to_string(attempt) +
                          " re-plan(s) with costs refined by the fine level)";
    }
    return false;
  }

  // 3b. Refine: every macro cell of the route with the fine method.
  Refinement refine(RouteRefiner& refiner, const RouteCells& route) {
    const auto t0 = Clock::now();
    progress("refine", 0.0);
    Refinement ref = refiner.refine(route);
    res_.stats.refine_s += seconds_since(t0);
    res_.stats.fine_fallbacks = refiner.fallbacks();
    if (ref.failure == RefineFailure::none) progress("refine", 1.0);
    return ref;
  }

  // Feedback of a failed refinement: close the move that does not refine and re-plan; false when
  // the plan fails instead (take-off or landing impossible, or out of re-plans).
  bool close_blocked_move(const Refinement& ref, const RouteCells& route, int attempt) {
    res_.plan.feasible = false;
    if (ref.failure == RefineFailure::takeoff || ref.failure == RefineFailure::landing) {
      res_.plan.reason = ref.reason;
      return false;
    }
    if (attempt >= opt_.max_replans || ref.failed_index < 0) {
      res_.plan.reason = ref.reason + "; gave up after " + std::to_string(attempt) + " re-plan(s)";
      return false;
    }
    const auto i = static_cast<std::size_t>(ref.failed_index);
    map_->set_open(to_coarse(route.cells[i]),
                   to_coarse(move_between(route.cells[i], route.cells[i + 1])), false);
    res_.stats.notes.push_back("re-plan " + std::to_string(attempt + 1) + ": " + ref.reason +
                               "; move closed");
    ++res_.stats.replans;
    return true;
  }

  // 3c. Smooth: every piece on its own (endpoints fixed), in parallel, deterministic.
  void smooth(std::vector<Piece>& pieces) {
    const auto t0 = Clock::now();
    res_.stats.energy_before_smoothing = stitch(pieces, m_.uav, opt_.airborne).energy;
    if (opt_.smooth) {
      progress("smooth", 0.0);
      std::vector<fine::SmoothResult> smoothed(pieces.size());
      const double top_m = m_.grid.altitudes_m.back();
      util::parallel_for(pieces.size(), opt_.threads, [&](std::size_t p) {
        if (pieces[p].points.size() < 3) return;
        smoothed[p] = fine::smooth_path(pieces[p].points, *space_, m_.uav, fine::SmoothParams{},
                                        fine::macro_bounds_W(m_.grid, pieces[p].cell, top_m));
      });
      for (std::size_t p = 0; p < pieces.size(); ++p) {
        if (!smoothed[p].waypoints_W.empty()) pieces[p].points = smoothed[p].waypoints_W;
      }
      progress("smooth", 1.0);
    }
    res_.stats.smooth_s += seconds_since(t0);
  }

  // 3d. Feedback of a battery overrun: the fine level needs more energy than the coarse level
  // assumed on a leg; raise the leg's move energies by the measured ratio and re-plan. False when
  // the plan fails instead (the first leg, or out of re-plans).
  bool raise_overrun_leg(const Stitched& st, const RouteCells& route, int attempt) {
    const LegOverrun o = measure_overrun(st, route, *map_, m_.uav);
    const MacroCell& at = route.cells[static_cast<std::size_t>(o.last)];
    if (attempt >= opt_.max_replans || o.last == 0) {
      res_.plan.feasible = false;
      res_.plan.reason = "the refined trajectory empties the battery before " +
                         geometry::to_string(at) + " (minimum " + std::to_string(st.min_battery) +
                         " < " + std::to_string(m_.uav.min_battery) + ") after " +
                         std::to_string(attempt) + " re-plan(s)";
      return false;
    }
    raise_leg_costs(*map_, route, o);
    std::ostringstream note;
    note << "re-plan " << attempt + 1 << ": leg "
         << geometry::to_string(route.cells[static_cast<std::size_t>(o.first)]) << " -> "
         << geometry::to_string(at) << " needs " << o.real
         << " of a battery, the coarse level assumed " << o.estimate << "; costs raised x"
         << o.ratio;
    res_.stats.notes.push_back(note.str());
    ++res_.stats.replans;
    return true;
  }

  const mission::Mission& m_;
  const PlannerOptions& opt_;
  const std::optional<MacroCell> air_cell_;  // a mid-air start's macro cell
  std::optional<coarse::StartState> start_;  // ... and its coarse start state
  std::vector<double> warm_;                 // the energy learner's warm start
  PlannerResult res_;
  std::optional<fine::FreeSpace> space_;
  FineWorld fw_;
  std::optional<coarse::MacroMap> map_;  // from derive_macro_costs on (lazy: the bounds map)
  const bool lazy_;                      // plans_lazily: the fine level along the search
  std::optional<LazyFineWorld> lazy_world_;
  std::optional<LazyMacroCosts> lazy_costs_;
  std::vector<double> heuristic_s_;  // lazy: admissible battery-aware time to go
  Clock::time_point coarse_map_t0_;
};

}  // namespace

const char* to_string(PolicyScope p) {
  switch (p) {
    case PolicyScope::automatic:
      return "auto";
    case PolicyScope::full:
      return "full";
    case PolicyScope::route:
      return "route";
  }
  return "?";
}

PolicyScope resolved_policy(const PlannerOptions& o, const geometry::GridSpec& g) {
  if (o.policy != PolicyScope::automatic) return o.policy;
  return static_cast<double>(g.rows) * g.cols <= kAutoFullPolicyCells ? PolicyScope::full
                                                                      : PolicyScope::route;
}

bool plans_lazily(const PlannerOptions& o, const geometry::GridSpec& g) {
  // Incremental re-planning reuses and keeps a whole (eager) fine world.
  return !o.eager && !o.coarse_only && resolved_policy(o, g) == PolicyScope::route &&
         o.coarse_method != mission::CoarseMethod::paper && !o.reuse_world && !o.keep_world;
}

PlannerOptions options_from_mission(const mission::Mission& m) {
  PlannerOptions o;
  o.coarse_method = m.coarse.method;
  o.fine_method = m.fine.method;
  o.seed = m.seed;
  return o;
}

PlannerResult plan_mission(const mission::Mission& m, const PlannerOptions& options) {
  TwoLevelPlanning planning(m, options);
  PlannerResult r = planning.run();
  if (options.keep_world) r.world = planning.take_world();
  return r;
}

}  // namespace uavplan::planner
