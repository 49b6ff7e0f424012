// coarse/coarse — dispatch to the configured coarse method.
#include "coarse/coarse.hpp"

#include <stdexcept>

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
      if (params.start) {
        throw std::invalid_argument(
            "coarse::plan_coarse: the paper learner starts at the map's start with a full battery");
      }
      PaperResult r = plan_paper(map, params.paper);
      res.route = std::move(r.route);
      res.policy = std::move(r.policy);
      res.deltas = std::move(r.learning.deltas);
      res.episodes_run = r.learning.episodes_run;
      res.q = std::move(r.learning.q);
      break;
    }
    case Method::energy: {
      EnergyParams ep = params.energy;
      if (params.start) ep.model.start = params.start;
      EnergyResult r = plan_energy(map, ep);
      res.route = std::move(r.route);
      res.policy = std::move(r.policy);
      res.deltas = std::move(r.learning.deltas);
      res.episodes_run = r.learning.episodes_run;
      res.q = std::move(r.learning.q);
      res.energy_quantum = r.quantum;
      break;
    }
    case Method::exact: {
      res.route = params.start ? solve_exact_from(map, *params.start) : solve_exact(map);
      if (params.exact_policy) res.policy = exact_policy(map);
      break;
    }
  }
  return res;
}

}  // namespace uavplan::coarse
