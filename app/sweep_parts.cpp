// app/sweep_parts — writing, reading and checking the part files of a sharded sweep.
#include "app/sweep_parts.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <ostream>
#include <regex>
#include <sstream>
#include <system_error>

#include "util/input_error.hpp"

namespace uavplan::app {
namespace {

using util::InputError;

constexpr int kMaxShards = 1000000;
constexpr int kMaxTrials = 1000000;     // as `sweep --trials`
constexpr int kMaxExtraPs = 100000000;  // more than any grid the mission reader accepts
constexpr const char* kColumns =
    "extra_ps,trial,exact_feasible,energy_feasible,energy_optimal,paper_feasible,paper_gap,"
    "reachable_fraction,all_reachable";
constexpr std::size_t kColumnCount = 9;

template <class Int>
bool parse_int(std::string_view text, Int& value) {
  const auto r = std::from_chars(text.data(), text.data() + text.size(), value);
  return !text.empty() && r.ec == std::errc{} && r.ptr == text.data() + text.size();
}

bool parse_flag(std::string_view text, bool& value) {
  if (text != "0" && text != "1") return false;
  value = text == "1";
  return true;
}

bool parse_double(std::string_view text, double& value) {
  const auto r = std::from_chars(text.data(), text.data() + text.size(), value);
  return !text.empty() && r.ec == std::errc{} && r.ptr == text.data() + text.size() &&
         std::isfinite(value);
}

/// Shortest text that reads back as the same double.
std::string round_trip(double x) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

std::vector<std::string_view> split(std::string_view line, char sep) {
  std::vector<std::string_view> fields;
  std::size_t begin = 0;
  while (true) {
    const std::size_t end = line.find(sep, begin);
    fields.push_back(line.substr(begin, end == std::string_view::npos ? end : end - begin));
    if (end == std::string_view::npos) return fields;
    begin = end + 1;
  }
}

std::string at_line(const std::string& file, std::size_t line) {
  return file + ":" + std::to_string(line);
}

std::string trial_name(int n, int trial) {
  return "trial " + std::to_string(trial) + " of n = " + std::to_string(n);
}

/// Parses "I/N" into a Shard; false unless 1 ≤ I ≤ N ≤ kMaxShards.
bool parse_shard_text(std::string_view text, Shard& shard) {
  const auto slash = text.find('/');
  if (slash == std::string_view::npos) return false;
  return parse_int(text.substr(0, slash), shard.index) &&
         parse_int(text.substr(slash + 1), shard.count) && shard.index >= 1 &&
         shard.index <= shard.count && shard.count <= kMaxShards;
}

SweepIdentity parse_identity(const std::string& file, std::string_view line, Shard& shard) {
  const auto fail = [&](const std::string& what) -> SweepIdentity {
    throw InputError(at_line(file, 1), "",
                     "expected the identity line \"# uavplan sweep part=I/N mission_sha256=... "
                     "ps=MIN:MAX trials=T seed=S paper=0|1 energy=0|1\"; " +
                         what);
  };
  const std::vector<std::string_view> tokens = split(line, ' ');
  static constexpr std::array<const char*, 7> kKeys = {"part", "mission_sha256", "ps",    "trials",
                                                       "seed", "paper",          "energy"};
  if (tokens.size() != 3 + kKeys.size() || tokens[0] != "#" || tokens[1] != "uavplan" ||
      tokens[2] != "sweep") {
    return fail("not a sweep part file");
  }
  std::array<std::string_view, kKeys.size()> value;
  for (std::size_t k = 0; k < kKeys.size(); ++k) {
    const std::string_view t = tokens[3 + k];
    const std::string key = std::string(kKeys[k]) + "=";
    if (t.substr(0, key.size()) != key)
      return fail("field " + std::to_string(k + 1) + " is not " + key);
    value[k] = t.substr(key.size());
  }
  SweepIdentity id;
  if (!parse_shard_text(value[0], shard)) return fail("bad part=");
  id.shards = shard.count;
  id.mission_sha256 = std::string(value[1]);
  if (id.mission_sha256.size() != 64 ||
      id.mission_sha256.find_first_not_of("0123456789abcdef") != std::string::npos) {
    return fail("mission_sha256 must be 64 lower-case hex digits");
  }
  const auto colon = value[2].find(':');
  if (colon == std::string_view::npos || !parse_int(value[2].substr(0, colon), id.ps_min) ||
      !parse_int(value[2].substr(colon + 1), id.ps_max) || id.ps_min < 0 || id.ps_max < id.ps_min) {
    return fail("bad ps=");
  }
  if (id.ps_max > kMaxExtraPs) return fail("ps= above " + std::to_string(kMaxExtraPs));
  if (!parse_int(value[3], id.trials) || id.trials < 1 || id.trials > kMaxTrials) {
    return fail("trials= outside [1, " + std::to_string(kMaxTrials) + "]");
  }
  if (!parse_int(value[4], id.seed)) return fail("bad seed=");
  if (!parse_flag(value[5], id.paper)) return fail("bad paper=");
  if (!parse_flag(value[6], id.energy)) return fail("bad energy=");
  return id;
}

/// The first field in which `b` differs from `a`, as "FIELD X (expected Y)"; "" when equal.
std::string identity_difference(const SweepIdentity& a, const SweepIdentity& b) {
  const auto diff = [](const char* field, const auto& got, const auto& want) {
    std::ostringstream s;
    s << field << ' ' << got << " (expected " << want << ')';
    return s.str();
  };
  if (a.mission_sha256 != b.mission_sha256) {
    return diff("mission_sha256", b.mission_sha256, a.mission_sha256);
  }
  if (a.ps_min != b.ps_min || a.ps_max != b.ps_max) {
    return diff("ps", std::to_string(b.ps_min) + ":" + std::to_string(b.ps_max),
                std::to_string(a.ps_min) + ":" + std::to_string(a.ps_max));
  }
  if (a.trials != b.trials) return diff("trials", b.trials, a.trials);
  if (a.seed != b.seed) return diff("seed", b.seed, a.seed);
  if (a.paper != b.paper) return diff("paper", b.paper, a.paper);
  if (a.energy != b.energy) return diff("energy", b.energy, a.energy);
  if (a.shards != b.shards) return diff("number of parts", b.shards, a.shards);
  return "";
}

std::string read_bytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  if (in) s << in.rdbuf();
  if (!in || in.bad()) throw InputError(file.string(), "", "cannot read the file");
  return s.str();
}

const std::regex& part_name_pattern() {
  static const std::regex pattern(R"(sweep\.part-([0-9]+)-of-([0-9]+)\.csv)");
  return pattern;
}

}  // namespace

Shard parse_shard(const std::string& text) {
  Shard shard;
  if (!parse_shard_text(text, shard)) {
    throw InputError("--shard", "",
                     "expected I/N with 1 <= I <= N <= " + std::to_string(kMaxShards) + ", got \"" +
                         text + "\"");
  }
  return shard;
}

std::vector<std::int64_t> shard_jobs(std::int64_t job_count, Shard shard) {
  std::vector<std::int64_t> jobs;
  for (std::int64_t j = shard.index - 1; j < job_count; j += shard.count) jobs.push_back(j);
  return jobs;
}

std::string part_file_name(Shard shard) {
  return "sweep.part-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count) +
         ".csv";
}

coarse::SweepParams aggregate_params(const SweepIdentity& id) {
  coarse::SweepParams p;
  p.ps_min = id.ps_min;
  p.ps_max = id.ps_max;
  p.trials = id.trials;
  p.seed = id.seed;
  p.run_paper = id.paper;
  p.run_energy = id.energy;
  return p;
}

void write_part_csv(std::ostream& out, const SweepIdentity& id, Shard shard,
                    std::span<const coarse::TrialOutcome> outcomes) {
  out << "# uavplan sweep part=" << shard.index << '/' << shard.count
      << " mission_sha256=" << id.mission_sha256 << " ps=" << id.ps_min << ':' << id.ps_max
      << " trials=" << id.trials << " seed=" << id.seed << " paper=" << int{id.paper}
      << " energy=" << int{id.energy} << '\n'
      << kColumns << '\n';
  for (const coarse::TrialOutcome& o : outcomes) {
    out << o.extra_ps << ',' << o.trial << ',' << int{o.exact_feasible} << ','
        << int{o.energy_feasible} << ',' << int{o.energy_optimal} << ',' << int{o.paper_feasible}
        << ',' << round_trip(o.paper_gap) << ',' << round_trip(o.reachable) << ','
        << int{o.all_reachable} << '\n';
  }
}

PartFile parse_part_csv(const std::string& file, const std::string& text) {
  PartFile part;
  part.file = file;
  std::vector<std::string_view> lines = split(text, '\n');
  if (lines.empty() || !lines.back().empty()) {
    throw InputError(file, "", "expected lines ending in a line feed (a truncated file?)");
  }
  lines.pop_back();
  if (lines.empty()) throw InputError(file, "", "empty file; expected a sweep part file");
  part.id = parse_identity(file, lines[0], part.shard);
  if (lines.size() < 2 || lines[1] != kColumns) {
    throw InputError(at_line(file, 2), "", std::string("expected the header \"") + kColumns + "\"");
  }
  const coarse::SweepParams params = aggregate_params(part.id);
  const std::int64_t job_count = coarse::sweep_job_count(params);
  // (job, line) of every row; checked once sorted, so memory follows the file, not the sweep.
  std::vector<std::pair<std::int64_t, std::size_t>> rows;
  for (std::size_t i = 2; i < lines.size(); ++i) {
    const std::string where = at_line(file, i + 1);
    const std::vector<std::string_view> f = split(lines[i], ',');
    coarse::TrialOutcome o;
    if (f.size() != kColumnCount || !parse_int(f[0], o.extra_ps) || !parse_int(f[1], o.trial) ||
        !parse_flag(f[2], o.exact_feasible) || !parse_flag(f[3], o.energy_feasible) ||
        !parse_flag(f[4], o.energy_optimal) || !parse_flag(f[5], o.paper_feasible) ||
        !parse_double(f[6], o.paper_gap) || !parse_double(f[7], o.reachable) ||
        !parse_flag(f[8], o.all_reachable) || o.reachable < 0.0 || o.reachable > 1.0) {
      throw InputError(where, "",
                       std::string("expected ") + std::to_string(kColumnCount) +
                           " fields (integers n and trial, 0/1 flags, finite doubles; "
                           "reachable_fraction in [0, 1]): " +
                           kColumns);
    }
    if (o.extra_ps < params.ps_min || o.extra_ps > params.ps_max || o.trial < 0 ||
        o.trial >= params.trials) {
      throw InputError(where, "",
                       trial_name(o.extra_ps, o.trial) + " is outside the sweep (ps=" +
                           std::to_string(params.ps_min) + ":" + std::to_string(params.ps_max) +
                           ", trials=" + std::to_string(params.trials) + ")");
    }
    const std::int64_t job =
        static_cast<std::int64_t>(o.extra_ps - params.ps_min) * params.trials + o.trial;
    if (job % part.shard.count != part.shard.index - 1) {
      throw InputError(where, "",
                       trial_name(o.extra_ps, o.trial) + " belongs to part " +
                           std::to_string(job % part.shard.count + 1) + ", not to part " +
                           std::to_string(part.shard.index));
    }
    rows.emplace_back(job, i + 1);
    part.outcomes.push_back(o);
  }
  const auto name = [&](std::int64_t job) {
    return trial_name(params.ps_min + static_cast<int>(job / params.trials),
                      static_cast<int>(job % params.trials));
  };
  std::sort(rows.begin(), rows.end());
  const std::int64_t first_job = part.shard.index - 1, step = part.shard.count;
  const std::int64_t expected =
      job_count > first_job ? (job_count - first_job + step - 1) / step : 0;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (k > 0 && rows[k].first == rows[k - 1].first) {
      throw InputError(at_line(file, rows[k].second), "", name(rows[k].first) + " twice");
    }
  }
  // No repeats, each in this part: the k-th smallest must be the part's k-th job.
  for (std::int64_t k = 0; k < expected; ++k) {
    const std::int64_t job = first_job + k * step;
    if (k >= static_cast<std::int64_t>(rows.size()) ||
        rows[static_cast<std::size_t>(k)].first != job) {
      throw InputError(file, "",
                       name(job) + " missing (" + std::to_string(rows.size()) + " of " +
                           std::to_string(expected) + " trials of part " +
                           std::to_string(part.shard.index) + " present)");
    }
  }
  return part;
}

MergedSweep read_parts(const std::vector<std::filesystem::path>& inputs) {
  std::vector<std::filesystem::path> files;
  for (const std::filesystem::path& input : inputs) {
    std::error_code ec;
    if (std::filesystem::is_directory(input, ec)) {
      std::vector<std::filesystem::path> found;
      for (const auto& entry : std::filesystem::directory_iterator(input)) {
        if (std::regex_match(entry.path().filename().string(), part_name_pattern())) {
          found.push_back(entry.path());
        }
      }
      if (found.empty()) {
        throw InputError(input.string(), "", "no sweep.part-I-of-N.csv file in this folder");
      }
      std::sort(found.begin(), found.end());
      files.insert(files.end(), found.begin(), found.end());
    } else if (std::filesystem::is_regular_file(input, ec)) {
      files.push_back(input);
    } else {
      throw InputError(input.string(), "",
                       "expected a folder of sweep.part-I-of-N.csv files or such a file");
    }
  }
  if (files.empty()) throw InputError("merge", "", "no part files given");

  std::map<int, PartFile> parts;  // by part index
  const PartFile* first = nullptr;
  for (const std::filesystem::path& file : files) {
    PartFile part = parse_part_csv(file.string(), read_bytes(file));
    std::smatch m;
    const std::string name = file.filename().string();
    if (std::regex_match(name, m, part_name_pattern()) &&
        (m[1].str() != std::to_string(part.shard.index) ||
         m[2].str() != std::to_string(part.shard.count))) {
      throw InputError(file.string(), "",
                       "the file name says part " + m[1].str() + " of " + m[2].str() +
                           " but its identity line says part=" + std::to_string(part.shard.index) +
                           "/" + std::to_string(part.shard.count));
    }
    if (first != nullptr) {
      const std::string diff = identity_difference(first->id, part.id);
      if (!diff.empty()) {
        throw InputError(file.string(), "",
                         "belongs to another sweep than " + first->file.string() + ": " + diff);
      }
    }
    const int index = part.shard.index;
    const auto [it, inserted] = parts.emplace(index, std::move(part));
    if (!inserted) {
      throw InputError(file.string(), "",
                       "part " + std::to_string(index) + " of " +
                           std::to_string(it->second.id.shards) + " given twice (also " +
                           it->second.file.string() + ")");
    }
    if (first == nullptr) first = &it->second;
  }
  std::string missing;
  int missing_count = 0;
  for (int i = 1; i <= first->id.shards; ++i) {
    if (parts.count(i) == 0) {
      if (missing_count < 10) missing += (missing.empty() ? "" : ", ") + std::to_string(i);
      ++missing_count;
    }
  }
  if (missing_count > 0) {
    std::string where;
    for (const auto& input : inputs) where += (where.empty() ? "" : ", ") + input.string();
    throw InputError(where, "",
                     std::to_string(missing_count) + " of " + std::to_string(first->id.shards) +
                         " parts missing: part " + missing + (missing_count > 10 ? ", ..." : ""));
  }
  MergedSweep merged;
  merged.id = first->id;
  for (auto& [index, part] : parts) {
    merged.outcomes.insert(merged.outcomes.end(), part.outcomes.begin(), part.outcomes.end());
  }
  return merged;
}

}  // namespace uavplan::app
