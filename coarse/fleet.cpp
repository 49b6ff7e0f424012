// coarse/fleet — CBS over pad holds with an exact time-expanded single-UAV low level.
#include "coarse/fleet.hpp"

#include <algorithm>
#include <cmath>
#include <queue>
#include <stdexcept>
#include <tuple>

#include "coarse/exact.hpp"

namespace uavplan::coarse {

int to_ticks(double seconds, double tick_s) {
  if (!(seconds > 0.0)) return 0;
  return static_cast<int>(std::ceil(seconds / tick_s - 1e-9));
}

int FleetPath::wait_ticks(int recharge_ticks) const {
  int w = 0;
  for (std::size_t i = 0; i < stops.size(); ++i) {
    const FleetStop& s = stops[i];
    if (i + 1 == stops.size()) {
      w += s.hover_before;
      break;
    }
    const int stay = s.leave_tick - s.arrive_tick;
    w += s.recharge ? std::max(0, stay - recharge_ticks) : stay;
  }
  return w;
}

int FleetPath::hover_ticks() const {
  int h = 0;
  for (const FleetStop& s : stops) h += s.hover_before + s.hover_after;
  return h;
}

namespace {

constexpr double kNone = -std::numeric_limits<double>::infinity();

/// Everything the low level needs about one UAV, computed once.
struct AgentModel {
  const MacroMap* map{nullptr};
  int n{0};                  ///< cells
  int r{0};                  ///< recharge ticks
  int t0{0};                 ///< departure tick
  int dmax{1};               ///< longest move in ticks
  double hover{0.0};         ///< battery per tick of hover
  std::vector<int> station;  ///< per cell: station slot or -1 (pads > 0, a station of this map)
  int stations{0};
  std::vector<int> station_cell;  ///< per station slot: its cell
  std::vector<int> move_ticks;    ///< per (cell, move); 0 = closed
  std::vector<int> next;          ///< per (cell, move): the cell reached, −1 = closed or no-fly
  std::vector<double> energy;     ///< per (cell, move): battery the move costs
  int states() const { return n + stations * (r + 1); }
  int air(int cell) const { return cell; }
  int pad(int cell, int p) const {
    return n + station[static_cast<std::size_t>(cell)] * (r + 1) + p;
  }
};

AgentModel make_model(const FleetProblem& p, std::size_t agent) {
  const FleetAgent& a = p.agents[agent];
  AgentModel m;
  m.map = &a.map;
  m.n = a.map.num_cells();
  m.r = to_ticks(a.map.recharge_s(), p.tick_s);
  m.t0 = to_ticks(a.depart_s, p.tick_s);
  m.hover = p.hover_energy_per_s * p.tick_s;
  m.station.assign(static_cast<std::size_t>(m.n), -1);
  const int dest = a.map.index(a.map.destination());
  for (int i = 0; i < m.n; ++i) {
    const Cell c = a.map.cell(i);
    if (i != dest && a.map.is_power_station(c) && p.pads[static_cast<std::size_t>(i)] > 0) {
      m.station[static_cast<std::size_t>(i)] = m.stations++;
      m.station_cell.push_back(i);
    }
  }
  const auto slots = static_cast<std::size_t>(m.n) * kNumMoves;
  m.move_ticks.assign(slots, 0);
  m.next.assign(slots, -1);
  m.energy.assign(slots, 0.0);
  for (int i = 0; i < m.n; ++i) {
    for (Move mv : kAllMoves) {
      const Cell c = a.map.cell(i);
      if (!a.map.open(c, mv)) continue;
      const int d = std::max(1, to_ticks(a.map.time_s(c, mv), p.tick_s));
      const std::size_t k = static_cast<std::size_t>(i) * kNumMoves + static_cast<std::size_t>(mv);
      m.move_ticks[k] = d;
      m.dmax = std::max(m.dmax, d);
      const Cell c1 = neighbour(c, mv);
      if (a.map.is_no_fly(c1)) continue;
      m.next[k] = a.map.index(c1);
      m.energy[k] = a.map.energy(c, mv);
    }
  }
  return m;
}

/// The low level's arrays, kept from call to call (their memory is reused, not their values).
struct SearchScratch {
  std::vector<double> battery;       ///< per (tick − t0, state): the fullest battery, kNone
  std::vector<std::int64_t> parent;  ///< per (tick − t0, state): tick · states + state, −1
};

/// The time-expanded label search (module comment); horizon = last tick looked at. Layers are
/// flat arrays (tick − t0) · states + state, grown as ticks are reached; the relaxations run in
/// a fixed order (air states by cell, then pad states by cell and progress) so that ties keep
/// the first label.
FleetPath search(const AgentModel& m, const std::vector<PadConstraint>& constraints,
                 const std::vector<int>& full_from, int horizon, SearchScratch& scratch,
                 const std::vector<AirConstraint>& air = {}) {
  const MacroMap& map = *m.map;
  const int S = m.states();
  const auto SZ = static_cast<std::size_t>(S);
  const double floor_b = map.min_battery() - kBatteryTol;
  const int span = std::max(0, horizon - m.t0 + 1);  // ticks t0 … horizon
  // Per station slot and tick: the pad may not be held during [t, t + 1).
  std::vector<std::uint8_t> blocked(
      static_cast<std::size_t>(m.stations) * static_cast<std::size_t>(span), 0);
  std::vector<int> last_blocked(static_cast<std::size_t>(m.n), -1);
  for (const PadConstraint& c : constraints) {
    int& lb = last_blocked[static_cast<std::size_t>(c.cell)];
    lb = std::max(lb, c.tick);
    const int slot = m.station[static_cast<std::size_t>(c.cell)];
    if (slot >= 0 && c.tick >= m.t0 && c.tick <= horizon)
      blocked[static_cast<std::size_t>(slot) * static_cast<std::size_t>(span) +
              static_cast<std::size_t>(c.tick - m.t0)] = 1;
  }
  auto full = [&](int cell) {
    return full_from.empty() ? kForever : full_from[static_cast<std::size_t>(cell)];
  };
  // Air constraints (fed back by the fine level): no air state at (cell, tick), no departure.
  auto airborne_banned = [&](int cell, int t) {
    for (const AirConstraint& a : air)
      if (a.cell == cell && a.from_tick <= t && t < a.to_tick) return true;
    return false;
  };
  const int dest = map.index(map.destination());
  const bool dest_ever = full(dest) == kForever;
  const int start = map.index(map.start());

  std::vector<double>& battery = scratch.battery;
  std::vector<std::int64_t>& parent = scratch.parent;
  battery.clear();
  parent.clear();
  // Layers are allocated up to the farthest tick a relaxation from the current tick can reach;
  // `alive` is the last layer a relaxation reached (beyond it nothing is alive).
  std::size_t allocated = 0;
  std::size_t alive = 0;
  auto allocate = [&](std::size_t layers) {
    layers = std::min(layers, static_cast<std::size_t>(span));
    if (layers <= allocated) return;
    allocated = layers;
    battery.resize(allocated * SZ, kNone);
    parent.resize(allocated * SZ, -1);
  };
  auto relax = [&](int t, int s, double b, std::int64_t from) {
    if (t > horizon || b < floor_b) return;
    if (s < m.n && !air.empty() && airborne_banned(s, t)) return;
    const auto i = static_cast<std::size_t>(t - m.t0);
    alive = std::max(alive, i);
    const std::size_t g = i * SZ + static_cast<std::size_t>(s);
    if (b > battery[g] + kBatteryTol) {
      battery[g] = b;
      parent[g] = from;
    }
  };
  // Hover a tick and every open move, from `cell` with battery b at tick t.
  auto fly_on = [&](int t, int cell, double b, std::int64_t self) {
    relax(t + 1, cell, b - m.hover, self);
    const std::size_t k0 = static_cast<std::size_t>(cell) * kNumMoves;
    for (std::size_t k = k0; k < k0 + kNumMoves; ++k) {
      if (m.next[k] < 0) continue;
      relax(t + m.move_ticks[k], m.next[k], b - m.energy[k], self);
    }
  };
  // 1. The start: on its pad (charged) at the departure tick.
  FleetPath out;
  if (m.station[static_cast<std::size_t>(start)] < 0) {
    out.reason = "its start " + to_string(map.start()) + " has no pad";
    return out;
  }
  allocate(1);
  relax(m.t0, m.pad(start, m.r), 1.0, -1);
  std::int64_t found = -1;
  for (int t = m.t0; t <= horizon && found < 0; ++t) {
    const auto i = static_cast<std::size_t>(t - m.t0);
    if (i > alive) break;  // nothing alive any more
    allocate(i + static_cast<std::size_t>(m.dmax) + 2);
    const std::int64_t base = static_cast<std::int64_t>(i) * S;
    // 2. Air states first: they may take a pad within the same tick.
    for (int cell = 0; cell < m.n; ++cell) {
      const double b = battery[i * SZ + static_cast<std::size_t>(cell)];
      if (b == kNone) continue;
      const std::int64_t self = base + cell;
      if (cell == dest && dest_ever && t > last_blocked[static_cast<std::size_t>(dest)]) {
        found = self;  // 3. The first tick the destination is reached and landable: optimal.
        break;
      }
      if (m.station[static_cast<std::size_t>(cell)] >= 0) {
        relax(t, m.pad(cell, 0), m.r == 0 ? 1.0 : b, self);
      }
      fly_on(t, cell, b, self);
    }
    if (found >= 0) break;
    // 4. Pad states: stay (free; charged after r ticks), leave to hover, or fly on.
    for (int slot = 0; slot < m.stations; ++slot) {
      const int cell = m.station_cell[static_cast<std::size_t>(slot)];
      const bool may_hold =
          t < full(cell) &&
          blocked[static_cast<std::size_t>(slot) * static_cast<std::size_t>(span) + i] == 0;
      for (int p = 0; p <= m.r; ++p) {
        const int s = m.pad(cell, p);
        const double b = battery[i * SZ + static_cast<std::size_t>(s)];
        if (b == kNone) continue;
        const std::int64_t self = base + s;
        if (may_hold) {
          const int p1 = std::min(p + 1, m.r);
          relax(t + 1, m.pad(cell, p1), p1 >= m.r ? 1.0 : b, self);
        }
        if (!air.empty() && airborne_banned(cell, t)) continue;  // may not take off now
        fly_on(t, cell, b, self);
      }
    }
  }
  if (found < 0) {
    out.reason = "no schedule within " + std::to_string(horizon - m.t0) +
                 " ticks around the pads other UAVs hold";
    return out;
  }
  // 5. Reconstruct, then fold the chain of (tick, state) into stops.
  std::vector<std::pair<int, int>> chain;  // (tick, state)
  for (std::int64_t g = found; g >= 0;) {
    const int t = static_cast<int>(g / S) + m.t0;
    const int s = static_cast<int>(g % S);
    chain.emplace_back(t, s);
    g = parent[static_cast<std::size_t>(g)];
  }
  std::reverse(chain.begin(), chain.end());
  auto cell_of = [&](int s) {
    return s < m.n ? s : m.station_cell[static_cast<std::size_t>((s - m.n) / (m.r + 1))];
  };
  auto battery_at = [&](int t, int s) {
    return battery[static_cast<std::size_t>(t - m.t0) * SZ + static_cast<std::size_t>(s)];
  };
  for (std::size_t i = 0; i < chain.size(); ++i) {
    const auto [t, s] = chain[i];
    const int c = cell_of(s);
    const bool on_pad = s >= m.n;
    const bool new_stop = out.stops.empty() || out.stops.back().cell != map.cell(c);
    if (new_stop) {
      FleetStop st;
      st.cell = map.cell(c);
      st.arrive_tick = t;
      st.leave_tick = t;
      st.battery = i == 0 ? 1.0 : battery_at(t, s);
      if (on_pad) {
        // Arrived on the pad only at the start; elsewhere the pad state follows an air state.
        st.hold_from = t;
        st.hold_to = t;
      }
      out.stops.push_back(st);
      continue;
    }
    FleetStop& st = out.stops.back();
    const auto [tp, sp] = chain[i - 1];
    const bool was_pad = sp >= m.n;
    if (!was_pad && on_pad) {  // took the pad (again, after a hover: keep the first hold)
      if (st.hold_from >= 0 && st.hold_to > st.hold_from)
        st.earlier_holds.emplace_back(st.hold_from, st.hold_to);
      st.hold_from = t;
      st.hold_to = t;
      if (battery_at(t, s) > battery_at(tp, sp) + kBatteryTol || m.r == 0) st.recharge = true;
    } else if (was_pad && on_pad) {  // stayed a tick
      st.hold_to = t;
      if (battery_at(t, s) > battery_at(tp, sp) + kBatteryTol) st.recharge = true;
    } else if (!on_pad) {  // hovered a tick (from the air or leaving the pad)
      if (st.hold_from >= 0) {
        ++st.hover_after;
      } else {
        ++st.hover_before;
      }
    }
    st.leave_tick = t;
  }
  if (!out.stops.empty()) {
    out.stops.front().recharge = false;
    FleetStop& last = out.stops.back();
    // Landed at the found state's tick (the arrival plus its hovers; a pad held there before,
    // while the pad was still forbidden later, stays an earlier hold).
    if (last.hold_from >= 0 && last.hold_to > last.hold_from && chain.size() > 1)
      last.earlier_holds.emplace_back(last.hold_from, last.hold_to);
    last.leave_tick = chain.back().first;
    last.hold_from = last.leave_tick;  // landed: the destination pad for ever
    last.hold_to = kForever;
    out.arrival_tick = last.hold_from;
  }
  out.feasible = true;
  return out;
}

/// Per UAV, cached: its model and its free duration (arrival alone − departure).
struct Context {
  const FleetProblem& p;
  std::vector<AgentModel> models;
  std::vector<FleetPath> free_paths;
  std::int64_t low_level_calls{0};
  SearchScratch scratch;

  explicit Context(const FleetProblem& problem) : p(problem) {
    for (std::size_t a = 0; a < p.agents.size(); ++a) models.push_back(make_model(p, a));
    for (std::size_t a = 0; a < p.agents.size(); ++a) free_paths.push_back(free_path(a));
  }

  FleetPath free_path(std::size_t a) {
    const AgentModel& m = models[a];
    const Route exact = solve_exact(*m.map);
    if (!exact.feasible) {
      FleetPath f;
      f.reason = exact.reason;
      return f;
    }
    // Without constraints an optimal path never waits: its arrival is bounded by the exact
    // route's moves and recharges (in ticks), so that horizon is safe.
    int bound = m.t0;
    for (std::size_t i = 1; i < exact.steps.size(); ++i) bound += m.dmax;
    bound += static_cast<int>(exact.steps.size()) * (m.r + 1) + 1;
    ++low_level_calls;
    FleetPath f = search(m, {}, {}, bound, scratch);
    const std::vector<AirConstraint>& air = air_of(a);
    if (!f.feasible || air.empty()) return f;
    // With air constraints it may have to wait: the horizon of plan() from this free duration.
    ++low_level_calls;
    FleetPath c = search(m, std::vector<PadConstraint>{}, std::vector<int>{},
                         air_horizon(a, m.t0, f.arrival_tick - m.t0), scratch, air);
    if (!c.feasible) c.reason = "no schedule around the air constraints the fine level fed back";
    return c;
  }

  const std::vector<AirConstraint>& air_of(std::size_t a) const {
    static const std::vector<AirConstraint> none;
    return p.air.empty() ? none : p.air[a];
  }

  /// The horizon of a search whose constraints end by `latest`: latest plus the slack.
  int air_horizon(std::size_t a, int latest, int free_ticks) const {
    for (const AirConstraint& c : air_of(a)) latest = std::max(latest, c.to_tick);
    const int r = models[a].r;
    return latest +
           (p.horizon_slack_ticks > 0 ? p.horizon_slack_ticks : 4 * free_ticks + 4 * r + 64);
  }

  FleetPath plan(std::size_t a, const std::vector<PadConstraint>& cons,
                 const std::vector<int>& full_from) {
    const AgentModel& m = models[a];
    if (!free_paths[a].feasible) return free_paths[a];
    int latest = m.t0;
    for (const PadConstraint& c : cons) latest = std::max(latest, c.tick + 1);
    for (int f : full_from)
      if (f != kForever) latest = std::max(latest, f);
    const int free_ticks = free_paths[a].arrival_tick - m.t0;
    ++low_level_calls;
    return search(m, cons, full_from, air_horizon(a, latest, free_ticks), scratch, air_of(a));
  }
};

int cost_of(const FleetProblem& p, const std::vector<FleetPath>& paths) {
  int sum = 0, mk = 0;
  for (const FleetPath& f : paths) {
    sum += f.arrival_tick;
    mk = std::max(mk, f.arrival_tick);
  }
  return p.objective == FleetObjective::makespan ? mk : sum;
}

struct Hold {
  int from, to, agent;
};

/// Holds per cell (only non-empty ones).
std::vector<std::vector<Hold>> holds_by_cell(const FleetProblem& p,
                                             const std::vector<FleetPath>& paths) {
  std::vector<std::vector<Hold>> by(p.pads.size());
  for (std::size_t a = 0; a < paths.size(); ++a) {
    const MacroMap& map = p.agents[a].map;
    for (const FleetStop& s : paths[a].stops) {
      for_each_hold(s, [&](int from, int to) {
        by[static_cast<std::size_t>(map.index(s.cell))].push_back({from, to, static_cast<int>(a)});
      });
    }
  }
  return by;
}

/// Every overloaded (cell, instant a hold begins), in scan order, one per hold that begins
/// there: pads + 1 of the UAVs holding the cell then (lowest indices).
std::vector<PadConflict> overloaded_instants(const FleetProblem& p,
                                             const std::vector<FleetPath>& paths) {
  std::vector<PadConflict> out;
  const auto by = holds_by_cell(p, paths);
  for (std::size_t c = 0; c < by.size(); ++c) {
    const auto& hs = by[c];
    const int cap = p.pads[c];
    if (static_cast<int>(hs.size()) <= cap) continue;
    for (const Hold& h : hs) {
      std::vector<int> at;
      for (const Hold& o : hs)
        if (o.from <= h.from && h.from < o.to) at.push_back(o.agent);
      if (static_cast<int>(at.size()) <= cap) continue;
      std::sort(at.begin(), at.end());
      at.resize(static_cast<std::size_t>(cap) + 1);
      out.push_back({true, static_cast<int>(c), h.from, std::move(at)});
    }
  }
  return out;
}

/// First overloaded instant (earliest, then lowest cell) and the number of overloaded
/// (cell, instant) pairs, one per hold beginning there.
PadConflict find_conflict(const FleetProblem& p, const std::vector<FleetPath>& paths, int* count) {
  std::vector<PadConflict> all = overloaded_instants(p, paths);
  if (count != nullptr) *count = static_cast<int>(all.size());
  PadConflict best;
  for (PadConflict& c : all) {
    if (!best.found || c.tick < best.tick || (c.tick == best.tick && c.cell < best.cell))
      best = std::move(c);
  }
  return best;
}

/// The tick CBS branches on: the last one of the run from the first overloaded tick during which
/// every UAV of `conflict` keeps holding the cell. Any overloaded (cell, tick) gives a complete
/// split (in a valid schedule one of those UAVs does not hold the pad then); the last tick of
/// the shared run makes the cheap child ("the later UAV does not hold the pad at the end of the
/// overlap") push that UAV's hold past the whole overlap at once instead of one tick per node.
int last_shared_tick(const FleetProblem& p, const std::vector<FleetPath>& paths,
                     const PadConflict& conflict) {
  // The end of the run: the earliest end of the conflicting holds that contain the tick.
  int end = kForever;
  for (int a : conflict.agents) {
    const FleetPath& f = paths[static_cast<std::size_t>(a)];
    const MacroMap& map = p.agents[static_cast<std::size_t>(a)].map;
    for (const FleetStop& s : f.stops) {
      if (map.index(s.cell) != conflict.cell) continue;
      for_each_hold(s, [&](int from, int to) {
        if (from <= conflict.tick && conflict.tick < to) end = std::min(end, to);
      });
    }
  }
  return end == kForever ? conflict.tick : end - 1;
}

/// In a 1-pad conflict of two UAVs, the one that has landed on the cell (its destination,
/// held for ever) while the other holds it at the conflict's tick; −1 when there is none or
/// both have.
int landed_agent(const FleetProblem& p, const std::vector<FleetPath>& paths,
                 const PadConflict& conflict) {
  if (conflict.agents.size() != 2 || p.pads[static_cast<std::size_t>(conflict.cell)] != 1)
    return -1;
  int landed = -1, count = 0;
  for (int a : conflict.agents) {
    const FleetPath& f = paths[static_cast<std::size_t>(a)];
    const MacroMap& map = p.agents[static_cast<std::size_t>(a)].map;
    if (map.index(map.destination()) != conflict.cell || f.stops.empty()) continue;
    const FleetStop& last = f.stops.back();
    if (last.hold_to == kForever && last.hold_from <= conflict.tick) {
      landed = a;
      ++count;
    }
  }
  return count == 1 ? landed : -1;
}

/// Every overloaded (cell, instant a hold begins), as find_conflict reports the first: earliest
/// first, then by cell.
std::vector<PadConflict> all_conflicts(const FleetProblem& p, const std::vector<FleetPath>& paths) {
  std::vector<PadConflict> out = overloaded_instants(p, paths);
  std::sort(out.begin(), out.end(), [](const PadConflict& x, const PadConflict& y) {
    return std::tie(x.tick, x.cell, x.agents) < std::tie(y.tick, y.cell, y.agents);
  });
  out.erase(std::unique(out.begin(), out.end(),
                        [](const PadConflict& x, const PadConflict& y) {
                          return x.tick == y.tick && x.cell == y.cell && x.agents == y.agents;
                        }),
            out.end());
  return out;
}

void check_problem(const FleetProblem& p) {
  if (p.agents.empty()) throw std::invalid_argument("coarse::solve_fleet: an empty fleet");
  if (!(p.tick_s > 0.0) || !std::isfinite(p.tick_s))
    throw std::invalid_argument("coarse::solve_fleet: tick_s must be > 0");
  const int n = p.agents.front().map.num_cells();
  for (const FleetAgent& a : p.agents) {
    if (a.map.rows() != p.agents.front().map.rows() || a.map.cols() != p.agents.front().map.cols())
      throw std::invalid_argument("coarse::solve_fleet: maps of different sizes");
    if (!(a.depart_s >= 0.0) || !std::isfinite(a.depart_s))
      throw std::invalid_argument("coarse::solve_fleet: depart_s must be ≥ 0");
  }
  if (static_cast<int>(p.pads.size()) != n)
    throw std::invalid_argument("coarse::solve_fleet: one pad count per cell expected");
  if (!p.air.empty() && p.air.size() != p.agents.size())
    throw std::invalid_argument("coarse::solve_fleet: air constraints: one list per UAV expected");
  for (const FleetAgent& a : p.agents) {
    for (Cell c : {a.map.start(), a.map.destination()}) {
      if (p.pads[static_cast<std::size_t>(a.map.index(c))] < 1)
        throw std::invalid_argument("coarse::solve_fleet: start / destination " + to_string(c) +
                                    " without a pad");
    }
  }
}

/// Point constraints and for-ever blocks for one UAV from the holds of the UAVs planned
/// before it (prioritized planning): a (cell, tick) is blocked when its pads are all held.
void reservations(const FleetProblem& p, const std::vector<FleetPath>& planned,
                  std::vector<PadConstraint>& cons, std::vector<int>& full_from) {
  cons.clear();
  full_from.assign(p.pads.size(), kForever);
  const auto by = holds_by_cell(p, planned);
  for (std::size_t c = 0; c < by.size(); ++c) {
    const auto& hs = by[c];
    if (hs.empty()) continue;
    const int cap = p.pads[c];
    // Parked UAVs (to = for ever): the cell is full for ever from the cap-th one's landing.
    std::vector<int> parked;
    int lo = kForever, hi = 0;
    for (const Hold& h : hs) {
      lo = std::min(lo, h.from);
      if (h.to == kForever) {
        parked.push_back(h.from);
      } else {
        hi = std::max(hi, h.to);
      }
    }
    std::sort(parked.begin(), parked.end());
    if (static_cast<int>(parked.size()) >= cap) {
      full_from[c] = parked[static_cast<std::size_t>(cap) - 1];
    }
    const int end = std::min(full_from[c], std::max(hi, parked.empty() ? 0 : parked.back() + 1));
    for (int t = lo; t < end; ++t) {
      int k = 0;
      for (const Hold& h : hs) k += (h.from <= t && t < h.to) ? 1 : 0;
      if (k >= cap) cons.push_back({static_cast<int>(c), t});
    }
  }
}

}  // namespace

FleetPath plan_fleet_agent(const FleetProblem& p, std::size_t agent,
                           const std::vector<PadConstraint>& constraints,
                           const std::vector<int>& full_from) {
  check_problem(p);
  if (agent >= p.agents.size()) throw std::invalid_argument("coarse::plan_fleet_agent: no agent");
  Context ctx(p);
  return ctx.plan(agent, constraints, full_from);
}

PadConflict first_pad_conflict(const FleetProblem& p, const std::vector<FleetPath>& paths) {
  return find_conflict(p, paths, nullptr);
}

FleetResult solve_fleet(const FleetProblem& p) {
  check_problem(p);
  Context ctx(p);
  FleetResult res;
  const std::size_t k = p.agents.size();
  // 1. Alone: the lower bound, and the reason of a UAV that cannot fly even alone.
  for (std::size_t a = 0; a < k; ++a) {
    const FleetPath& f = ctx.free_paths[a];
    if (!f.feasible) {
      res.reason = "UAV " + std::to_string(a) + ": " + f.reason;
      res.blocked_agent = static_cast<int>(a);
      res.paths = ctx.free_paths;
      return res;
    }
    res.lower_bound_ticks.push_back(f.arrival_tick);
  }
  // 2. CBS: nodes hold one re-planned path and the constraint that caused it: the pad at one
  // tick, the pad from a tick on for ever (a landed UAV's destination, below), or none (a
  // bypass: the same constraints as the parent with a path of equal cost and fewer conflicts).
  enum class Kind : std::uint8_t { tick, for_ever, bypass };
  struct Node {
    int parent;
    int agent;
    Kind kind;
    PadConstraint constraint;
    FleetPath path;
    int cost;
    int overloads;
  };
  std::vector<Node> nodes;
  {
    int overloads = 0;
    (void)find_conflict(p, ctx.free_paths, &overloads);
    nodes.push_back({-1, -1, Kind::bypass, {}, {}, cost_of(p, ctx.free_paths), overloads});
  }
  auto paths_of = [&](int id) {
    std::vector<FleetPath> out = ctx.free_paths;
    std::vector<std::uint8_t> set(k, 0);
    for (int n = id; n > 0; n = nodes[static_cast<std::size_t>(n)].parent) {
      const Node& nd = nodes[static_cast<std::size_t>(n)];
      const auto a = static_cast<std::size_t>(nd.agent);
      if (set[a] == 0) {
        out[a] = nd.path;
        set[a] = 1;
      }
    }
    return out;
  };
  auto constraints_of = [&](int id, int agent, std::vector<int>& full_from) {
    std::vector<PadConstraint> out;
    full_from.clear();
    for (int n = id; n > 0; n = nodes[static_cast<std::size_t>(n)].parent) {
      const Node& nd = nodes[static_cast<std::size_t>(n)];
      if (nd.agent != agent) continue;
      if (nd.kind == Kind::tick) out.push_back(nd.constraint);
      if (nd.kind == Kind::for_ever) {
        if (full_from.empty()) full_from.assign(p.pads.size(), kForever);
        int& f = full_from[static_cast<std::size_t>(nd.constraint.cell)];
        f = std::min(f, nd.constraint.tick);
      }
    }
    return out;
  };
  using Entry = std::tuple<int, int, int>;  // cost, overloads, node: least first
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  open.emplace(nodes[0].cost, nodes[0].overloads, 0);
  int solution = -1;
  while (!open.empty()) {
    if (res.stats.cbs_nodes >= p.max_nodes) break;
    const int id = std::get<2>(open.top());
    open.pop();
    ++res.stats.cbs_nodes;
    const std::vector<FleetPath> paths = paths_of(id);
    const std::vector<PadConflict> conflicts = all_conflicts(p, paths);
    if (conflicts.empty()) {
      solution = id;
      break;
    }
    const int parent_cost = nodes[static_cast<std::size_t>(id)].cost;
    const int parent_overloads = nodes[static_cast<std::size_t>(id)].overloads;
    // The children of one conflict: per UAV of it, its path under one more constraint.
    struct Child {
      int agent;
      Kind kind;
      PadConstraint constraint;
      FleetPath path;
      int cost, overloads;
    };
    auto children_of = [&](PadConflict conflict, bool& all_dearer, int& bypass) {
      conflict.tick = last_shared_tick(p, paths, conflict);
      const int landed = landed_agent(p, paths, conflict);
      const PadConstraint added{conflict.cell, conflict.tick};
      std::vector<Child> out;
      std::vector<int> full_from;
      all_dearer = true;
      bypass = -1;
      for (int a : conflict.agents) {
        // With a landed UAV in a 1-pad conflict the other child forbids the pad for ever from
        // the tick: if the landed UAV holds it then, it holds it for ever (target reasoning).
        const Kind kind = landed >= 0 && a != landed ? Kind::for_ever : Kind::tick;
        std::vector<PadConstraint> cons = constraints_of(id, a, full_from);
        if (kind == Kind::tick) {
          cons.push_back(added);
        } else {
          if (full_from.empty()) full_from.assign(p.pads.size(), kForever);
          int& f = full_from[static_cast<std::size_t>(added.cell)];
          f = std::min(f, added.tick);
        }
        FleetPath f = ctx.plan(static_cast<std::size_t>(a), cons, full_from);
        if (!f.feasible) continue;  // an infeasible child is dearer than any
        std::vector<FleetPath> child = paths;
        child[static_cast<std::size_t>(a)] = f;
        int overloads = 0;
        (void)find_conflict(p, child, &overloads);
        const int cost = cost_of(p, child);
        all_dearer = all_dearer && cost > parent_cost;
        out.push_back({a, kind, added, std::move(f), cost, overloads});
        // Bypass (Boyarski et al., IJCAI 2015): a child path that costs nothing more and
        // removes conflicts also satisfies the parent's constraints; take it, do not branch.
        if (cost == parent_cost && overloads < parent_overloads) {
          bypass = static_cast<int>(out.size()) - 1;
          break;
        }
      }
      return out;
    };
    // Conflict choice (Boyarski et al. 2015, ICBS): among the first kClassified conflicts, the
    // first cardinal one (every child costs more: the parent's cost cannot be met); else the
    // first one. Any conflict gives a complete split, so the choice keeps optimality.
    constexpr std::size_t kClassified = 4;
    std::vector<Child> chosen;
    int bypass = -1;
    for (std::size_t ci = 0; ci < std::min(conflicts.size(), kClassified); ++ci) {
      bool cardinal = false;
      std::vector<Child> kids = children_of(conflicts[ci], cardinal, bypass);
      if (bypass >= 0) {
        chosen = std::move(kids);
        break;
      }
      if (ci == 0 || cardinal) chosen = std::move(kids);
      if (cardinal) break;
    }
    if (bypass >= 0) {
      Child& c = chosen[static_cast<std::size_t>(bypass)];
      nodes.push_back({id, c.agent, Kind::bypass, {}, std::move(c.path), c.cost, c.overloads});
      ++res.stats.bypasses;
      ++res.stats.cbs_generated;
      open.emplace(c.cost, c.overloads, static_cast<int>(nodes.size()) - 1);
      continue;
    }
    for (Child& c : chosen) {
      nodes.push_back({id, c.agent, c.kind, c.constraint, std::move(c.path), c.cost, c.overloads});
      ++res.stats.cbs_generated;
      open.emplace(c.cost, c.overloads, static_cast<int>(nodes.size()) - 1);
    }
  }
  res.stats.low_level_calls = ctx.low_level_calls;
  if (solution >= 0) {
    res.paths = paths_of(solution);
    res.stats.optimal = true;
    for (int n = solution; n > 0; n = nodes[static_cast<std::size_t>(n)].parent)
      ++res.stats.conflicts_resolved;
  } else if (open.empty()) {
    // CBS explored every node: no schedule exists in the model.
    res.reason =
        "no schedule lets every UAV through the pads: conflict-based search proved it "
        "(every UAV can fly alone)";
    res.paths = ctx.free_paths;
    return res;
  } else {
    // 3. Node limit: prioritized planning, shortest single-UAV optimum first.
    res.stats.fallback = true;
    std::vector<std::size_t> order(k);
    for (std::size_t a = 0; a < k; ++a) order[a] = a;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
      return res.lower_bound_ticks[x] < res.lower_bound_ticks[y];
    });
    std::vector<FleetPath> planned;  // indexed like the fleet; empty paths hold nothing
    planned.resize(k);
    std::vector<PadConstraint> cons;
    std::vector<int> full_from;
    for (std::size_t a : order) {
      reservations(p, planned, cons, full_from);
      FleetPath f = ctx.plan(a, cons, full_from);
      if (!f.feasible) {
        res.reason = "UAV " + std::to_string(a) +
                     ": prioritized planning (CBS stopped at its node limit of " +
                     std::to_string(p.max_nodes) + ") found " + f.reason;
        res.blocked_agent = static_cast<int>(a);
        res.paths = ctx.free_paths;
        res.stats.low_level_calls = ctx.low_level_calls;
        return res;
      }
      planned[a] = std::move(f);
    }
    res.paths = std::move(planned);
    res.stats.low_level_calls = ctx.low_level_calls;
  }
  res.feasible = true;
  res.sum_ticks = 0;
  for (const FleetPath& f : res.paths) {
    res.sum_ticks += f.arrival_tick;
    res.makespan_ticks = std::max(res.makespan_ticks, f.arrival_tick);
  }
  return res;
}

}  // namespace uavplan::coarse
