// A peer side by side (docs/fine.md). In the same random macro cells (tests/fine/random_cells.hpp,
// queries from a face voxel to one voxel drawn from the exit face's entrances or the pad column),
// OMPL's RRT* and PRM* plan in the cell's box with the SAME validity checker
// (fine::FreeSpace::point_free) and motion check (FreeSpace::segment_free, samples ≤ 2 m apart) and
// the SAME objective (SPEC energy per motion), against ours: the fine solver (exact / Q-learner) +
// smoothing. Printed: success counts, median energy relative to ours, median wall time.
//   build-fine/bench/fine/bench_fine_ompl_peer [cells=50] [seconds_per_planner=0.5]
//   [first_seed=5000]
#include <ompl/base/MotionValidator.h>
#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "fine/fine_planner.hpp"
#include "fine/smoothing.hpp"
#include "mission/uav_model.hpp"
#include "tests/fine/random_cells.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace uavplan;

namespace {

Eigen::Vector3d to_vec(const ob::State* s) {
  const auto* r = s->as<ob::RealVectorStateSpace::StateType>();
  return {r->values[0], r->values[1], r->values[2]};
}

/// Motion check = our segment check (samples ≤ 2 m apart, clearance + coverage + zones + cells).
class SegmentValidator : public ob::MotionValidator {
 public:
  SegmentValidator(const ob::SpaceInformationPtr& si, const fine::FreeSpace* space)
      : ob::MotionValidator(si), space_(space) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    return space_->segment_free(to_vec(s1), to_vec(s2));
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    // Walk the same samples to report the last valid one.
    const Eigen::Vector3d a = to_vec(s1), b = to_vec(s2);
    const double len = (b - a).norm();
    const auto n = static_cast<int>(std::max(1.0, std::ceil(len / space_->max_step_m())));
    for (int i = 1; i <= n; ++i) {
      const double t = static_cast<double>(i) / n;
      if (!space_->point_free(a + t * (b - a))) {
        const double tv = static_cast<double>(i - 1) / n;
        if (last_valid.first != nullptr)
          si_->getStateSpace()->interpolate(s1, s2, tv, last_valid.first);
        last_valid.second = tv;
        return false;
      }
    }
    return true;
  }

 private:
  const fine::FreeSpace* space_;
};

/// SPEC energy as OMPL's path cost.
class EnergyObjective : public ob::OptimizationObjective {
 public:
  EnergyObjective(const ob::SpaceInformationPtr& si, mission::UavParams uav)
      : ob::OptimizationObjective(si), uav_(uav) {
    description_ = "SPEC energy";
  }
  ob::Cost stateCost(const ob::State*) const override { return identityCost(); }
  ob::Cost motionCost(const ob::State* s1, const ob::State* s2) const override {
    return ob::Cost(mission::segment_energy(uav_, to_vec(s1), to_vec(s2)));
  }
  ob::Cost motionCostHeuristic(const ob::State* s1, const ob::State* s2) const override {
    return motionCost(s1, s2);  // the straight line is the cheapest motion: admissible
  }

 private:
  mission::UavParams uav_;
};

struct PeerResult {
  bool solved{false};
  double energy{0.0};
  double time_s{0.0};
};

template <class Planner>
PeerResult run_ompl(const fine::testing::RandomCell& rc, const fine::FreeSpace& space,
                    const geometry::Box& bounds, const Eigen::Vector3d& start,
                    const std::vector<Eigen::Vector3d>& goals, double seconds,
                    bool first_solution) {
  auto ss_space = std::make_shared<ob::RealVectorStateSpace>(3);
  ob::RealVectorBounds b(3);
  for (int k = 0; k < 3; ++k) {
    b.setLow(static_cast<unsigned>(k), bounds.min_m[k]);
    b.setHigh(static_cast<unsigned>(k), bounds.max_m[k]);
  }
  ss_space->setBounds(b);
  og::SimpleSetup ss(ss_space);
  const ob::SpaceInformationPtr si = ss.getSpaceInformation();
  ss.setStateValidityChecker([&space](const ob::State* s) { return space.point_free(to_vec(s)); });
  si->setMotionValidator(std::make_shared<SegmentValidator>(si, &space));
  ob::ScopedState<> st(ss_space);
  for (int k = 0; k < 3; ++k) st[static_cast<unsigned>(k)] = start[k];
  ss.setStartState(st);
  auto goal = std::make_shared<ob::GoalStates>(si);
  for (const Eigen::Vector3d& g : goals) {
    ob::ScopedState<> gs(ss_space);
    for (int k = 0; k < 3; ++k) gs[static_cast<unsigned>(k)] = g[k];
    goal->addState(gs);
  }
  ss.setGoal(goal);
  auto objective = std::make_shared<EnergyObjective>(si, rc.mission.uav);
  // RRT* and PRM* stop early once the objective is satisfied: with an infinite threshold that is
  // at the first solution.
  if (first_solution)
    objective->setCostThreshold(ob::Cost(std::numeric_limits<double>::infinity()));
  ss.setOptimizationObjective(objective);
  ss.setPlanner(std::make_shared<Planner>(si));
  const auto t0 = std::chrono::steady_clock::now();
  ss.setup();
  // Either the whole budget (asymptotically optimal planners keep improving) or until the first
  // exact solution.
  const ob::PlannerStatus status =
      first_solution ? ss.solve(ob::plannerOrTerminationCondition(
                           ob::timedPlannerTerminationCondition(seconds),
                           ob::exactSolnPlannerTerminationCondition(ss.getProblemDefinition())))
                     : ss.solve(seconds);
  PeerResult r;
  r.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (status != ob::PlannerStatus::EXACT_SOLUTION) return r;
  const og::PathGeometric& path = ss.getSolutionPath();
  std::vector<Eigen::Vector3d> pts;
  for (unsigned i = 0; i < path.getStateCount(); ++i) pts.push_back(to_vec(path.getState(i)));
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    if (!space.segment_free(pts[i], pts[i + 1])) return r;  // cannot happen: same checker
  }
  r.solved = true;
  r.energy = fine::path_energy(pts, rc.mission.uav);
  return r;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct Column {
  explicit Column(const char* n) : name(n) {}
  const char* name;
  int solved{0};
  std::vector<double> ratio, time_s;
};

void print(const Column& c, int used) {
  std::vector<double> r = c.ratio;
  std::sort(r.begin(), r.end());
  const auto q = [&](double f) {
    return r.empty() ? 0.0 : r[static_cast<std::size_t>(f * static_cast<double>(r.size() - 1))];
  };
  const long worse = std::count_if(r.begin(), r.end(), [](double x) { return x > 1.0 + 1e-9; });
  const long better = std::count_if(r.begin(), r.end(), [](double x) { return x < 1.0 - 1e-9; });
  std::printf("  %-38s %3d/%-3d %8.3f %8.3f %8.3f %3ld/%-3ld %10.4f\n", c.name, c.solved, used,
              q(0.25), q(0.5), q(0.75), worse, better, median(c.time_s));
}

}  // namespace

int main(int argc, char** argv) {
  const int cells = argc > 1 ? std::atoi(argv[1]) : 50;
  const double seconds = argc > 2 ? std::atof(argv[2]) : 0.5;
  const long first = argc > 3 ? std::atol(argv[3]) : 5000;
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(42);
  using clock = std::chrono::steady_clock;
  Column ours_q{"ours: Q-learner + smoothing"}, voxel{"ours: exact voxel path, unsmoothed"};
  Column rrt{"OMPL RRT*, full budget"}, prm{"OMPL PRM*, full budget"};
  Column rrt1{"OMPL RRT*, first solution"}, prm1{"OMPL PRM*, first solution"};
  std::vector<double> ours_exact_s;
  int used = 0;
  for (long seed = first; used < cells && seed < first + 100 * cells; ++seed) {
    const fine::testing::RandomCell rc =
        fine::testing::random_cell(static_cast<std::uint64_t>(seed));
    if (rc.query.takeoff || rc.query.land) continue;  // ground points: keep the peer's task simple
    // One exit voxel, drawn from the free goal voxels: a point-to-point task for everyone (with
    // a whole face as goal the optimum is mostly a straight line and nothing is left to compare).
    fine::FineQuery query = rc.query;
    {
      std::vector<geometry::Voxel> free_goals;
      for (const geometry::Voxel& v : rc.query.goal) {
        if (rc.map.free(v)) free_goals.push_back(v);
      }
      if (free_goals.empty()) continue;
      std::mt19937_64 pick(static_cast<std::uint64_t>(seed));
      query.goal = {
          free_goals[std::uniform_int_distribution<std::size_t>(0, free_goals.size() - 1)(pick)]};
    }
    const fine::FreeSpace space(rc.mission, fine::make_world(rc.mission),
                                fine::make_coverage(rc.mission));
    const geometry::GridSpec& g = rc.mission.grid;
    const geometry::Box bounds = fine::macro_bounds_W(g, rc.cell, g.altitudes_m.back());
    auto t0 = clock::now();
    const fine::FinePath e = fine::solve_exact(rc.map, query, rc.mission.uav);
    // Non-trivial crossings only: at least 10 voxel moves.
    if (e.status != fine::FineStatus::found || e.moves.size() < 10) continue;
    const fine::SmoothResult se =
        fine::smooth_path(e.waypoints_W, space, rc.mission.uav, {}, bounds);
    ours_exact_s.push_back(std::chrono::duration<double>(clock::now() - t0).count());
    const double ours = se.energy_after;
    t0 = clock::now();
    const fine::FinePath q = fine::solve_q(rc.map, query, rc.mission.uav, fine::FineQParams{},
                                           static_cast<std::uint64_t>(seed));
    const fine::SmoothResult sq =
        fine::smooth_path(q.waypoints_W, space, rc.mission.uav, {}, bounds);
    ours_q.time_s.push_back(std::chrono::duration<double>(clock::now() - t0).count());
    ++ours_q.solved;
    ours_q.ratio.push_back(sq.energy_after / ours);
    ++voxel.solved;
    voxel.ratio.push_back(e.energy / ours);
    // The peer: same start and goal voxel centres.
    std::vector<Eigen::Vector3d> goals;
    for (const geometry::Voxel& v : query.goal)
      goals.push_back(geometry::voxel_center_W(g, rc.cell, v));
    const Eigen::Vector3d start = geometry::voxel_center_W(g, rc.cell, rc.query.start.front());
    const auto add = [&](Column& c, const PeerResult& r) {
      c.time_s.push_back(r.time_s);
      if (!r.solved) return;
      ++c.solved;
      c.ratio.push_back(r.energy / ours);
    };
    add(rrt, run_ompl<og::RRTstar>(rc, space, bounds, start, goals, seconds, false));
    add(prm, run_ompl<og::PRMstar>(rc, space, bounds, start, goals, seconds, false));
    add(rrt1, run_ompl<og::RRTstar>(rc, space, bounds, start, goals, seconds, true));
    add(prm1, run_ompl<og::PRMstar>(rc, space, bounds, start, goals, seconds, true));
    ++used;
  }
  std::printf(
      "OMPL peer: %d random cells, point-to-point crossings of >= 10 voxel moves (seeds from %ld), "
      "budget %.2f s per OMPL run\n",
      used, first, seconds);
  std::printf("  energy relative to ours (exact voxel path + smoothing = 1):\n");
  std::printf("  %-38s %7s %8s %8s %8s %7s %10s\n", "planner", "solved", "q25", "median", "q75",
              "wrs/btr", "time [s]");
  std::printf("  %-38s %3d/%-3d %8.3f %8.3f %8.3f %3d/%-3d %10.4f\n", "ours: exact + smoothing",
              used, used, 1.0, 1.0, 1.0, 0, 0, median(ours_exact_s));
  for (const Column* c : {&ours_q, &voxel, &rrt, &prm, &rrt1, &prm1}) print(*c, used);
  return 0;
}
