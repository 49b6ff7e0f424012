// planner/fleet on small fleets: feasible plans whose pads and separation are checked here by an
// implementation of the rules of docs/fleet.md of its own (interval sweep per pad; closest
// approach of two straight segments in time, solved in closed form), the battery column, the
// lower bound, the coarse-only fleet and the infeasible UAV's name.
#include "planner/fleet.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "mission/mission_io.hpp"
#include "mission/uav_model.hpp"
#include "plan/plan_io.hpp"
#include "plan/verify.hpp"

namespace uavplan::planner {
namespace {

// 1 × 7 macro cells of 400 m without base stations, fine 4 × 4 × {30, 60} m. 10 m/s for 200 s
// 10 m/s for 180 s = 4.5 level macro moves a battery: 5 moves need the 1-pad station at [0, 3].
std::string corridor(const std::string& fleet, const std::string& uav_extra = "") {
  return R"({ "name": "corridor", "seed": 2,
  "grid": { "rows": 1, "cols": 7, "cell_m": 400,
            "fine": { "rows": 4, "cols": 4, "altitudes_m": [30, 60] } },
  "uav": { "speed_mps": 10, "endurance_s": 180, "climb_s_per_m": 0.05, "recharge_s": 60,
           "separation_m": 30 )" +
         uav_extra + R"( },
  "power_stations": [[0, 3]],
  "fleet": )" +
         fleet + R"(, "fine": { "method": "exact" } })";
}

const char* kTwoSameWay =
    R"([ { "id": "a", "start": [0, 0], "destination": [0, 5] },
         { "id": "b", "start": [0, 1], "destination": [0, 6] } ])";
const char* kHeadOn =
    R"([ { "id": "east", "start": [0, 0], "destination": [0, 6] },
         { "id": "west", "start": [0, 6], "destination": [0, 0], "depart_s": 5 } ])";

struct Interval {
  double from, to;
};

double leave(const plan::Waypoint& w, double recharge_s) {
  return w.t_s + (w.event == plan::WaypointEvent::recharge ? recharge_s : 0.0) + w.wait_s;
}

/// Pads: every hold from the trajectories (takeoff, recharge, land to the makespan), and at no
/// instant more holds of a cell than its pads. Also: the plan's `pads` list the same holds.
void expect_pads_respected(const mission::Mission& m, const plan::Plan& p) {
  std::map<std::pair<int, int>, std::vector<Interval>> holds;
  std::size_t n = 0;
  for (const auto& f : p.fleet) {
    for (const auto& w : f.trajectory) {
      const int col = static_cast<int>(std::floor(w.position_m.x() / m.grid.cell_m));
      const int row = static_cast<int>(std::floor(w.position_m.y() / m.grid.cell_m));
      if (w.event == plan::WaypointEvent::takeoff || w.event == plan::WaypointEvent::recharge) {
        holds[{row, col}].push_back({w.t_s, leave(w, m.uav.recharge_s)});
        ++n;
      } else if (w.event == plan::WaypointEvent::land) {
        holds[{row, col}].push_back({w.t_s, p.fleet_summary.makespan_s});
        ++n;
      }
    }
  }
  EXPECT_EQ(p.pads.size(), n);
  for (const auto& [cell, hs] : holds) {
    for (const Interval& h : hs) {
      int at = 0;
      for (const Interval& o : hs) at += (o.from <= h.from && h.from < o.to) ? 1 : 0;
      EXPECT_LE(at, m.pads_at({cell.first, cell.second}))
          << "cell [" << cell.first << ", " << cell.second << "] at " << h.from << " s";
    }
  }
}

/// Separation: every pair of airborne segments of two UAVs, over their common time.
double least_separation_m(const mission::Mission& m, const plan::Plan& p) {
  struct S {
    double t0, t1;
    Eigen::Vector3d a, b;
  };
  std::vector<std::vector<S>> segs;
  for (const auto& f : p.fleet) {
    segs.emplace_back();
    for (std::size_t i = 0; i + 1 < f.trajectory.size(); ++i) {
      const plan::Waypoint& w = f.trajectory[i];
      if (w.event == plan::WaypointEvent::wait) {  // hovering: airborne, standing still
        segs.back().push_back({w.t_s, w.t_s + w.wait_s, w.position_m, w.position_m});
      }
      const double t0 = leave(w, m.uav.recharge_s), t1 = f.trajectory[i + 1].t_s;
      if (t1 > t0) segs.back().push_back({t0, t1, w.position_m, f.trajectory[i + 1].position_m});
    }
  }
  double least = std::numeric_limits<double>::infinity();
  for (std::size_t u = 0; u < segs.size(); ++u) {
    for (std::size_t v = u + 1; v < segs.size(); ++v) {
      for (const S& x : segs[u]) {
        for (const S& y : segs[v]) {
          const double lo = std::max(x.t0, y.t0), hi = std::min(x.t1, y.t1);
          if (lo > hi) continue;
          // d(t) = p + q t on [lo, hi]; |d|² is least at t* = −p·q / q·q (clamped).
          auto vel = [](const S& z) {
            return z.t1 > z.t0 ? Eigen::Vector3d((z.b - z.a) / (z.t1 - z.t0))
                               : Eigen::Vector3d::Zero();
          };
          const Eigen::Vector3d vx = vel(x), vy = vel(y);
          const Eigen::Vector3d p0 = (x.a + vx * (lo - x.t0)) - (y.a + vy * (lo - y.t0));
          const Eigen::Vector3d q = vx - vy;
          double t = q.squaredNorm() > 0 ? -p0.dot(q) / q.squaredNorm() : 0.0;
          t = std::clamp(t, 0.0, hi - lo);
          least = std::min(least, (p0 + q * t).norm());
        }
      }
    }
  }
  return least;
}

void expect_battery_column(const mission::Mission& m, const plan::Plan& p) {
  for (const auto& f : p.fleet) {
    double b = 1.0;
    for (std::size_t i = 1; i < f.trajectory.size(); ++i) {
      const auto& w0 = f.trajectory[i - 1];
      if (w0.event == plan::WaypointEvent::recharge) b = 1.0;
      if (w0.event == plan::WaypointEvent::wait) {
        b -= mission::hover_energy(m.uav, w0.wait_s);
        EXPECT_GE(b, m.uav.min_battery - 1e-9) << f.id << " after hovering at " << i - 1;
      }
      b -= mission::segment_energy(m.uav, w0.position_m, f.trajectory[i].position_m);
      EXPECT_NEAR(f.trajectory[i].battery, b, 1e-9) << f.id << " waypoint " << i;
      EXPECT_GE(f.trajectory[i].battery, m.uav.min_battery - 1e-9);
    }
  }
}

PlannerOptions exact_options(const mission::Mission& m) {
  PlannerOptions o = options_from_mission(m);
  o.threads = 1;
  return o;
}

TEST(FleetPlanner, TwoUavsShareOnePad) {
  const mission::Mission m = mission::parse_mission(corridor(kTwoSameWay), "c.json");
  const FleetPlannerResult r = plan_fleet(m, exact_options(m));
  ASSERT_TRUE(r.plan.feasible) << r.plan.reason;
  ASSERT_EQ(r.plan.fleet.size(), 2u);
  expect_pads_respected(m, r.plan);
  EXPECT_GE(least_separation_m(m, r.plan), m.uav.separation_m - 1e-6);
  expect_battery_column(m, r.plan);
  const auto& s = r.plan.fleet_summary;
  EXPECT_GE(s.sum_time_s, s.lower_bound_s - 1e-9);
  EXPECT_NEAR(s.gap_s, s.sum_time_s - s.lower_bound_s, 1e-9);
  EXPECT_FALSE(r.plan.notes.empty());
}

TEST(FleetPlanner, HeadOnUavsKeepSeparation) {
  const mission::Mission m = mission::parse_mission(corridor(kHeadOn), "c.json");
  const FleetPlannerResult r = plan_fleet(m, exact_options(m));
  ASSERT_TRUE(r.plan.feasible) << r.plan.reason;
  expect_pads_respected(m, r.plan);
  EXPECT_GE(least_separation_m(m, r.plan), m.uav.separation_m - 1e-6);
  expect_battery_column(m, r.plan);
  EXPECT_EQ(r.plan.fleet[1].trajectory.front().t_s, 5.0);  // departs at depart_s
  // Both recharge 60 s on the one pad of [0, 3] and would meet over it: "west" waits on its
  // start pad (55 s: east's recharge ends at 170 s, west's arrival would be 115 s).
  const auto& s = r.plan.fleet_summary;
  EXPECT_NEAR(s.wait_s, 55.0, 1e-6);
  EXPECT_NEAR(s.gap_s, 55.0, 1e-6);
  EXPECT_NEAR(r.plan.fleet[1].trajectory.front().wait_s, 55.0, 1e-6);
}

TEST(FleetPlanner, CoarseOnlyFleet) {
  const mission::Mission m = mission::parse_mission(corridor(kTwoSameWay), "c.json");
  PlannerOptions o = exact_options(m);
  o.coarse_only = true;
  const FleetPlannerResult r = plan_fleet(m, o);
  ASSERT_TRUE(r.plan.feasible) << r.plan.reason;
  EXPECT_TRUE(r.plan.coarse_only);
  for (const auto& f : r.plan.fleet) EXPECT_TRUE(f.trajectory.empty());
  EXPECT_GE(r.plan.fleet_summary.sum_time_s, r.plan.fleet_summary.lower_bound_s);
  EXPECT_TRUE(r.stats.coarse.optimal);
}

TEST(FleetPlanner, InfeasibleUavIsNamed) {
  // A no-fly cell at [0, 4] walls "far" off from its destination; "a" flies.
  std::string text = corridor(R"([ { "id": "a", "start": [0, 0], "destination": [0, 2] },
                                   { "id": "far", "start": [0, 6], "destination": [0, 1] } ])");
  const std::string ps = R"("power_stations": [[0, 3]],)";
  text.replace(text.find(ps), ps.size(), ps + R"( "no_fly_cells": [[0, 4]],)");
  const mission::Mission m = mission::parse_mission(text, "c.json");
  const FleetPlannerResult r = plan_fleet(m, exact_options(m));
  ASSERT_FALSE(r.plan.feasible) << plan::plan_to_json(r.plan);
  EXPECT_EQ(r.plan.reason.rfind("UAV \"far\": ", 0), 0u) << r.plan.reason;
}

// 3 × 4 macro cells of 400 m, no stations but the endpoints: "a" flies east along row 1 from
// [1, 1] to [1, 3], "b" south along column 2 from [0, 2] to [2, 2]; both leave at 50 s and reach
// the middle of [1, 2] together. A ground wait of ~5 s would separate them; `max_wait_s` of 4 s
// forbids it, so the fine level must resolve the crossing in the air (or feed it back).
std::string crossing(double endurance_s, const std::string& uav_extra = "") {
  return R"({ "name": "crossing", "seed": 2,
  "grid": { "rows": 3, "cols": 4, "cell_m": 400,
            "fine": { "rows": 4, "cols": 4, "altitudes_m": [30, 60] } },
  "uav": { "speed_mps": 10, "endurance_s": )" +
         std::to_string(endurance_s) + R"(, "climb_s_per_m": 0.05, "recharge_s": 60,
           "separation_m": 30 )" +
         uav_extra + R"( },
  "fleet": [ { "id": "a", "start": [1, 1], "destination": [1, 3], "depart_s": 50 },
             { "id": "b", "start": [0, 2], "destination": [2, 2], "depart_s": 50 } ],
  "fine": { "method": "exact" } })";
}

std::size_t hovers(const plan::Plan& p) {
  std::size_t n = 0;
  for (const auto& f : p.fleet)
    for (const auto& w : f.trajectory) n += w.event == plan::WaypointEvent::wait ? 1 : 0;
  return n;
}

void expect_verified(const mission::Mission& m, const plan::Plan& p) {
  const plan::VerifyReport v = plan::verify_plan(m, p);
  EXPECT_TRUE(v.ok()) << plan::format_report(v);
  expect_pads_respected(m, p);
  EXPECT_GE(least_separation_m(m, p), m.uav.separation_m - 1e-6);
  expect_battery_column(m, p);
}

TEST(FleetPlanner, CrossingSeparatedByGroundWaitsByDefault) {
  const mission::Mission m = mission::parse_mission(crossing(1000), "x.json");
  const FleetPlannerResult r = plan_fleet(m, exact_options(m));
  ASSERT_TRUE(r.plan.feasible) << r.plan.reason;
  expect_verified(m, r.plan);
  EXPECT_EQ(hovers(r.plan), 0u);  // ground waits are the first choice
  EXPECT_GT(r.plan.fleet_summary.wait_s, 4.0);
  EXPECT_EQ(r.stats.feedback_rounds, 0);
}

void expect_hover_resolves(const std::string& uav_extra) {
  SCOPED_TRACE(uav_extra);
  const mission::Mission m = mission::parse_mission(crossing(1000, uav_extra), "x.json");
  FleetOptions fo;
  fo.max_wait_s = 4.0;
  const FleetPlannerResult r = plan_fleet(m, exact_options(m), fo);
  ASSERT_TRUE(r.plan.feasible) << r.plan.reason;
  expect_verified(m, r.plan);
  EXPECT_EQ(hovers(r.plan), 1u);
  EXPECT_EQ(r.stats.hover_waits, 1);
  EXPECT_EQ(r.stats.feedback_rounds, 0);
  // The hover is in the air before the crossing, and its energy is in the battery column and
  // in the member's summary.
  for (const auto& f : r.plan.fleet) {
    double hover = 0.0, segments = 0.0;
    for (std::size_t i = 0; i < f.trajectory.size(); ++i) {
      const auto& w = f.trajectory[i];
      if (i > 0)
        segments += mission::segment_energy(m.uav, f.trajectory[i - 1].position_m, w.position_m);
      if (w.event != plan::WaypointEvent::wait) continue;
      EXPECT_GT(w.position_m.z(), 0.0);
      EXPECT_GT(w.wait_s, 0.0);
      EXPECT_LE(w.wait_s, fo.max_hover_s);
      hover += mission::hover_energy(m.uav, w.wait_s);
    }
    EXPECT_NEAR(f.summary.energy, segments + hover, 1e-9) << f.id;
  }
  bool noted = false;
  for (const auto& n : r.plan.notes) noted = noted || n.find("hover wait") != std::string::npos;
  EXPECT_TRUE(noted);
  // No ground wait beyond 4 s anywhere.
  for (const auto& f : r.plan.fleet)
    for (const auto& w : f.trajectory)
      if (w.event == plan::WaypointEvent::takeoff) {
        EXPECT_LE(w.wait_s, 4.0);
      }
}

TEST(FleetPlanner, CrossingResolvedByAHoverWhenGroundWaitsCannot) {
  expect_hover_resolves("");
  // The rotary-wing model: the hover costs P(0)·t (mission::hover_energy), not t / endurance_s.
  expect_hover_resolves(R"(, "energy_model": "rotary-wing")");
}

TEST(FleetPlanner, CrossingResolvedOnlyByTheCoarseFeedback) {
  // No hovers at the fine level: the conflict goes back to the coarse level as an air
  // constraint on one of the two UAVs, whose coarse schedule then waits before the crossing.
  const mission::Mission m = mission::parse_mission(crossing(1000), "x.json");
  FleetOptions fo;
  fo.max_wait_s = 4.0;
  fo.hover_waits = false;
  const FleetPlannerResult r = plan_fleet(m, exact_options(m), fo);
  ASSERT_TRUE(r.plan.feasible) << r.plan.reason;
  expect_verified(m, r.plan);
  EXPECT_GE(r.stats.feedback_rounds, 1);
  bool noted = false;
  for (const auto& n : r.plan.notes) noted = noted || n.find("fine → coarse") != std::string::npos;
  EXPECT_TRUE(noted);
  // Without the feedback the same fleet is infeasible, and the reason names the UAV.
  fo.max_feedback_rounds = 0;
  const FleetPlannerResult none = plan_fleet(m, exact_options(m), fo);
  ASSERT_FALSE(none.plan.feasible);
  EXPECT_TRUE(none.plan.reason.rfind("UAV \"a\": ", 0) == 0 ||
              none.plan.reason.rfind("UAV \"b\": ", 0) == 0)
      << none.plan.reason;
}

TEST(FleetPlanner, HeadOnInAOneCellCorridorStaysInfeasible) {
  // 1 × 4 cells: "east" lands on the pad "west" leaves and the other way round, so neither can
  // wait for the other to arrive; in the corridor they meet head on whatever the timing, hovers
  // do not help and no coarse re-solve routes around it. The reason names the UAV.
  const std::string text = R"({ "name": "head-on", "seed": 2,
  "grid": { "rows": 1, "cols": 4, "cell_m": 400,
            "fine": { "rows": 4, "cols": 4, "altitudes_m": [30, 60] } },
  "uav": { "speed_mps": 10, "endurance_s": 1000, "climb_s_per_m": 0.05, "recharge_s": 60 },
  "fleet": [ { "id": "east", "start": [0, 0], "destination": [0, 3] },
             { "id": "west", "start": [0, 3], "destination": [0, 0] } ],
  "fine": { "method": "exact" } })";
  const mission::Mission m = mission::parse_mission(text, "h.json");
  const FleetPlannerResult r = plan_fleet(m, exact_options(m));
  ASSERT_FALSE(r.plan.feasible) << plan::plan_to_json(r.plan);
  EXPECT_EQ(r.plan.reason.rfind("UAV \"east\": ", 0), 0u) << r.plan.reason;
  EXPECT_NE(r.plan.reason.find("re-solved"), std::string::npos) << r.plan.reason;
  EXPECT_EQ(r.stats.feedback_rounds, FleetOptions{}.max_feedback_rounds);
}

TEST(FleetPlanner, MisuseThrows) {
  const mission::Mission one = mission::parse_mission(
      R"({"grid": {"rows": 2, "cols": 2}, "start": [0, 0], "destination": [1, 1]})", "m.json");
  EXPECT_THROW((void)plan_fleet(one, options_from_mission(one)), std::invalid_argument);
}

}  // namespace
}  // namespace uavplan::planner
