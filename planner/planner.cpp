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
#include "mission/uav_model.hpp"
#include "planner/coarse_adapter.hpp"
#include "planner/detail/parallel.hpp"
#include "planner/macro_costs.hpp"
#include "planner/refine.hpp"
#include "planner/trajectory.hpp"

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

plan::Plan base_plan(const mission::Mission& m, const PlannerOptions& opt) {
  plan::Plan p;
  p.mission = m.name;
  p.coarse_method = mission::to_string(opt.coarse_method);
  p.fine_method = mission::to_string(opt.fine_method);
  p.seed = opt.seed;
  p.coarse_only = opt.coarse_only;
  return p;
}

}  // namespace

PlannerOptions options_from_mission(const mission::Mission& m) {
  PlannerOptions o;
  o.coarse_method = m.coarse.method;
  o.fine_method = m.fine.method;
  o.seed = m.seed;
  return o;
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
    if (air) p.start = coarse::StartState{to_coarse(cur), opt.airborne->battery};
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
    res.plan.summary.energy = r.moves() * mission::macro_move_energy(m.uav, g.cell_m);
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
  std::optional<fine::FieldSeed> air_entry;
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
        air_entry = fine::FieldSeed{cand[k].second, mission::segment_energy(m.uav, p, c),
                                    mission::segment_time_s(m.uav, p, c)};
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
                            mission::segment_energy(m.uav, a, b) +
                            fn.to_hub.energy_at(g, back, e.to);
          if (en < best_e) {
            best_e = en;
            best_t = fc.from_hub.time_at(g, face, e.from) + mission::segment_time_s(m.uav, a, b) +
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
          real += mission::segment_energy(m.uav, st.waypoints[w - 1].position_m,
                                          st.waypoints[w].position_m);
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
