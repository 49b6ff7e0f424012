#include "plan/detail/fleet_verifier.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "plan/detail/verifier.hpp"

namespace uavplan::plan::detail {

namespace {

std::string time_text(double t_s) { return std::isfinite(t_s) ? num(t_s) + " s" : "the end"; }

std::string ids(const FleetInput& in, const std::vector<int>& uavs) {
  std::string s;
  for (int u : uavs) {
    if (!s.empty()) s += ", ";
    s += in.uavs[static_cast<std::size_t>(u)].id;
  }
  return s;
}

bool same_time(double a, double b, double tol) {
  if (std::isinf(a) || std::isinf(b)) return a == b;
  return std::abs(a - b) <= tol;
}

// 1. Derived holds swept against the pad counts.
void check_overbooking(const FleetInput& in, const std::vector<HoldInterval>& holds,
                       std::vector<Violation>& out) {
  for (const Overbooking& o : overbookings(holds, in.pad_count, in.time_tol_s)) {
    Violation v = viol(ViolationKind::pad_overbooked,
                       "station " + cell_text(o.cell) + " holds " + std::to_string(o.holders) +
                           " UAVs (" + ids(in, o.uavs) + ") on " + std::to_string(o.pads) + " pad" +
                           (o.pads == 1 ? "" : "s") + " from " + num(o.from_s) + " s to " +
                           time_text(o.to_s));
    v.cell = o.cell;
    v.t_s = o.from_s;
    v.uav = ids(in, o.uavs);
    out.push_back(std::move(v));
  }
}

// 2. The plan's pads list: every entry a derived hold and every hold an entry (one to one), pad
//    numbers in range, no pad number double-booked by the plan's own assignment.
void check_pad_list(const FleetInput& in, const std::vector<HoldInterval>& holds,
                    std::vector<Violation>& out) {
  const auto at = [&](std::string msg, const geometry::MacroCell& c, double t, int uav) {
    Violation v = viol(ViolationKind::pad_schedule, std::move(msg));
    v.cell = c;
    if (std::isfinite(t)) v.t_s = t;
    if (uav >= 0) v.uav = in.uavs[static_cast<std::size_t>(uav)].id;
    out.push_back(std::move(v));
  };
  std::vector<bool> used(in.pads.size(), false);
  for (std::size_t k = 0; k < in.pads.size(); ++k) {
    const PadEntry& e = in.pads[k];
    const std::string name = "pads entry " + std::to_string(k) + " (" + cell_text(e.cell) +
                             " pad " + std::to_string(e.pad) + ", " + num(e.from_s) + " s to " +
                             time_text(e.to_s) + ")";
    if (e.uav < 0) {
      at(name + " names a UAV that is not in the fleet", e.cell, e.from_s, -1);
      used[k] = true;
      continue;
    }
    const int n = in.pad_count(e.cell);
    if (e.pad < 0 || e.pad >= n) {
      at(name + ": the station has " + std::to_string(n) + " pad" + (n == 1 ? "" : "s") +
             " (numbered from 0)",
         e.cell, e.from_s, e.uav);
    }
  }
  for (const HoldInterval& h : holds) {
    bool found = false;
    for (std::size_t k = 0; k < in.pads.size() && !found; ++k) {
      const PadEntry& e = in.pads[k];
      const double tol = in.time_tol_s * (1.0 + std::abs(h.from_s));
      if (!used[k] && e.uav == h.uav && e.cell == h.cell && same_time(e.from_s, h.from_s, tol) &&
          same_time(e.to_s, h.to_s, in.time_tol_s * (1.0 + std::abs(h.to_s)))) {
        used[k] = found = true;
      }
    }
    if (!found) {
      at("the trajectory holds a pad of " + cell_text(h.cell) + " from " + num(h.from_s) +
             " s to " + time_text(h.to_s) + ", but the plan's pads list has no such entry",
         h.cell, h.from_s, h.uav);
    }
  }
  for (std::size_t k = 0; k < in.pads.size(); ++k) {
    if (used[k]) continue;
    const PadEntry& e = in.pads[k];
    at("pads entry " + std::to_string(k) + " (" + cell_text(e.cell) + " pad " +
           std::to_string(e.pad) + ", " + num(e.from_s) + " s to " + time_text(e.to_s) +
           ") is no hold of the UAV's trajectory",
       e.cell, e.from_s, e.uav);
  }
  // The plan's own pad numbers: two entries on one pad must not overlap.
  for (std::size_t i = 0; i < in.pads.size(); ++i) {
    for (std::size_t j = i + 1; j < in.pads.size(); ++j) {
      const PadEntry& a = in.pads[i];
      const PadEntry& b = in.pads[j];
      if (a.cell != b.cell || a.pad != b.pad) continue;
      const double lo = std::max(a.from_s, b.from_s), hi = std::min(a.to_s, b.to_s);
      if (hi - lo > in.time_tol_s) {
        at("pads entries " + std::to_string(i) + " and " + std::to_string(j) +
               " both put a UAV on " + cell_text(a.cell) + " pad " + std::to_string(a.pad) +
               " from " + num(lo) + " s to " + time_text(hi),
           a.cell, lo, -1);
        out.back().uav = ids(in, {a.uav, b.uav});
      }
    }
  }
}

// 3. Separation: per pair, the least exact distance over all pairs of airborne motions.
void check_separation(const FleetInput& in, std::vector<Violation>& out) {
  std::vector<std::vector<Motion>> air(in.uavs.size());
  for (std::size_t u = 0; u < in.uavs.size(); ++u) {
    for (const Motion& m : timeline(in.uavs[u].waypoints)) {
      if (m.on_pad) continue;  // on the station: not airborne (docs/fleet.md "Pads")
      if (const auto a = airborne_part(m, in.ground_m)) air[u].push_back(*a);
    }
  }
  for (std::size_t u = 0; u < air.size(); ++u) {
    for (std::size_t w = u + 1; w < air.size(); ++w) {
      const auto& p = air[u];
      const auto& q = air[w];
      std::optional<Approach2> worst;
      Eigen::Vector3d where_p, where_q;
      int close_pairs = 0;
      // Both lists are in time order: a merge walk meets every pair that shares time.
      std::size_t i = 0, j = 0;
      while (i < p.size() && j < q.size()) {
        if (const auto a = closest_approach(p[i], q[j])) {
          if (a->distance_m < in.separation_m - in.distance_tol_m) {
            ++close_pairs;
            if (!worst || a->distance_m < worst->distance_m) {
              worst = a;
              where_p = p[i].at(a->t_s);
              where_q = q[j].at(a->t_s);
            }
          }
        }
        if (p[i].t1_s <= q[j].t1_s) {
          ++i;
        } else {
          ++j;
        }
      }
      if (!worst) continue;
      Violation v = viol(ViolationKind::separation,
                         in.uavs[u].id + " at " + point_text(where_p) + " m and " + in.uavs[w].id +
                             " at " + point_text(where_q) + " m are " + num(worst->distance_m) +
                             " m apart, separation " + num(in.separation_m) + " m (closest " +
                             "approach; " + std::to_string(close_pairs) + " pair" +
                             (close_pairs == 1 ? "" : "s") + " of segments too close)");
      v.t_s = worst->t_s;
      v.position_m = where_p;
      v.uav = in.uavs[u].id + ", " + in.uavs[w].id;
      out.push_back(std::move(v));
    }
  }
}

}  // namespace

std::vector<Violation> check_fleet(const FleetInput& in) {
  std::vector<HoldInterval> holds;
  for (std::size_t u = 0; u < in.uavs.size(); ++u) {
    const auto h = pad_holds(static_cast<int>(u), in.uavs[u].waypoints, in.cell_of, in.end_s);
    holds.insert(holds.end(), h.begin(), h.end());
  }
  std::vector<Violation> out;
  check_overbooking(in, holds, out);
  check_pad_list(in, holds, out);
  check_separation(in, out);
  return out;
}

}  // namespace uavplan::plan::detail
