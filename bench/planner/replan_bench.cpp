// Claim (docs/replan.md): re-planning on a changed map warm-started from the previous coarse Q
// table needs fewer learner episodes than a cold start. On the default mission the aerial station
// a2 is moved from (4500, 10000, 300) to (15000, 1000, 300) m — which breaks the original plan's
// coverage after ~850 s — and the plan is re-planned from T ∈ {150, 300, 600, 900} s:
//   warm  = energy learner from the previous table (and its battery quantum),
//   cold  = the same model (same quantum), Q from the admissible heuristic,
//   fresh = cold with the quantum chosen for the updated map (what `replan --cold` does).
// Prints per T the medians over runs of the coarse episodes, coarse time and whole re-plan wall
// time, and whether each plan passes verify after T on the updated mission.
//
// Usage: bench_replan [MISSION.json] [runs]   (default: data/default.json, 5 runs)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "mission/mission_io.hpp"
#include "plan/verify.hpp"
#include "planner/planner.hpp"
#include "planner/replan.hpp"

using namespace uavplan;

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Row {
  std::vector<double> episodes, coarse_s, wall_s;
  bool feasible{true}, verified{true};
  double mission_s{0.0};
};

}  // namespace

int main(int argc, char** argv) {
  const std::string path =
      argc > 1 ? argv[1] : std::string(UAVPLAN_SOURCE_DIR) + "/data/default.json";
  const int runs = argc > 2 ? std::max(1, std::stoi(argv[2])) : 5;
  const mission::Mission m = mission::read_mission(path);
  planner::PlannerOptions o = planner::options_from_mission(m);
  o.threads = 1;  // timing on one core (results do not depend on it)

  auto t0 = std::chrono::steady_clock::now();
  const planner::WarmStart warm = planner::previous_coarse(m, o);
  const double plan_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const plan::Plan& old = warm.reproduced;
  if (!old.feasible) {
    std::printf("the mission is infeasible: %s\n", old.reason.c_str());
    return 1;
  }
  const mission::Mission updated = mission::apply_update(
      m, mission::parse_update(
             R"({ "move_base_stations": [ { "id": "a2", "position_m": [15000, 1000, 300] } ] })",
             "bench-update.json", m));
  std::printf(
      "mission %s: plan %.3f s, %d macro moves, %.1f s mission, quantum %.6g, %zu Q entries\n",
      m.name.c_str(), plan_s, old.summary.coarse_steps, old.summary.time_s, warm.energy_quantum,
      warm.q.size());
  std::printf("update: a2 moved to (15000, 1000, 300) m; runs per cell: %d (medians)\n\n", runs);
  std::printf("%8s  %-6s  %9s  %10s  %10s  %9s  %8s  %8s\n", "T_s", "start", "episodes",
              "coarse_ms", "replan_s", "mission_s", "feasible", "verify");
  for (double T : {150.0, 300.0, 600.0, 900.0}) {
    for (const char* kind : {"warm", "cold", "fresh"}) {
      Row row;
      for (int i = 0; i < runs; ++i) {
        planner::PlannerOptions oi = o;
        planner::WarmStart w;
        const std::string k = kind;
        if (k == "warm") w = warm;
        if (k != "fresh") oi.coarse_energy_quantum = warm.energy_quantum;
        if (k == "warm") w.reproduced = {};
        // Every variant builds every cell: this bench compares coarse starts, not fine reuse
        // (bench_replan_incremental measures that).
        w.world.reset();
        t0 = std::chrono::steady_clock::now();
        const planner::ReplanResult r = planner::replan_mission(m, old, updated, T, oi, w);
        row.wall_s.push_back(
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        row.episodes.push_back(static_cast<double>(r.planner.stats.coarse_episodes));
        row.coarse_s.push_back(r.planner.stats.coarse_s);
        row.feasible = row.feasible && r.plan.feasible;
        row.mission_s = r.plan.summary.time_s;
        if (i == 0 && r.plan.feasible) {
          plan::VerifyOptions vo;
          vo.from_time_s = r.state.t_s;
          row.verified = plan::verify_plan(updated, r.plan, vo).ok();
        }
      }
      std::printf("%8.0f  %-6s  %9.0f  %10.3f  %10.3f  %9.1f  %8s  %8s\n", T, kind,
                  median(row.episodes), 1e3 * median(row.coarse_s), median(row.wall_s),
                  row.mission_s, row.feasible ? "yes" : "no", row.verified ? "OK" : "FAIL");
    }
  }
  return 0;
}
