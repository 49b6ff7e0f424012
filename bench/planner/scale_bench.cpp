// Claim (README "Cost model", issue 12 §4): with the lazy fine level the plan's cost follows the
// route, not the area. Plans scale missions (bench/planner/scale_mission.hpp) of N × N cells for
// each N, lazily (--policy route) and — where affordable — eagerly (every cell's fine level up
// front: the planner before the lazy level, same coarse method), each run in a child process so
// that its peak memory (getrusage ru_maxrss of the child) is its own. Prints a table and writes
// a CSV row per run; medians over --runs runs.
//
// Usage: bench_scale [--sizes 20,50,100,200,500,1000] [--eager-max 100] [--runs 3]
//                    [--runs-max-n 100] [--seed 1] [--tx-dbm 23] [--coarse exact]
//                    [--verify-max 1000] [--csv FILE] [--today-max 100]
//  --runs applies to N ≤ runs-max-n (larger N: one run). --today-max: also time "today's"
//  default (eager, energy learner, full policy) up to that N.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "bench/planner/scale_mission.hpp"
#include "mission/mission_io.hpp"
#include "plan/verify.hpp"
#include "planner/planner.hpp"

using namespace uavplan;

namespace {

struct Result {
  int n{0};
  std::string mode;  // lazy | eager | today
  int feasible{0};
  int moves{0};
  long long cells_built{0};
  long long cells_rebuilt{0};
  double read_s{0}, plan_s{0}, verify_s{-1};
  int verify_ok{-1};
  double cache_peak_mib{0};
  double peak_rss_mib{0};
  int stations{0};
};

// Runs one configuration in a child process; the child writes its numbers to a pipe.
Result run_child(const bench::ScaleSpec& spec, const std::string& mode, bool verify) {
  int fd[2];
  if (pipe(fd) != 0) std::perror("pipe");
  const pid_t pid = fork();
  if (pid == 0) {
    close(fd[0]);
    Result r;
    r.n = spec.n;
    r.mode = mode;
    const auto t0 = std::chrono::steady_clock::now();
    bench::ScaleSpec s = spec;
    if (mode == "today") s.coarse_method = "energy";
    const mission::Mission m = mission::parse_mission(bench::scale_mission_json(s), "scale.json");
    const auto t1 = std::chrono::steady_clock::now();
    r.read_s = std::chrono::duration<double>(t1 - t0).count();
    r.stations = static_cast<int>(m.base_stations.size());
    planner::PlannerOptions o = planner::options_from_mission(m);
    o.threads = 2;
    if (mode == "lazy") o.policy = planner::PolicyScope::route;
    if (mode == "eager") {
      o.policy = planner::PolicyScope::route;  // same coarse search, every cell built up front
      o.eager = true;
    }
    if (mode == "today") o.policy = planner::PolicyScope::full;
    const planner::PlannerResult res = planner::plan_mission(m, o);
    const auto t2 = std::chrono::steady_clock::now();
    r.plan_s = std::chrono::duration<double>(t2 - t1).count();
    r.feasible = res.plan.feasible ? 1 : 0;
    r.moves = res.plan.summary.coarse_steps;
    r.cells_built = res.stats.lazy.used ? res.stats.lazy.cells_built
                                        : static_cast<long long>(m.grid.macro_count());
    r.cells_rebuilt = res.stats.lazy.cells_rebuilt;
    r.cache_peak_mib = static_cast<double>(res.stats.lazy.cache_peak_bytes) / (1024.0 * 1024.0);
    if (!res.plan.feasible)
      std::fprintf(stderr, "N=%d %s: %s\n", spec.n, mode.c_str(), res.plan.reason.c_str());
    if (verify && res.plan.feasible) {
      const plan::VerifyReport rep = plan::verify_plan(m, res.plan);
      r.verify_ok = rep.ok() ? 1 : 0;
      r.verify_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t2).count();
    }
    std::ostringstream out;
    out << r.feasible << ' ' << r.moves << ' ' << r.cells_built << ' ' << r.cells_rebuilt << ' '
        << r.read_s << ' ' << r.plan_s << ' ' << r.verify_s << ' ' << r.verify_ok << ' '
        << r.cache_peak_mib << ' ' << r.stations << '\n';
    const std::string text = out.str();
    if (write(fd[1], text.data(), text.size()) < 0) std::perror("write");
    close(fd[1]);
    _exit(0);
  }
  close(fd[1]);
  std::string text;
  char buf[256];
  for (ssize_t k; (k = read(fd[0], buf, sizeof buf)) > 0;) text.append(buf, static_cast<size_t>(k));
  close(fd[0]);
  int status = 0;
  rusage ru{};
  wait4(pid, &status, 0, &ru);
  Result r;
  r.n = spec.n;
  r.mode = mode;
  std::istringstream in(text);
  in >> r.feasible >> r.moves >> r.cells_built >> r.cells_rebuilt >> r.read_s >> r.plan_s >>
      r.verify_s >> r.verify_ok >> r.cache_peak_mib >> r.stations;
  if (!in) {
    std::fprintf(stderr, "N=%d %s: the child failed (status %d)\n", spec.n, mode.c_str(), status);
    r.feasible = -1;
  }
  r.peak_rss_mib = static_cast<double>(ru.ru_maxrss) / 1024.0;
  return r;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

std::vector<int> parse_sizes(const std::string& s) {
  std::vector<int> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');) out.push_back(std::stoi(item));
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> sizes{20, 50, 100, 200, 500, 1000};
  int eager_max = 100, today_max = 100, runs = 3, runs_max_n = 100, verify_max = 1000;
  bench::ScaleSpec base;
  base.tx_power_dbm = 23.0;
  std::string csv_path;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto next = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
    if (a == "--sizes")
      sizes = parse_sizes(next());
    else if (a == "--eager-max")
      eager_max = std::stoi(next());
    else if (a == "--today-max")
      today_max = std::stoi(next());
    else if (a == "--runs")
      runs = std::stoi(next());
    else if (a == "--runs-max-n")
      runs_max_n = std::stoi(next());
    else if (a == "--verify-max")
      verify_max = std::stoi(next());
    else if (a == "--seed")
      base.seed = std::stoull(next());
    else if (a == "--tx-dbm")
      base.tx_power_dbm = std::stod(next());
    else if (a == "--coarse")
      base.coarse_method = next();
    else if (a == "--csv")
      csv_path = next();
    else {
      std::fprintf(stderr, "bench_scale: unknown argument %s (see the header comment)\n",
                   a.c_str());
      return 2;
    }
  }
  std::ofstream csv;
  if (!csv_path.empty()) {
    csv.open(csv_path);
    csv << "n,cells,stations,mode,run,feasible,route_moves,cells_built,cells_rebuilt,read_s,plan_s,"
           "ms_per_route_move,peak_rss_mib,cache_peak_mib,verify_ok,verify_s\n";
  }
  std::printf(
      "scale missions: seed %llu, %.0f dBm stations every %.0f m, coarse %s, %d run(s) up "
      "to N = %d\n",
      static_cast<unsigned long long>(base.seed), base.tx_power_dbm, base.lattice_m,
      base.coarse_method.c_str(), runs, runs_max_n);
  std::printf("%6s %8s %7s %-6s %4s %6s %9s %9s %10s %9s %9s %s\n", "N", "cells", "stations",
              "mode", "ok", "moves", "built", "plan_s", "ms/move", "peak_MiB", "cache_MiB",
              "verify");
  for (int n : sizes) {
    bench::ScaleSpec s = base;
    s.n = n;
    std::vector<std::string> modes{"lazy"};
    if (n <= eager_max) modes.push_back("eager");
    if (n <= today_max) modes.push_back("today");
    const int k = n <= runs_max_n ? runs : 1;
    // Interleaved runs (lazy, eager, today, lazy, ...): the machine's load hits all alike.
    std::map<std::string, std::vector<Result>> by_mode;
    for (int run = 0; run < k; ++run) {
      for (const std::string& mode : modes) {
        const bool verify = run == 0 && mode == "lazy" && n <= verify_max;
        const Result r = run_child(s, mode, verify);
        by_mode[mode].push_back(r);
        if (csv) {
          csv << n << ',' << static_cast<long long>(n) * n << ',' << r.stations << ',' << mode
              << ',' << run << ',' << r.feasible << ',' << r.moves << ',' << r.cells_built << ','
              << r.cells_rebuilt << ',' << r.read_s << ',' << r.plan_s << ','
              << (r.moves > 0 ? 1000.0 * r.plan_s / r.moves : 0.0) << ',' << r.peak_rss_mib << ','
              << r.cache_peak_mib << ',' << r.verify_ok << ',' << r.verify_s << '\n';
          csv.flush();
        }
      }
    }
    for (const std::string& mode : modes) {
      const std::vector<Result>& rs = by_mode[mode];
      std::vector<double> plan_s, rss;
      for (const Result& r : rs) {
        plan_s.push_back(r.plan_s);
        rss.push_back(r.peak_rss_mib);
      }
      const Result& r0 = rs.front();
      const double p = median(plan_s);
      char verify[64] = "-";
      if (r0.verify_ok >= 0)
        std::snprintf(verify, sizeof verify, "%s %.1f s", r0.verify_ok ? "OK" : "FAIL",
                      r0.verify_s);
      std::printf("%6d %8lld %7d %-6s %4d %6d %9lld %9.2f %10.2f %9.1f %9.1f %s\n", n,
                  static_cast<long long>(n) * n, r0.stations, mode.c_str(), r0.feasible, r0.moves,
                  r0.cells_built, p, r0.moves > 0 ? 1000.0 * p / r0.moves : 0.0, median(rss),
                  r0.cache_peak_mib, verify);
      std::fflush(stdout);
    }
  }
  return 0;
}
