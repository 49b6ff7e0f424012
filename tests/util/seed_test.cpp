#include "util/seed.hpp"

#include <gtest/gtest.h>

namespace uavplan::util {
namespace {

// splitmix64's reference outputs (Vigna's splitmix64.c): the first three outputs from state 0
// are the output function at γ, 2γ, 3γ, i.e. splitmix64(0), splitmix64(γ), splitmix64(2γ).
TEST(Seed, Splitmix64MatchesTheReferenceSequence) {
  EXPECT_EQ(splitmix64(0), 0xE220A8397B1DCDAFULL);
  EXPECT_EQ(splitmix64(kGoldenGamma), 0x6E789E6AA1B965F4ULL);
  EXPECT_EQ(splitmix64(2 * kGoldenGamma), 0x06C45D188009454FULL);
}

// The planner's per-query seeds before the mixer moved here: z = seed + γ(a+1) + C(b+7), then
// the output function. mix_seed must give the same values (plans stay byte-identical).
TEST(Seed, MixSeedEqualsThePlannersFormerFormula) {
  const auto former = [](std::uint64_t seed, std::uint64_t a, std::uint64_t b) {
    std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (a + 1) + 0xBF58476D1CE4E5B9ULL * (b + 7);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  };
  for (std::uint64_t seed : {0ULL, 1ULL, 12345ULL, ~0ULL}) {
    for (std::uint64_t a = 0; a < 5; ++a) {
      for (std::uint64_t b = 0; b < 5; ++b) EXPECT_EQ(mix_seed(seed, a, b), former(seed, a, b));
    }
  }
  EXPECT_NE(mix_seed(1, 0, 1), mix_seed(1, 1, 0));
}

}  // namespace
}  // namespace uavplan::util
