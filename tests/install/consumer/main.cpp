// The installed package's smoke test: read a mission, plan it with the mission's own options,
// check the plan with the independent verifier.
#include <iostream>
#include <uavplan/uavplan.hpp>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: consumer MISSION.json\n";
    return 2;
  }
  try {
    const uavplan::mission::Mission mission = uavplan::mission::read_mission(argv[1]);
    const uavplan::planner::PlannerResult result =
        uavplan::planner::plan_mission(mission, uavplan::planner::options_from_mission(mission));
    if (!result.plan.feasible) {
      std::cerr << "consumer: infeasible: " << result.plan.reason << '\n';
      return 1;
    }
    const uavplan::plan::VerifyReport report = uavplan::plan::verify_plan(mission, result.plan);
    std::cout << "consumer: uavplan " << UAVPLAN_VERSION << ", feasible plan, "
              << result.plan.summary.coarse_steps << " macro moves, verify "
              << (report.ok() ? "OK" : "FAILED") << '\n';
    return report.ok() ? 0 : 1;
  } catch (const uavplan::mission::InputError& e) {
    std::cerr << e.what() << '\n';
    return 2;
  }
}
