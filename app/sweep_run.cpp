// app/sweep_run — setup, progress and outputs shared by every way of running a sweep.
#include "app/sweep_run.hpp"

#include <charconv>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>

#include "app/sha256.hpp"
#include "mission/mission_io.hpp"
#include "planner/coarse_adapter.hpp"
#include "render/render.hpp"
#include "util/atomic_write.hpp"
#include "util/input_error.hpp"

namespace uavplan::app {
namespace {

using util::InputError;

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
    throw InputError("--ps", "", "expected MIN:MAX with 0 <= MIN <= MAX, got \"" + s + "\"");
  }
  return {lo, hi};
}

/// The mission's bytes as read_mission saw them (it has just read the same file).
std::string mission_bytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  if (!in) throw InputError(file.string(), "", "cannot read the file");
  return s.str();
}

}  // namespace

SweepSetup prepare_sweep(const SweepCliOptions& o) {
  const mission::Mission m = mission::read_mission(o.mission);
  const auto [lo, hi] = parse_range(o.ps_range);
  if (o.trials < 1 || o.trials > 1000000) {
    throw InputError("--trials", "", "expected an integer in [1, 1000000]");
  }
  std::optional<Shard> shard;
  if (!o.shard.empty()) shard = parse_shard(o.shard);
  SweepSetup s{planner::coarse_only_map(m), {}, {}, shard, {}, o.output_dir};
  const int free_cells = s.base.num_cells() - s.base.count(coarse::CellKind::no_fly) - 2;
  if (hi > free_cells) {
    throw InputError("--ps", "",
                     "at most " + std::to_string(free_cells) +
                         " extra power stations fit on this grid, got " + std::to_string(hi));
  }
  coarse::SweepParams& sp = s.params;
  sp.ps_min = lo;
  sp.ps_max = hi;
  sp.trials = o.trials;
  sp.seed = o.seed.value_or(m.seed);
  sp.threads = o.threads;
  sp.run_energy = true;
  sp.run_paper = o.paper;
  sp.paper = planner::coarse_params(m, mission::CoarseMethod::paper, sp.seed).paper;
  coarse::check_sweep(s.base, sp);

  SweepIdentity& id = s.identity;
  id.mission_sha256 = sha256_hex(mission_bytes(o.mission));
  id.ps_min = sp.ps_min;
  id.ps_max = sp.ps_max;
  id.trials = sp.trials;
  id.seed = sp.seed;
  id.paper = sp.run_paper;
  id.energy = sp.run_energy;
  id.shards = shard ? shard->count : 1;
  s.jobs = shard_jobs(coarse::sweep_job_count(sp), shard.value_or(Shard{}));
  return s;
}

coarse::SweepProgress progress_bar(std::ostream& err, bool quiet, const std::string& label) {
  if (quiet) return {};
  auto last_pct = std::make_shared<int>(-1);
  return [&err, label, last_pct](std::int64_t done, std::int64_t total) {
    const int pct = static_cast<int>(100 * done / std::max<std::int64_t>(total, 1));
    if (pct == *last_pct) return;
    *last_pct = pct;
    const int bar = pct / 4;
    err << "\rsweep" << (label.empty() ? "" : " ") << label << " ["
        << std::string(static_cast<std::size_t>(bar), '#')
        << std::string(static_cast<std::size_t>(25 - bar), ' ') << "] " << done << '/' << total
        << " trials" << (done == total ? "\n" : "") << std::flush;
  };
}

void write_sweep_result(const coarse::SweepParams& params,
                        std::vector<coarse::TrialOutcome> outcomes,
                        const std::filesystem::path& output_dir, std::ostream& out,
                        std::ostream& err, bool quiet) {
  const std::vector<coarse::SweepRow> rows = coarse::aggregate_sweep(params, std::move(outcomes));
  std::filesystem::create_directories(output_dir);
  std::ostringstream csv;
  coarse::write_sweep_csv(csv, rows);
  const std::filesystem::path csv_path = output_dir / "sweep.csv";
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
  render::render_sweep(points, render::FigureOptions{}, output_dir / "sweep.png");
  out << csv.str();
  if (!quiet) {
    err << "uavplan: wrote " << csv_path.string() << " and " << (output_dir / "sweep.png").string()
        << '\n';
  }
}

void write_sweep_output(const SweepSetup& setup, std::vector<coarse::TrialOutcome> outcomes,
                        std::ostream& out, std::ostream& err, bool quiet) {
  if (!setup.shard) {
    write_sweep_result(setup.params, std::move(outcomes), setup.output_dir, out, err, quiet);
    return;
  }
  std::filesystem::create_directories(setup.output_dir);
  std::ostringstream csv;
  write_part_csv(csv, setup.identity, *setup.shard, outcomes);
  const std::filesystem::path file = setup.output_dir / part_file_name(*setup.shard);
  util::write_file_atomic(file, csv.str());
  if (!quiet) {
    err << "uavplan: wrote " << file.string() << " (" << outcomes.size() << " trials; merge the "
        << setup.shard->count << " parts with 'uavplan merge')\n";
  }
}

}  // namespace uavplan::app
