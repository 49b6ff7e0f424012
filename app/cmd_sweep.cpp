// `uavplan sweep`: the paper's Fig. 4 experiment on the mission's grid (start, destination,
// no-fly cells, battery per move), n extra random power stations per point.
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <mutex>
#include <sstream>

#include "app/commands.hpp"
#include "app/plan_commands.hpp"
#include "coarse/sweep.hpp"
#include "mission/mission_io.hpp"
#include "planner/coarse_adapter.hpp"
#include "render/render.hpp"
#include "util/atomic_write.hpp"

namespace uavplan::app {
namespace {

std::pair<int, int> parse_range(const std::string& s) {
  const auto colon = s.find(':');
  int lo = -1, hi = -1;
  const auto ok = [](std::string_view v, int& x) {
    const auto r = std::from_chars(v.data(), v.data() + v.size(), x);
    return r.ec == std::errc{} && r.ptr == v.data() + v.size();
  };
  const std::string_view sv(s);
  if (colon == std::string::npos || !ok(sv.substr(0, colon), lo) || !ok(sv.substr(colon + 1), hi) ||
      lo < 0 || hi < lo) {
    throw mission::InputError("--ps", "",
                              "expected MIN:MAX with 0 <= MIN <= MAX, got \"" + s + "\"");
  }
  return {lo, hi};
}

}  // namespace

int cmd_sweep(const SweepCliOptions& o, std::ostream& out, std::ostream& err) {
  const mission::Mission m = mission::read_mission(o.mission);
  const auto [lo, hi] = parse_range(o.ps_range);
  if (o.trials < 1 || o.trials > 1000000) {
    throw mission::InputError("--trials", "", "expected an integer in [1, 1000000]");
  }
  const coarse::MacroMap base = planner::coarse_only_map(m);
  const int free_cells = base.num_cells() - base.count(coarse::CellKind::no_fly) - 2;
  if (hi > free_cells) {
    throw mission::InputError("--ps", "",
                              "at most " + std::to_string(free_cells) +
                                  " extra power stations fit on this grid, got " +
                                  std::to_string(hi));
  }
  std::filesystem::create_directories(o.output_dir);
  coarse::SweepParams sp;
  sp.ps_min = lo;
  sp.ps_max = hi;
  sp.trials = o.trials;
  sp.seed = o.seed.value_or(m.seed);
  sp.threads = o.threads;
  sp.run_energy = true;
  sp.run_paper = o.paper;
  sp.paper = planner::coarse_params(m, mission::CoarseMethod::paper, sp.seed).paper;
  std::mutex mu;
  int last_pct = -1;
  const auto progress = [&](std::int64_t done, std::int64_t total) {
    if (o.quiet) return;
    const int pct = static_cast<int>(100 * done / std::max<std::int64_t>(total, 1));
    std::lock_guard lock(mu);
    if (pct == last_pct) return;
    last_pct = pct;
    const int bar = pct / 4;
    err << "\rsweep [" << std::string(static_cast<std::size_t>(bar), '#')
        << std::string(static_cast<std::size_t>(25 - bar), ' ') << "] " << done << '/' << total
        << " trials" << (done == total ? "\n" : "") << std::flush;
  };
  const std::vector<coarse::SweepRow> rows = coarse::run_sweep(base, sp, progress);

  std::ostringstream csv;
  coarse::write_sweep_csv(csv, rows);
  const std::filesystem::path csv_path = o.output_dir / "sweep.csv";
  util::write_file_atomic(csv_path, csv.str());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<render::SweepPoint> points;
  for (const auto& r : rows) {
    render::SweepPoint p;
    p.extra_ps = r.extra_ps;
    p.exact = r.exact_feasible.value;
    p.exact_lo = r.exact_feasible.lo;
    p.exact_hi = r.exact_feasible.hi;
    const bool e = r.energy_success.trials > 0, q = r.paper_success.trials > 0;
    p.energy = e ? r.energy_success.value : nan;
    p.energy_lo = e ? r.energy_success.lo : nan;
    p.energy_hi = e ? r.energy_success.hi : nan;
    p.paper = q ? r.paper_success.value : nan;
    p.paper_lo = q ? r.paper_success.lo : nan;
    p.paper_hi = q ? r.paper_success.hi : nan;
    p.reachable_fraction = r.mean_reachable_fraction;
    p.all_reachable = r.all_reachable.value;
    points.push_back(p);
  }
  render::render_sweep(points, render::FigureOptions{}, o.output_dir / "sweep.png");
  out << csv.str();
  if (!o.quiet) {
    err << "uavplan: wrote " << csv_path.string() << " and "
        << (o.output_dir / "sweep.png").string() << '\n';
  }
  return kExitOk;
}

}  // namespace uavplan::app
