// `uavplan validate MISSION.json`: the strict read (mission::read_mission) plus a short summary a
// user can check against what they meant: grid and area, stations, battery range in macro moves
// (SPEC --coarse-only accounting) and radio coverage per altitude (paper eq. 1 and the SNR test).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "channel/channel.hpp"
#include "geometry/grid.hpp"
#include "mission/mission_io.hpp"
#include "mission/station_file.hpp"
#include "mission/uav_model.hpp"
#include "util/json_reader.hpp"

namespace uavplan::app {
namespace {

std::string num(double v, int decimals) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(decimals) << v;
  return s.str();
}

/// Shortest round-trip-ish text for a parameter ("13.3333", "800", "2e+09" → "2000000000").
std::string val(double v) {
  std::ostringstream s;
  s << std::setprecision(6) << v;
  return s.str();
}

std::string radius_text(const std::optional<double>& lo, const std::optional<double>& hi, int count,
                        int out_of_reach) {
  if (count == 0) return "-";
  std::string s;
  if (!lo) {
    s = "none";
  } else if (std::abs(*hi - *lo) < 0.5) {
    s = num(*lo, 0) + " m";
  } else {
    s = num(*lo, 0) + "-" + num(*hi, 0) + " m";
  }
  if (out_of_reach > 0 && lo) s += " (" + std::to_string(out_of_reach) + " none)";
  return s;
}

void widen(std::optional<double>& lo, std::optional<double>& hi, double r) {
  lo = lo ? std::min(*lo, r) : r;
  hi = hi ? std::max(*hi, r) : r;
}

}  // namespace

CoverageSummary summarize_coverage(const mission::Mission& m, const CoverageProgress& progress) {
  const auto& g = m.grid;
  CoverageSummary summary;
  const channel::CoverageField field(m.base_stations, m.radio);
  summary.field_bytes = field.memory_bytes();
  summary.bucket_entries = field.bucket_entries();

  // Sample lattice: every fine-cell centre when samples × stations ≤ budget, else every k-th.
  // A sample costs a look at every station, or, in a large mission whose field prunes, at its
  // bucket's list (entries per bucket on average, at least 1).
  constexpr double kWorkBudget = 2e7;
  const long long nx_all = static_cast<long long>(g.cols) * g.fine_cols;
  const long long ny_all = static_cast<long long>(g.rows) * g.fine_rows;
  summary.fine_x = nx_all;
  summary.fine_y = ny_all;
  double per_sample = static_cast<double>(std::max<std::size_t>(1, m.base_stations.size()));
  if (mission::large_mission(m) && field.prunes()) {
    const double buckets = static_cast<double>(field.buckets_x()) * field.buckets_y();
    per_sample = std::max(1.0, static_cast<double>(field.bucket_entries()) / buckets);
  }
  const double per_axis =
      std::sqrt(kWorkBudget /
                (per_sample * static_cast<double>(std::max<std::size_t>(1, g.altitudes_m.size()))));
  const auto cap = std::max(16LL, static_cast<long long>(per_axis));
  const long long step_x = (nx_all + cap - 1) / cap;
  const long long step_y = (ny_all + cap - 1) / cap;
  summary.samples_x = (nx_all + step_x - 1) / step_x;
  summary.samples_y = (ny_all + step_y - 1) / step_y;
  summary.subsampled = step_x > 1 || step_y > 1;
  const double dx = g.fine_cell_x_m();
  const double dy = g.fine_cell_y_m();

  for (const double h : g.altitudes_m) {
    if (progress) progress(summary.levels.size(), g.altitudes_m.size());
    AltitudeCoverage a;
    a.altitude_m = h;
    for (const auto& s : m.base_stations) {
      const auto r = channel::coverage_radius_m(s, h, m.radio);
      const bool ground = s.type == channel::StationType::ground;
      if (r) {
        widen(ground ? a.ground_min_m : a.aerial_min_m, ground ? a.ground_max_m : a.aerial_max_m,
              *r);
      } else {
        ++(ground ? a.ground_out_of_reach : a.aerial_out_of_reach);
      }
    }
    long long covered = 0;
    for (long long iy = 0; iy < summary.samples_y; ++iy) {
      const long long fy = std::min(ny_all - 1, iy * step_y + step_y / 2);
      for (long long ix = 0; ix < summary.samples_x; ++ix) {
        const long long fx = std::min(nx_all - 1, ix * step_x + step_x / 2);
        const Eigen::Vector3d p((static_cast<double>(fx) + 0.5) * dx,
                                (static_cast<double>(fy) + 0.5) * dy, h);
        covered += field.covered(p) ? 1 : 0;
      }
    }
    a.covered_fraction =
        static_cast<double>(covered) / static_cast<double>(summary.samples_x * summary.samples_y);
    summary.levels.push_back(a);
  }
  if (progress) progress(summary.levels.size(), g.altitudes_m.size());
  return summary;
}

/// Bytes of the mission's station list: the BaseStation objects and the ids longer than the
/// small-string buffer.
std::size_t station_list_bytes(const mission::Mission& m) {
  std::size_t bytes = m.base_stations.capacity() * sizeof(channel::BaseStation);
  for (const auto& s : m.base_stations) {
    if (s.id.capacity() > std::string().capacity()) bytes += s.id.capacity() + 1;
  }
  return bytes;
}

std::string mib(std::size_t bytes) { return num(static_cast<double>(bytes) / 1048576.0, 1); }

int cmd_validate(const ValidateOptions& options, std::ostream& out, std::ostream& err) {
  const mission::Mission m = mission::read_mission(options.mission);
  const bool large = mission::large_mission(m);
  const auto& g = m.grid;
  const auto& u = m.uav;

  int ground = 0;
  int aerial = 0;
  for (const auto& s : m.base_stations)
    ++(s.type == channel::StationType::ground ? ground : aerial);
  const bool start_listed = std::find(m.power_stations.begin(), m.power_stations.end(), m.start) !=
                            m.power_stations.end();

  std::ostringstream o;
  o << options.mission.string() << ": valid mission \"" << m.name << "\" (seed " << m.seed << ")\n";
  o << "grid        " << g.rows << " x " << g.cols << " macro cells of " << val(g.cell_m)
    << " m = " << val(g.width_m() / 1000.0) << " x " << val(g.height_m() / 1000.0) << " km ("
    << val(g.width_m() * g.height_m() / 1e6) << " km^2)\n";
  o << "fine grid   " << g.fine_rows << " x " << g.fine_cols << " cells of "
    << val(g.fine_cell_x_m()) << " x " << val(g.fine_cell_y_m()) << " m per macro cell, "
    << g.levels() << " altitudes (";
  for (std::size_t k = 0; k < g.altitudes_m.size(); ++k)
    o << (k ? ", " : "") << val(g.altitudes_m[k]);
  o << " m)\n";
  o << "route       start " << geometry::to_string(m.start) << ", destination "
    << geometry::to_string(m.destination) << "\n";
  o << "objects     " << m.power_stations.size() << " power stations"
    << (start_listed ? " (start included)" : " (+ the start)") << ", " << m.no_fly_cells.size()
    << " no-fly cells, " << m.no_fly_zones.size() << " no-fly zones, " << m.obstacles.size()
    << " obstacles, " << m.base_stations.size() << " base stations (" << ground << " ground, "
    << aerial << " aerial)\n";
  o << "octomap     " << (m.octomap_path ? m.octomap_path->string() : std::string("none")) << "\n";
  // Geo-referenced missions only (SPEC "Geo-referencing"): other summaries stay as they were.
  if (m.origin) {
    o << "origin      lat " << util::format_number(m.origin->lat_deg) << " deg, lon "
      << util::format_number(m.origin->lon_deg) << " deg, " << util::format_number(m.origin->alt_m)
      << " m (WGS84 ellipsoidal height)\n";
  }
  for (const auto& f : m.station_files)
    o << "stations    " << f.path.string() << ": " << mission::summary_line(f.counts) << "\n";

  const int moves = mission::battery_range_moves(m.uav, m.grid.cell_m);
  if (u.energy_model == mission::EnergyModel::rotary_wing) {
    const auto& rw = u.rotary_wing;
    const double p_w = mission::propulsion_power_w(rw, u.speed_mps);
    const double v_range = mission::max_range_speed_mps(rw);
    o << "energy      rotary-wing (Zeng et al. 2019 eq. 12): P(" << val(u.speed_mps)
      << " m/s) = " << num(p_w, 2)
      << " W, hover P(0) = " << num(mission::propulsion_power_w(rw, 0.0), 2) << " W, climb "
      << val(rw.mass_kg) << " kg x g; max-range speed " << num(v_range, 2) << " m/s ("
      << num(mission::propulsion_power_w(rw, v_range) / v_range, 3) << " J/m vs "
      << num(p_w / u.speed_mps, 3) << " J/m at the mission's speed)\n";
    o << "battery     " << moves << " macro moves per charge: (1 - " << val(u.min_battery) << ") x "
      << val(rw.battery_wh) << " Wh / " << num(p_w / u.speed_mps, 3) << " J/m / " << val(g.cell_m)
      << " m = " << num(mission::battery_range_cells(m.uav, m.grid.cell_m), 6) << " cells\n";
  } else {
    o << "battery     " << moves << " macro moves per charge: (1 - " << val(u.min_battery) << ") x "
      << val(u.speed_mps) << " m/s x " << val(u.endurance_s) << " s / " << val(g.cell_m)
      << " m = " << num(mission::battery_range_cells(m.uav, m.grid.cell_m), 6)
      << " cells (SPEC: 800/60 m/s gives 10, 13.333 m/s gives 9)\n";
  }
  o << "radio       carrier " << val(m.radio.carrier_hz / 1e9) << " GHz, noise "
    << val(m.radio.noise_dbm) << " dBm, min SNR " << val(m.radio.min_snr_db) << " dB, min SINR "
    << (m.radio.min_sinr_db ? val(*m.radio.min_sinr_db) + " dB" : std::string("none"));
  const bool antennas = std::any_of(m.base_stations.begin(), m.base_stations.end(),
                                    [](const auto& s) { return s.antenna.has_value(); });
  if (m.radio.model != channel::RadioModel::free_space || antennas) {
    // Free-space missions keep their summary unchanged; the others say what decides coverage.
    o << ", model " << channel::to_string(m.radio.model)
      << " (covered: p >= " << val(m.radio.min_coverage_probability) << ")"
      << (antennas ? ", sector antennas on some stations" : "");
  }
  o << "\n";
  o << "planning    coarse " << mission::to_string(m.coarse.method) << " (" << m.coarse.episodes
    << " episodes, gamma " << val(m.coarse.gamma) << ", alpha " << val(m.coarse.alpha) << "), fine "
    << mission::to_string(m.fine.method) << "\n";

  if (m.base_stations.empty()) {
    o << "coverage    no base stations: coverage is no constraint (SPEC)\n";
  } else {
    CoverageProgress progress;
    if (large && !options.quiet) {
      // Large missions only (the others finish in well under a second and keep their output).
      progress = [&err](std::size_t done, std::size_t total) {
        const std::size_t bar = 25 * done / std::max<std::size_t>(total, 1);
        err << "\ruavplan: coverage scan [" << std::string(bar, '#') << std::string(25 - bar, ' ')
            << "] " << done << '/' << total << " altitudes" << (done == total ? "\n" : "")
            << std::flush;
      };
    }
    const CoverageSummary cs = summarize_coverage(m, progress);
    if (large) {
      // Memory per station (bounded, so it is reported), large missions only.
      const double n = static_cast<double>(std::max<std::size_t>(1, m.base_stations.size()));
      const std::size_t list = station_list_bytes(m);
      o << "memory      " << m.base_stations.size() << " base stations: " << mib(list)
        << " MiB in the mission (" << num(static_cast<double>(list) / n, 0)
        << " B/station), coverage field " << mib(cs.field_bytes) << " MiB ("
        << num(static_cast<double>(cs.field_bytes) / n, 0) << " B/station, "
        << num(static_cast<double>(cs.bucket_entries) / n, 2) << " bucket entries/station)\n";
    }
    o << "coverage    altitude  ground radius (eq. 1)  aerial radius (eq. 1)  covered area\n";
    for (const auto& a : cs.levels) {
      std::ostringstream line;
      line << "            " << std::left << std::setw(10) << (val(a.altitude_m) + " m")
           << std::setw(23)
           << radius_text(a.ground_min_m, a.ground_max_m, ground, a.ground_out_of_reach)
           << std::setw(23)
           << radius_text(a.aerial_min_m, a.aerial_max_m, aerial, a.aerial_out_of_reach)
           << num(100.0 * a.covered_fraction, 1) << " %";
      o << line.str() << "\n";
    }
    o << "            (covered area sampled at " << cs.samples_x << " x " << cs.samples_y
      << (cs.subsampled ? " regularly spaced fine-cell centres" : " fine-cell centres")
      << " per altitude; none = disc empty at that altitude)\n";
    if (large && cs.subsampled) {
      // Say how coarse the estimate is: the fraction of the fine-cell centres sampled.
      const double share = static_cast<double>(cs.samples_x * cs.samples_y) /
                           (static_cast<double>(cs.fine_x) * static_cast<double>(cs.fine_y));
      o << "            (a sample: " << cs.samples_x * cs.samples_y << " of " << cs.fine_x << " x "
        << cs.fine_y << " fine-cell centres, " << val(100.0 * share) << " %; every point is within "
        << val(0.5 * std::hypot(static_cast<double>((cs.fine_x + cs.samples_x - 1) / cs.samples_x) *
                                    g.fine_cell_x_m(),
                                static_cast<double>((cs.fine_y + cs.samples_y - 1) / cs.samples_y) *
                                    g.fine_cell_y_m()))
        << " m of a sample)\n";
    }
    if (m.radio.model != channel::RadioModel::free_space || antennas) {
      o << "            (the radii are eq. 1's free-space, isotropic discs; the covered area is "
           "the "
           "mission's model)\n";
    }
  }
  out << o.str();
  return kExitOk;
}

}  // namespace uavplan::app
