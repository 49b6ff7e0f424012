#include "plan/verify.hpp"

#include <octomap/AbstractOcTree.h>
#include <octomap/OcTree.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <stdexcept>

#include "plan/detail/models.hpp"

namespace uavplan::plan {
namespace {

using geometry::MacroCell;
using Vec3 = Eigen::Vector3d;

/// Numbers in messages: 7 significant digits, locale-independent.
std::string num(double v) {
  std::array<char, 64> buf{};
  const auto res =
      std::to_chars(buf.data(), buf.data() + buf.size(), v, std::chars_format::general, 7);
  return std::string(buf.data(), res.ptr);
}
std::string cell_text(const MacroCell& c) {
  // Appended piecewise: GCC 12 warns falsely (-Wrestrict) on "[" + std::to_string(...).
  std::string s(1, '[');
  return s.append(std::to_string(c.row)).append(", ").append(std::to_string(c.col)).append("]");
}
std::string point_text(const Vec3& p) {
  std::string s(1, '(');
  return s.append(num(p.x()))
      .append(", ")
      .append(num(p.y()))
      .append(", ")
      .append(num(p.z()))
      .append(")");
}

// ---------------------------------------------------------------------------------------------
// The mission's OctoMap, read again here: occupied leaves near a point via bbox queries.

class OctomapObstacles {
 public:
  explicit OctomapObstacles(const std::filesystem::path& file) {
    const std::string name = file.string();
    const auto fail = [&](const std::string& why) {
      throw mission::InputError(name, "", "cannot use the mission's OctoMap: " + why);
    };
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) fail("no such file");
    if (file.extension() == ".ot") {
      std::unique_ptr<octomap::AbstractOcTree> any(octomap::AbstractOcTree::read(name));
      if (!any) fail("not a readable .ot tree");
      auto* tree = dynamic_cast<octomap::OcTree*>(any.get());
      if (tree == nullptr)
        fail("the .ot file holds a " + any->getTreeType() + ", expected an OcTree");
      any.release();
      tree_.reset(tree);
    } else {
      tree_ = std::make_unique<octomap::OcTree>(0.1);
      if (!tree_->readBinary(name)) fail("not a readable .bt binary tree");
    }
    if (tree_->size() > 0) {
      const octomap::OcTree& t = *tree_;
      t.getMetricMin(lo_.x(), lo_.y(), lo_.z());
      t.getMetricMax(hi_.x(), hi_.y(), hi_.z());
      for (auto it = t.begin_leafs(), end = t.end_leafs(); it != end; ++it) {
        if (t.isNodeOccupied(*it)) ++occupied_;
      }
    }
  }

  bool empty() const { return occupied_ == 0; }

  /// Smallest distance from p to an occupied leaf within `radius_m` of p, or +inf.
  double nearest_within(const Vec3& p, double radius_m) const {
    const double inf = std::numeric_limits<double>::infinity();
    if (empty()) return inf;
    Vec3 q_lo = p.array() - radius_m;
    Vec3 q_hi = p.array() + radius_m;
    if ((q_hi.array() < lo_.array()).any() || (q_lo.array() > hi_.array()).any()) return inf;
    // Clamp to the tree's extent: its keys are valid there (coordToKeyChecked would refuse far
    // coordinates and turn the query into an empty one).
    q_lo = q_lo.cwiseMax(lo_);
    q_hi = q_hi.cwiseMin(hi_);
    const octomap::OcTree& t = *tree_;
    double best = inf;
    const octomap::point3d a(static_cast<float>(q_lo.x()), static_cast<float>(q_lo.y()),
                             static_cast<float>(q_lo.z()));
    const octomap::point3d b(static_cast<float>(q_hi.x()), static_cast<float>(q_hi.y()),
                             static_cast<float>(q_hi.z()));
    for (auto it = t.begin_leafs_bbx(a, b), end = t.end_leafs_bbx(); it != end; ++it) {
      if (!t.isNodeOccupied(*it)) continue;
      const double half = it.getSize() / 2.0;
      const octomap::point3d c = it.getCoordinate();
      const Vec3 centre(c.x(), c.y(), c.z());
      best =
          std::min(best, detail::box_distance_m(centre.array() - half, centre.array() + half, p));
    }
    return best;
  }

 private:
  std::unique_ptr<octomap::OcTree> tree_;
  Vec3 lo_{0, 0, 0}, hi_{0, 0, 0};
  std::size_t occupied_{0};
};

// ---------------------------------------------------------------------------------------------
// Per-macro-cell bins of boxes and zones, so that a sample looks only at nearby shapes.

class Bins {
 public:
  Bins(const geometry::GridSpec& g) : g_(g), bins_(g.macro_count()) {}

  /// Adds item i covering [lo, hi] in (x, y), grown by margin_m.
  void add(int i, double x_lo, double y_lo, double x_hi, double y_hi, double margin_m) {
    const auto range = [&](double lo, double hi, int n) {
      const double a = std::floor((lo - margin_m) / g_.cell_m);
      const double b = std::floor((hi + margin_m) / g_.cell_m);
      return std::pair<int, int>{
          static_cast<int>(std::clamp(a, 0.0, n - 1.0)),
          b < 0.0 || a > n - 1.0 ? -1 : static_cast<int>(std::min(b, n - 1.0))};
    };
    const auto [c0, c1] = range(x_lo, x_hi, g_.cols);
    const auto [r0, r1] = range(y_lo, y_hi, g_.rows);
    for (int r = r0; r <= r1; ++r) {
      for (int c = c0; c <= c1; ++c) bins_[geometry::macro_index(g_, {r, c})].push_back(i);
    }
  }

  /// Items of every macro cell overlapping the (x, y) rectangle [lo, hi], each once, sorted.
  std::vector<int> query(double x_lo, double y_lo, double x_hi, double y_hi) const {
    std::vector<int> out;
    const auto range = [&](double lo, double hi, int n) {
      return std::pair<int, int>{
          static_cast<int>(std::clamp(std::floor(lo / g_.cell_m), 0.0, n - 1.0)),
          static_cast<int>(std::clamp(std::floor(hi / g_.cell_m), 0.0, n - 1.0))};
    };
    if (!(std::isfinite(x_lo) && std::isfinite(y_lo) && std::isfinite(x_hi) &&
          std::isfinite(y_hi))) {
      return out;
    }
    const auto [c0, c1] = range(x_lo, x_hi, g_.cols);
    const auto [r0, r1] = range(y_lo, y_hi, g_.rows);
    for (int r = r0; r <= r1; ++r) {
      for (int c = c0; c <= c1; ++c) {
        const auto& b = bins_[geometry::macro_index(g_, {r, c})];
        out.insert(out.end(), b.begin(), b.end());
      }
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

 private:
  const geometry::GridSpec& g_;
  std::vector<std::vector<int>> bins_;
};

// ---------------------------------------------------------------------------------------------

Violation viol(ViolationKind kind, std::string message) {
  Violation v;
  v.kind = kind;
  v.message = std::move(message);
  return v;
}

/// One failed point test, before it is turned into a Violation.
struct PointFailure {
  ViolationKind kind;
  std::string message;
};

class Verifier {
 public:
  Verifier(const mission::Mission& m, const Plan& p, const VerifyOptions& o)
      : m_(m), p_(p), o_(o), g_(m.grid), box_bins_(g_), zone_bins_(g_) {
    no_fly_.assign(g_.macro_count(), 0);
    for (const MacroCell& c : m.no_fly_cells) {
      if (geometry::contains(g_, c)) no_fly_[geometry::macro_index(g_, c)] = 1;
    }
    max_alt_m_ = g_.altitudes_m.empty()
                     ? 0.0
                     : *std::max_element(g_.altitudes_m.begin(), g_.altitudes_m.end());
    r_ = m.uav.safety_radius_m;
    for (std::size_t i = 0; i < m.obstacles.size(); ++i) {
      const auto& b = m.obstacles[i];
      box_bins_.add(static_cast<int>(i), b.min_m.x(), b.min_m.y(), b.max_m.x(), b.max_m.y(), r_);
    }
    for (std::size_t i = 0; i < m.no_fly_zones.size(); ++i) {
      const auto& z = m.no_fly_zones[i];
      zone_bins_.add(static_cast<int>(i), z.center_m.x() - z.radius_m, z.center_m.y() - z.radius_m,
                     z.center_m.x() + z.radius_m, z.center_m.y() + z.radius_m, 0.0);
    }
    if (m.octomap_path) octomap_ = std::make_unique<OctomapObstacles>(*m.octomap_path);
  }

  VerifyReport run() {
    rep_.coarse_only = p_.coarse_only;
    rep_.waypoints = p_.trajectory.size();
    if (!p_.feasible) {
      add(viol(ViolationKind::infeasible,
               "the plan says the mission is infeasible" +
                   (p_.reason.empty() ? std::string() : ": " + p_.reason) + "; nothing to verify"));
      return std::move(rep_);
    }
    if (p_.mission != m_.name) {
      add(viol(ViolationKind::mission_mismatch,
               "plan is for mission \"" + p_.mission + "\", the mission is \"" + m_.name + "\""));
    }
    check_route();
    check_policy();
    if (p_.coarse_only) {
      check_coarse_accounting();
    } else {
      check_trajectory();
    }
    return std::move(rep_);
  }

 private:
  void add(Violation v) { rep_.violations.push_back(std::move(v)); }

  bool is_ps(const MacroCell& c) const { return m_.is_power_station(c); }

  bool windowed() const { return o_.from_time_s.has_value() || o_.until_time_s.has_value(); }
  // Inside the time window, with the same slack as the time checks.
  bool after_from(double t) const {
    return !o_.from_time_s || t >= *o_.from_time_s - o_.time_rel_tol * (1.0 + std::abs(t));
  }
  bool before_until(double t) const {
    return !o_.until_time_s || t <= *o_.until_time_s + o_.time_rel_tol * (1.0 + std::abs(t));
  }
  // Route no-fly test under a window: only cells that a waypoint in the window (by its t_s)
  // lies in; coarse-only plans have no trajectory and keep the test.
  bool cell_in_window(const MacroCell& c) const {
    if (!windowed() || p_.trajectory.empty() || p_.coarse_only) return true;
    for (const Waypoint& w : p_.trajectory) {
      if (!after_from(w.t_s) || !before_until(w.t_s)) continue;
      const auto wc = detail::macro_cell_at(g_, w.position_m.x(), w.position_m.y());
      if (wc && *wc == c) return true;
    }
    return false;
  }

  // --- route -----------------------------------------------------------------------------

  void check_route() {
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
                                             std::to_string(g_.rows) + "x" +
                                             std::to_string(g_.cols) + " grid");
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

  void check_policy() {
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

  // --- coarse-only: the paper's accounting --------------------------------------------------

  void check_coarse_accounting() {
    const auto& route = p_.route;
    if (route.empty()) return;
    const double move_cost = g_.cell_m / (m_.uav.speed_mps * m_.uav.endurance_s);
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
        at(ViolationKind::battery_below_min, "battery " + num(b) + " on arrival at " +
                                                 cell_text(c) + " is below min_battery " +
                                                 num(m_.uav.min_battery));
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

  void check_summary(double time_s, double distance_m, double energy, double min_b, int recharges) {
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

  // --- trajectory -------------------------------------------------------------------------

  /// Every point test of SPEC "Models" at p. `skip_coverage` for exempted pad segments.
  void test_point(const Vec3& p, const std::vector<int>& boxes, const std::vector<int>& zones,
                  bool skip_coverage, std::vector<PointFailure>& out) const {
    const double tol = o_.position_tol_m;
    if (!p.allFinite()) {
      out.push_back({ViolationKind::out_of_bounds, "position is not a finite number"});
      return;
    }
    const auto cell = detail::macro_cell_at(g_, p.x(), p.y());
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
      if (detail::in_zone(z, p)) {
        out.push_back({ViolationKind::no_fly_zone,
                       "inside no-fly zone " + std::to_string(i) + " (centre (" +
                           num(z.center_m.x()) + ", " + num(z.center_m.y()) + ") m, radius " +
                           num(z.radius_m) + " m, top " + num(z.top_m) + " m)"});
        break;
      }
    }
    const auto too_close = [&](double d) { return d < r_ - tol || d <= 0.0; };
    for (int i : boxes) {
      const auto& b = m_.obstacles[static_cast<std::size_t>(i)];
      const double d = detail::box_distance_m(b.min_m, b.max_m, p);
      if (too_close(d)) {
        out.push_back({ViolationKind::obstacle_clearance,
                       num(d) + " m from obstacle box " + std::to_string(i) + " " +
                           point_text(b.min_m) + "-" + point_text(b.max_m) + ", safety radius " +
                           num(r_) + " m"});
        break;
      }
    }
    if (octomap_) {
      const double d = octomap_->nearest_within(p, r_);
      if (too_close(d)) {
        out.push_back(
            {ViolationKind::octomap_clearance,
             num(d) + " m from an occupied OctoMap voxel, safety radius " + num(r_) + " m"});
      }
    }
    if (!skip_coverage && !m_.base_stations.empty()) {
      const detail::Link l = detail::link_at(m_.base_stations, m_.radio, p, o_.coverage_tol_db);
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

  std::vector<int> boxes_near(const Vec3& lo, const Vec3& hi) const {
    std::vector<int> ids = box_bins_.query(lo.x() - r_, lo.y() - r_, hi.x() + r_, hi.y() + r_);
    // Keep boxes whose AABB comes within r of the segment's AABB in z as well.
    std::erase_if(ids, [&](int i) {
      const auto& b = m_.obstacles[static_cast<std::size_t>(i)];
      return b.min_m.z() > hi.z() + r_ || b.max_m.z() < lo.z() - r_;
    });
    return ids;
  }
  std::vector<int> zones_near(const Vec3& lo, const Vec3& hi) const {
    return zone_bins_.query(lo.x(), lo.y(), hi.x(), hi.y());
  }

  void check_trajectory() {
    const auto& w = p_.trajectory;
    const std::size_t n = w.size();
    if (n == 0) {
      add(viol(ViolationKind::takeoff, "the trajectory is empty (a full plan needs one)"));
      return;
    }
    rep_.segments = n - 1;
    const double tol = o_.position_tol_m;
    const auto wp = [&](std::size_t i, ViolationKind k, std::string msg, double t_c) {
      Violation v = viol(k, std::move(msg));
      v.waypoint_index = static_cast<int>(i);
      v.position_m = w[i].position_m;
      v.cell = detail::macro_cell_at(g_, w[i].position_m.x(), w[i].position_m.y());
      v.t_s = t_c;
      add(std::move(v));
    };

    // 1. Battery and time recomputed from the energy model, waypoint by waypoint.
    const auto& uav = m_.uav;
    std::vector<double> b_c(n), t_c(n);
    b_c[0] = 1.0;  // e(S) = E_max
    t_c[0] = 0.0;
    double distance_m = 0.0, energy = 0.0;
    int recharges = 0;
    std::vector<double> leave_t(n), leave_b(n);
    for (std::size_t i = 0; i < n; ++i) {
      leave_t[i] = t_c[i];
      leave_b[i] = b_c[i];
      if (i > 0 && i + 1 < n &&
          (w[i].event == WaypointEvent::takeoff || w[i].event == WaypointEvent::land)) {
        wp(i, ViolationKind::event,
           std::string("event ") + to_string(w[i].event) +
               " in the middle of the trajectory (only recharge is allowed there)",
           t_c[i]);
      }
      if (w[i].event == WaypointEvent::recharge) {
        ++recharges;
        const auto c = detail::macro_cell_at(g_, w[i].position_m.x(), w[i].position_m.y());
        if (!c || !is_ps(*c) ||
            !detail::over_pad(g_, *c, w[i].position_m.x(), w[i].position_m.y())) {
          wp(i, ViolationKind::recharge_off_pad,
             "recharge at " + point_text(w[i].position_m) + " is not over a power-station pad",
             t_c[i]);
        }
        // Applied anyway, so that one misplaced recharge is one violation, not a cascade.
        leave_b[i] = 1.0;
        leave_t[i] += uav.recharge_s;
      }
      if (i + 1 < n) {
        const Vec3& a = w[i].position_m;
        const Vec3& b = w[i + 1].position_m;
        const double len = (b - a).norm();
        const double e =
            detail::segment_energy(a, b, uav.speed_mps, uav.climb_s_per_m, uav.endurance_s);
        distance_m += len;
        energy += e;
        b_c[i + 1] = leave_b[i] - e;
        t_c[i + 1] = leave_t[i] + len / uav.speed_mps;
      }
    }
    // 2. Take-off and landing (SPEC: on the ground at the start / destination pad).
    {
      const Waypoint& a = w.front();
      std::string why;
      if (a.event != WaypointEvent::takeoff)
        why = "first waypoint's event is not takeoff";
      else if (std::abs(a.position_m.z()) > tol)
        why = "take-off is not on the ground (z = " + num(a.position_m.z()) + " m)";
      else if (!detail::over_pad(g_, m_.start, a.position_m.x(), a.position_m.y()))
        why = "take-off is not at the start pad of " + cell_text(m_.start);
      if (!why.empty()) wp(0, ViolationKind::takeoff, why, 0.0);
      const Waypoint& b = w.back();
      why.clear();
      if (b.event != WaypointEvent::land)
        why = "last waypoint's event is not land";
      else if (std::abs(b.position_m.z()) > tol)
        why = "landing is not on the ground (z = " + num(b.position_m.z()) + " m)";
      else if (!detail::over_pad(g_, m_.destination, b.position_m.x(), b.position_m.y()))
        why = "landing is not at the destination pad of " + cell_text(m_.destination);
      if (!why.empty()) wp(n - 1, ViolationKind::landing, why, t_c[n - 1]);
    }

    double min_b = 1.0;
    for (std::size_t i = 0; i < n; ++i) {
      if (std::abs(w[i].battery - b_c[i]) > o_.battery_tol) {
        wp(i, ViolationKind::battery_mismatch,
           "battery " + num(w[i].battery) + " on arrival, the energy model gives " + num(b_c[i]),
           t_c[i]);
      }
      if (std::abs(w[i].t_s - t_c[i]) > o_.time_rel_tol * (1.0 + std::abs(t_c[i]))) {
        wp(i, ViolationKind::time_mismatch,
           "t_s " + num(w[i].t_s) + " s, length/speed + recharge_s gives " + num(t_c[i]) + " s",
           t_c[i]);
      }
      if (i > 0 && w[i].t_s < w[i - 1].t_s) {
        wp(i, ViolationKind::time_order,
           "t_s " + num(w[i].t_s) + " s is before the previous waypoint's " + num(w[i - 1].t_s) +
               " s",
           t_c[i]);
      }
      if (b_c[i] < uav.min_battery - o_.battery_tol) {
        wp(i, ViolationKind::battery_below_min,
           "battery " + num(b_c[i]) + " on arrival is below min_battery " + num(uav.min_battery),
           t_c[i]);
      }
      min_b = std::min(min_b, b_c[i]);
    }
    check_summary(t_c[n - 1], distance_m, energy, min_b, recharges);

    // 3. Space: every waypoint, then every segment's interior sampled at ≤ sample_step_m.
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
      if (!after_from(t_c[i]) || !before_until(t_c[i])) continue;  // outside the time window
      const Vec3& p = w[i].position_m;
      const bool skip = (i == 0 && first_pad_seg) || (i + 1 == n && last_pad_seg);
      fails.clear();
      test_point(p, boxes_near(p, p), zones_near(p, p), skip, fails);
      ++rep_.samples;
      for (auto& f : fails) wp(i, f.kind, std::move(f.message), t_c[i]);
    }
    for (std::size_t i = 0; i + 1 < n; ++i) {
      const Vec3& a = w[i].position_m;
      const Vec3& b = w[i + 1].position_m;
      if (!a.allFinite() || !b.allFinite()) continue;  // reported at the waypoint
      if (!after_from(leave_t[i]) || !before_until(t_c[i + 1])) continue;  // outside the window
      const double len = (b - a).norm();
      const auto parts = static_cast<long>(std::ceil(len / o_.sample_step_m));
      if (parts <= 1) continue;  // no interior sample: both ends were tested above
      const Vec3 lo = a.cwiseMin(b), hi = a.cwiseMax(b);
      const std::vector<int> boxes = boxes_near(lo, hi), zones = zones_near(lo, hi);
      const bool skip = (i == 0 && first_pad_seg) || (i + 2 == n && last_pad_seg);
      // First failing sample and count per kind (one violation per segment and kind).
      std::map<ViolationKind, std::pair<Violation, int>> first;
      for (long k = 1; k < parts; ++k) {
        const double s = static_cast<double>(k) / static_cast<double>(parts);
        const Vec3 p = a + s * (b - a);
        fails.clear();
        test_point(p, boxes, zones, skip, fails);
        ++rep_.samples;
        for (auto& f : fails) {
          auto it = first.find(f.kind);
          if (it == first.end()) {
            Violation v = viol(f.kind, std::move(f.message));
            v.segment_index = static_cast<int>(i);
            v.position_m = p;
            v.cell = detail::macro_cell_at(g_, p.x(), p.y());
            v.t_s = leave_t[i] + s * len / uav.speed_mps;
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
        add(std::move(vc.first));
      }
    }
  }

  const mission::Mission& m_;
  const Plan& p_;
  const VerifyOptions& o_;
  const geometry::GridSpec& g_;
  std::vector<std::uint8_t> no_fly_;
  double max_alt_m_{0.0};
  double r_{0.0};
  Bins box_bins_, zone_bins_;
  std::unique_ptr<OctomapObstacles> octomap_;
  VerifyReport rep_;
};

}  // namespace

const char* to_string(ViolationKind k) {
  switch (k) {
    case ViolationKind::infeasible:
      return "infeasible";
    case ViolationKind::mission_mismatch:
      return "mission_mismatch";
    case ViolationKind::route_start:
      return "route_start";
    case ViolationKind::route_end:
      return "route_end";
    case ViolationKind::route_adjacency:
      return "route_adjacency";
    case ViolationKind::route_no_fly:
      return "route_no_fly";
    case ViolationKind::route_recharge:
      return "route_recharge";
    case ViolationKind::route_battery:
      return "route_battery";
    case ViolationKind::policy:
      return "policy";
    case ViolationKind::takeoff:
      return "takeoff";
    case ViolationKind::landing:
      return "landing";
    case ViolationKind::event:
      return "event";
    case ViolationKind::out_of_bounds:
      return "out_of_bounds";
    case ViolationKind::no_fly_cell:
      return "no_fly_cell";
    case ViolationKind::no_fly_zone:
      return "no_fly_zone";
    case ViolationKind::obstacle_clearance:
      return "obstacle_clearance";
    case ViolationKind::octomap_clearance:
      return "octomap_clearance";
    case ViolationKind::coverage:
      return "coverage";
    case ViolationKind::recharge_off_pad:
      return "recharge_off_pad";
    case ViolationKind::battery_mismatch:
      return "battery_mismatch";
    case ViolationKind::battery_below_min:
      return "battery_below_min";
    case ViolationKind::time_mismatch:
      return "time_mismatch";
    case ViolationKind::time_order:
      return "time_order";
    case ViolationKind::summary:
      return "summary";
  }
  return "?";
}

std::size_t VerifyReport::count(ViolationKind k) const {
  return static_cast<std::size_t>(std::count_if(violations.begin(), violations.end(),
                                                [k](const Violation& v) { return v.kind == k; }));
}

VerifyReport verify_plan(const mission::Mission& mission, const Plan& plan,
                         const VerifyOptions& options) {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  const auto non_negative = [](double v) { return std::isfinite(v) && v >= 0.0; };
  if (!positive(options.sample_step_m)) {
    throw std::invalid_argument("verify_plan: sample_step_m must be a positive number");
  }
  if (!non_negative(options.battery_tol) || !non_negative(options.time_rel_tol) ||
      !non_negative(options.distance_rel_tol) || !non_negative(options.position_tol_m) ||
      !non_negative(options.coverage_tol_db)) {
    throw std::invalid_argument("verify_plan: tolerances must be finite and >= 0");
  }
  if ((options.from_time_s && !std::isfinite(*options.from_time_s)) ||
      (options.until_time_s && !std::isfinite(*options.until_time_s)) ||
      (options.from_time_s && options.until_time_s &&
       *options.from_time_s > *options.until_time_s)) {
    throw std::invalid_argument("verify_plan: the time window must be finite with from <= until");
  }
  const auto& g = mission.grid;
  if (g.rows <= 0 || g.cols <= 0 || g.fine_rows <= 0 || g.fine_cols <= 0 || !positive(g.cell_m) ||
      !positive(mission.uav.speed_mps) || !positive(mission.uav.endurance_s)) {
    throw std::invalid_argument("verify_plan: the mission's grid or UAV parameters are not valid");
  }
  Verifier v(mission, plan, options);
  return v.run();
}

std::string format_report(const VerifyReport& report) {
  std::string out;
  for (const Violation& v : report.violations) {
    std::string line = to_string(v.kind);
    if (v.route_index >= 0) line += " route step " + std::to_string(v.route_index);
    if (v.waypoint_index >= 0) line += " waypoint " + std::to_string(v.waypoint_index);
    if (v.segment_index >= 0) {
      line += " segment " + std::to_string(v.segment_index) + " (waypoints " +
              std::to_string(v.segment_index) + "-" + std::to_string(v.segment_index + 1) + ")";
    }
    if (v.t_s && std::isfinite(*v.t_s)) line += " t=" + num(*v.t_s) + " s";
    if (v.position_m) line += " at " + point_text(*v.position_m) + " m";
    if (v.cell) line += " cell " + cell_text(*v.cell);
    line += ": " + v.message + "\n";
    out += line;
  }
  const std::string what = report.coarse_only
                               ? std::string("coarse-only plan")
                               : std::to_string(report.waypoints) + " waypoints, " +
                                     std::to_string(report.samples) + " points sampled";
  if (report.ok()) {
    out += "verify: OK (" + what + ")\n";
  } else {
    out += "verify: " + std::to_string(report.violations.size()) + " violation" +
           (report.violations.size() == 1 ? "" : "s") + " (" + what + ")\n";
  }
  return out;
}

}  // namespace uavplan::plan
