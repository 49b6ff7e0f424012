// coarse/coarse — dispatch to the configured coarse method.
#include "coarse/coarse.hpp"

namespace uavplan::coarse {

const char* to_string(Method m) {
  switch (m) {
    case Method::paper:
      return "paper";
    case Method::energy:
      return "energy";
    case Method::exact:
      return "exact";
  }
  return "?";
}

CoarseResult plan_coarse(const MacroMap& map, const CoarseParams& params) {
  CoarseResult res;
  switch (params.method) {
    case Method::paper: {
      PaperResult r = plan_paper(map, params.paper);
      res.route = std::move(r.route);
      res.policy = std::move(r.policy);
      res.deltas = std::move(r.learning.deltas);
      res.episodes_run = r.learning.episodes_run;
      break;
    }
    case Method::energy: {
      EnergyResult r = plan_energy(map, params.energy);
      res.route = std::move(r.route);
      res.policy = std::move(r.policy);
      res.deltas = std::move(r.learning.deltas);
      res.episodes_run = r.learning.episodes_run;
      break;
    }
    case Method::exact: {
      res.route = solve_exact(map);
      if (params.exact_policy) res.policy = exact_policy(map);
      break;
    }
  }
  return res;
}

}  // namespace uavplan::coarse
