// libFuzzer target over the mission reader: any bytes must give a Mission or a
// mission::InputError — never a crash, a hang, a sanitizer report or another exception type
// (which escapes here and aborts, so the fuzzer reports it).
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz/input_error_check.hpp"
#include "mission/mission_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);  // NOLINT: bytes as text
  try {
    const auto m = uavplan::mission::parse_mission(text, "fuzz/input.json");
    // Touch what a consumer would read first, so that a half-built mission would show.
    volatile std::size_t n =
        m.power_stations.size() + m.base_stations.size() + m.grid.macro_count();
    (void)n;
  } catch (const uavplan::mission::InputError& e) {
    // The expected outcome for bad input, if its message keeps the contract.
    if (!uavplan::fuzz::well_formed(e)) __builtin_trap();
  }
  return 0;
}
