// coarse/coarse — one entry point for the planner and the CLI: run the configured coarse method
// (SPEC `coarse.method`: paper | energy | exact) on a MacroMap and get the route and the Fig. 2
// policy letters.
#pragma once

#include <cstdint>
#include <optional>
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
  /// Re-planning from a mid-flight state (planner/replan.hpp) instead of from the map's start
  /// with a full battery. Supported by the energy learner (copied into energy.model.start) and
  /// the exact solver (solve_exact_from); the paper learner always starts at the map's start
  /// (std::invalid_argument when it is set).
  std::optional<StartState> start{};
};

struct CoarseResult {
  Route route;
  std::vector<std::string> policy;  ///< one string per row (U D L R X *; '-' unreachable, exact)
  std::vector<double> deltas;       ///< learners only (Fig. 3)
  std::int64_t episodes_run{0};
  /// Learners: the final Q table (row-major [s·actions + a]) — the warm start of a later re-plan
  /// (EnergyParams::warm_q / QLearningParams::initial_q); with the energy method's quantum.
  std::vector<double> q;
  double energy_quantum{0.0};  ///< energy method: battery quantum used (full batteries)
};

/// Seeds come from params.paper.learning.seed / params.energy.learning.seed.
CoarseResult plan_coarse(const MacroMap& map, const CoarseParams& params);

}  // namespace uavplan::coarse
