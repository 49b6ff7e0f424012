// planner/fleet — coarse CBS, single-UAV refinement per UAV, then pad and separation waits.
#include "planner/fleet.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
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

/// Waits of one UAV, per waypoint: seconds, and whether the wait is a hover (a `wait` event at
/// an airborne waypoint) rather than a wait on the pad of a takeoff or recharge waypoint.
struct Waits {
  std::vector<double> s;
  std::vector<std::uint8_t> hover;
  explicit Waits(std::size_t n = 0) : s(n, 0.0), hover(n, 0) {}
};

/// Mission times of `base` (times from 0) departing at depart_s with the given waits; a hover
/// becomes a `wait` event and costs mission::hover_energy, drawn from every later waypoint's
/// battery up to the next recharge (which refills it).
void retime(const std::vector<plan::Waypoint>& base, double depart_s, const Waits& wait,
            const mission::UavParams& uav, std::vector<plan::Waypoint>& out) {
  out = base;
  double shift = depart_s, drawn = 0.0;
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i].t_s = base[i].t_s + shift;
    out[i].wait_s = wait.s[i];
    shift += wait.s[i];
    out[i].battery = base[i].battery - drawn;
    if (out[i].event == plan::WaypointEvent::recharge) drawn = 0.0;
    if (wait.hover[i] != 0 && wait.s[i] > 0.0) {
      out[i].event = plan::WaypointEvent::wait;
      drawn += mission::hover_energy(uav, wait.s[i]);
    }
  }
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
/// A hover at a `wait` waypoint is a segment that stays at its point.
struct Seg {
  double t0, t1;
  Eigen::Vector3d p0, p1;
  std::size_t from_wp{0};  ///< the waypoint the segment leaves (or hovers at)
  Eigen::Vector3d at(double t) const {
    return t1 > t0 ? Eigen::Vector3d(p0 + (p1 - p0) * ((t - t0) / (t1 - t0))) : p0;
  }
};
std::vector<Seg> airborne(const Timed& t, double recharge_s) {
  std::vector<Seg> s;
  for (std::size_t i = 0; i + 1 < t.w.size(); ++i) {
    const plan::Waypoint& w = t.w[i];
    if (w.event == plan::WaypointEvent::wait && w.wait_s > 0.0) {
      s.push_back({w.t_s, w.t_s + w.wait_s, w.position_m, w.position_m, i});
    }
    const double t0 = leave_s(w, recharge_s), t1 = t.w[i + 1].t_s;
    if (t1 > t0) s.push_back({t0, t1, w.position_m, t.w[i + 1].position_m, i});
  }
  return s;
}

/// Least distance of two UAVs flying straight segments a and b during their common time: the
/// relative position is affine in t, so its squared norm is a quadratic minimised in closed form.
double closest_m(const Seg& a, const Seg& b, double* at_s) {
  const double lo = std::max(a.t0, b.t0), hi = std::min(a.t1, b.t1);
  if (!(hi >= lo)) return kInf;
  auto vel = [](const Seg& s) {
    return s.t1 > s.t0 ? Eigen::Vector3d((s.p1 - s.p0) / (s.t1 - s.t0)) : Eigen::Vector3d::Zero();
  };
  const Eigen::Vector3d d0 = a.at(lo) - b.at(lo);
  const Eigen::Vector3d v = vel(a) - vel(b);
  double t = 0.0;
  if (v.squaredNorm() > 0.0) t = std::clamp(-d0.dot(v) / v.squaredNorm(), 0.0, hi - lo);
  if (at_s != nullptr) *at_s = lo + t;
  return (d0 + v * t).norm();
}

/// The first conflict of a UAV's leg with a UAV scheduled before it: when, with whom, where
/// each of the two is then (the coarse feedback's cells).
struct SepConflict {
  bool found{false};
  double t_s{0.0};
  std::size_t other{0};
  Eigen::Vector3d mine_m{0.0, 0.0, 0.0}, theirs_m{0.0, 0.0, 0.0};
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
          if (!c.found || at < c.t_s) c = {true, at, ids[o], mine[i].at(at), s.at(at)};
        }
      }
    }
  }
  return c;
}

/// How one UAV's waits are searched next to the UAVs scheduled already.
struct ScheduleRules {
  double max_wait_s{7200.0};  ///< longest ground wait at one pad stop
  bool hover{false};          ///< a leg that ground waits cannot clear may hover before a conflict
  double max_hover_s{600.0};  ///< longest hover at one waypoint (the battery bounds it too)
};

/// What one UAV's scheduling did or why it failed.
struct ScheduleOutcome {
  std::string why;       ///< empty when scheduled
  SepConflict conflict;  ///< the first conflict met (the coarse feedback's pair and cells)
  int conflicts{0};      ///< conflicts the waits removed
  int hovers{0};         ///< hover waits added
};

/// Lowest battery on arrival from waypoint `from` to `to` (inclusive) and at leaving `from`.
double lowest_battery(const std::vector<plan::Waypoint>& w, std::size_t from, std::size_t to) {
  double b = 1.0;
  for (std::size_t i = from; i <= to && i < w.size(); ++i) b = std::min(b, w[i].battery);
  return b;
}

/// One UAV's waits next to the UAVs scheduled already; false when a leg cannot be cleared.
/// Leg by leg (pad stop to pad stop): first the wait on the pad at the leg's start grows until
/// the leg flies clear of the others and the hold at its end fits its pads (free, so the first
/// choice); when no such wait exists within max_wait_s (or the pad is needed by another UAV
/// meanwhile) and rules.hover, the least hover at one airborne waypoint of the leg (the latest
/// among equal hovers) that clears it, the battery re-checked against min_battery.
bool schedule_uav(const mission::Mission& m, std::size_t u, const std::vector<plan::Waypoint>& base,
                  const std::vector<MacroCell>& cells, const Waits& initial,
                  const std::vector<Timed>& done, const std::vector<std::size_t>& done_ids,
                  const ScheduleRules& rules, Timed& out, ScheduleOutcome& res) {
  const double rs = m.uav.recharge_s, sep = m.uav.separation_m;
  out.cells = cells;
  std::vector<Hold> others;
  std::vector<std::vector<Seg>> other_segs;
  for (std::size_t k = 0; k < done.size(); ++k) {
    for (const Hold& h : holds_of(done[k], done_ids[k], rs)) others.push_back(h);
    other_segs.push_back(airborne(done[k], rs));
  }
  Waits wait = initial;
  std::vector<std::size_t> stops;  // pad-stop waypoints, then the landing
  for (std::size_t i = 0; i < base.size(); ++i) {
    const auto e = base[i].event;
    if (e == plan::WaypointEvent::takeoff || e == plan::WaypointEvent::recharge ||
        e == plan::WaypointEvent::land)
      stops.push_back(i);
  }
  const double step_s = std::max(1.0, sep / m.uav.speed_mps);
  enum class Leg { clear, pad_a, pad_b, separation };
  // The leg (a, b) of the retimed `out`: its holds and its airborne segments against the others.
  auto check = [&](std::size_t a, std::size_t b, double* jump, SepConflict* sc) {
    retime(base, m.fleet[u].depart_s, wait, m.uav, out.w);
    const std::vector<Hold> mine = holds_of(out, u, rs);
    // The hold at a (extended by its wait) and the one at b (its recharge, or for ever).
    const Hold* ha = nullptr;
    const Hold* hb = nullptr;
    for (const Hold& h : mine) {
      if (h.cell == cells[a] && h.from_s == out.w[a].t_s) ha = &h;
      if (h.cell == cells[b] && h.from_s == out.w[b].t_s) hb = &h;
    }
    if (ha != nullptr && !fits(*ha, others, m.pads_at(ha->cell))) return Leg::pad_a;
    if (hb != nullptr && !fits(*hb, others, m.pads_at(hb->cell))) {
      const double rel = next_release(*hb, others);
      // Wait until the first hold in the way ends (for ever: no wait helps).
      *jump = std::isfinite(rel) ? std::max(1e-3, rel - hb->from_s) : kInf;
      if (sc != nullptr && !sc->found) {
        for (const Hold& o : others) {
          if (o.cell == hb->cell && o.to_s > hb->from_s && o.from_s < hb->to_s) {
            *sc = {true, hb->from_s, o.uav, out.w[b].position_m, out.w[b].position_m};
            break;
          }
        }
      }
      return Leg::pad_b;
    }
    // The leg's airborne segments: from leaving a to arriving at b (hovers included).
    const std::vector<Seg> segs = airborne(out, rs);
    std::size_t first = 0, last = 0;
    for (std::size_t i = 0; i < segs.size(); ++i) {
      if (segs[i].t0 < leave_s(out.w[a], rs) - 1e-9) first = i + 1;
      if (segs[i].t1 <= out.w[b].t_s + 1e-9) last = i + 1;
    }
    const SepConflict c = separation_conflict(segs, first, last, other_segs, done_ids, sep);
    *jump = step_s;
    if (!c.found) return Leg::clear;
    if (sc != nullptr && !sc->found) *sc = c;
    return Leg::separation;
  };
  for (std::size_t k = 0; k + 1 < stops.size(); ++k) {
    const std::size_t a = stops[k], b = stops[k + 1];
    // 1. Ground: the wait on the pad at a.
    std::string ground_why;
    for (;;) {
      double jump = step_s;
      const Leg l = check(a, b, &jump, &res.conflict);
      if (l == Leg::clear) break;
      if (l == Leg::pad_a) {
        ground_why =
            "its pad at " + geometry::to_string(cells[a]) + " is taken while it waits there";
        break;
      }
      ++res.conflicts;
      wait.s[a] += jump;
      if (!(wait.s[a] <= rules.max_wait_s)) {
        ground_why =
            l == Leg::pad_b
                ? "no pad of " + geometry::to_string(cells[b]) + " frees up within " +
                      fmt(rules.max_wait_s) + " s of waiting at " + geometry::to_string(cells[a])
                : "separation from the other UAVs needs more than " + fmt(rules.max_wait_s) +
                      " s of waiting at " + geometry::to_string(cells[a]);
        break;
      }
    }
    if (ground_why.empty()) continue;
    if (!rules.hover) {
      res.why = ground_why;
      return false;
    }
    // 2. Air: the pad wait at a as it came in, plus the least hover at one airborne waypoint of
    // the leg, in steps of step_s; the battery after it must stay ≥ min_battery to b.
    wait.s[a] = initial.s[a];
    std::vector<std::size_t> cand;  // latest first
    for (std::size_t j = b - 1; j > a; --j) {
      if (base[j].event == plan::WaypointEvent::none && base[j].position_m.z() > 0.0)
        cand.push_back(j);
    }
    retime(base, m.fleet[u].depart_s, wait, m.uav, out.w);
    std::vector<double> room(cand.size());  // hover energy each candidate can afford
    for (std::size_t c = 0; c < cand.size(); ++c) {
      room[c] = lowest_battery(out.w, cand[c], b) - m.uav.min_battery;
    }
    bool cleared = false;
    for (double w = step_s; w <= rules.max_hover_s && !cleared; w += step_s) {
      bool any = false;
      for (std::size_t c = 0; c < cand.size() && !cleared; ++c) {
        const std::size_t j = cand[c];
        if (mission::hover_energy(m.uav, w) > room[c] + mission::kBatteryTolerance) continue;
        any = true;
        const Waits keep = wait;
        wait.s[j] += w;
        wait.hover[j] = 1;
        double jump = 0.0;
        if (check(a, b, &jump, nullptr) == Leg::clear) {
          cleared = true;
          ++res.conflicts;
          ++res.hovers;
        } else {
          wait = keep;
        }
      }
      if (!any) break;  // no waypoint of the leg can afford a longer hover
    }
    if (!cleared) {
      res.why = ground_why + ", and no hover of at most " + fmt(rules.max_hover_s) +
                " s at one waypoint of the leg to " + geometry::to_string(cells[b]) +
                " clears it with the battery kept at min_battery or above";
      return false;
    }
  }
  retime(base, m.fleet[u].depart_s, wait, m.uav, out.w);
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
    // Fine conflicts no wait resolves go back to the coarse level as air constraints: one branch
    // per UAV of the conflict, breadth first, at most fo_.max_feedback_rounds re-solves.
    std::deque<std::vector<std::vector<coarse::AirConstraint>>> branches;
    std::optional<FineSchedule> first_failure;  // reported when no branch schedules
    coarse::FleetResult first_coarse;
    auto next_branch = [&] {
      if (branches.empty() || res_.stats.feedback_rounds >= fo_.max_feedback_rounds) return false;
      air_ = std::move(branches.front());
      branches.pop_front();
      ++res_.stats.feedback_rounds;
      return true;
    };
    auto fail_fine = [&] {
      const int rounds = res_.stats.feedback_rounds;
      coarse_ = first_coarse;
      air_.clear();
      fill_members_coarse();
      std::string why =
          first_failure->why + " (fine level, after " + std::to_string(k) + " scheduling orders";
      if (rounds > 0) {
        why += "; the coarse level re-solved " + std::to_string(rounds) +
               " time(s) under air constraints fed back from the conflict, none scheduled";
      } else if (fo_.max_feedback_rounds > 0) {
        why += "; no conflict to feed back to the coarse level";
      }
      return fail(first_failure->blocked, why + ")");
    };
    for (int attempt = 0;;) {
      coarse::FleetProblem cp = coarse_problem(m_, maps_, fo_);
      cp.air = air_;
      coarse_ = coarse::solve_fleet(cp);
      res_.stats.coarse = coarse_.stats;
      if (air_.empty()) free_lower_bound_ticks_ = coarse_.lower_bound_ticks;
      if (!coarse_.feasible && first_failure) {
        if (next_branch()) continue;
        return fail_fine();
      }
      if (!coarse_.feasible) {
        res_.plan.feasible = false;
        res_.plan.reason = named_reason(m_, coarse_);
        fill_members_coarse();
        return std::move(res_);
      }
      fill_members_coarse();
      if (opt_.coarse_only) return finish_coarse_only();
      // Fine: refine every UAV's route; a failure feeds back to its coarse map.
      bool again = false, dead_branch = false;
      for (std::size_t i = 0; i < k && !again; ++i) {
        const RouteCells route = route_of(coarse_.paths[i]);
        std::string why;
        std::optional<Stitched> st = refine_route(i, route, why);
        if (!st) {
          if (attempt >= opt_.max_replans || why.empty()) {
            // Under fed-back constraints a route that does not refine only ends that branch.
            if (first_failure) {
              dead_branch = true;
              break;
            }
            return fail(i, why.empty() ? "its route does not refine" : why);
          }
          again = true;
          break;
        }
        if (st->first_violation_route_index >= 0) {
          if (attempt >= opt_.max_replans) {
            if (first_failure) {
              dead_branch = true;
              break;
            }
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
      if (dead_branch) {
        if (next_branch()) continue;
        return fail_fine();
      }
      if (again) {
        ++attempt;
        ++res_.stats.coarse_replans;
        continue;
      }
      FineSchedule fs = schedule_fleet();
      if (fs.ok) return finish_fine(fs);
      if (!first_failure) {
        first_failure = fs;
        first_coarse = coarse_;
      }
      if (fs.conflict.found && fo_.max_feedback_rounds > 0) {
        const std::size_t pair[2] = {fs.blocked, fs.conflict.other};
        const Eigen::Vector3d at[2] = {fs.conflict.mine_m, fs.conflict.theirs_m};
        for (int x = 0; x < 2; ++x) {
          const auto c = feedback_for(pair[x], at[x], fs.conflict.t_s);
          if (!c) continue;
          std::vector<std::vector<coarse::AirConstraint>> child = air_;
          child.resize(k);
          auto& mine = child[pair[x]];
          if (std::find(mine.begin(), mine.end(), *c) != mine.end()) continue;
          mine.push_back(*c);
          branches.push_back(std::move(child));
        }
      }
      if (next_branch()) continue;
      return fail_fine();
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
    // The unconstrained optima (under fed-back air constraints the coarse root's are larger).
    for (int t : free_lower_bound_ticks_) lb += t * fo_.tick_s;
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
        coarse::for_each_hold(s, [&](int from, int to) {
          holds[i].push_back(
              {to_geometry(s.cell), from * tick, to == coarse::kForever ? kInf : to * tick, i});
        });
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

  /// The fine schedule of the whole fleet, or why a UAV could not be scheduled.
  struct FineSchedule {
    bool ok{false};
    std::vector<Timed> timed;
    std::vector<std::size_t> ids;
    int conflicts{0};
    int hovers{0};
    std::size_t blocked{0};
    std::string why;
    SepConflict conflict;  ///< the first unresolved conflict (the coarse feedback's input)
  };

  /// Waits, UAV by UAV in the order of their coarse arrivals; a UAV that cannot be scheduled
  /// goes first and the schedule starts over (at most k orders).
  FineSchedule schedule_fine(bool hover) {
    const std::size_t k = m_.fleet.size();
    std::vector<std::size_t> order(k);
    for (std::size_t i = 0; i < k; ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return coarse_.paths[a].arrival_tick < coarse_.paths[b].arrival_tick;
    });
    FineSchedule fs;
    const ScheduleRules rules{fo_.max_wait_s, hover, fo_.max_hover_s};
    for (std::size_t round = 0; round < k && !fs.ok; ++round) {
      fs.timed.clear();
      fs.ids.clear();
      fs.conflicts = 0;
      fs.hovers = 0;
      fs.ok = true;
      for (std::size_t u : order) {
        std::vector<MacroCell> cells;
        for (const auto& w : stitched_[u].waypoints) {
          cells.push_back(*geometry::macro_cell_of_checked(m_.grid, w.position_m.head<2>()));
        }
        Timed t;
        t.start = m_.fleet[u].start;
        t.destination = m_.fleet[u].destination;
        ScheduleOutcome out;
        if (!schedule_uav(m_, u, stitched_[u].waypoints, cells, initial_waits(u), fs.timed, fs.ids,
                          rules, t, out)) {
          fs.ok = false;
          fs.blocked = u;
          fs.why = out.why;
          if (round == 0) fs.conflict = out.conflict;
          order.erase(std::find(order.begin(), order.end(), u));
          order.insert(order.begin(), u);
          break;
        }
        fs.conflicts += out.conflicts;
        fs.hovers += out.hovers;
        fs.timed.push_back(std::move(t));
        fs.ids.push_back(u);
      }
    }
    return fs;
  }

  /// Ground waits first (free); only when they cannot schedule the fleet, hovers as well.
  FineSchedule schedule_fleet() {
    FineSchedule fs = schedule_fine(false);
    if (fs.ok) return fs;
    if (!fo_.hover_waits) return fs;
    FineSchedule h = schedule_fine(true);
    if (!h.ok && !h.conflict.found) h.conflict = fs.conflict;
    return h;
  }

  /// A UAV the coarse level re-planned under air constraints starts from the coarse schedule's
  /// waits: on its start pad, on the pad after each recharge, and (as hovers) wherever else the
  /// coarse path stays, each hover cut to what the battery affords. Every other UAV starts at 0.
  Waits initial_waits(std::size_t u) const {
    const std::vector<plan::Waypoint>& w = stitched_[u].waypoints;
    Waits out(w.size());
    if (air_.empty() || air_[u].empty()) return out;
    const coarse::FleetPath& p = coarse_.paths[u];
    const double tick = fo_.tick_s;
    const int r = coarse::to_ticks(m_.uav.recharge_s, tick);
    std::vector<std::size_t> recharges;
    for (std::size_t i = 0; i < w.size(); ++i)
      if (w[i].event == plan::WaypointEvent::recharge) recharges.push_back(i);
    std::size_t next_recharge = 0;
    for (std::size_t s = 0; s + 1 < p.stops.size(); ++s) {
      const coarse::FleetStop& st = p.stops[s];
      const int stay = st.leave_tick - st.arrive_tick;
      if (s == 0) {
        out.s[0] = stay * tick;
        continue;
      }
      if (st.recharge) {
        if (next_recharge < recharges.size())
          out.s[recharges[next_recharge++]] = std::max(0, stay - r) * tick;
        continue;
      }
      if (stay <= 0) continue;
      // A hover at the first airborne waypoint of that route cell's piece.
      for (std::size_t j = 1; j + 1 < w.size(); ++j) {
        if (stitched_[u].waypoint_route_index[j] != static_cast<int>(s)) continue;
        if (w[j].event != plan::WaypointEvent::none || !(w[j].position_m.z() > 0.0)) continue;
        out.s[j] = stay * tick;
        out.hover[j] = 1;
        break;
      }
    }
    // Hovers the battery cannot afford are cut (to 0 when nothing is left).
    std::vector<plan::Waypoint> timed;
    for (std::size_t j = 0; j < w.size(); ++j) {
      if (out.hover[j] == 0) continue;
      retime(w, 0.0, out, m_.uav, timed);
      std::size_t end = j;
      while (end + 1 < w.size() && w[end].event != plan::WaypointEvent::recharge) ++end;
      const double low = lowest_battery(timed, j, end);
      if (low < m_.uav.min_battery) {
        const double over = m_.uav.min_battery - low;
        const double per_s = mission::hover_energy(m_.uav, 1.0);
        out.s[j] = std::max(0.0, out.s[j] - std::ceil(over / per_s));
        if (out.s[j] == 0.0) out.hover[j] = 0;
      }
    }
    return out;
  }

  /// The air constraint that keeps UAV x out of the cell it is over at `t_s` while its coarse
  /// schedule is there (a tick either side): the coarse feedback of one unresolved conflict.
  std::optional<coarse::AirConstraint> feedback_for(std::size_t x, const Eigen::Vector3d& at_m,
                                                    double t_s) const {
    const auto cell = geometry::macro_cell_of_checked(m_.grid, at_m.head<2>());
    if (!cell) return std::nullopt;
    const coarse::FleetPath& p = coarse_.paths[x];
    const coarse::FleetStop* best = nullptr;
    for (const coarse::FleetStop& s : p.stops) {
      if (!(to_geometry(s.cell) == *cell)) continue;
      if (best == nullptr || std::abs(s.arrive_tick * fo_.tick_s - t_s) <
                                 std::abs(best->arrive_tick * fo_.tick_s - t_s))
        best = &s;
    }
    if (best == nullptr) return std::nullopt;
    const int idx = static_cast<int>(geometry::macro_index(m_.grid, *cell));
    return coarse::AirConstraint{idx, std::max(0, best->arrive_tick - 1), best->leave_tick + 2};
  }

  FleetPlannerResult finish_fine(const FineSchedule& fs) {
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
    const int conflicts = fs.conflicts;
    res_.stats.fine_conflicts_resolved = conflicts;
    res_.stats.hover_waits = fs.hovers;
    std::vector<std::vector<Hold>> holds(k);
    std::vector<double> arrivals(k, 0.0);
    for (std::size_t j = 0; j < fs.timed.size(); ++j) {
      const std::size_t u = fs.ids[j];
      plan::FleetMember& f = res_.plan.fleet[u];
      f.trajectory = fs.timed[j].w;
      plan::Plan one;
      one.route = f.route;
      one.trajectory = f.trajectory;
      f.summary = summarize(one, m_.uav);
      for (const auto& w : f.trajectory)  // hovers draw energy (summarize sees segments only)
        if (w.event == plan::WaypointEvent::wait)
          f.summary.energy += mission::hover_energy(m_.uav, w.wait_s);
      holds[u] = holds_of(fs.timed[j], u, m_.uav.recharge_s);
      arrivals[u] = f.summary.time_s;
    }
    finish_summary_and_pads(holds, arrivals);
    plan::FleetSummary& s = res_.plan.fleet_summary;
    s.lower_bound_s = lb;
    s.gap_s = s.sum_time_s - lb;
    if (fs.hovers == 0) {
      res_.plan.notes.push_back(
          "fine: every route refined as a single UAV's; waits on the pads (free) added UAV by UAV "
          "in the order of the coarse arrivals so that no pad is over-full and airborne UAVs "
          "keep " +
          fmt(m_.uav.separation_m) + " m (" + std::to_string(conflicts) +
          " conflicts resolved); a sound schedule, optimal only within the coarse model");
    } else {
      res_.plan.notes.push_back(
          "fine: every route refined as a single UAV's; waits added UAV by UAV in the order of "
          "the coarse arrivals so that no pad is over-full and airborne UAVs keep " +
          fmt(m_.uav.separation_m) + " m (" + std::to_string(conflicts) +
          " conflicts resolved): waits on the pads could not, so " + std::to_string(fs.hovers) +
          " hover wait(s) before a conflict were added, each within the battery (min_battery "
          "kept); a sound schedule, optimal only within the coarse model");
    }
    if (res_.stats.feedback_rounds > 0) res_.plan.notes.push_back(feedback_note());
    res_.plan.notes.push_back(
        "lower_bound_s: the sum of the UAVs' single-UAV plans, pads and separation ignored");
    res_.plan.feasible = true;
    for (auto& f : res_.plan.fleet) f.feasible = true;
    return std::move(res_);
  }

  std::string feedback_note() const {
    std::ostringstream o;
    o << "fine → coarse: " << res_.stats.feedback_rounds
      << " coarse re-solve(s) under air constraints fed back from conflicts no wait resolved "
         "(branching on which of the two UAVs gets the constraint, at most "
      << fo_.max_feedback_rounds << "); in force:";
    for (std::size_t u = 0; u < air_.size(); ++u) {
      for (const auto& c : air_[u]) {
        const MacroCell cell =
            geometry::macro_from_index(m_.grid, static_cast<std::size_t>(c.cell));
        o << " \"" << m_.fleet[u].id << "\" not airborne over " << geometry::to_string(cell)
          << " during [" << fmt(c.from_tick * fo_.tick_s) << ", " << fmt(c.to_tick * fo_.tick_s)
          << ") s;";
      }
    }
    o << " the answer is sound (every check passed), its optimality only that of the coarse "
         "model under those constraints";
    return o.str();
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
  /// Air constraints fed back by the fine level (per UAV; empty before any feedback).
  std::vector<std::vector<coarse::AirConstraint>> air_;
  std::vector<int> free_lower_bound_ticks_;  ///< the coarse single-UAV optima without air_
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
