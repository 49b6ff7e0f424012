// libFuzzer target over the re-plan state reader of `uavplan replan --state` (planner/
// replan_state): any bytes must give a ReplanState or a mission::InputError — never a crash, a
// hang, a sanitizer report, an allocation the file cannot back or another exception type (which
// escapes here and aborts, so the fuzzer reports it). A state that reads must hold what the
// re-plan indexes without checking (one voxel map and one set of hub fields per macro cell of
// the grid it declares, arrays of the declared sizes, voxels inside the grid), and checking it
// against a mission and a plan (checked_warm_start) must again give a warm start or an
// InputError; a warm start that passes is on the mission's own grid.
//
// The mission and plan it checks against are fuzz/replan_state/tiny-{mission,plan}.json (3 × 3
// cells of 4 × 4 × 2 voxels, planned with `uavplan plan tiny-mission.json --fine exact -o
// tiny-plan.json --save-state fuzz/corpus/replan_state/tiny.state`: 32 KB); mutations of that
// complete state reach the fingerprint, digest and grid checks. The corpus's default-*.state are
// the head of data/default.json's real state (~10 MB whole, too large for a seed).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>

#include "fuzz/input_error_check.hpp"
#include "mission/mission_io.hpp"
#include "plan/plan_io.hpp"
#include "planner/macro_costs.hpp"
#include "planner/replan_state.hpp"

namespace {

namespace up = uavplan::planner;

std::string slurp(const char* name) {
  std::ifstream in(std::string(UAVPLAN_SOURCE_DIR) + "/fuzz/replan_state/" + name,
                   std::ios::binary);
  if (!in) __builtin_trap();  // the fuzzer's own fixtures are missing
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// What the re-plan relies on in a state that parsed (planner/replan.cpp reuses the maps by
// macro index, fine/ reads them by voxel index).
void check_parsed(const up::ReplanState& st) {
  if (!st.warm.world) __builtin_trap();
  const up::FineWorld& w = *st.warm.world;
  const uavplan::geometry::GridSpec& g = w.grid;
  const std::size_t n = g.macro_count();
  if (w.maps.size() != n || w.fields.size() != n) __builtin_trap();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& map = w.maps[i];
    if (map.reasons.size() != g.voxels_per_macro() || map.moves.size() != g.voxels_per_macro() ||
        map.ground.size() != static_cast<std::size_t>(g.fine_rows) * g.fine_cols ||
        map.cell != uavplan::geometry::macro_from_index(g, i)) {
      __builtin_trap();
    }
    for (const auto* list : {&w.fields[i].hub, &w.fields[i].pad_free}) {
      for (const auto& v : *list) {
        if (!uavplan::geometry::contains(g, v)) __builtin_trap();
      }
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const uavplan::mission::Mission mission = uavplan::mission::parse_mission(
      slurp("tiny-mission.json"), "fuzz/replan_state/tiny-mission.json");
  static const uavplan::plan::Plan plan =
      uavplan::plan::parse_plan(slurp("tiny-plan.json"), "fuzz/replan_state/tiny-plan.json");
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);  // NOLINT: bytes
  up::ReplanState state;
  try {
    state = up::parse_state(bytes, "fuzz/plan.state");
  } catch (const uavplan::mission::InputError& e) {
    // The expected outcome for bad input, if its message keeps the contract.
    if (!uavplan::fuzz::well_formed(e)) __builtin_trap();
    return 0;
  }
  check_parsed(state);
  up::WarmStart warm;
  try {
    warm = up::checked_warm_start(std::move(state), mission, plan, "fuzz/plan.state");
  } catch (const uavplan::mission::InputError& e) {
    if (!uavplan::fuzz::well_formed(e)) __builtin_trap();
    return 0;
  }
  const auto& g = warm.world->grid;
  if (g.rows != mission.grid.rows || g.cols != mission.grid.cols ||
      g.fine_rows != mission.grid.fine_rows || g.fine_cols != mission.grid.fine_cols ||
      g.altitudes_m != mission.grid.altitudes_m || g.cell_m != mission.grid.cell_m) {
    __builtin_trap();
  }
  if (!warm.q.empty() && !(std::isfinite(warm.energy_quantum) && warm.energy_quantum > 0.0)) {
    __builtin_trap();
  }
  return 0;
}
