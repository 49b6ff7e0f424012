// coarse/lazy_exact — lazy A* over (cell, battery) labels with bound-keyed pending moves.
#include "coarse/lazy_exact.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>

#include "coarse/detail/need.hpp"

namespace uavplan::coarse {

namespace {

struct Label {
  double t_s;      ///< time on leaving the cell (after any recharge there)
  double battery;  ///< battery on leaving the cell
  double arrival;  ///< battery on arrival, before any recharge
  int cell;
  int parent;  ///< label index, −1 at the origin
  bool recharged;
};

/// A heap entry is a label (move < 0) or a pending move of a settled label (move = its index,
/// `label` = the settled label), keyed by the bound. Order: smallest rounded f; then the larger
/// time (deeper, see kLazyKeyResolutionS); then the fuller battery; then label and move indices
/// (deterministic).
struct Entry {
  std::int64_t f_key;
  double t_s;
  double battery;
  int label;
  int move;
  bool operator>(const Entry& o) const {
    if (f_key != o.f_key) return f_key > o.f_key;
    if (t_s != o.t_s) return t_s < o.t_s;
    if (battery != o.battery) return battery < o.battery;
    if (label != o.label) return label > o.label;
    return move > o.move;
  }
};

std::int64_t key_of(double f_s) { return std::llround(f_s / kLazyKeyResolutionS); }

/// Battery-free reachability of the destination, evaluating every move it follows.
bool connected_lazy(MacroMap& map, LazyMoves& moves, Cell from, LazyExactStats& st) {
  std::vector<std::uint8_t> seen(static_cast<std::size_t>(map.num_cells()), 0);
  std::vector<int> stack{map.index(from)};
  seen[static_cast<std::size_t>(map.index(from))] = 1;
  while (!stack.empty()) {
    const Cell c = map.cell(stack.back());
    stack.pop_back();
    if (c == map.destination()) return true;
    for (Move m : kAllMoves) {
      if (!map.open(c, m)) continue;
      const Cell c1 = neighbour(c, m);
      const auto i = static_cast<std::size_t>(map.index(c1));
      if (map.is_no_fly(c1) || seen[i] != 0) continue;
      if (!moves.evaluated(c, m)) {
        moves.evaluate(map, c, m);
        ++st.moves_evaluated;
        if (!map.open(c, m) || map.is_no_fly(c1)) continue;
      }
      seen[i] = 1;
      stack.push_back(map.index(c1));
    }
  }
  return false;
}

}  // namespace

Route solve_exact_lazy(MacroMap& map, LazyMoves& moves, const std::vector<double>& h_s,
                       StartState start, LazyExactStats* stats) {
  const Cell from = start.cell;
  const double battery = start.battery;
  if (!map.contains(from))
    throw std::invalid_argument("coarse::solve_exact_lazy: " + to_string(from) +
                                " is outside the grid");
  if (!(battery >= 0.0 && battery <= 1.0)) {
    throw std::invalid_argument("coarse::solve_exact_lazy: battery must be in [0, 1], got " +
                                std::to_string(battery));
  }
  if (h_s.size() != static_cast<std::size_t>(map.num_cells()))
    throw std::invalid_argument("coarse::solve_exact_lazy: one heuristic value per cell expected");
  Route route;
  LazyExactStats local;
  if (map.is_no_fly(from)) {
    route.reason = "the origin " + to_string(from) + " is a no-fly cell";
    return route;
  }
  const double floor_b = map.min_battery() - kBatteryTol;
  const bool free_recharge = map.recharge_s() == 0.0;
  const int n = map.num_cells();
  const int dest = map.index(map.destination());
  // Why this is exact with an admissible, possibly inconsistent h (the battery-aware one is
  // not consistent: a move spends battery, h assumes a full one, so a child's f can be below
  // its parent's and a cell can be reached again faster after it was settled):
  //  - Pareto sets. Per cell the settled labels (time, battery) form a list; a label is
  //    dominated iff a settled label of its cell has t ≤ its t (within the key resolution) and
  //    battery ≥ its battery (within kBatteryTol). Dominated labels are dropped at push and at
  //    pop; every other popped label is settled and expanded, even when its cell was settled
  //    before (that is A*'s re-opening). With a consistent h labels of a cell pop in time order,
  //    and this is solve_exact_from's "battery above the fullest settled one".
  //  - Dominance is safe: whatever a route does from (cell, t, b) it can do from (cell, t' ≤ t,
  //    b' ≥ b) no later (more battery never removes a move, a recharge refills to 1 either way).
  //  - Invariant when the destination label pops with key f = its time: take an optimal route
  //    R (time T*). Walk it from the origin; at its first label that is not settled, that label
  //    is in the heap (key = t + h ≤ T*: h admissible), or its move is pending (key = bound
  //    t + h ≤ T*: bounds ≤ true costs), or it was skipped as dominated by a settled label L;
  //    then replace R by "route to L, then R's remaining moves replayed from L" — no slower, and
  //    its first unsettled label is strictly nearer the destination along R's moves, so the walk
  //    ends. Hence some entry with key ≤ T* stays in the heap until a label of the destination
  //    with time ≤ T* pops: the first destination label popped is optimal.
  //  - The pending-move skip below is the same dominance applied to a bound: a settled label at
  //    the target with t ≤ t_bound (≤ the true arrival time) and battery ≥ the best the move
  //    could bring (b_bound ≥ the true arrival battery, or 1 at a power station) dominates every
  //    label the move can make. Labels with h = +inf are never pushed (no route from there).
  struct Settled {
    double t_s;
    double battery;
    int next;  ///< previous settled label of the same cell, −1 at the end
  };
  std::vector<int> settled_head(static_cast<std::size_t>(n), -1);
  std::vector<Settled> settled;
  const auto dominated = [&](int cell, double t_s, double b) {
    for (int k = settled_head[static_cast<std::size_t>(cell)]; k >= 0;
         k = settled[static_cast<std::size_t>(k)].next) {
      const Settled& s = settled[static_cast<std::size_t>(k)];
      if (s.t_s <= t_s + kLazyKeyResolutionS && s.battery >= b - kBatteryTol) return true;
    }
    return false;
  };
  std::vector<Label> labels;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> heap;
  const auto h = [&](int cell) { return h_s[static_cast<std::size_t>(cell)]; };
  auto push = [&](const Label& l) {
    if (dominated(l.cell, l.t_s, l.battery)) return;
    if (!std::isfinite(h(l.cell))) return;  // the bounds already prove it cannot finish
    labels.push_back(l);
    heap.push(
        {key_of(l.t_s + h(l.cell)), l.t_s, l.battery, static_cast<int>(labels.size()) - 1, -1});
    ++local.labels_pushed;
  };
  // The true relaxation of move m from label p: solve_exact_from's step 4, on values that are
  // the true ones (the move was evaluated).
  auto relax = [&](int p, Move m) {
    const Label l = labels[static_cast<std::size_t>(p)];
    const Cell c = map.cell(l.cell);
    if (!map.open(c, m)) return;
    const Cell c1 = neighbour(c, m);
    if (map.is_no_fly(c1)) return;
    const double b1 = l.battery - map.energy(c, m);
    if (b1 < floor_b) return;
    const double t1 = l.t_s + map.time_s(c, m);
    const int i1 = map.index(c1);
    if (i1 != dest && map.is_power_station(c1)) {
      if (free_recharge) {
        push({t1, 1.0, b1, i1, p, b1 < 1.0 - kBatteryTol});
      } else {
        push({t1, b1, b1, i1, p, false});
        push({t1 + map.recharge_s(), 1.0, b1, i1, p, true});
      }
    } else {
      push({t1, b1, b1, i1, p, false});
    }
  };
  // 1. The origin, as in solve_exact_from.
  const int origin = map.index(from);
  const bool origin_ps = map.is_power_station(from);
  push({0.0, (origin_ps && free_recharge) ? 1.0 : battery, battery, origin, -1,
        origin_ps && free_recharge && battery < 1.0 - kBatteryTol});
  if (origin_ps && !free_recharge && battery < 1.0 - kBatteryTol) {
    push({map.recharge_s(), 1.0, battery, origin, -1, true});
  }
  int found = -1;
  while (!heap.empty()) {
    const Entry e = heap.top();
    heap.pop();
    // 2. A pending move: evaluate it now (its key was a lower bound of every label it makes),
    //    then relax it with the true values.
    if (e.move >= 0) {
      const Cell c = map.cell(labels[static_cast<std::size_t>(e.label)].cell);
      const auto m = static_cast<Move>(e.move);
      if (!moves.evaluated(c, m)) {
        moves.evaluate(map, c, m);
        ++local.moves_evaluated;
      }
      relax(e.label, m);
      continue;
    }
    // 3. A label: skip it if a settled label at its cell dominates it; else settle it.
    const Label l = labels[static_cast<std::size_t>(e.label)];
    if (dominated(l.cell, l.t_s, l.battery)) continue;
    settled.push_back({l.t_s, l.battery, settled_head[static_cast<std::size_t>(l.cell)]});
    settled_head[static_cast<std::size_t>(l.cell)] = static_cast<int>(settled.size()) - 1;
    ++local.labels_settled;
    if (l.cell == dest) {
      found = e.label;
      break;
    }
    // 4. Its moves: evaluated ones relax at once; the others wait in the heap at their bound
    //    unless even the bound cannot be paid or cannot beat what is settled at the target.
    const Cell c = map.cell(l.cell);
    for (Move m : kAllMoves) {
      if (!map.open(c, m)) continue;
      const Cell c1 = neighbour(c, m);
      if (map.is_no_fly(c1)) continue;
      if (moves.evaluated(c, m)) {
        relax(e.label, m);
        continue;
      }
      const double b_bound = l.battery - map.energy(c, m);
      if (b_bound < floor_b) continue;
      const int i1 = map.index(c1);
      const double b_best = (i1 != dest && map.is_power_station(c1)) ? 1.0 : b_bound;
      const double t_bound = l.t_s + map.time_s(c, m);
      if (dominated(i1, t_bound, b_best)) continue;
      if (!std::isfinite(h(i1))) continue;
      heap.push({key_of(t_bound + h(i1)), t_bound, b_bound, e.label, static_cast<int>(m)});
      ++local.pending_pushed;
    }
  }
  if (found < 0) {
    const bool conn = connected_lazy(map, moves, from, local);
    if (stats != nullptr) *stats = local;
    route.reason =
        conn ? "a gap between power stations exceeds the battery range: no "
               "battery-feasible route from " +
                   to_string(from) + " to the destination " + to_string(map.destination())
             : "the destination " + to_string(map.destination()) +
                   " is walled off by no-fly cells / closed moves from " + to_string(from);
    return route;
  }
  if (stats != nullptr) *stats = local;
  // 5. Reconstruct start → destination.
  std::vector<int> chain;
  for (int i = found; i >= 0; i = labels[static_cast<std::size_t>(i)].parent) chain.push_back(i);
  std::reverse(chain.begin(), chain.end());
  route.min_battery = 1.0;
  for (int i : chain) {
    const Label& l = labels[static_cast<std::size_t>(i)];
    route.steps.push_back({map.cell(l.cell), l.arrival, l.recharged});
    route.min_battery = std::min(route.min_battery, l.arrival);
    if (l.recharged) ++route.recharges;
  }
  route.time_s = labels[static_cast<std::size_t>(found)].t_s;
  route.reached_destination = true;
  route.feasible = true;
  return route;
}

// ---------------------------------------------------------------------------------------------
// The battery-aware heuristic.
//
// Why h(c) ≤ solve_exact_from(map, {c, b}).time_s for every battery b (admissible):
//  1. Take any battery-feasible route from c with battery b. Raising b to 1 keeps it feasible
//     and its time (more battery never removes a move), so compare with full-battery routes.
//  2. Cut the route at the cells where it recharges (each a power station of `map`, each
//     recharge taking recharge_s): pieces c → x1, x1 → x2, …, xk → destination. On each piece
//     the UAV leaves full and never drops below min_battery (− tol), so the piece's energy is
//     ≤ 1 − min_battery + tol ≤ `budget`. With recharge_s = 0 a route recharges at every power
//     station it passes; here a piece may also fly through one (only more routes).
//  3. Every cell of a piece to x can reach x within the budget along the piece's own suffix
//     (energies are positive), so the whole piece lies in R(x) = {cells whose min-energy path to
//     x is ≤ budget}; its time is ≥ dt_x(start of the piece), the min-time path to x inside
//     R(x). The pieces' times and the k recharges sum to ≥ the same sum of dt's and recharge_s.
//  4. H(s) = min over targets x with s ∈ R(x), x ≠ s, of dt_x(s) + rc(x) + H(x), H(destination)
//     = 0, rc(x) = recharge_s (0 for the destination), is the least such sum from a power
//     station s (Dijkstra on the station graph), and h(c) = min(H(c) if c is a station,
//     min over x with c ∈ R(x) of dt_x(c) + rc(x) + H(x)) the least from any cell — ≤ the
//     route's time. A route to the destination that passes through it earlier is cut there.
// The map's kinds are used as they are; on a bounds map (stations ⊇ the true ones, no-fly ⊆,
// costs ≤ true) the true optimum is ≥ the bounds map's, so h is admissible for the true map.

namespace {

/// Backward searches toward one target: the region R(x) by energy, then min times inside it.
/// Arrays are per cell and stamped per run, so a run costs its region, not the grid.
class RangeSearch {
 public:
  RangeSearch(const MacroMap& map, double budget)
      : map_(map),
        budget_(budget),
        e_(static_cast<std::size_t>(map.num_cells())),
        t_(static_cast<std::size_t>(map.num_cells())),
        seen_e_(static_cast<std::size_t>(map.num_cells()), 0),
        in_(static_cast<std::size_t>(map.num_cells()), 0),
        seen_t_(static_cast<std::size_t>(map.num_cells()), 0) {}

  /// Calls visit(cell index, dt_x(cell)) once for every cell of R(x), x first (dt 0).
  template <class Visit>
  void run(int x, Visit&& visit) {
    ++gen_;
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
    // R(x): min-energy Dijkstra backward from x, cut at the budget.
    seen_e_[at(x)] = gen_;
    e_[at(x)] = 0.0;
    heap.push({0.0, x});
    while (!heap.empty()) {
      // Plain variables, not a structured binding: lambdas below capture them (clang 14).
      const double eu = heap.top().first;
      const int u = heap.top().second;
      heap.pop();
      if (in_[at(u)] == gen_ || eu > e_[at(u)]) continue;
      in_[at(u)] = gen_;
      for_predecessors(u, [&](int v, Move back) {
        const double ev = eu + map_.energy(map_.cell(v), back);
        if (ev > budget_) return;
        if (seen_e_[at(v)] != gen_ || ev < e_[at(v)]) {
          seen_e_[at(v)] = gen_;
          e_[at(v)] = ev;
          heap.push({ev, v});
        }
      });
    }
    // Min times to x on paths inside R(x).
    seen_t_[at(x)] = gen_;
    t_[at(x)] = 0.0;
    heap.push({0.0, x});
    while (!heap.empty()) {
      const double tu = heap.top().first;
      const int u = heap.top().second;
      heap.pop();
      if (tu > t_[at(u)]) continue;
      visit(u, tu);
      for_predecessors(u, [&](int v, Move back) {
        if (in_[at(v)] != gen_) return;
        const double tv = tu + map_.time_s(map_.cell(v), back);
        if (seen_t_[at(v)] != gen_ || tv < t_[at(v)]) {
          seen_t_[at(v)] = gen_;
          t_[at(v)] = tv;
          heap.push({tv, v});
        }
      });
    }
  }

 private:
  /// f(v, back) for every v with an open move v → u (back) that is not no-fly.
  template <class F>
  void for_predecessors(int u, F&& f) const {
    const Cell cu = map_.cell(u);
    for (Move m : kAllMoves) {
      const Cell cv = neighbour(cu, m);
      if (!map_.contains(cv) || map_.is_no_fly(cv)) continue;
      const Move back = detail::opposite(m);
      if (!map_.open(cv, back)) continue;
      f(map_.index(cv), back);
    }
  }

  static std::size_t at(int i) { return static_cast<std::size_t>(i); }

  const MacroMap& map_;
  double budget_;
  std::vector<double> e_, t_;
  std::vector<int> seen_e_, in_, seen_t_;  ///< == gen_: set in this run
  int gen_{0};
};

}  // namespace

std::vector<double> battery_time_to_destination_s(const MacroMap& map) {
  const double inf = std::numeric_limits<double>::infinity();
  const auto n = static_cast<std::size_t>(map.num_cells());
  const int dest = map.index(map.destination());
  // The budget of one piece (step 2), with the solver's tolerance on both ends.
  RangeSearch search(map, 1.0 - map.min_battery() + 2.0 * kBatteryTol);
  // Dijkstra over the station graph from the destination (step 4), generating a target's edges
  // when it pops: its backward range search lists the stations s ∈ R(x) (edges s → x) and, since
  // H(x) is final then, also gives every cell of R(x) its candidate dt + rc(x) + H(x) for h. So
  // each reachable target costs one range search, and targets that cannot reach the
  // destination none.
  std::vector<double> big_h(n, inf), h(n, inf);
  std::vector<std::uint8_t> done(n, 0);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
  big_h[static_cast<std::size_t>(dest)] = 0.0;
  heap.push({0.0, dest});
  while (!heap.empty()) {
    const double hx = heap.top().first;  // not a binding: the lambda below captures it
    const int x = heap.top().second;
    heap.pop();
    if (done[static_cast<std::size_t>(x)] != 0) continue;
    done[static_cast<std::size_t>(x)] = 1;
    const double rc = x == dest ? 0.0 : map.recharge_s();
    h[static_cast<std::size_t>(x)] = std::min(h[static_cast<std::size_t>(x)], hx);
    search.run(x, [&](int c, double dt) {
      if (c == x) return;
      auto& hc = h[static_cast<std::size_t>(c)];
      hc = std::min(hc, dt + rc + hx);
      if (c == dest || !map.is_power_station(map.cell(c))) return;
      auto& hs = big_h[static_cast<std::size_t>(c)];
      if (dt + rc + hx < hs) {
        hs = dt + rc + hx;
        heap.push({hs, c});
      }
    });
  }
  return h;
}

}  // namespace uavplan::coarse
