// plan/detail/verifier — the state of one verify_plan run and its checks, one file per group:
// verifier.cpp (set-up, the run, message text), verify_route.cpp (route, policy, coarse-only
// accounting, summary), verify_trajectory.cpp (waypoints and segments). Like the rest of
// plan/, it uses only the verifier's own models (plan/detail/models.hpp), never the planner's.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "geometry/grid.hpp"
#include "mission/mission.hpp"
#include "plan/detail/bins.hpp"
#include "plan/detail/fleet_checks.hpp"
#include "plan/detail/octomap_obstacles.hpp"
#include "plan/detail/station_index.hpp"
#include "plan/plan.hpp"
#include "plan/verify.hpp"

namespace uavplan::plan::detail {

/// Numbers in messages: 7 significant digits, locale-independent.
std::string num(double v);
std::string cell_text(const geometry::MacroCell& c);
std::string point_text(const Eigen::Vector3d& p);

Violation viol(ViolationKind kind, std::string message);

/// One failed point test, before it is turned into a Violation.
struct PointFailure {
  ViolationKind kind;
  std::string message;
};

class Verifier {
 public:
  /// start_time_s: the time of the take-off (a fleet UAV's depart_s; 0 for one UAV).
  Verifier(const mission::Mission& m, const Plan& p, const VerifyOptions& o,
           double start_time_s = 0.0);

  VerifyReport run();

  /// After run(): the waypoints with the recomputed arrival and departure times and the pads
  /// they hold, for the fleet checks (empty for a coarse-only or infeasible plan).
  std::vector<TimedWaypoint> timed_waypoints() const;

 private:
  using MacroCell = geometry::MacroCell;
  using Vec3 = Eigen::Vector3d;

  void add(Violation v) { rep_.violations.push_back(std::move(v)); }

  // A flag per macro cell (power_stations may list the whole grid): not Mission's list scan.
  bool is_ps(const MacroCell& c) const {
    return geometry::contains(g_, c) && ps_[geometry::macro_index(g_, c)] != 0;
  }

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
  bool cell_in_window(const MacroCell& c) const;

  // verify_route.cpp
  void check_route();
  void check_policy();
  void check_coarse_accounting();
  void check_summary(double time_s, double distance_m, double energy, double min_b, int recharges);

  // verify_trajectory.cpp
  /// Every point test of SPEC "Models" at p (clearance only with `clearance`: segments get an
  /// exact test of their own). `skip_coverage` for exempted pad segments.
  void test_point(const Vec3& p, const std::vector<int>& boxes, const std::vector<int>& zones,
                  bool skip_coverage, bool clearance, std::vector<PointFailure>& out) const;
  std::vector<int> boxes_near(const Vec3& lo, const Vec3& hi) const;
  std::vector<int> zones_near(const Vec3& lo, const Vec3& hi) const;
  void check_trajectory();

  /// The energy model's battery and time along the trajectory.
  struct Recomputed {
    std::vector<double> battery, t_s;              ///< on arrival at each waypoint
    std::vector<double> leave_battery, leave_t_s;  ///< on leaving it (after a recharge there)
    double distance_m{0.0};
    double energy{0.0};
    int recharges{0};
  };
  Recomputed recompute_battery_and_time();
  /// Fleets (verify_fleet.cpp): a waypoint's wait_s (and a `wait` event): the departure moves by
  /// wait_s, a hover costs its energy, wait_s only where docs/fleet.md allows it.
  void apply_wait(std::size_t i, Recomputed& rc);
  void check_takeoff_and_landing(const Recomputed& rc);
  void check_arrivals(const Recomputed& rc);
  void check_space(const Recomputed& rc);
  void check_segment(std::size_t i, bool skip_coverage, double leave_t_s, bool ends_tested);
  void check_segment_clearance(std::size_t i, const std::vector<int>& boxes, double leave_t_s,
                               bool ends_tested, std::vector<Violation>& out) const;
  void add_at_waypoint(std::size_t i, ViolationKind k, std::string msg, double t_c);

  const mission::Mission& m_;
  const Plan& p_;
  const VerifyOptions& o_;
  double start_time_s_{0.0};
  Recomputed rc_;  ///< of the last check_trajectory()
  const geometry::GridSpec& g_;
  std::vector<std::uint8_t> no_fly_;
  std::vector<std::uint8_t> ps_;  ///< power stations, the start included
  double max_alt_m_{0.0};
  /// Free space with isotropic stations: the paper's SNR rule (link_at); otherwise coverage
  /// probability (radio_3gpp).
  bool paper_radio_{true};
  double r_{0.0};
  Bins box_bins_, zone_bins_;
  std::unique_ptr<OctomapObstacles> octomap_;
  /// The best-server index (VerifyOptions::station_index) when the radio allows one.
  std::unique_ptr<StationIndex> station_index_;
  VerifyReport rep_;
};

}  // namespace uavplan::plan::detail
