// Claim (README "Cost model"): the lazy search's cells built per route move grew with N because
// the battery-free heuristic lets it clear every route whose battery-free time is below the
// optimum, and the optimum's detours to power stations grow with the route; the battery-aware
// heuristic (coarse::battery_time_to_destination_s) closes that gap. On the bounds map of each
// scale mission (no voxel map is built: the bounds are taken as the true costs) it prints the
// optimum T, both heuristics at the start (and their gap to T), the time to compute each, and
// what the lazy search touches with each: moves evaluated and distinct cells they leave from.
//
// With --eager-max N it also builds, for sizes ≤ N, every cell's fine level (the eager map) and
// checks that the lazy search on the TRUE costs (cells built on demand) finds the eager optimum's
// time with either heuristic, printing both times and the cells each built.
//
// Usage: bench_lazy_heuristic [--sizes 20,50,100,200,500] [--seed 1] [--tx-dbm 23]
//                             [--eager-max 0]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "bench/planner/scale_mission.hpp"
#include "coarse/exact.hpp"
#include "coarse/lazy_exact.hpp"
#include "coarse/mdp.hpp"
#include "fine/free_space.hpp"
#include "fine/voxel_map.hpp"
#include "mission/mission_io.hpp"
#include "planner/coarse_adapter.hpp"
#include "planner/lazy_world.hpp"
#include "planner/macro_costs.hpp"

using namespace uavplan;

namespace {

// The bounds are the truth: evaluating a move only records that it was needed.
class CountingMoves final : public coarse::LazyMoves {
 public:
  explicit CountingMoves(int cells) : done_(static_cast<std::size_t>(cells) * coarse::kNumMoves) {}
  bool evaluated(coarse::Cell, coarse::Move) const override { return false; }
  void evaluate(coarse::MacroMap& map, coarse::Cell from, coarse::Move m) override {
    done_[static_cast<std::size_t>(map.index(from)) * coarse::kNumMoves +
          static_cast<std::size_t>(m)] = 1;
  }
  int cells_touched() const {
    int n = 0;
    for (std::size_t i = 0; i < done_.size(); i += coarse::kNumMoves) {
      bool any = false;
      for (int k = 0; k < coarse::kNumMoves; ++k)
        any = any || done_[i + static_cast<std::size_t>(k)];
      n += any ? 1 : 0;
    }
    return n;
  }

 private:
  std::vector<std::uint8_t> done_;
};

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> sizes{20, 50, 100, 200, 500};
  int eager_max = 0;
  bench::ScaleSpec base;
  base.tx_power_dbm = 23.0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto next = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
    if (a == "--sizes") {
      sizes.clear();
      std::string s = next();
      for (std::size_t p = 0; p < s.size();) {
        const std::size_t q = s.find(',', p);
        sizes.push_back(std::stoi(s.substr(p, q - p)));
        p = q == std::string::npos ? s.size() : q + 1;
      }
    } else if (a == "--seed") {
      base.seed = std::stoull(next());
    } else if (a == "--eager-max") {
      eager_max = std::stoi(next());
    } else if (a == "--tx-dbm") {
      base.tx_power_dbm = std::stod(next());
    } else {
      std::fprintf(stderr, "bench_lazy_heuristic: unknown argument %s (see the header comment)\n",
                   a.c_str());
      return 2;
    }
  }
  std::printf("bounds maps of the scale missions (seed %llu), bounds taken as true costs\n",
              static_cast<unsigned long long>(base.seed));
  std::printf("%5s %5s %9s | %9s %7s %6s %7s %7s | %9s %7s %6s %7s %7s\n", "N", "moves", "T_s",
              "hfree_s", "gap_s", "h_ms", "evals", "cells", "hbatt_s", "gap_s", "h_ms", "evals",
              "cells");
  for (int n : sizes) {
    bench::ScaleSpec spec = base;
    spec.n = n;
    const mission::Mission m =
        mission::parse_mission(bench::scale_mission_json(spec), "scale.json");
    const fine::FreeSpace space(m, fine::make_world(m), fine::make_coverage(m));
    planner::LazyFineWorld world(m, space, false, 16);
    planner::LazyMacroCosts costs(world, m);
    const coarse::MacroMap bounds = costs.bounds_map(2);
    const coarse::StartState from{planner::to_coarse(m.start), 1.0};
    const int s = bounds.index(from.cell);
    auto t0 = std::chrono::steady_clock::now();
    const std::vector<double> hf = coarse::time_to_destination_s(bounds);
    const double hf_ms = since(t0) * 1e3;
    t0 = std::chrono::steady_clock::now();
    const std::vector<double> hb = coarse::battery_time_to_destination_s(bounds);
    const double hb_ms = since(t0) * 1e3;
    struct Run {
      coarse::Route route;
      coarse::LazyExactStats st;
      int cells{0};
    };
    const auto run = [&](const std::vector<double>& h) {
      coarse::MacroMap map = bounds;
      CountingMoves moves(map.num_cells());
      Run r;
      r.route = coarse::solve_exact_lazy(map, moves, h, from, &r.st);
      r.cells = moves.cells_touched();
      return r;
    };
    const Run rf = run(hf), rb = run(hb);
    const double t = rb.route.time_s;
    std::printf("%5d %5d %9.1f | %9.1f %7.1f %6.1f %7lld %7d | %9.1f %7.1f %6.1f %7lld %7d%s\n", n,
                rb.route.moves(), t, hf[static_cast<std::size_t>(s)],
                t - hf[static_cast<std::size_t>(s)], hf_ms,
                static_cast<long long>(rf.st.moves_evaluated), rf.cells,
                hb[static_cast<std::size_t>(s)], t - hb[static_cast<std::size_t>(s)], hb_ms,
                static_cast<long long>(rb.st.moves_evaluated), rb.cells,
                rf.route.time_s == rb.route.time_s ? "" : "  (optima differ!)");
    std::fflush(stdout);
    if (n > eager_max) continue;
    // The true costs: the eager map, against the lazy search building cells on demand.
    planner::FineWorld fw;
    fw.grid = m.grid;
    fw.maps = fine::build_all_voxel_maps(space, 2);
    planner::compute_hub_fields(fw, m, 2);
    const coarse::MacroMap eager = planner::derive_macro_map(fw, m);
    const coarse::Route re = coarse::solve_exact(eager);
    int failures = 0;
    for (int which = 0; which < 2; ++which) {
      planner::LazyFineWorld lw(m, space, false, 1 << 20);
      planner::LazyMacroCosts lc(lw, m);
      coarse::MacroMap b = lc.bounds_map(2);
      const std::vector<double> h =
          which == 0 ? coarse::time_to_destination_s(b) : coarse::battery_time_to_destination_s(b);
      lc.resolve(b, m.start);
      lc.resolve(b, m.destination);
      const coarse::Route rl = coarse::solve_exact_lazy(b, lc, h, from);
      const bool same =
          rl.feasible == re.feasible &&
          std::abs(rl.time_s - re.time_s) <= coarse::kLazyKeyResolutionS * (rl.moves() + 1);
      failures += same ? 0 : 1;
      std::printf(
          "      eager check (%s h): eager optimum %.6f s, lazy %.6f s, %s route, %lld "
          "cells built: %s\n",
          which == 0 ? "battery-free" : "battery-aware", re.time_s, rl.time_s,
          rl.steps == re.steps ? "same" : "another", static_cast<long long>(lw.stats().cells_built),
          same ? "OK" : "MISMATCH");
    }
    if (failures > 0) return 1;
  }
  return 0;
}
