// planner/fleet — coarse CBS, single-UAV refinement per UAV, then pad and separation waits.
#include "planner/fleet.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "fine/free_space.hpp"
#include "fine/smoothing.hpp"
#include "fine/voxel_map.hpp"
#include "mission/uav_model.hpp"
#include "planner/coarse_adapter.hpp"
#include "planner/macro_costs.hpp"
#include "planner/refine.hpp"
#include "planner/trajectory.hpp"
#include "util/parallel.hpp"
#include "util/seed.hpp"

namespace uavplan::planner {
namespace {

using geometry::MacroCell;
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string fmt(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

/// Pads per cell for the coarse search: a station's pads at every station (the fleet's starts
/// included) and at every endpoint; 0 elsewhere.
std::vector<int> pads_per_cell(const mission::Mission& m) {
  std::vector<int> pads(m.grid.macro_count(), 0);
  for (std::size_t i = 0; i < pads.size(); ++i) {
    const MacroCell c = geometry::macro_from_index(m.grid, i);
    bool endpoint = false;
    for (const auto& u : m.fleet) endpoint = endpoint || c == u.start || c == u.destination;
    if (endpoint || m.is_power_station(c)) pads[i] = m.pads_at(c);
  }
  return pads;
}

coarse::FleetProblem coarse_problem(const mission::Mission& m,
                                    const std::vector<coarse::MacroMap>& maps,
                                    const FleetOptions& fo) {
  coarse::FleetProblem p;
  for (std::size_t i = 0; i < maps.size(); ++i) p.agents.push_back({maps[i], m.fleet[i].depart_s});
  p.pads = pads_per_cell(m);
  p.tick_s = fo.tick_s;
  p.hover_energy_per_s = mission::hover_energy(m.uav, 1.0);
  p.objective = fo.objective;
  p.max_nodes = fo.max_nodes;
  return p;
}

/// The coarse reason with the UAV's id instead of its index.
std::string named_reason(const mission::Mission& m, const coarse::FleetResult& r) {
  if (r.blocked_agent < 0) return r.reason;
  const std::string prefix = "UAV " + std::to_string(r.blocked_agent);
  std::string why = r.reason;
  if (why.rfind(prefix, 0) == 0) why = why.substr(prefix.size());
  return "UAV \"" + m.fleet[static_cast<std::size_t>(r.blocked_agent)].id + "\"" + why;
}

RouteCells route_of(const coarse::FleetPath& f) {
  RouteCells r;
  for (std::size_t i = 0; i < f.stops.size(); ++i) {
    r.cells.push_back(to_geometry(f.stops[i].cell));
    r.recharge.push_back(f.stops[i].recharge && i > 0 && i + 1 < f.stops.size());
  }
  return r;
}

std::vector<plan::RouteStep> route_steps(const coarse::FleetPath& f) {
  std::vector<plan::RouteStep> out;
  for (std::size_t i = 0; i < f.stops.size(); ++i) {
    const auto& s = f.stops[i];
    out.push_back({to_geometry(s.cell), s.battery, s.recharge && i + 1 < f.stops.size()});
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// The fine schedule: a stitched trajectory (times from 0, no waits) plus the UAV's departure and
// its waits on the pad at the take-off and after every recharge.

struct Timed {
  std::vector<plan::Waypoint> w;  ///< with mission times and wait_s
  MacroCell start, destination;
  std::vector<MacroCell> cells;  ///< macro cell of every waypoint
};

struct Hold {
  MacroCell cell;
  double from_s, to_s;
  std::size_t uav;
};

/// Leaves waypoint i at: t_s + recharge_s (recharge) + wait_s.
double leave_s(const plan::Waypoint& w, double recharge_s) {
  return w.t_s + (w.event == plan::WaypointEvent::recharge ? recharge_s : 0.0) + w.wait_s;
}

/// Mission times of `base` (times from 0) departing at depart_s with the given waits at the
/// pad-stop waypoints (index → wait).
void retime(const std::vector<plan::Waypoint>& base, double depart_s,
            const std::vector<double>& wait, double recharge_s, std::vector<plan::Waypoint>& out) {
  out = base;
  double shift = depart_s;
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i].t_s = base[i].t_s + shift;
    out[i].wait_s = wait[i];
    shift += wait[i];
  }
  (void)recharge_s;
}

std::vector<Hold> holds_of(const Timed& t, std::size_t uav, double recharge_s) {
  std::vector<Hold> h;
  for (std::size_t i = 0; i < t.w.size(); ++i) {
    const plan::Waypoint& w = t.w[i];
    if (w.event == plan::WaypointEvent::takeoff || w.event == plan::WaypointEvent::recharge) {
      h.push_back({t.cells[i], w.t_s, leave_s(w, recharge_s), uav});
    } else if (w.event == plan::WaypointEvent::land) {
      h.push_back({t.cells[i], w.t_s, kInf, uav});
    }
  }
  return h;
}

/// True when `h` fits the pads of its cell next to `others` (closed-open intervals).
bool fits(const Hold& h, const std::vector<Hold>& others, int pads) {
  if (!(h.to_s > h.from_s)) return true;
  std::vector<double> starts{h.from_s};
  std::vector<const Hold*> at;
  for (const Hold& o : others) {
    if (o.cell == h.cell && o.from_s < h.to_s && h.from_s < o.to_s && o.to_s > o.from_s) {
      at.push_back(&o);
      if (o.from_s > h.from_s) starts.push_back(o.from_s);
    }
  }
  for (double t : starts) {
    int k = 1;
    for (const Hold* o : at) k += (o->from_s <= t && t < o->to_s) ? 1 : 0;
    if (k > pads) return false;
  }
  return true;
}

/// The earliest time ≥ h.from_s from which others at h's cell free a pad (for the jump of a
/// wait); h.from_s itself when nothing ends later.
double next_release(const Hold& h, const std::vector<Hold>& others) {
  double best = kInf;
  for (const Hold& o : others) {
    if (o.cell == h.cell && o.to_s > h.from_s && o.from_s < h.to_s) best = std::min(best, o.to_s);
  }
  return best;
}

/// Airborne segments of a timed trajectory: (t0, p0) → (t1, p1), t1 > t0.
struct Seg {
  double t0, t1;
  Eigen::Vector3d p0, p1;
};
std::vector<Seg> airborne(const Timed& t, double recharge_s) {
  std::vector<Seg> s;
  for (std::size_t i = 0; i + 1 < t.w.size(); ++i) {
    const double t0 = leave_s(t.w[i], recharge_s), t1 = t.w[i + 1].t_s;
    if (t1 > t0) s.push_back({t0, t1, t.w[i].position_m, t.w[i + 1].position_m});
  }
  return s;
}

/// Least distance of two UAVs flying straight segments a and b during their common time: the
/// relative position is affine in t, so its squared norm is a quadratic minimised in closed form.
double closest_m(const Seg& a, const Seg& b, double* at_s) {
  const double lo = std::max(a.t0, b.t0), hi = std::min(a.t1, b.t1);
  if (!(hi >= lo)) return kInf;
  auto pos = [](const Seg& s, double t) {
    return Eigen::Vector3d(s.p0 + (s.p1 - s.p0) * ((t - s.t0) / (s.t1 - s.t0)));
  };
  const Eigen::Vector3d d0 = pos(a, lo) - pos(b, lo);
  const Eigen::Vector3d v = (a.p1 - a.p0) / (a.t1 - a.t0) - (b.p1 - b.p0) / (b.t1 - b.t0);
  double t = 0.0;
  if (v.squaredNorm() > 0.0) t = std::clamp(-d0.dot(v) / v.squaredNorm(), 0.0, hi - lo);
  if (at_s != nullptr) *at_s = lo + t;
  return (d0 + v * t).norm();
}

struct SepConflict {
  bool found{false};
  double t_s{0.0};
  std::size_t other{0};
};
SepConflict separation_conflict(const std::vector<Seg>& mine, std::size_t first, std::size_t last,
                                const std::vector<std::vector<Seg>>& others,
                                const std::vector<std::size_t>& ids, double sep_m) {
  SepConflict c;
  for (std::size_t i = first; i < last && i < mine.size(); ++i) {
    for (std::size_t o = 0; o < others.size(); ++o) {
      for (const Seg& s : others[o]) {
        if (s.t1 < mine[i].t0 || s.t0 > mine[i].t1) continue;
        double at = 0.0;
        if (closest_m(mine[i], s, &at) < sep_m - 1e-9) {
          if (!c.found || at < c.t_s) c = {true, at, ids[o]};
        }
      }
    }
  }
  return c;
}

/// One UAV's waits next to the UAVs scheduled already; false when some pad stop would need
/// more than max_wait_s. Leg by leg: the wait at the leg's first pad stop grows until the leg
/// flies clear of the others and the hold at its end fits its pads.
bool schedule_uav(const mission::Mission& m, std::size_t u, const std::vector<plan::Waypoint>& base,
                  const std::vector<MacroCell>& cells, const std::vector<Timed>& done,
                  const std::vector<std::size_t>& done_ids, double max_wait_s, Timed& out,
                  int& conflicts, std::string& why) {
  const double rs = m.uav.recharge_s, sep = m.uav.separation_m;
  out.cells = cells;
  std::vector<Hold> others;
  std::vector<std::vector<Seg>> other_segs;
  for (std::size_t k = 0; k < done.size(); ++k) {
    for (const Hold& h : holds_of(done[k], done_ids[k], rs)) others.push_back(h);
    other_segs.push_back(airborne(done[k], rs));
  }
  std::vector<double> wait(base.size(), 0.0);
  std::vector<std::size_t> stops;  // pad-stop waypoints, then the landing
  for (std::size_t i = 0; i < base.size(); ++i) {
    const auto e = base[i].event;
    if (e == plan::WaypointEvent::takeoff || e == plan::WaypointEvent::recharge ||
        e == plan::WaypointEvent::land)
      stops.push_back(i);
  }
  const double step_s = std::max(1.0, sep / m.uav.speed_mps);
  for (std::size_t k = 0; k + 1 < stops.size(); ++k) {
    const std::size_t a = stops[k], b = stops[k + 1];
    for (;;) {
      retime(base, m.fleet[u].depart_s, wait, rs, out.w);
      const std::vector<Hold> mine = holds_of(out, u, rs);
      // The hold at a (extended by its wait) and the one at b (its recharge, or for ever).
      const Hold* ha = nullptr;
      const Hold* hb = nullptr;
      for (const Hold& h : mine) {
        if (h.cell == cells[a] && h.from_s == out.w[a].t_s) ha = &h;
        if (h.cell == cells[b] && h.from_s == out.w[b].t_s) hb = &h;
      }
      if (ha != nullptr && !fits(*ha, others, m.pads_at(ha->cell))) {
        why = "its pad at " + geometry::to_string(cells[a]) + " is taken while it waits there";
        return false;
      }
      bool ok = true;
      double jump = step_s;
      if (hb != nullptr && !fits(*hb, others, m.pads_at(hb->cell))) {
        ok = false;
        const double rel = next_release(*hb, others);
        // Wait until the first hold in the way ends (for ever: no wait helps).
        jump = std::isfinite(rel) ? std::max(1e-3, rel - hb->from_s) : kInf;
      } else {
        // The leg's airborne segments: from leaving a to arriving at b.
        const std::vector<Seg> segs = airborne(out, rs);
        std::size_t first = 0, last = 0;
        for (std::size_t i = 0; i < segs.size(); ++i) {
          if (segs[i].t0 < leave_s(out.w[a], rs) - 1e-9) first = i + 1;
          if (segs[i].t1 <= out.w[b].t_s + 1e-9) last = i + 1;
        }
        const SepConflict c = separation_conflict(segs, first, last, other_segs, done_ids, sep);
        if (c.found) ok = false;
      }
      if (ok) break;
      ++conflicts;
      wait[a] += jump;
      if (!(wait[a] <= max_wait_s)) {
        why = (hb != nullptr && !fits(*hb, others, m.pads_at(hb->cell)))
                  ? "no pad of " + geometry::to_string(cells[b]) + " frees up within " +
                        fmt(max_wait_s) + " s of waiting at " + geometry::to_string(cells[a])
                  : "separation from the other UAVs needs more than " + fmt(max_wait_s) +
                        " s of waiting at " + geometry::to_string(cells[a]);
        return false;
      }
    }
  }
  retime(base, m.fleet[u].depart_s, wait, rs, out.w);
  return true;
}

// ---------------------------------------------------------------------------------------------

class FleetPlanning {
 public:
  FleetPlanning(const mission::Mission& m, const PlannerOptions& opt, const FleetOptions& fo)
      : m_(m), opt_(opt), fo_(fo) {
    res_.plan.mission = m.name;
    res_.plan.coarse_method = mission::CoarseMethod::exact;
    res_.plan.fine_method = opt.fine_method;
    res_.plan.seed = opt.seed;
    res_.plan.coarse_only = opt.coarse_only;
    for (const auto& u : m.fleet) {
      plan::FleetMember f;
      f.id = u.id;
      res_.plan.fleet.push_back(f);
    }
  }

  FleetPlannerResult run() {
    const std::size_t k = m_.fleet.size();
    std::vector<mission::Mission> ms;
    for (std::size_t i = 0; i < k; ++i) ms.push_back(m_.for_uav(i));
    if (opt_.coarse_only) {
      for (const auto& mi : ms) maps_.push_back(coarse_only_map(mi, &res_.notes));
    } else {
      space_.emplace(m_, fine::make_world(m_), fine::make_coverage(m_));
      fw_.grid = m_.grid;
      fw_.maps = fine::build_all_voxel_maps(*space_, opt_.threads);
      for (std::size_t i = 0; i < k; ++i) {
        compute_hub_fields(fw_, ms[i], opt_.threads);
        if (auto why = pad_failure(fw_, ms[i])) {
          return fail(i, *why);
        }
        maps_.push_back(derive_macro_map(fw_, ms[i], i == 0 ? &res_.notes : nullptr));
        fields_.push_back(fw_.fields);
      }
    }
    for (int attempt = 0;; ++attempt) {
      coarse_ = coarse::solve_fleet(coarse_problem(m_, maps_, fo_));
      res_.stats.coarse = coarse_.stats;
      if (!coarse_.feasible) {
        res_.plan.feasible = false;
        res_.plan.reason = named_reason(m_, coarse_);
        fill_members_coarse();
        return std::move(res_);
      }
      fill_members_coarse();
      if (opt_.coarse_only) return finish_coarse_only();
      // Fine: refine every UAV's route; a failure feeds back to its coarse map.
      bool again = false;
      for (std::size_t i = 0; i < k && !again; ++i) {
        const RouteCells route = route_of(coarse_.paths[i]);
        std::string why;
        std::optional<Stitched> st = refine_route(i, route, why);
        if (!st) {
          if (attempt >= opt_.max_replans || why.empty()) {
            return fail(i, why.empty() ? "its route does not refine" : why);
          }
          again = true;
          break;
        }
        if (st->first_violation_route_index >= 0) {
          if (attempt >= opt_.max_replans) {
            return fail(i, "the refined trajectory empties the battery after " +
                               std::to_string(attempt) + " re-plan(s)");
          }
          const LegOverrun o = measure_overrun(*st, route, maps_[i], m_.uav);
          raise_leg_costs(maps_[i], route, o);
          res_.notes.push_back("UAV \"" + m_.fleet[i].id + "\": leg costs raised x" + fmt(o.ratio) +
                               ", coarse search again");
          again = true;
          break;
        }
        stitched_.resize(k);
        stitched_[i] = std::move(*st);
      }
      if (again) {
        ++res_.stats.coarse_replans;
        continue;
      }
      return finish_fine();
    }
  }

 private:
  FleetPlannerResult fail(std::size_t i, const std::string& why) {
    res_.plan.feasible = false;
    res_.plan.reason = "UAV \"" + m_.fleet[i].id + "\": " + why;
    res_.plan.fleet[i].reason = why;
    return std::move(res_);
  }

  void fill_members_coarse() {
    for (std::size_t i = 0; i < m_.fleet.size(); ++i) {
      plan::FleetMember& f = res_.plan.fleet[i];
      const coarse::FleetPath& p = coarse_.paths[i];
      f.feasible = p.feasible;
      if (!p.feasible) f.reason = p.reason;
      f.route = route_steps(p);
    }
  }

  // The single planner's refinement of one route (planner.cpp's stages 3b–3d, one UAV).
  std::optional<Stitched> refine_route(std::size_t i, const RouteCells& route, std::string& why) {
    fw_.fields = fields_[i];
    RouteRefiner refiner(fw_, m_.uav, opt_.fine_method, util::mix_seed(opt_.seed, i, 0));
    Refinement ref = refiner.refine(route);
    if (ref.failure != RefineFailure::none) {
      if (ref.failure == RefineFailure::move_blocked && ref.failed_index >= 0) {
        const auto j = static_cast<std::size_t>(ref.failed_index);
        maps_[i].set_open(to_coarse(route.cells[j]),
                          to_coarse(move_between(route.cells[j], route.cells[j + 1])), false);
        res_.notes.push_back("UAV \"" + m_.fleet[i].id + "\": " + ref.reason + "; move closed");
        why = ref.reason;
        return std::nullopt;
      }
      why.clear();
      res_.plan.reason = ref.reason;
      return std::nullopt;
    }
    if (opt_.smooth) {
      std::vector<fine::SmoothResult> smoothed(ref.pieces.size());
      const double top_m = m_.grid.altitudes_m.back();
      util::parallel_for(ref.pieces.size(), opt_.threads, [&](std::size_t p) {
        if (ref.pieces[p].points.size() < 3) return;
        smoothed[p] = fine::smooth_path(ref.pieces[p].points, *space_, m_.uav, fine::SmoothParams{},
                                        fine::macro_bounds_W(m_.grid, ref.pieces[p].cell, top_m));
      });
      for (std::size_t p = 0; p < ref.pieces.size(); ++p) {
        if (!smoothed[p].waypoints_W.empty()) ref.pieces[p].points = smoothed[p].waypoints_W;
      }
    }
    return stitch(ref.pieces, m_.uav);
  }

  // `arrivals`: every UAV's arrival in mission time (its departure and waits included).
  void finish_summary_and_pads(const std::vector<std::vector<Hold>>& holds,
                               const std::vector<double>& arrivals) {
    plan::Plan& p = res_.plan;
    plan::FleetSummary& s = p.fleet_summary;
    s = {};
    for (double a : arrivals) {
      s.makespan_s = std::max(s.makespan_s, a);
      s.sum_time_s += a;
    }
    for (const auto& f : p.fleet)
      for (const auto& w : f.trajectory) s.wait_s += w.wait_s;
    // Pads: per cell, holds by start time, each on the lowest pad free then.
    std::vector<Hold> all;
    for (const auto& h : holds) all.insert(all.end(), h.begin(), h.end());
    std::sort(all.begin(), all.end(), [&](const Hold& a, const Hold& b) {
      return std::tie(a.cell.row, a.cell.col, a.from_s, a.uav) <
             std::tie(b.cell.row, b.cell.col, b.from_s, b.uav);
    });
    std::vector<double> free_at;
    MacroCell cur{-1, -1};
    for (const Hold& h : all) {
      if (!(h.cell == cur)) {
        cur = h.cell;
        free_at.assign(static_cast<std::size_t>(m_.pads_at(h.cell)), -kInf);
      }
      std::size_t pad = 0;
      while (pad + 1 < free_at.size() && free_at[pad] > h.from_s) ++pad;
      const double to = std::isfinite(h.to_s) ? h.to_s : s.makespan_s;
      free_at[pad] = std::isfinite(h.to_s) ? h.to_s : kInf;
      p.pads.push_back({h.cell, static_cast<int>(pad), m_.fleet[h.uav].id, h.from_s, to});
    }
    std::sort(p.pads.begin(), p.pads.end(), [](const plan::PadHold& a, const plan::PadHold& b) {
      return std::tie(a.cell.row, a.cell.col, a.pad, a.from_s) <
             std::tie(b.cell.row, b.cell.col, b.pad, b.from_s);
    });
  }

  void coarse_notes() {
    const auto& st = coarse_.stats;
    double lb = 0.0;
    for (int t : coarse_.lower_bound_ticks) lb += t * fo_.tick_s;
    res_.stats.coarse_lower_bound_s = lb;
    res_.stats.coarse_sum_s = coarse_.sum_ticks * fo_.tick_s;
    std::ostringstream o;
    o << "coarse: "
      << (st.fallback ? "prioritized planning (CBS stopped at its node limit of " +
                            std::to_string(fo_.max_nodes) +
                            " nodes): a sound schedule, no optimality guarantee"
                      : std::string("conflict-based search, optimal"))
      << " for the " << (fo_.objective == coarse::FleetObjective::makespan ? "makespan" : "sum")
      << " of arrival times in ticks of " << fmt(fo_.tick_s) << " s (move times rounded up); "
      << st.cbs_nodes << " CBS nodes, " << st.conflicts_resolved << " pad conflicts resolved; sum "
      << fmt(res_.stats.coarse_sum_s) << " s vs the single-UAV optima " << fmt(lb) << " s";
    res_.plan.notes.push_back(o.str());
  }

  FleetPlannerResult finish_coarse_only() {
    coarse_notes();
    const double tick = fo_.tick_s;
    std::vector<std::vector<Hold>> holds(m_.fleet.size());
    std::vector<double> arrivals;
    for (std::size_t i = 0; i < m_.fleet.size(); ++i) {
      const coarse::FleetPath& p = coarse_.paths[i];
      plan::FleetMember& f = res_.plan.fleet[i];
      arrivals.push_back(p.arrival_tick * tick);
      f.summary.coarse_steps = static_cast<int>(p.stops.size()) - 1;
      f.summary.distance_m = f.summary.coarse_steps * m_.grid.cell_m;
      f.summary.energy =
          f.summary.coarse_steps * mission::macro_move_energy(m_.uav, m_.grid.cell_m);
      for (const auto& s : p.stops) {
        f.summary.min_battery = std::min(f.summary.min_battery, s.battery);
        f.summary.recharges += (s.recharge && &s != &p.stops.back()) ? 1 : 0;
        if (s.hold_from >= 0 && s.hold_to > s.hold_from) {
          holds[i].push_back({to_geometry(s.cell), s.hold_from * tick,
                              s.hold_to == coarse::kForever ? kInf : s.hold_to * tick, i});
        }
      }
    }
    for (auto& f : res_.plan.fleet) {
      // A member's own coarse-only accounting (SPEC --coarse-only), as a one-UAV plan's: flight
      // and recharge time, without its departure and waits (those are in the fleet summary).
      f.summary.time_s =
          f.summary.distance_m / m_.uav.speed_mps + f.summary.recharges * m_.uav.recharge_s;
    }
    finish_summary_and_pads(holds, arrivals);
    double waits = 0.0;
    for (std::size_t i = 0; i < m_.fleet.size(); ++i) {
      waits += coarse_.paths[i].wait_ticks(coarse::to_ticks(m_.uav.recharge_s, tick)) * tick;
    }
    res_.plan.fleet_summary.wait_s = waits;
    res_.plan.fleet_summary.lower_bound_s = res_.stats.coarse_lower_bound_s;
    res_.plan.fleet_summary.gap_s =
        res_.plan.fleet_summary.sum_time_s - res_.plan.fleet_summary.lower_bound_s;
    res_.plan.notes.push_back(
        "coarse-only: times in the coarse accounting (macro moves, tick-rounded); lower_bound_s "
        "is the sum of the single-UAV optima with pads ignored");
    res_.plan.feasible = true;
    return std::move(res_);
  }

  FleetPlannerResult finish_fine() {
    coarse_notes();
    const std::size_t k = m_.fleet.size();
    // Lower bound: every UAV's single-UAV plan (its free coarse route refined), pads ignored.
    double lb = 0.0;
    for (std::size_t i = 0; i < k; ++i) {
      double t = stitched_[i].waypoints.back().t_s;
      coarse::FleetProblem one = coarse_problem(m_, maps_, fo_);
      const coarse::FleetPath alone = coarse::plan_fleet_agent(one, i, {});
      if (alone.feasible && route_of(alone).cells != route_of(coarse_.paths[i]).cells) {
        std::string why;
        if (auto st = refine_route(i, route_of(alone), why);
            st && st->first_violation_route_index < 0)
          t = std::min(t, st->waypoints.back().t_s);
      }
      lb += m_.fleet[i].depart_s + t;
    }
    // Waits, UAV by UAV in the order of their coarse arrivals; a UAV that cannot be scheduled
    // goes first and the schedule starts over (at most k orders).
    std::vector<std::size_t> order(k);
    for (std::size_t i = 0; i < k; ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return coarse_.paths[a].arrival_tick < coarse_.paths[b].arrival_tick;
    });
    std::vector<Timed> timed;
    std::vector<std::size_t> ids;
    std::string why;
    std::size_t blocked = 0;
    bool scheduled = false;
    int conflicts = 0;
    for (std::size_t round = 0; round < k && !scheduled; ++round) {
      timed.clear();
      ids.clear();
      conflicts = 0;
      scheduled = true;
      for (std::size_t u : order) {
        std::vector<MacroCell> cells;
        for (const auto& w : stitched_[u].waypoints) {
          cells.push_back(*geometry::macro_cell_of_checked(m_.grid, w.position_m.head<2>()));
        }
        Timed t;
        t.start = m_.fleet[u].start;
        t.destination = m_.fleet[u].destination;
        if (!schedule_uav(m_, u, stitched_[u].waypoints, cells, timed, ids, fo_.max_wait_s, t,
                          conflicts, why)) {
          scheduled = false;
          blocked = u;
          order.erase(std::find(order.begin(), order.end(), u));
          order.insert(order.begin(), u);
          break;
        }
        timed.push_back(std::move(t));
        ids.push_back(u);
      }
    }
    if (!scheduled)
      return fail(blocked,
                  why + " (fine level, after " + std::to_string(k) + " scheduling orders)");
    res_.stats.fine_conflicts_resolved = conflicts;
    std::vector<std::vector<Hold>> holds(k);
    std::vector<double> arrivals(k, 0.0);
    for (std::size_t j = 0; j < timed.size(); ++j) {
      const std::size_t u = ids[j];
      plan::FleetMember& f = res_.plan.fleet[u];
      f.trajectory = timed[j].w;
      plan::Plan one;
      one.route = f.route;
      one.trajectory = f.trajectory;
      f.summary = summarize(one, m_.uav);
      holds[u] = holds_of(timed[j], u, m_.uav.recharge_s);
      arrivals[u] = f.summary.time_s;
    }
    finish_summary_and_pads(holds, arrivals);
    plan::FleetSummary& s = res_.plan.fleet_summary;
    s.lower_bound_s = lb;
    s.gap_s = s.sum_time_s - lb;
    res_.plan.notes.push_back(
        "fine: every route refined as a single UAV's; waits on the pads (free) added UAV by UAV in "
        "the order of the coarse arrivals so that no pad is over-full and airborne UAVs keep " +
        fmt(m_.uav.separation_m) + " m (" + std::to_string(conflicts) +
        " conflicts resolved); a sound schedule, optimal only within the coarse model");
    res_.plan.notes.push_back(
        "lower_bound_s: the sum of the UAVs' single-UAV plans, pads and separation ignored");
    res_.plan.feasible = true;
    for (auto& f : res_.plan.fleet) f.feasible = true;
    return std::move(res_);
  }

  const mission::Mission& m_;
  const PlannerOptions& opt_;
  const FleetOptions& fo_;
  FleetPlannerResult res_;
  std::optional<fine::FreeSpace> space_;
  FineWorld fw_;
  std::vector<coarse::MacroMap> maps_;
  std::vector<std::vector<CellFields>> fields_;
  coarse::FleetResult coarse_;
  std::vector<Stitched> stitched_;
};

}  // namespace

FleetPlannerResult plan_fleet(const mission::Mission& m, const PlannerOptions& options,
                              const FleetOptions& fleet) {
  if (m.fleet.empty()) throw std::invalid_argument("planner::plan_fleet: the mission has no fleet");
  if (options.airborne) {
    throw std::invalid_argument("planner::plan_fleet: fleets do not start mid-air");
  }
  return FleetPlanning(m, options, fleet).run();
}

}  // namespace uavplan::planner
