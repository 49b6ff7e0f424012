// bench/plan/large_inputs_bench — issue 12 §2 "Large inputs": what reading 10^5–10^6 base
// stations costs (listed in the mission JSON, and from an OpenCelliD station file), what the
// coverage field over them holds, and what `verify` costs on a plan across a 1000 × 1000-cell
// (800 km) mission, with the verifier's station index and with the per-sample scan it replaces.
//
//   bench_large_inputs [--stations 100000,1000000] [--grid 1000] [--scan-cells 20]
//
// Every case runs in a child process (fork), so that its peak resident memory (wait4's
// ru_maxrss) is its own; wall time is measured in the child. Stations are uniform random over
// the area (seeded, 20 dBm at 25 m). The plan: take off at the start [1, 1], fly at 40 m from
// macro-cell centre to macro-cell centre east along row 1, then north along column N − 2 to the
// destination [N − 2, N − 2] (2·(N − 3) macro moves), recharging in the air every
// 8 cells at power stations placed there, over the scale mission's 3 km station lattice
// (bench/planner/scale_mission.hpp; covered along both legs). The scan is timed on the first
// --scan-cells cells of the same route and scaled per sample. Prints one table; docs/plan.md
// ("Large inputs") holds the figures of one run.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "bench/planner/scale_mission.hpp"
#include "channel/channel.hpp"
#include "mission/geo.hpp"
#include "mission/mission_io.hpp"
#include "plan/verify.hpp"

namespace {

namespace fs = std::filesystem;
using namespace uavplan;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// Runs work() in a child; prints "label  <child's line>  peak RSS". The child writes one line of
/// results to the pipe.
void in_child(const std::string& label, const std::function<std::string()>& work) {
  int fd[2];
  if (pipe(fd) != 0) std::abort();
  std::cout.flush();
  const pid_t pid = fork();
  if (pid == 0) {
    close(fd[0]);
    std::string line;
    try {
      line = work();
    } catch (const std::exception& e) {
      line = std::string("error: ") + e.what();
    }
    (void)!write(fd[1], line.data(), line.size());
    close(fd[1]);
    _exit(0);
  }
  close(fd[1]);
  std::string line;
  char buf[4096];
  for (ssize_t n; (n = read(fd[0], buf, sizeof buf)) > 0;)
    line.append(buf, static_cast<std::size_t>(n));
  close(fd[0]);
  int status = 0;
  rusage u{};
  wait4(pid, &status, 0, &u);
  std::printf("%-34s %s  peak RSS %.1f MiB\n", label.c_str(), line.c_str(),
              static_cast<double>(u.ru_maxrss) / 1024.0);
  std::fflush(stdout);
}

std::string fixed(double v, int decimals) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  return b;
}

/// A grid × grid mission of 800 m cells with `n` random stations listed in base_stations (or,
/// with csv, in one OpenCelliD file next to it), written to dir; returns the mission's path.
fs::path write_station_mission(const fs::path& dir, int grid, long n, bool csv) {
  const double side_m = grid * 800.0;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, side_m);
  const fs::path mission =
      dir / (std::string(csv ? "csv-" : "json-") + std::to_string(n) + ".json");
  std::ofstream j(mission);
  j.precision(10);
  j << "{ \"name\": \"large\", \"grid\": { \"rows\": " << grid << ", \"cols\": " << grid
    << ", \"cell_m\": 800 },\n  \"start\": [1, 1], \"destination\": [" << grid - 2 << ", "
    << grid - 2 << "],\n";
  if (csv) {
    const mission::GeoFrame frame(mission::GeoOrigin{40.0, -3.0, 600.0});
    const fs::path towers = dir / ("towers-" + std::to_string(n) + ".csv");
    std::ofstream t(towers);
    t << "radio,mcc,net,area,cell,unit,lon,lat,range,samples,changeable,created,updated,"
         "averageSignal\n";
    char line[200];
    for (long i = 0; i < n; ++i) {
      // Inside the area by a margin (the tangent plane bends away from the ellipsoid).
      const double x = 1000.0 + u(rng) * (side_m - 2000.0) / side_m;
      const double y = 1000.0 + u(rng) * (side_m - 2000.0) / side_m;
      const mission::GeoPoint g = frame.to_wgs84({x, y, 0.0});
      const int len = std::snprintf(line, sizeof line,
                                    "LTE,214,1,%ld,%ld,0,%.7f,%.7f,1000,10,1,1459692397,"
                                    "1600000000,-90\n",
                                    i / 1000, i, g.lon_deg, g.lat_deg);
      t.write(line, len);
    }
    j << "  \"origin\": { \"lat_deg\": 40.0, \"lon_deg\": -3.0, \"alt_m\": 600 },\n"
      << "  \"station_files\": [ { \"path\": \"" << towers.filename().string()
      << "\", \"format\": \"opencellid\" } ]\n}\n";
  } else {
    j << "  \"base_stations\": [\n";
    for (long i = 0; i < n; ++i) {
      j << (i ? ",\n" : "") << "    { \"id\": \"s" << i << "\", \"position_m\": [" << u(rng) << ", "
        << u(rng) << ", 25], \"tx_power_dbm\": 20 }";
    }
    j << "\n  ]\n}\n";
  }
  return mission;
}

/// The read of a station mission: time, stations kept, and the coverage field's build and size.
std::string read_case(const fs::path& mission) {
  const auto t0 = Clock::now();
  const mission::Mission m = mission::read_mission(mission);
  const double read_s = seconds_since(t0);
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  const double rss_read_mib = static_cast<double>(u.ru_maxrss) / 1024.0;
  const auto t1 = Clock::now();
  const channel::CoverageField field(m.base_stations, m.radio);
  const double field_s = seconds_since(t1);
  const double n = static_cast<double>(m.base_stations.size());
  return std::to_string(m.base_stations.size()) + " stations: read " + fixed(read_s, 2) +
         " s (peak RSS after the read " + fixed(rss_read_mib, 0) + " MiB, file " +
         fixed(static_cast<double>(fs::file_size(mission)) / 1048576.0, 1) +
         " MiB), coverage field " + fixed(field_s, 2) + " s, " +
         fixed(static_cast<double>(field.memory_bytes()) / n, 0) + " B/station (" +
         fixed(static_cast<double>(field.bucket_entries()) / n, 2) + " bucket entries/station)";
}

/// The scale mission's lattice over grid × grid cells, no random cells, with power stations
/// every 8 cells along the plan's route; `extra` random stations on top.
mission::Mission verify_mission(const fs::path& dir, int grid, long extra) {
  bench::ScaleSpec spec;
  spec.n = grid;
  spec.power_station_p = 0.0;
  spec.no_fly_p = 0.0;
  const fs::path file = dir / "verify-mission.json";
  std::ofstream(file) << bench::scale_mission_json(spec);
  mission::Mission m = mission::read_mission(file);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, grid * 800.0);
  for (long i = 0; i < extra; ++i) {
    m.base_stations.push_back(
        {"x" + std::to_string(i), channel::StationType::ground, {u(rng), u(rng), 25.0}, 20.0});
  }
  return m;
}

/// Route row 1 east from [1, 1] to [1, N − 2], then column N − 2 north to [N − 2, N − 2];
/// `cells` limits it (0: all). Waypoints at 40 m over every cell centre, recharges every 8.
plan::Plan straight_plan(mission::Mission& m, int cells) {
  const int n = m.grid.rows;
  std::vector<geometry::MacroCell> route;
  for (int c = 1; c <= n - 2; ++c) route.push_back({1, c});
  for (int r = 2; r <= n - 2; ++r) route.push_back({r, n - 2});
  if (cells > 0 && static_cast<int>(route.size()) > cells)
    route.resize(static_cast<std::size_t>(cells));
  m.destination = route.back();
  m.power_stations.clear();
  plan::Plan p;
  p.mission = m.name;
  p.feasible = true;
  const auto& uav = m.uav;
  const auto centre = [&](const geometry::MacroCell& c, double z) {
    return Eigen::Vector3d((c.col + 0.5) * 800.0, (c.row + 0.5) * 800.0, z);
  };
  double t = 0.0, b = 1.0, dist = 0.0, energy = 0.0, min_b = 1.0;
  int recharges = 0;
  Eigen::Vector3d prev = centre(route.front(), 0.0);
  const auto go = [&](const Eigen::Vector3d& q, plan::WaypointEvent e) {
    const double len = (q - prev).norm();
    const double de = (len / uav.speed_mps + std::max(0.0, q.z() - prev.z()) * uav.climb_s_per_m) /
                      uav.endurance_s;
    t += len / uav.speed_mps;
    b -= de;
    dist += len;
    energy += de;
    min_b = std::min(min_b, b);
    p.trajectory.push_back({t, q, b, e});
    prev = q;
  };
  p.trajectory.push_back({0.0, prev, 1.0, plan::WaypointEvent::takeoff});
  go(centre(route.front(), 40.0), plan::WaypointEvent::none);
  for (std::size_t i = 0; i < route.size(); ++i) {
    const bool recharge = i > 0 && i % 8 == 0 && i + 1 < route.size();
    if (recharge) m.power_stations.push_back(route[i]);
    if (i > 0)
      go(centre(route[i], 40.0),
         recharge ? plan::WaypointEvent::recharge : plan::WaypointEvent::none);
    if (recharge) {
      ++recharges;
      b = 1.0;
      t += uav.recharge_s;
    }
    p.route.push_back({route[i], 1.0, recharge});
  }
  go(centre(route.back(), 0.0), plan::WaypointEvent::land);
  p.summary = {t, dist, energy, min_b, recharges, static_cast<int>(route.size()) - 1};
  return p;
}

std::string verify_case(const fs::path& dir, int grid, long extra, int cells, bool index) {
  mission::Mission m = verify_mission(dir, grid, extra);
  const plan::Plan p = straight_plan(m, cells);
  plan::VerifyOptions o;
  o.station_index = index;
  const auto t0 = Clock::now();
  const plan::VerifyReport r = plan::verify_plan(m, p, o);
  const double s = seconds_since(t0);
  return std::to_string(m.base_stations.size()) + " stations, " + std::to_string(p.route.size()) +
         " cells, " + std::to_string(r.samples) + " samples: " + fixed(s, 2) + " s (" +
         fixed(1e6 * s / static_cast<double>(r.samples), 2) + " us/sample), " +
         (r.ok() ? std::string("OK") : std::to_string(r.violations.size()) + " violations");
}

std::vector<long> parse_list(const std::string& s) {
  std::vector<long> v;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');) v.push_back(std::stol(item));
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<long> counts = {100000, 1000000};
  int grid = 1000, scan_cells = 20;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--stations") {
      counts = parse_list(argv[i + 1]);
    } else if (a == "--grid") {
      grid = std::atoi(argv[i + 1]);
    } else if (a == "--scan-cells") {
      scan_cells = std::atoi(argv[i + 1]);
    } else {
      std::cerr << "usage: bench_large_inputs [--stations N,...] [--grid N] [--scan-cells N]\n";
      return 2;
    }
  }
  const fs::path dir = fs::temp_directory_path() / ("uavplan-large-" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::printf("large inputs: %d x %d macro cells of 800 m (%.0f km square)\n", grid, grid,
              grid * 0.8);
  for (long n : counts) {
    for (bool csv : {false, true}) {
      const fs::path mission = write_station_mission(dir, grid, n, csv);
      in_child(std::string(csv ? "read station file " : "read base_stations ") + std::to_string(n),
               [&] { return read_case(mission); });
      fs::remove(mission);
    }
    fs::remove(dir / ("towers-" + std::to_string(n) + ".csv"));
  }
  const long lattice = static_cast<long>(bench::scale_lattice_count(bench::ScaleSpec{grid})) *
                       bench::scale_lattice_count(bench::ScaleSpec{grid});
  in_child("verify, index, lattice", [&] { return verify_case(dir, grid, 0, 0, true); });
  in_child("verify, scan, lattice (prefix)",
           [&] { return verify_case(dir, grid, 0, scan_cells, false); });
  in_child("verify, index, prefix", [&] { return verify_case(dir, grid, 0, scan_cells, true); });
  for (long n : counts) {
    in_child("verify, index, lattice + " + std::to_string(n),
             [&] { return verify_case(dir, grid, n, 0, true); });
  }
  std::printf(
      "(lattice: %ld stations; the scan's full-route time is its us/sample times the "
      "index run's samples)\n",
      lattice);
  fs::remove_all(dir);
  return 0;
}
