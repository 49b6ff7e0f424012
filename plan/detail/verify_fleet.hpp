// plan/detail/verify_fleet — verify_plan's path for fleet plans (verify_fleet.cpp): each UAV as a
// one-UAV plan from its depart_s, the fleet summary, then pads and separation (fleet_verifier).
#pragma once

#include "mission/mission.hpp"
#include "plan/plan.hpp"
#include "plan/verify.hpp"

namespace uavplan::plan::detail {

/// The report of a fleet plan, or of a plan whose mission has a fleet (a mismatch is a `fleet`
/// violation). Violations of one UAV carry its id in Violation::uav.
VerifyReport verify_fleet(const mission::Mission& m, const Plan& p, const VerifyOptions& o);

}  // namespace uavplan::plan::detail
