// `uavplan radio MISSION.json --points POINTS.csv [-o OUT.csv]`: the probe of SPEC "Radio models".
// Per point, the best station (highest p, then lowest id) and every quantity the coverage rule
// uses, so that a user can check a map against the formulas (docs/radio.md). POINTS.csv is read
// with libcsv; numbers are written as the shortest text that reads back to the same double.
#include <csv.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <exception>
#include <filesystem>
#include <fstream>
#include <limits>
#include <new>
#include <sstream>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "app/plan_commands.hpp"
#include "channel/channel.hpp"
#include "mission/mission_io.hpp"
#include "mission/station_file.hpp"
#include "util/atomic_write.hpp"

namespace uavplan::app {
namespace {

constexpr std::uintmax_t kMaxPointsBytes = 256u * 1024u * 1024u;
constexpr std::array<const char*, 3> kPointColumns{"x_m", "y_m", "z_m"};

/// One CSV record with the line it starts on.
struct Record {
  std::size_t line{0};
  std::vector<std::string> fields;
};

/// libcsv's callbacks append to this; they never throw (C code calls them).
struct Collector {
  std::vector<Record> records;
  Record current;
  std::size_t line{1};
  bool bad_alloc{false};

  static void on_field(void* data, std::size_t len, void* self) {
    auto* c = static_cast<Collector*>(self);
    try {
      if (c->current.fields.empty()) c->current.line = c->line;
      c->current.fields.emplace_back(static_cast<const char*>(data), len);
      c->line += static_cast<std::size_t>(
          std::count(c->current.fields.back().begin(), c->current.fields.back().end(), '\n'));
    } catch (...) {
      c->bad_alloc = true;
    }
  }
  static void on_record(int terminator, void* self) {
    auto* c = static_cast<Collector*>(self);
    const bool blank = c->current.fields.empty() ||
                       (c->current.fields.size() == 1 && c->current.fields[0].empty());
    if (!blank) {
      try {
        c->records.push_back(std::move(c->current));
      } catch (...) {
        c->bad_alloc = true;
      }
    }
    c->current = Record{};
    if (terminator == '\n') ++c->line;
  }
};

[[noreturn]] void fail(const std::string& file, std::size_t line, std::string column,
                       const std::string& message) {
  throw mission::StationFileError(file, line, std::move(column), message);
}

std::string excerpt(const std::string& s) {
  return "\"" + (s.size() > 40 ? s.substr(0, 40) + "..." : s) + "\"";
}

std::vector<Eigen::Vector3d> read_points(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) fail(name, 0, "", "no such file");
  if (std::filesystem::file_size(file, ec) > kMaxPointsBytes) {
    fail(name, 0, "", "expected at most 256 MiB of points");
  }
  std::ifstream in(file, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  if (!in && !in.eof()) fail(name, 0, "", "cannot read the file");
  std::string text = ss.str();
  if (text.starts_with("\xEF\xBB\xBF")) text.erase(0, 3);  // UTF-8 BOM

  csv_parser parser;
  if (csv_init(&parser, CSV_STRICT | CSV_STRICT_FINI | CSV_REPALL_NL) != 0) throw std::bad_alloc();
  Collector c;
  const std::size_t used =
      csv_parse(&parser, text.data(), text.size(), &Collector::on_field, &Collector::on_record, &c);
  const int fini = csv_fini(&parser, &Collector::on_field, &Collector::on_record, &c);
  const int error = csv_error(&parser);
  csv_free(&parser);
  if (c.bad_alloc) throw std::bad_alloc();
  if (used < text.size() || fini != 0) {
    const std::size_t line = 1 + static_cast<std::size_t>(std::count(
                                     text.begin(), text.begin() + static_cast<long>(used), '\n'));
    fail(name, line, "",
         error == CSV_EPARSE ? "expected well-formed CSV (a quote opens, is doubled inside and "
                               "closes a field)"
                             : "a quoted field is not closed before the end of the file");
  }
  if (c.records.empty()) fail(name, 0, "", "expected the header x_m,y_m,z_m, got an empty file");
  const Record& header = c.records.front();
  std::string got;
  for (std::size_t i = 0; i < header.fields.size(); ++i) got += (i ? "," : "") + header.fields[i];
  if (got != "x_m,y_m,z_m") {
    fail(name, header.line, "", "expected the header x_m,y_m,z_m, got " + excerpt(got));
  }
  std::vector<Eigen::Vector3d> points;
  points.reserve(c.records.size() - 1);
  for (std::size_t r = 1; r < c.records.size(); ++r) {
    const Record& rec = c.records[r];
    if (rec.fields.size() != 3) {
      fail(name, rec.line, "",
           "expected 3 columns (x_m,y_m,z_m), got " + std::to_string(rec.fields.size()));
    }
    Eigen::Vector3d p;
    for (std::size_t k = 0; k < 3; ++k) {
      const std::string& f = rec.fields[k];
      double v = 0.0;
      const auto res = std::from_chars(f.data(), f.data() + f.size(), v);
      if (f.empty() || res.ec != std::errc() || res.ptr != f.data() + f.size() ||
          !std::isfinite(v) || std::abs(v) > 1e7) {
        fail(name, rec.line, kPointColumns[k],
             "expected a number in [-10000000, 10000000] m, got " + excerpt(f));
      }
      p[static_cast<Eigen::Index>(k)] = v;
    }
    points.push_back(p);
  }
  return points;
}

std::string shortest(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (v == 0.0) v = 0.0;
  std::array<char, 64> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return std::string(buf.data(), r.ptr);
}

}  // namespace

int cmd_radio(const RadioCliOptions& o, std::ostream& out, std::ostream& err) {
  const mission::Mission m = mission::read_mission(o.mission);
  const std::vector<Eigen::Vector3d> points = read_points(o.points);
  const auto& stations = m.base_stations;

  std::string csv =
      "x_m,y_m,z_m,best_id,d2d_m,d3d_m,p_los,pl_los_db,pl_nlos_db,gain_db,p_covered,covered\n";
  for (const Eigen::Vector3d& p : points) {
    csv += shortest(p.x()) + "," + shortest(p.y()) + "," + shortest(p.z()) + ",";
    if (stations.empty()) {
      csv += ",,,,,,,1,1\n";  // SPEC: no stations, coverage is no constraint
      continue;
    }
    // SPEC's best station: the highest p (SNR requirement), then the lowest id.
    std::size_t best = 0;
    double best_p = -1.0;
    for (std::size_t i = 0; i < stations.size(); ++i) {
      const double pi = channel::coverage_probability(stations[i], p, m.radio);
      if (pi > best_p || (pi == best_p && stations[i].id < stations[best].id)) {
        best = i;
        best_p = pi;
      }
    }
    const channel::LinkStats s = channel::link_stats(stations[best], p, m.radio);
    // `covered` is the planner's decision (channel::best_server): with min_sinr_db it also
    // requires the SINR, which p_covered (SNR only) does not show.
    const bool covered = channel::best_server(stations, p, m.radio).covered;
    csv += stations[best].id + "," + shortest(s.d2d_m) + "," + shortest(s.d3d_m) + "," +
           shortest(s.p_los) + "," + shortest(s.pl_los_db) + "," + shortest(s.pl_nlos_db) + "," +
           shortest(s.gain_db) + "," + shortest(best_p) + "," + (covered ? "1" : "0") + "\n";
  }
  if (o.output) {
    util::write_file_atomic(*o.output, csv);
    if (!o.quiet) {
      err << "radio: " << points.size() << " points, model " << channel::to_string(m.radio.model)
          << " -> " << o.output->string() << "\n";
    }
  } else {
    out << csv;
  }
  return kExitOk;
}

}  // namespace uavplan::app
