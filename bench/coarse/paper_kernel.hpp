// The reference for bench_coarse_paper: Algorithm 1 with the paper method's default readings as
// a minimal flat-array kernel, written straight from the MacroMap without the Model interface —
// what the learner's inner loop costs at least on this machine. Not part of any library.
//
// Same rules as coarse::plan_paper with PaperParams{} (paper Algorithm 1, §IV; docs/coarse.md):
// rewards of the entered cell (PS +1, regular −0.1, destination +1000, no-fly −30), a move off
// the grid stays and pays the current cell's reward, Q(s, a) starts at the reward of the cell a
// leads to (terminal ≡ 0), a = argmax Q[start] with lowest-index ties, ε = 0.9/t with the
// gridworld t = 1 + 0.01·(1 + ⌊episode/100⌋), keep a with probability 1 − ε else uniform over
// U D L R, a2 = argmax Q[s1] taken before the update, α = 0.1/(0.995 + 0.005·n(s, a)), γ = 0.9,
// episodes end at the destination or after 10 000 moves. Differences on purpose: a xorshift64
// generator instead of the learner's seeded std::mt19937_64 (so the numbers differ, the learned
// policy should not), and no per-episode deltas, counters or result bookkeeping.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "coarse/detail/mt64.hpp"
#include "coarse/macro_map.hpp"

namespace uavplan::coarse::bench {

/// Marsaglia's xorshift64 (13, 7, 17): three shifts and xors per number.
struct XorShift64 {
  explicit XorShift64(std::uint64_t seed) : x(seed == 0 ? 0x9E3779B97F4A7C15ull : seed) {}
  std::uint64_t x;
  std::uint64_t next() {
    x ^= x << 13;
    x ^= x >> 7;
    x ^= x << 17;
    return x;
  }
  bool below(double eps) { return static_cast<double>(next() >> 11) * 0x1.0p-53 < eps; }
  int action4() { return static_cast<int>(next() >> 62); }  ///< 0 … 3
};

/// The learner's generator instead (std::mt19937_64's stream, batched, coarse/detail/mt64.hpp,
/// with the learner's integer ε test): how much of the gap the random numbers are.
struct LearnerRng {
  explicit LearnerRng(std::uint64_t seed) : mt(seed) {}
  detail::Mt64 mt;
  double eps{-1.0};
  std::uint64_t last{0};
  bool below(double e) {
    if (e != eps) last = detail::last_word_below(eps = e);
    return mt() <= last;
  }
  int action4() { return detail::below(mt, 4); }
};

struct KernelResult {
  std::vector<double> q;  ///< row-major [cell·4 + move]
  std::int64_t updates{0};
};

/// Algorithm 1 on `map` (paper method defaults), `episodes` episodes.
template <class Rng = XorShift64>
KernelResult paper_kernel(const MacroMap& map, std::int64_t episodes, std::uint64_t seed) {
  constexpr int A = kNumMoves;
  constexpr double kGamma = 0.9, kAlpha = 0.1, kEpsilon = 0.9;
  constexpr std::int64_t kCap = 10000;
  const int S = map.num_cells();
  const auto reward = [&](Cell c) {
    switch (map.kind(c)) {
      case CellKind::regular:
        return -0.1;
      case CellKind::power_station:
        return 1.0;
      case CellKind::no_fly:
        return -30.0;
      case CellKind::destination:
        return 1000.0;
    }
    return 0.0;
  };
  const int goal = map.index(map.destination());
  const int start = map.index(map.start());
  // Transitions and the initial Q as flat arrays [s·4 + a].
  std::vector<int> next(static_cast<std::size_t>(S) * A);
  std::vector<double> r(next.size());
  KernelResult res;
  res.q.assign(next.size(), 0.0);
  for (int s = 0; s < S; ++s) {
    const Cell c = map.cell(s);
    for (int a = 0; a < A; ++a) {
      const auto m = static_cast<Move>(a);
      const std::size_t sa = static_cast<std::size_t>(s) * A + a;
      const bool in = map.open(c, m);
      next[sa] = in ? map.index(neighbour(c, m)) : s;
      r[sa] = in ? reward(neighbour(c, m)) : reward(c);
      if (s != goal) res.q[sa] = r[sa];
    }
  }
  std::vector<std::uint32_t> n(next.size(), 0);
  double* const q = res.q.data();
  const auto argmax = [q](int s, double& best) {
    const double* row = q + static_cast<std::size_t>(s) * A;
    int arg = 0;
    best = row[0];
    for (int a = 1; a < A; ++a) {
      if (row[a] > best) {
        best = row[a];
        arg = a;
      }
    }
    return arg;
  };
  Rng rng(seed);
  std::int64_t updates = 0;
  for (std::int64_t episode = 0; episode < episodes; ++episode) {
    const double eps = kEpsilon / (1.0 + 0.01 * static_cast<double>(episode / 100 + 1));
    int s = start;
    double unused;
    int a = argmax(s, unused);
    for (std::int64_t step = 0; s != goal && step < kCap; ++step) {
      if (rng.below(eps)) a = rng.action4();
      const std::size_t sa = static_cast<std::size_t>(s) * A + a;
      const int s1 = next[sa];
      const double alpha = kAlpha / (0.995 + 0.005 * static_cast<double>(n[sa]++));
      double max_q1;
      const int a2 = argmax(s1, max_q1);  // Q[goal] ≡ 0: no bootstrap from the destination
      q[sa] += alpha * (r[sa] + kGamma * max_q1 - q[sa]);
      s = s1;
      a = a2;
      ++updates;
    }
  }
  res.updates = updates;
  return res;
}

/// Greedy rollout of the kernel's Q from the start (lowest-index ties): the visited cells, up to
/// the destination, a repeated cell or 4·cells moves.
inline std::vector<Cell> kernel_route(const MacroMap& map, const KernelResult& k) {
  std::vector<Cell> cells{map.start()};
  std::vector<std::uint8_t> seen(static_cast<std::size_t>(map.num_cells()), 0);
  int s = map.index(map.start());
  seen[static_cast<std::size_t>(s)] = 1;
  for (int i = 0; i < 4 * map.num_cells() && map.cell(s) != map.destination(); ++i) {
    const double* row = &k.q[static_cast<std::size_t>(s) * kNumMoves];
    int a = 0;
    for (int b = 1; b < kNumMoves; ++b)
      if (row[b] > row[a]) a = b;
    const Cell c1 = neighbour(map.cell(s), static_cast<Move>(a));
    if (!map.open(map.cell(s), static_cast<Move>(a))) break;  // bumps the edge for ever
    s = map.index(c1);
    if (seen[static_cast<std::size_t>(s)] != 0) break;
    seen[static_cast<std::size_t>(s)] = 1;
    cells.push_back(c1);
  }
  return cells;
}

/// The kernel's Fig. 2 letters in the learner's format ('*' destination, 'X' no-fly).
inline std::vector<std::string> kernel_policy(const MacroMap& map, const KernelResult& k) {
  std::vector<std::string> rows;
  for (int r = 0; r < map.rows(); ++r) {
    std::string row;
    for (int c = 0; c < map.cols(); ++c) {
      const Cell cell{r, c};
      const double* q = &k.q[static_cast<std::size_t>(map.index(cell)) * kNumMoves];
      int a = 0;
      for (int b = 1; b < kNumMoves; ++b)
        if (q[b] > q[a]) a = b;
      row += cell == map.destination() ? '*'
             : map.is_no_fly(cell)     ? 'X'
                                       : to_letter(static_cast<Move>(a));
    }
    rows.push_back(row);
  }
  return rows;
}

}  // namespace uavplan::coarse::bench
