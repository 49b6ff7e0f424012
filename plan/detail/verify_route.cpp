#include <algorithm>
#include <cmath>
#include <string>
#include <string_view>

#include "plan/detail/models.hpp"
#include "plan/detail/verifier.hpp"

namespace uavplan::plan::detail {

using geometry::MacroCell;

void Verifier::check_route() {
  const auto& route = p_.route;
  if (route.empty()) {
    add(viol(ViolationKind::route_start, "the coarse route is empty"));
    return;
  }
  if (route.front().cell != m_.start) {
    Violation v =
        viol(ViolationKind::route_start, "route starts at " + cell_text(route.front().cell) +
                                             ", the mission's start is " + cell_text(m_.start));
    v.route_index = 0;
    v.cell = route.front().cell;
    add(std::move(v));
  }
  if (route.back().cell != m_.destination) {
    Violation v = viol(ViolationKind::route_end, "route ends at " + cell_text(route.back().cell) +
                                                     ", the mission's destination is " +
                                                     cell_text(m_.destination));
    v.route_index = static_cast<int>(route.size() - 1);
    v.cell = route.back().cell;
    add(std::move(v));
  }
  for (std::size_t i = 0; i < route.size(); ++i) {
    const MacroCell& c = route[i].cell;
    const auto at = [&](ViolationKind k, std::string msg) {
      Violation v = viol(k, std::move(msg));
      v.route_index = static_cast<int>(i);
      v.cell = c;
      add(std::move(v));
    };
    if (!geometry::contains(g_, c)) {
      at(ViolationKind::out_of_bounds, "route cell " + cell_text(c) + " is outside the " +
                                           std::to_string(g_.rows) + "x" + std::to_string(g_.cols) +
                                           " grid");
      continue;
    }
    if (i > 0) {
      const MacroCell& b = route[i - 1].cell;
      if (std::abs(c.row - b.row) + std::abs(c.col - b.col) != 1) {
        at(ViolationKind::route_adjacency, "route steps from " + cell_text(b) + " to " +
                                               cell_text(c) + ", which are not 4-adjacent");
      }
    }
    if (no_fly_[geometry::macro_index(g_, c)] != 0 && cell_in_window(c)) {
      at(ViolationKind::route_no_fly, "route enters no-fly cell " + cell_text(c));
    }
    if (route[i].recharge && !is_ps(c)) {
      at(ViolationKind::route_recharge,
         "route recharges at " + cell_text(c) + ", which is not a power station");
    }
  }
  if (p_.summary.coarse_steps != static_cast<int>(route.size()) - 1) {
    add(viol(ViolationKind::summary,
             "summary coarse_steps is " + std::to_string(p_.summary.coarse_steps) +
                 ", the route has " + std::to_string(route.size() - 1) + " macro moves"));
  }
}

void Verifier::check_policy() {
  const auto& pol = p_.policy;
  if (pol.empty()) return;  // a policy map is optional for verification
  if (static_cast<int>(pol.size()) != g_.rows) {
    add(viol(ViolationKind::policy, "policy has " + std::to_string(pol.size()) +
                                        " rows, the grid has " + std::to_string(g_.rows)));
    return;
  }
  for (int r = 0; r < g_.rows; ++r) {
    const std::string& row = pol[static_cast<std::size_t>(r)];
    if (static_cast<int>(row.size()) != g_.cols) {
      add(viol(ViolationKind::policy, "policy row " + std::to_string(r) + " has " +
                                          std::to_string(row.size()) + " letters, the grid has " +
                                          std::to_string(g_.cols) + " columns"));
      continue;
    }
    for (int c = 0; c < g_.cols; ++c) {
      const char ch = row[static_cast<std::size_t>(c)];
      const MacroCell cell{r, c};
      std::string msg;
      // '-' is the project's addition to SPEC's letters: "no battery-feasible way to the
      // destination from this cell" (the exact method's policy has nothing to say there).
      if (std::string_view("UDLRX*-").find(ch) == std::string_view::npos) {
        msg = std::string("letter '") + ch + "' is not one of U D L R X * -";
      } else if (cell == m_.destination && ch != '*') {
        msg = std::string("the destination must be '*', got '") + ch + "'";
      } else if (cell != m_.destination && ch == '*') {
        msg = "'*' marks a cell that is not the destination";
      } else if (no_fly_[geometry::macro_index(g_, cell)] != 0 && ch != 'X') {
        msg = std::string("no-fly cell must be 'X', got '") + ch + "'";
      }
      if (!msg.empty()) {
        Violation v = viol(ViolationKind::policy, "policy " + cell_text(cell) + ": " + msg);
        v.cell = cell;
        add(std::move(v));
      }
    }
  }
}

void Verifier::check_coarse_accounting() {
  const auto& route = p_.route;
  if (route.empty()) return;
  const double move_cost = uav_macro_move_energy(m_.uav, g_.cell_m);
  double b = 1.0;  // SPEC: the UAV leaves the start full, e(S) = E_max
  double min_b = 1.0;
  int recharges = 0;
  for (std::size_t i = 0; i < route.size(); ++i) {
    const MacroCell& c = route[i].cell;
    const auto at = [&](ViolationKind k, std::string msg) {
      Violation v = viol(k, std::move(msg));
      v.route_index = static_cast<int>(i);
      v.cell = c;
      add(std::move(v));
    };
    if (std::abs(route[i].battery - b) > o_.battery_tol) {
      at(ViolationKind::route_battery, "route battery " + num(route[i].battery) +
                                           " on arrival at " + cell_text(c) +
                                           ", the paper accounting gives " + num(b));
    }
    if (b < m_.uav.min_battery - o_.battery_tol) {
      at(ViolationKind::battery_below_min, "battery " + num(b) + " on arrival at " + cell_text(c) +
                                               " is below min_battery " + num(m_.uav.min_battery));
    }
    min_b = std::min(min_b, b);
    // A recharge flag off a power station is reported by check_route(); it is still applied
    // here so that one wrong flag gives one violation, not a cascade.
    if (route[i].recharge) {
      ++recharges;  // every flagged step, the start too (coarse::simulate_route does the same)
      b = 1.0;
    }
    b -= move_cost;
  }
  const int steps = static_cast<int>(route.size()) - 1;
  const double distance_m = steps * g_.cell_m;
  const double time_s = distance_m / m_.uav.speed_mps + recharges * m_.uav.recharge_s;
  check_summary(time_s, distance_m, steps * move_cost, min_b, recharges);
}

void Verifier::check_summary(double time_s, double distance_m, double energy, double min_b,
                             int recharges) {
  const PlanSummary& s = p_.summary;
  const auto cmp = [&](const char* name, double got, double want, double tol) {
    if (!(std::abs(got - want) <= tol)) {
      add(viol(ViolationKind::summary,
               std::string("summary ") + name + " is " + num(got) + ", recomputed " + num(want)));
    }
  };
  cmp("time_s", s.time_s, time_s, o_.time_rel_tol * (1.0 + std::abs(time_s)));
  cmp("distance_m", s.distance_m, distance_m, o_.distance_rel_tol * (1.0 + std::abs(distance_m)));
  cmp("energy", s.energy, energy, o_.battery_tol * (1.0 + std::abs(energy)));
  cmp("min_battery", s.min_battery, min_b, o_.battery_tol);
  if (s.recharges != recharges) {
    add(viol(ViolationKind::summary, "summary recharges is " + std::to_string(s.recharges) +
                                         ", the plan has " + std::to_string(recharges)));
  }
}

}  // namespace uavplan::plan::detail
