#include "plan/detail/fleet_checks.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <utility>

#include "plan/detail/models.hpp"

namespace uavplan::plan::detail {

using Vec3 = Eigen::Vector3d;

Vec3 Motion::at(double t_s) const {
  const double dt = t1_s - t0_s;
  if (!(dt > 0.0)) return a;
  const double f = std::clamp((t_s - t0_s) / dt, 0.0, 1.0);
  return a + f * (b - a);
}

namespace {

bool jump(const Motion& m) { return !(m.t1_s > m.t0_s) && m.a != m.b; }

}  // namespace

std::optional<Approach2> closest_approach(const Motion& p, const Motion& q) {
  const double lo = std::max(p.t0_s, q.t0_s);
  const double hi = std::min(p.t1_s, q.t1_s);
  if (!(lo <= hi)) return std::nullopt;
  if (jump(p) || jump(q)) {
    // One instant (lo == hi): a jump stands at both of its ends then; take the closer pairing.
    double best = kForever;
    for (const Vec3& x : jump(p) ? std::vector<Vec3>{p.a, p.b} : std::vector<Vec3>{p.at(lo)}) {
      for (const Vec3& y : jump(q) ? std::vector<Vec3>{q.a, q.b} : std::vector<Vec3>{q.at(lo)}) {
        best = std::min(best, (x - y).norm());
      }
    }
    return Approach2{best, lo};
  }
  // 1. Relative position Δ(lo + s) = d0 + w·s for s ∈ [0, hi − lo], w the relative velocity.
  const auto velocity = [](const Motion& m) -> Vec3 {
    const double dt = m.t1_s - m.t0_s;
    return dt > 0.0 ? Vec3((m.b - m.a) / dt) : Vec3::Zero();
  };
  const Vec3 d0 = p.at(lo) - q.at(lo);
  const Vec3 w = velocity(p) - velocity(q);
  // 2. |Δ|² = |d0|² + 2·(d0·w)·s + |w|²·s² is least at s* = −(d0·w)/|w|², clamped to the interval.
  const double ww = w.squaredNorm();
  const double s = ww > 0.0 ? std::clamp(-d0.dot(w) / ww, 0.0, hi - lo) : 0.0;
  return Approach2{(d0 + s * w).norm(), lo + s};
}

std::optional<Motion> airborne_part(const Motion& m, double ground_m) {
  const double za = m.a.z(), zb = m.b.z();
  const bool a_up = za > ground_m, b_up = zb > ground_m;
  if (!a_up && !b_up) return std::nullopt;
  if (a_up && b_up) return m;
  // z crosses ground_m once, at the fraction f of the motion (za ≠ zb here).
  const double f = (ground_m - za) / (zb - za);
  const Vec3 c = m.a + f * (m.b - m.a);
  const double tc = m.t0_s + f * (m.t1_s - m.t0_s);
  if (b_up) return Motion{c, m.b, tc, m.t1_s, m.on_pad};  // taking off
  return Motion{m.a, c, m.t0_s, tc, m.on_pad};            // landing
}

std::vector<Motion> timeline(std::span<const TimedWaypoint> w) {
  std::vector<Motion> out;
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (w[i].leave_s > w[i].arrive_s) {
      out.push_back({w[i].p_m, w[i].p_m, w[i].arrive_s, w[i].leave_s, w[i].hold != Hold::none});
    }
    if (i + 1 < w.size()) {
      // A next arrival before this departure is a time error reported on its own; the motion
      // then takes no time.
      out.push_back(
          {w[i].p_m, w[i + 1].p_m, w[i].leave_s, std::max(w[i].leave_s, w[i + 1].arrive_s), false});
    }
  }
  return out;
}

std::vector<HoldInterval> pad_holds(
    int uav, std::span<const TimedWaypoint> w,
    const std::function<std::optional<geometry::MacroCell>(const Eigen::Vector3d&)>& cell_of,
    double end_s) {
  std::vector<HoldInterval> out;
  for (const TimedWaypoint& x : w) {
    if (x.hold == Hold::none) continue;
    const auto cell = cell_of(x.p_m);
    if (!cell) continue;
    out.push_back({uav, *cell, x.arrive_s, x.hold == Hold::until_end ? end_s : x.leave_s});
  }
  return out;
}

std::vector<Overbooking> overbookings(std::span<const HoldInterval> holds,
                                      const std::function<int(const geometry::MacroCell&)>& pads,
                                      double tol_s) {
  // 1. Events per station: arrivals (+1) and departures (−1, moved tol_s earlier so that an
  //    overlap of ≤ tol_s does not count). Holds of ≤ tol_s cannot overbook by more than that.
  struct Event {
    double t_s;  ///< when it counts (departures tol_s early)
    int delta;
    int uav;
    double real_t_s;  ///< when it happens, for the report
  };
  std::map<std::pair<int, int>, std::vector<Event>> by_cell;
  for (const HoldInterval& h : holds) {
    const double leave = h.to_s - tol_s;
    if (!(leave > h.from_s)) continue;
    auto& ev = by_cell[{h.cell.row, h.cell.col}];
    ev.push_back({h.from_s, +1, h.uav, h.from_s});
    ev.push_back({leave, -1, h.uav, h.to_s});
  }
  std::vector<Overbooking> out;
  for (auto& [key, ev] : by_cell) {
    // 2. In time order, departures first at equal times ([from, to) holds).
    std::stable_sort(ev.begin(), ev.end(), [](const Event& x, const Event& y) {
      return x.t_s < y.t_s || (x.t_s == y.t_s && x.delta < y.delta);
    });
    const geometry::MacroCell cell{key.first, key.second};
    const int n_pads = pads(cell);
    std::multiset<int> on;
    std::optional<Overbooking> open;
    // 3. A period opens when the count exceeds the pads and closes when it falls back.
    for (const Event& e : ev) {
      if (e.delta > 0) {
        on.insert(e.uav);
      } else {
        on.erase(on.find(e.uav));
      }
      const int n = static_cast<int>(on.size());
      if (n > n_pads) {
        if (!open) open = Overbooking{cell, e.t_s, kForever, n, n_pads, {}};
        open->holders = std::max(open->holders, n);
        for (int u : on) open->uavs.push_back(u);
      } else if (open) {
        open->to_s = e.real_t_s;
        std::sort(open->uavs.begin(), open->uavs.end());
        open->uavs.erase(std::unique(open->uavs.begin(), open->uavs.end()), open->uavs.end());
        out.push_back(std::move(*open));
        open.reset();
      }
    }
    if (open) {  // only a hold for good (to_s = +inf) leaves a period open
      std::sort(open->uavs.begin(), open->uavs.end());
      open->uavs.erase(std::unique(open->uavs.begin(), open->uavs.end()), open->uavs.end());
      out.push_back(std::move(*open));
    }
  }
  return out;
}

double hover_energy(const mission::UavParams& uav, double wait_s) {
  if (uav.energy_model == mission::EnergyModel::rotary_wing) {
    const auto& r = uav.rotary_wing;
    return rotary_wing_power_w(r, 0.0) * wait_s / (3600.0 * r.battery_wh);
  }
  return wait_s / uav.endurance_s;
}

double wait_energy(const mission::UavParams& uav, bool on_pad, double wait_s) {
  return on_pad ? 0.0 : detail::hover_energy(uav, wait_s);
}

}  // namespace uavplan::plan::detail
