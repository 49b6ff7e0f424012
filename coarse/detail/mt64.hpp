// coarse/detail/mt64 — the Q-learner's random numbers at the cost its inner loop can afford:
// exactly the stream of std::mt19937_64 (so results stay those of the seeded engine), generated
// 312 words at a time in loops the compiler vectorises and tempered there, plus the two mappings
// the learner uses — libstdc++'s std::uniform_real_distribution<double>(0, 1) and
// std::uniform_int_distribution<int>(0, n − 1) on a 64-bit engine — written out without the
// branch GCC emits for an unsigned 64-bit → double conversion (a random sign bit, mispredicted
// every other draw). tests/coarse/mt64_test.cpp checks all three against the standard library.
//
// External documentation: Matsumoto & Nishimura, "Mersenne Twister" (1998) and Nishimura,
// "Tables of 64-bit Mersenne Twisters" (2000) for MT19937-64 ([rand.predef] in the C++ standard:
// the 10 000th output of a default-constructed std::mt19937_64 is 9981545732273789042);
// Lemire, "Fast Random Integer Generation in an Interval" (2019), which libstdc++ uses.
#pragma once

#include <cstdint>

namespace uavplan::coarse::detail {

/// std::mt19937_64, the same numbers for the same seed.
class Mt64 {
 public:
  static constexpr int kN = 312;
  explicit Mt64(std::uint64_t seed) {
    x_[0] = seed;
    for (int i = 1; i < kN; ++i)
      x_[i] = 6364136223846793005ull * (x_[i - 1] ^ (x_[i - 1] >> 62)) + static_cast<unsigned>(i);
  }
  std::uint64_t operator()() {
    if (i_ == kN) [[unlikely]]
      refill();
    return out_[i_++];
  }

 private:
  static constexpr int kM = 156;
  static constexpr std::uint64_t kUpper = ~std::uint64_t{0} << 31, kLower = ~kUpper;
  static constexpr std::uint64_t kA = 0xb5026f5aa96619e9ull;
  static std::uint64_t twist(std::uint64_t y) { return (y >> 1) ^ ((0 - (y & 1u)) & kA); }
  [[gnu::noinline]] void refill() {  // keeps operator() small enough to inline everywhere
    for (int k = 0; k < kN - kM; ++k)
      x_[k] = x_[k + kM] ^ twist((x_[k] & kUpper) | (x_[k + 1] & kLower));
    for (int k = kN - kM; k < kN - 1; ++k)
      x_[k] = x_[k + kM - kN] ^ twist((x_[k] & kUpper) | (x_[k + 1] & kLower));
    x_[kN - 1] = x_[kM - 1] ^ twist((x_[kN - 1] & kUpper) | (x_[0] & kLower));
    for (int k = 0; k < kN; ++k) {
      std::uint64_t z = x_[k];
      z ^= (z >> 29) & 0x5555555555555555ull;
      z ^= (z << 17) & 0x71d67fffeda60000ull;
      z ^= (z << 37) & 0xfff7eee000000000ull;
      z ^= z >> 43;
      out_[k] = z;
    }
    i_ = 0;
  }
  alignas(64) std::uint64_t x_[kN];
  alignas(64) std::uint64_t out_[kN];
  int i_{kN};
};

/// libstdc++'s std::uniform_real_distribution<double>(0, 1) of one 64-bit word
/// (generate_canonical: x / 2^64 rounded to nearest, 1 replaced by the largest double below 1).
/// The two halves convert exactly and their sum rounds once, as the direct conversion does.
inline double unit_of(std::uint64_t x) {
  const double v = static_cast<double>(static_cast<std::int64_t>(x >> 32)) * 0x1p32 +
                   static_cast<double>(static_cast<std::int64_t>(x & 0xffffffffu));
  const double u = v * 0x1p-64;
  return u >= 1.0 ? 0x1.fffffffffffffp-1 : u;
}

/// The largest word x with unit_of(x) < eps, for eps > 0: unit_of is non-decreasing, so
/// unit_of(x) < eps ⇔ x ≤ last_word_below(eps) — the learner's ε test becomes one integer
/// comparison per move (the threshold is found once per ε, by bisection on unit_of itself).
inline std::uint64_t last_word_below(double eps) {
  std::uint64_t lo = 0, hi = ~std::uint64_t{0};  // unit_of(0) = 0 < eps
  if (unit_of(hi) < eps) return hi;
  while (hi - lo > 1) {  // invariant: unit_of(lo) < eps ≤ unit_of(hi)
    const std::uint64_t mid = lo + (hi - lo) / 2;
    (unit_of(mid) < eps ? lo : hi) = mid;
  }
  return lo;
}

/// libstdc++'s std::uniform_int_distribution<int>(0, n − 1)(engine) for a 64-bit engine and
/// n ≥ 1: Lemire's multiply-and-reject, drawing exactly the words it draws.
__extension__ using Uint128 = unsigned __int128;  // what libstdc++ multiplies in (GCC, Clang)

template <class Engine>
int below(Engine& engine, int n) {
  const auto range = static_cast<std::uint64_t>(n);
  Uint128 product = static_cast<Uint128>(engine()) * range;
  auto low = static_cast<std::uint64_t>(product);
  if (low < range) {
    const std::uint64_t threshold = (0 - range) % range;
    while (low < threshold) {
      product = static_cast<Uint128>(engine()) * range;
      low = static_cast<std::uint64_t>(product);
    }
  }
  return static_cast<int>(product >> 64);
}

}  // namespace uavplan::coarse::detail
