// coarse/coarse — one entry point for the planner and the CLI: run the configured coarse method
// (SPEC `coarse.method`: paper | energy | exact) on a MacroMap and get the route and the Fig. 2
// policy letters.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "coarse/exact.hpp"
#include "coarse/macro_map.hpp"
#include "coarse/q_learning.hpp"

namespace uavplan::coarse {

enum class Method : std::uint8_t { paper, energy, exact };
const char* to_string(Method m);

struct CoarseParams {
  Method method{Method::energy};
  PaperParams paper{};
  EnergyParams energy{};
  /// Compute exact_policy (one solve per cell) for the exact method. The lead may switch it off
  /// on very large maps; policy is then empty.
  bool exact_policy{true};
};

struct CoarseResult {
  Route route;
  std::vector<std::string> policy;  ///< one string per row (U D L R X *; '-' unreachable, exact)
  std::vector<double> deltas;       ///< learners only (Fig. 3)
  std::int64_t episodes_run{0};
};

/// Seeds come from params.paper.learning.seed / params.energy.learning.seed.
CoarseResult plan_coarse(const MacroMap& map, const CoarseParams& params);

}  // namespace uavplan::coarse
