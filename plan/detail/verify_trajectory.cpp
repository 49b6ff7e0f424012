#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>

#include "plan/detail/models.hpp"
#include "plan/detail/radio_3gpp.hpp"
#include "plan/detail/verifier.hpp"

namespace uavplan::plan::detail {

using Vec3 = Eigen::Vector3d;

void Verifier::test_point(const Vec3& p, const std::vector<int>& boxes,
                          const std::vector<int>& zones, bool skip_coverage, bool clearance,
                          std::vector<PointFailure>& out) const {
  const double tol = o_.position_tol_m;
  if (!p.allFinite()) {
    out.push_back({ViolationKind::out_of_bounds, "position is not a finite number"});
    return;
  }
  const auto cell = macro_cell_at(g_, p.x(), p.y());
  if (!cell) {
    out.push_back({ViolationKind::out_of_bounds, "outside the area [0, " + num(g_.width_m()) +
                                                     ") x [0, " + num(g_.height_m()) + ") m"});
  } else if (no_fly_[geometry::macro_index(g_, *cell)] != 0) {
    out.push_back({ViolationKind::no_fly_cell, "inside no-fly cell " + cell_text(*cell)});
  }
  if (p.z() < -tol || p.z() > max_alt_m_ + tol) {
    out.push_back({ViolationKind::out_of_bounds,
                   "altitude " + num(p.z()) + " m outside [0, " + num(max_alt_m_) + "] m"});
  }
  for (int i : zones) {
    const auto& z = m_.no_fly_zones[static_cast<std::size_t>(i)];
    if (in_zone(z, p)) {
      out.push_back({ViolationKind::no_fly_zone,
                     "inside no-fly zone " + std::to_string(i) + " (centre (" +
                         num(z.center_m.x()) + ", " + num(z.center_m.y()) + ") m, radius " +
                         num(z.radius_m) + " m, top " + num(z.top_m) + " m)"});
      break;
    }
  }
  const auto too_close = [&](double d) { return d < r_ - tol || d <= 0.0; };
  for (int i : clearance ? boxes : std::vector<int>{}) {
    const auto& b = m_.obstacles[static_cast<std::size_t>(i)];
    const double d = box_distance_m(b.min_m, b.max_m, p);
    if (too_close(d)) {
      out.push_back({ViolationKind::obstacle_clearance,
                     num(d) + " m from obstacle box " + std::to_string(i) + " " +
                         point_text(b.min_m) + "-" + point_text(b.max_m) + ", safety radius " +
                         num(r_) + " m"});
      break;
    }
  }
  if (octomap_ && clearance) {
    const double d = octomap_->nearest_within(p, r_);
    if (too_close(d)) {
      out.push_back(
          {ViolationKind::octomap_clearance,
           num(d) + " m from an occupied OctoMap voxel, safety radius " + num(r_) + " m"});
    }
  }
  if (!skip_coverage && !m_.base_stations.empty() && !paper_radio_) {
    // A 3GPP model or a sector antenna: coverage probability, the verifier's own TR 36.777 code.
    const RadioLink l = radio_link_at(m_.base_stations, m_.radio, p, o_.coverage_tol_db);
    if (!l.covered) {
      const auto& id = m_.base_stations[static_cast<std::size_t>(l.best)].id;
      out.push_back({ViolationKind::coverage,
                     "best server " + id + ": coverage probability " + num(l.p_covered) +
                         " < min_coverage_probability " + num(m_.radio.min_coverage_probability)});
    }
  } else if (!skip_coverage && !m_.base_stations.empty()) {
    const Link l = station_index_ ? station_index_->best_link(p, o_.coverage_tol_db)
                                  : link_at(m_.base_stations, m_.radio, p, o_.coverage_tol_db);
    if (!l.covered) {
      const auto& id = m_.base_stations[static_cast<std::size_t>(l.best)].id;
      std::string msg = "best server " + id + ": SNR " + num(l.snr_db) + " dB";
      if (l.snr_db < m_.radio.min_snr_db - o_.coverage_tol_db) {
        msg += " < min_snr_db " + num(m_.radio.min_snr_db);
      } else {
        msg += ", SINR " + num(l.sinr_db) + " dB < min_sinr_db " + num(*m_.radio.min_sinr_db);
      }
      out.push_back({ViolationKind::coverage, msg});
    }
  }
}

std::vector<int> Verifier::boxes_near(const Vec3& lo, const Vec3& hi) const {
  std::vector<int> ids = box_bins_.query(lo.x() - r_, lo.y() - r_, hi.x() + r_, hi.y() + r_);
  // Keep boxes whose AABB comes within r of the segment's AABB in z as well.
  std::erase_if(ids, [&](int i) {
    const auto& b = m_.obstacles[static_cast<std::size_t>(i)];
    return b.min_m.z() > hi.z() + r_ || b.max_m.z() < lo.z() - r_;
  });
  return ids;
}
std::vector<int> Verifier::zones_near(const Vec3& lo, const Vec3& hi) const {
  return zone_bins_.query(lo.x(), lo.y(), hi.x(), hi.y());
}

void Verifier::add_at_waypoint(std::size_t i, ViolationKind k, std::string msg, double t_c) {
  const Waypoint& w = p_.trajectory[i];
  Violation v = viol(k, std::move(msg));
  v.waypoint_index = static_cast<int>(i);
  v.position_m = w.position_m;
  v.cell = macro_cell_at(g_, w.position_m.x(), w.position_m.y());
  v.t_s = t_c;
  add(std::move(v));
}

void Verifier::check_trajectory() {
  const std::size_t n = p_.trajectory.size();
  if (n == 0) {
    add(viol(ViolationKind::takeoff, "the trajectory is empty (a full plan needs one)"));
    return;
  }
  rep_.segments = n - 1;
  rc_ = recompute_battery_and_time();
  const Recomputed& rc = rc_;
  check_takeoff_and_landing(rc);
  check_arrivals(rc);
  check_space(rc);
}

// 1. Battery and time recomputed from the energy model, waypoint by waypoint.
Verifier::Recomputed Verifier::recompute_battery_and_time() {
  const auto& w = p_.trajectory;
  const std::size_t n = w.size();
  const auto& uav = m_.uav;
  Recomputed rc;
  rc.battery.assign(n, 0.0);
  rc.t_s.assign(n, 0.0);
  rc.leave_battery.assign(n, 0.0);
  rc.leave_t_s.assign(n, 0.0);
  rc.battery[0] = 1.0;        // e(S) = E_max
  rc.t_s[0] = start_time_s_;  // 0, or a fleet UAV's depart_s
  for (std::size_t i = 0; i < n; ++i) {
    rc.leave_t_s[i] = rc.t_s[i];
    rc.leave_battery[i] = rc.battery[i];
    if (i > 0 && i + 1 < n &&
        (w[i].event == WaypointEvent::takeoff || w[i].event == WaypointEvent::land)) {
      add_at_waypoint(i, ViolationKind::event,
                      std::string("event ") + to_string(w[i].event) +
                          " in the middle of the trajectory (only recharge is allowed there)",
                      rc.t_s[i]);
    }
    if (w[i].event == WaypointEvent::recharge) {
      ++rc.recharges;
      const auto c = macro_cell_at(g_, w[i].position_m.x(), w[i].position_m.y());
      if (!c || !is_ps(*c) || !over_pad(g_, *c, w[i].position_m.x(), w[i].position_m.y())) {
        add_at_waypoint(
            i, ViolationKind::recharge_off_pad,
            "recharge at " + point_text(w[i].position_m) + " is not over a power-station pad",
            rc.t_s[i]);
      }
      // SPEC uav.land_to_recharge: on the ground at the pad. Plans store the ground as an exact
      // 0; the tolerance only absorbs a text round trip.
      if (uav.land_to_recharge && std::abs(w[i].position_m.z()) > 1e-9) {
        add_at_waypoint(i, ViolationKind::recharge_in_air,
                        "recharge at " + point_text(w[i].position_m) +
                            " is in the air, but uav.land_to_recharge requires z = 0",
                        rc.t_s[i]);
      }
      // Applied anyway, so that one misplaced recharge is one violation, not a cascade.
      rc.leave_battery[i] = 1.0;
      rc.leave_t_s[i] += uav.recharge_s;
    }
    if (w[i].wait_s != 0.0 || w[i].event == WaypointEvent::wait) apply_wait(i, rc);
    if (i + 1 < n) {
      const Vec3& a = w[i].position_m;
      const Vec3& b = w[i + 1].position_m;
      const double len = (b - a).norm();
      const double e = uav_segment_energy(uav, a, b);
      rc.distance_m += len;
      rc.energy += e;
      rc.battery[i + 1] = rc.leave_battery[i] - e;
      rc.t_s[i + 1] = rc.leave_t_s[i] + len / uav.speed_mps;
    }
  }
  return rc;
}

// 2. Take-off and landing (SPEC: on the ground at the start / destination pad).
void Verifier::check_takeoff_and_landing(const Recomputed& rc) {
  const double tol = o_.position_tol_m;
  const Waypoint& a = p_.trajectory.front();
  std::string why;
  if (a.event != WaypointEvent::takeoff)
    why = "first waypoint's event is not takeoff";
  else if (std::abs(a.position_m.z()) > tol)
    why = "take-off is not on the ground (z = " + num(a.position_m.z()) + " m)";
  else if (!over_pad(g_, m_.start, a.position_m.x(), a.position_m.y()))
    why = "take-off is not at the start pad of " + cell_text(m_.start);
  if (!why.empty()) add_at_waypoint(0, ViolationKind::takeoff, why, 0.0);
  const std::size_t last = p_.trajectory.size() - 1;
  const Waypoint& b = p_.trajectory.back();
  why.clear();
  if (b.event != WaypointEvent::land)
    why = "last waypoint's event is not land";
  else if (std::abs(b.position_m.z()) > tol)
    why = "landing is not on the ground (z = " + num(b.position_m.z()) + " m)";
  else if (!over_pad(g_, m_.destination, b.position_m.x(), b.position_m.y()))
    why = "landing is not at the destination pad of " + cell_text(m_.destination);
  if (!why.empty()) add_at_waypoint(last, ViolationKind::landing, why, rc.t_s[last]);
}

// The plan's battery and time at every waypoint against the recomputed ones, then the summary.
void Verifier::check_arrivals(const Recomputed& rc) {
  const auto& w = p_.trajectory;
  const std::size_t n = w.size();
  const auto& uav = m_.uav;
  const std::vector<double>& b_c = rc.battery;
  const std::vector<double>& t_c = rc.t_s;
  double min_b = 1.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (std::abs(w[i].battery - b_c[i]) > o_.battery_tol) {
      add_at_waypoint(
          i, ViolationKind::battery_mismatch,
          "battery " + num(w[i].battery) + " on arrival, the energy model gives " + num(b_c[i]),
          t_c[i]);
    }
    if (std::abs(w[i].t_s - t_c[i]) > o_.time_rel_tol * (1.0 + std::abs(t_c[i]))) {
      add_at_waypoint(
          i, ViolationKind::time_mismatch,
          "t_s " + num(w[i].t_s) + " s, length/speed + recharge_s gives " + num(t_c[i]) + " s",
          t_c[i]);
    }
    if (i > 0 && w[i].t_s < w[i - 1].t_s) {
      add_at_waypoint(i, ViolationKind::time_order,
                      "t_s " + num(w[i].t_s) + " s is before the previous waypoint's " +
                          num(w[i - 1].t_s) + " s",
                      t_c[i]);
    }
    if (b_c[i] < uav.min_battery - o_.battery_tol) {
      add_at_waypoint(
          i, ViolationKind::battery_below_min,
          "battery " + num(b_c[i]) + " on arrival is below min_battery " + num(uav.min_battery),
          t_c[i]);
    }
    min_b = std::min(min_b, b_c[i]);
  }
  check_summary(t_c[n - 1], rc.distance_m, rc.energy, min_b, rc.recharges);
}

// 3. Space: every waypoint, then every segment: clearance exactly, the rest at interior samples
// ≤ sample_step_m apart.
void Verifier::check_space(const Recomputed& rc) {
  const auto& w = p_.trajectory;
  const std::size_t n = w.size();
  const double tol = o_.position_tol_m;
  const auto vertical = [&](std::size_t i) {
    return (w[i + 1].position_m.head<2>() - w[i].position_m.head<2>()).norm() <= tol;
  };
  const bool pad_exempt = !o_.check_pad_segment_coverage;
  const bool first_pad_seg =
      pad_exempt && n >= 2 && w[0].event == WaypointEvent::takeoff && vertical(0);
  const bool last_pad_seg =
      pad_exempt && n >= 2 && w[n - 1].event == WaypointEvent::land && vertical(n - 2);
  std::vector<PointFailure> fails;
  for (std::size_t i = 0; i < n; ++i) {
    if (!after_from(rc.t_s[i]) || !before_until(rc.t_s[i])) continue;  // outside the time window
    const Vec3& p = w[i].position_m;
    const bool skip = (i == 0 && first_pad_seg) || (i + 1 == n && last_pad_seg);
    fails.clear();
    test_point(p, boxes_near(p, p), zones_near(p, p), skip, true, fails);
    ++rep_.samples;
    for (auto& f : fails) add_at_waypoint(i, f.kind, std::move(f.message), rc.t_s[i]);
  }
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const Vec3& a = w[i].position_m;
    const Vec3& b = w[i + 1].position_m;
    if (!a.allFinite() || !b.allFinite()) continue;  // reported at the waypoint
    if (!after_from(rc.leave_t_s[i]) || !before_until(rc.t_s[i + 1])) continue;  // outside
    const bool skip = (i == 0 && first_pad_seg) || (i + 2 == n && last_pad_seg);
    // Waypoint i+1 is tested whenever segment i is; waypoint i unless a recharge there
    // straddles the window's start.
    check_segment(i, skip, rc.leave_t_s[i], after_from(rc.t_s[i]) && before_until(rc.t_s[i]));
  }
}

// Segment i: exact clearance (check_segment_clearance), then the other tests at its interior
// samples ≤ sample_step_m apart, one violation per kind at its first failing sample, with the
// count. Reported in kind order.
void Verifier::check_segment(std::size_t i, bool skip_coverage, double leave_t_s,
                             bool ends_tested) {
  const Vec3& a = p_.trajectory[i].position_m;
  const Vec3& b = p_.trajectory[i + 1].position_m;
  const double len = (b - a).norm();
  const Vec3 lo = a.cwiseMin(b), hi = a.cwiseMax(b);
  std::vector<Violation> found;
  check_segment_clearance(i, boxes_near(lo, hi), leave_t_s, ends_tested, found);
  const auto parts = static_cast<long>(std::ceil(len / o_.sample_step_m));
  // First failing sample and count per kind (one violation per segment and kind).
  std::map<ViolationKind, std::pair<Violation, int>> first;
  std::vector<PointFailure> fails;
  const std::vector<int> zones = parts > 1 ? zones_near(lo, hi) : std::vector<int>{};
  for (long k = 1; k < parts; ++k) {  // none when parts ≤ 1: both ends were tested as waypoints
    const double s = static_cast<double>(k) / static_cast<double>(parts);
    const Vec3 p = a + s * (b - a);
    fails.clear();
    test_point(p, {}, zones, skip_coverage, false, fails);
    ++rep_.samples;
    for (auto& f : fails) {
      auto it = first.find(f.kind);
      if (it == first.end()) {
        Violation v = viol(f.kind, std::move(f.message));
        v.segment_index = static_cast<int>(i);
        v.position_m = p;
        v.cell = macro_cell_at(g_, p.x(), p.y());
        v.t_s = leave_t_s + s * len / m_.uav.speed_mps;
        first.emplace(f.kind, std::pair<Violation, int>{std::move(v), 1});
      } else {
        ++it->second.second;
      }
    }
  }
  for (auto& [kind, vc] : first) {
    vc.first.samples = vc.second;
    vc.first.message += " (" + std::to_string(vc.second) + " of " + std::to_string(parts - 1) +
                        " samples of the segment)";
    found.push_back(std::move(vc.first));
  }
  std::stable_sort(found.begin(), found.end(),
                   [](const Violation& x, const Violation& y) { return x.kind < y.kind; });
  for (Violation& v : found) add(std::move(v));
}

// Exact clearance of segment i to boxes and OctoMap voxels: its closest approach to each (own
// segment–box distance, plan/detail/models.hpp), one violation per kind at the closest point. A
// closest approach at a waypoint tested on its own (ends_tested: the first; always the last)
// was reported there and is not repeated.
void Verifier::check_segment_clearance(std::size_t i, const std::vector<int>& boxes,
                                       double leave_t_s, bool ends_tested,
                                       std::vector<Violation>& out) const {
  const Vec3& a = p_.trajectory[i].position_m;
  const Vec3& b = p_.trajectory[i + 1].position_m;
  const double len = (b - a).norm();
  const double tol = o_.position_tol_m;
  const auto too_close = [&](const Approach& x) {
    if (!(x.distance_m < r_ - tol || x.distance_m <= 0.0)) return false;
    return !(x.t == 1.0 || (x.t == 0.0 && ends_tested));
  };
  const auto at = [&](ViolationKind k, const Approach& x, std::string msg) {
    Violation v = viol(k, std::move(msg));
    v.segment_index = static_cast<int>(i);
    const Vec3 p = a + x.t * (b - a);
    v.position_m = p;
    v.cell = macro_cell_at(g_, p.x(), p.y());
    v.t_s = leave_t_s + x.t * len / m_.uav.speed_mps;
    out.push_back(std::move(v));
  };
  int closest_box = -1;
  Approach box_best{r_, 0.0};
  for (int k : boxes) {
    const auto& box = m_.obstacles[static_cast<std::size_t>(k)];
    const Approach x = segment_box_approach(box.min_m, box.max_m, a, b);
    if (too_close(x) && (closest_box < 0 || x.distance_m < box_best.distance_m)) {
      closest_box = k;
      box_best = x;
    }
  }
  if (closest_box >= 0) {
    const auto& box = m_.obstacles[static_cast<std::size_t>(closest_box)];
    at(ViolationKind::obstacle_clearance, box_best,
       num(box_best.distance_m) + " m from obstacle box " + std::to_string(closest_box) + " " +
           point_text(box.min_m) + "-" + point_text(box.max_m) + ", safety radius " + num(r_) +
           " m (the segment's closest approach)");
  }
  if (octomap_) {
    const Approach x = octomap_->segment_within(a, b, r_, o_.sample_step_m);
    if (too_close(x)) {
      at(ViolationKind::octomap_clearance, x,
         num(x.distance_m) + " m from an occupied OctoMap voxel, safety radius " + num(r_) +
             " m (the segment's closest approach)");
    }
  }
}

}  // namespace uavplan::plan::detail
