// Claim (issue 12 §3, docs/replan.md): re-planning the default mission after one moved station
// is ≥ 5× faster when only the voxel maps the update touches are rebuilt and the original
// mission is not planned again to recover the coarse Q table. The aerial station a2 moves from
// (4500, 10000, 300) to (15000, 1000, 300) m and the plan is re-planned from T = 600 s:
//   today        = plan the original mission again (Q table), then re-plan building every cell
//                  (what `uavplan replan` did before; the fine world is not reused),
//   incremental  = the same re-derivation, its fine world reused except the touched cells
//                  (`uavplan replan` without --state),
//   state        = read the state `plan --save-state` wrote, check it against the mission and
//                  the plan, re-plan reusing its world (`uavplan replan --state`).
// The three are run in turn within every round (so that load on the machine hits them alike);
// prints the medians over the rounds, the cells built, and whether the three plans are the same
// bytes.
//
// Usage: bench_replan_incremental [MISSION.json] [rounds] [T_s]   (default: data/default.json, 5,
//        600; the mission must have a station a2)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "mission/mission_io.hpp"
#include "plan/plan_io.hpp"
#include "planner/planner.hpp"
#include "planner/replan.hpp"
#include "planner/replan_state.hpp"
#include "util/atomic_write.hpp"

using namespace uavplan;

namespace {

using Clock = std::chrono::steady_clock;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  const std::string path =
      argc > 1 ? argv[1] : std::string(UAVPLAN_SOURCE_DIR) + "/data/default.json";
  const int rounds = argc > 2 ? std::max(1, std::stoi(argv[2])) : 5;
  const double T = argc > 3 ? std::stod(argv[3]) : 600.0;
  const mission::Mission m = mission::read_mission(path);
  planner::PlannerOptions o = planner::options_from_mission(m);
  o.threads = 1;  // timing on one core (results do not depend on it)

  // The plan being re-planned, and its state file (what `plan --save-state` writes).
  planner::PlannerOptions keep = o;
  keep.keep_world = true;
  auto t0 = Clock::now();
  const planner::PlannerResult original = planner::plan_mission(m, keep);
  const double plan_s = seconds_since(t0);
  if (!original.plan.feasible) {
    std::printf("the mission is infeasible: %s\n", original.plan.reason.c_str());
    return 1;
  }
  const std::filesystem::path state_file =
      std::filesystem::temp_directory_path() / "bench_replan_incremental.state";
  const std::string state_bytes = planner::state_to_bytes(m, original);
  util::write_file_atomic(state_file, state_bytes);
  const mission::Mission updated = mission::apply_update(
      m, mission::parse_update(
             R"({ "move_base_stations": [ { "id": "a2", "position_m": [15000, 1000, 300] } ] })",
             "bench-update.json", m));
  const planner::TouchedCells touched = planner::touched_cells(m, updated);
  std::printf("mission %s: plan %.3f s, %zu cells, state file %.1f MB\n", m.name.c_str(), plan_s,
              m.grid.macro_count(), static_cast<double>(state_bytes.size()) / 1e6);
  std::printf(
      "update: a2 moved to (15000, 1000, 300) m, re-planned at T = %.0f s; touched cells "
      "%zu%s\n",
      T, touched.count, touched.all ? (" (all: " + touched.why_all + ")").c_str() : "");
  std::printf("rounds: %d (medians), one thread\n\n", rounds);

  std::vector<double> today_s, incremental_s, state_s;
  std::size_t built_today = 0, built_inc = 0, built_state = 0;
  bool same = true;
  for (int i = 0; i < rounds; ++i) {
    // today: re-derive the table (the world thrown away), re-plan building every cell.
    t0 = Clock::now();
    {
      planner::PlannerResult again = planner::plan_mission(m, o);
      planner::WarmStart w;
      w.q = std::move(again.coarse.q);
      w.energy_quantum = again.coarse.energy_quantum;
      const planner::ReplanResult r = planner::replan_mission(m, original.plan, updated, T, o, w);
      today_s.push_back(seconds_since(t0));
      built_today = r.planner.stats.cells_built;
      static std::string first;
      if (i == 0) first = plan::plan_to_json(r.plan);
      // incremental, no state file.
      t0 = Clock::now();
      const planner::WarmStart wi = planner::previous_coarse(m, o);
      const planner::ReplanResult ri = planner::replan_mission(m, original.plan, updated, T, o, wi);
      incremental_s.push_back(seconds_since(t0));
      built_inc = ri.planner.stats.cells_built;
      // incremental from the state file.
      t0 = Clock::now();
      const planner::WarmStart ws = planner::checked_warm_start(planner::read_state(state_file), m,
                                                                original.plan, state_file);
      const planner::ReplanResult rs = planner::replan_mission(m, original.plan, updated, T, o, ws);
      state_s.push_back(seconds_since(t0));
      built_state = rs.planner.stats.cells_built;
      same = same && plan::plan_to_json(r.plan) == first && plan::plan_to_json(ri.plan) == first &&
             plan::plan_to_json(rs.plan) == first;
    }
  }
  std::filesystem::remove(state_file);
  const double today = median(today_s);
  std::printf("%-12s  %12s  %11s  %8s\n", "variant", "cells_built", "wall_s", "speedup");
  std::printf("%-12s  %12zu  %11.3f  %8.2f\n", "today", built_today, today, 1.0);
  std::printf("%-12s  %12zu  %11.3f  %8.2f\n", "incremental", built_inc, median(incremental_s),
              today / median(incremental_s));
  std::printf("%-12s  %12zu  %11.3f  %8.2f\n", "state", built_state, median(state_s),
              today / median(state_s));
  std::printf("\nsame plan bytes (all variants, all rounds): %s\n", same ? "yes" : "NO");
  return same ? 0 : 1;
}
