// libFuzzer target over the plan-file reader (plan/plan_io): any bytes must give a Plan or a
// mission::InputError — never a crash, a hang, a sanitizer report or another exception type
// (which escapes here and aborts, so the fuzzer reports it). A plan that reads must also survive
// the round trip the CLI relies on (`replan`, `verify` read what `plan` wrote): written back it
// reads as the same Plan and writes as the same bytes.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz/input_error_check.hpp"
#include "plan/plan_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);  // NOLINT: bytes as text
  uavplan::plan::Plan plan;
  try {
    plan = uavplan::plan::parse_plan(text, "fuzz/plan.json");
  } catch (const uavplan::mission::InputError& e) {
    // The expected outcome for bad input, if its message keeps the contract.
    if (!uavplan::fuzz::well_formed(e)) __builtin_trap();
    return 0;
  }
  // The reader refuses non-finite numbers, so the writer (which throws on them) must not throw,
  // and its output must read back: any exception from here on escapes and aborts.
  const std::string written = uavplan::plan::plan_to_json(plan);
  const uavplan::plan::Plan again = uavplan::plan::parse_plan(written, "fuzz/written.json");
  if (!(again == plan) || uavplan::plan::plan_to_json(again) != written) __builtin_trap();
  return 0;
}
