// util/seed — the one seed mixer: splitmix64 (Steele, Lea & Flood 2014). Derived seeds of
// independent streams (one per fine query, one per sweep trial) come from it, so a result depends
// only on (seed, indices), never on the order in which threads or ranks run.
#pragma once

#include <cstdint>

namespace uavplan::util {

inline constexpr std::uint64_t kGoldenGamma = 0x9E3779B97F4A7C15ULL;

/// splitmix64's output function of state x + γ: a bijection with full avalanche.
constexpr std::uint64_t splitmix64(std::uint64_t x) {
  x += kGoldenGamma;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

/// A seed for item (a, b) of a run seeded `seed`: one splitmix64 step from a state that moves by
/// γ per a and by another odd constant per b.
constexpr std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t a, std::uint64_t b) {
  return splitmix64(seed + kGoldenGamma * a + 0xBF58476D1CE4E5B9ULL * (b + 7));
}

}  // namespace uavplan::util
