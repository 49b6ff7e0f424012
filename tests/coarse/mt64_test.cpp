// coarse/detail/mt64: the learner's batched engine and its two mappings against the standard
// library they replace — the same numbers, draw for draw.
#include "coarse/detail/mt64.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

namespace uavplan::coarse::detail {
namespace {

TEST(Mt64, StandardsCheckValue) {
  // [rand.predef]: the 10 000th output of a default-constructed std::mt19937_64.
  Mt64 mt(5489);
  std::uint64_t x = 0;
  for (int i = 0; i < 10000; ++i) x = mt();
  EXPECT_EQ(x, 9981545732273789042ull);
}

TEST(Mt64, SameStreamAsStdMt19937_64) {
  for (std::uint64_t seed : {0ull, 1ull, 2ull, 12345ull, 0xffffffffffffffffull}) {
    std::mt19937_64 ref(seed);
    Mt64 mt(seed);
    for (int i = 0; i < 100000; ++i) ASSERT_EQ(mt(), ref()) << "seed " << seed << " draw " << i;
  }
}

TEST(Mt64, UnitOfIsLibstdcxxUniformReal) {
#if !defined(__GLIBCXX__)
  GTEST_SKIP() << "the mappings are libstdc++'s (the learner uses them only with it)";
#endif
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::mt19937_64 ref(7);
  Mt64 mt(7);
  for (int i = 0; i < 1000000; ++i) ASSERT_EQ(unit_of(mt()), unit(ref)) << i;
  // The words where rounding matters: a constant engine returns them to the distribution.
  struct Fixed {
    using result_type = std::uint64_t;
    static constexpr result_type min() { return 0; }
    static constexpr result_type max() { return std::numeric_limits<result_type>::max(); }
    result_type x;
    result_type operator()() { return x; }
  };
  for (std::uint64_t x : {0ull, 1ull, 2047ull, 2048ull, 2049ull, 3072ull, (1ull << 53) - 1,
                          1ull << 53, (1ull << 53) + 1, (1ull << 63) - 1, 1ull << 63,
                          (1ull << 63) + 1024, (1ull << 63) + 1025, 0xfffffffffffff7ffull,
                          0xfffffffffffffbffull, 0xfffffffffffffc00ull, 0xffffffffffffffffull}) {
    Fixed f{x};
    EXPECT_EQ(unit_of(x), unit(f)) << x;
  }
  EXPECT_LT(unit_of(0xffffffffffffffffull), 1.0);
}

TEST(Mt64, LastWordBelowIsTheEpsilonTest) {
  std::mt19937_64 g(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 2000; ++i) {
    // ε from the learner's schedules and arbitrary ones, down to tiny values, and 1.
    const double eps = i == 0     ? 1.0
                       : i == 1   ? 0x1p-60
                       : i == 2   ? 0x1.fffffffffffffp-1
                       : i < 1000 ? 0.9 / (1.0 + 0.01 * static_cast<double>(i / 100 + 1))
                                  : unit(g) * (i % 2 == 0 ? 1.0 : 1e-6);
    if (eps <= 0.0) continue;
    const std::uint64_t last = last_word_below(eps);
    ASSERT_LT(unit_of(last), eps) << eps;
    if (last != ~std::uint64_t{0}) {
      ASSERT_GE(unit_of(last + 1), eps) << eps;
    }
    for (int k = 0; k < 200; ++k) {
      const std::uint64_t x = g();
      ASSERT_EQ(unit_of(x) < eps, x <= last) << eps << " " << x;
    }
  }
  EXPECT_EQ(last_word_below(1.0), ~std::uint64_t{0});
}

/// Engine returning given words in turn (then repeating the last).
struct Words {
  using result_type = std::uint64_t;
  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return std::numeric_limits<result_type>::max(); }
  std::vector<result_type> words;
  std::size_t next{0};
  result_type operator()() { return words[std::min(next++, words.size() - 1)]; }
};

TEST(Mt64, BelowIsLibstdcxxUniformInt) {
#if !defined(__GLIBCXX__)
  GTEST_SKIP() << "the mappings are libstdc++'s (the learner uses them only with it)";
#endif
  // Random n from 1 to 16 (what the learner asks for), interleaved with the engine's stream.
  std::mt19937_64 ref(3), pick(4);
  Mt64 mt(3);
  for (int i = 0; i < 1000000; ++i) {
    const int n = 1 + static_cast<int>(pick() % 16);
    ASSERT_EQ(below(mt, n), std::uniform_int_distribution<int>(0, n - 1)(ref)) << i << " n " << n;
  }
  EXPECT_EQ(mt(), ref());  // both consumed the same number of words
  // Rejections (probability < n / 2^64, so never seen above): 2^64 mod 3 = 1 rejects x = 0,
  // 2^64 mod 6 = 4 rejects x = 0 too; both must draw the same extra words.
  struct Case {
    int n;
    std::vector<std::uint64_t> words;
    std::size_t drawn;  // words libstdc++ takes
  };
  for (const Case& c : {Case{3, {0, 5}, 2}, Case{6, {0, 0, 0xfedcba9876543210ull}, 3},
                        Case{16, {0, 1}, 1}, Case{1, {0, 9}, 1}}) {
    Words a{c.words}, b{c.words};
    EXPECT_EQ(below(a, c.n), std::uniform_int_distribution<int>(0, c.n - 1)(b)) << c.n;
    EXPECT_EQ(b.next, c.drawn) << c.n;
    EXPECT_EQ(a.next, c.drawn) << c.n;
  }
}

}  // namespace
}  // namespace uavplan::coarse::detail
