// Sweeps beyond one process, through run_cli: the same sweep.csv (and sweep.png), byte for byte,
// from one process, any --threads, and shards merged in any grouping; merge refuses parts that
// are not the N parts of one sweep (exit 2, naming the file and the problem). The MPI runs are
// checked by the SweepCli.MpiMatchesSingleProcess test (tests/app/mpi_sweep_test.cmake).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "app/sha256.hpp"
#include "tests/app/cli_support.hpp"
#include "tests/mission/test_support.hpp"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using uavplan::testing::CliResult;
using uavplan::testing::run;
using uavplan::testing::TempDir;

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

void spit(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

/// The paper's Fig. 4 grid with a short paper learner, so that --paper (its gaps are doubles that
/// must survive the part files exactly) stays fast.
std::string fig4_mission(int episodes = 300) {
  return R"({ "name": "fig4-small", "seed": 1,
  "grid": { "rows": 20, "cols": 20, "cell_m": 800 },
  "uav": { "speed_mps": 13.333333333333334, "endurance_s": 600 },
  "start": [1, 1], "destination": [14, 14], "power_stations": [[14, 14]],
  "coarse": { "episodes": )" +
         std::to_string(episodes) + " } }\n";
}

std::vector<std::string> sweep_args(const fs::path& mission, const fs::path& out,
                                    std::vector<std::string> extra) {
  std::vector<std::string> args{"sweep", mission.string(), "--ps", "2:12", "--trials",
                                "4",     "--paper",        "-q",   "-o",   out.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

TEST(SweepCli, Sha256MatchesTheStandardVectors) {
  using uavplan::app::sha256_hex;
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256_hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
  // 55, 56 and 64 bytes: the padding's edge cases (values from sha256sum).
  EXPECT_EQ(sha256_hex(std::string(55, 'x')),
            "d5e285683cd4efc02d021a5c62014694958901005d6f71e89e0989fac77e4072");
  EXPECT_EQ(sha256_hex(std::string(56, 'x')),
            "04c26261370ee7541549d16dee320c723e3fd14671e66a099afe0a377c16888e");
  EXPECT_EQ(sha256_hex(std::string(64, 'x')),
            "7ce100971f64e7001e8fe5a51973ecdfe1ced42befe7ee8d5fd6219506b5393c");
}

TEST(SweepCli, ThreadsAndMergedShardsWriteTheSameBytes) {
  TempDir dir;
  const fs::path mission = dir.write("fig4.json", fig4_mission());
  const CliResult one = run(sweep_args(mission, dir.path() / "one", {"--threads", "1"}));
  ASSERT_EQ(one.code, 0) << one.err;
  const std::string csv = slurp(dir.path() / "one" / "sweep.csv");
  const std::string png = slurp(dir.path() / "one" / "sweep.png");
  ASSERT_EQ(csv, one.out);
  // The paper learner ran and found routes: its gaps are in the CSV.
  ASSERT_THAT(csv, HasSubstr("\n12,4,"));
  const CliResult two = run(sweep_args(mission, dir.path() / "two", {"--threads", "2"}));
  ASSERT_EQ(two.code, 0) << two.err;
  EXPECT_EQ(slurp(dir.path() / "two" / "sweep.csv"), csv);

  // Three shards in two folders (part 1 alone, parts 2 and 3 together), merged.
  for (const char* shard : {"1/3", "2/3", "3/3"}) {
    const fs::path out = dir.path() / (shard[0] == '1' ? "a" : "b");
    const CliResult r = run(sweep_args(mission, out, {"--shard", shard, "--threads", "2"}));
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.out, "");  // a part writes its file only
  }
  EXPECT_TRUE(fs::exists(dir.path() / "a" / "sweep.part-1-of-3.csv"));
  EXPECT_FALSE(fs::exists(dir.path() / "a" / "sweep.csv"));
  const std::string part2 = slurp(dir.path() / "b" / "sweep.part-2-of-3.csv");
  EXPECT_THAT(part2, HasSubstr("# uavplan sweep part=2/3 mission_sha256=" +
                               uavplan::app::sha256_hex(fig4_mission()) +
                               " ps=2:12 trials=4 seed=1 paper=1 energy=1\n"));
  const CliResult merged = run({"merge", (dir.path() / "a").string(), (dir.path() / "b").string(),
                                "-o", (dir.path() / "merged").string()});
  ASSERT_EQ(merged.code, 0) << merged.err;
  EXPECT_EQ(merged.out, csv);
  EXPECT_EQ(slurp(dir.path() / "merged" / "sweep.csv"), csv);
  EXPECT_EQ(slurp(dir.path() / "merged" / "sweep.png"), png);
  EXPECT_THAT(merged.err, HasSubstr("wrote"));

  // One part of one; and the part files named one by one instead of their folders.
  ASSERT_EQ(run(sweep_args(mission, dir.path() / "whole", {"--shard", "1/1"})).code, 0);
  ASSERT_EQ(
      run({"merge", (dir.path() / "whole").string(), "-o", (dir.path() / "merged1").string(), "-q"})
          .code,
      0);
  EXPECT_EQ(slurp(dir.path() / "merged1" / "sweep.csv"), csv);
  const CliResult files = run({"merge", (dir.path() / "b" / "sweep.part-3-of-3.csv").string(),
                               (dir.path() / "a" / "sweep.part-1-of-3.csv").string(),
                               (dir.path() / "b" / "sweep.part-2-of-3.csv").string(), "-o",
                               (dir.path() / "merged2").string(), "-q"});
  ASSERT_EQ(files.code, 0) << files.err;
  EXPECT_EQ(files.out, csv);
}

TEST(SweepCli, RefusesBadShards) {
  TempDir dir;
  const fs::path mission = dir.write("fig4.json", fig4_mission());
  for (const char* bad : {"0/3", "4/3", "3", "a/b", "1/0", "-1/2", "1/3/4", " 1/3"}) {
    const CliResult r = run(sweep_args(mission, dir.path() / "out", {"--shard", bad}));
    EXPECT_EQ(r.code, 2) << bad;
    EXPECT_THAT(r.err, HasSubstr("--shard: expected I/N with 1 <= I <= N")) << bad;
  }
  EXPECT_FALSE(fs::exists(dir.path() / "out"));
}

TEST(SweepCli, MpiWithoutMpiBuildIsAUsageError) {
  if (UAVPLAN_MPI_BUILT) {
    GTEST_SKIP() << "built with MPI: SweepCli.MpiMatchesSingleProcess runs --mpi under mpirun";
  }
  TempDir dir;
  const fs::path mission = dir.write("fig4.json", fig4_mission());
  const CliResult r = run(sweep_args(mission, dir.path() / "out", {"--mpi"}));
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("--mpi: this uavplan was built without MPI"));
  EXPECT_FALSE(fs::exists(dir.path() / "out"));
}

/// Merges `inputs` into dir/out and expects exit 2 with `message` (and no output written).
void expect_refused(const TempDir& dir, const std::vector<fs::path>& inputs,
                    const std::string& message) {
  std::vector<std::string> args{"merge"};
  for (const auto& p : inputs) args.push_back(p.string());
  args.insert(args.end(), {"-o", (dir.path() / "out").string()});
  const CliResult r = run(args);
  EXPECT_EQ(r.code, 2) << message;
  EXPECT_THAT(r.err, HasSubstr(message));
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(dir.path() / "out" / "sweep.csv"));
}

TEST(SweepCli, MergeRefusesWhatIsNotOneWholeSweep) {
  TempDir dir;
  const fs::path mission = dir.write("fig4.json", fig4_mission());
  const fs::path parts = dir.path() / "parts";
  for (const char* shard : {"1/3", "2/3", "3/3"}) {
    ASSERT_EQ(run(sweep_args(mission, parts, {"--shard", shard})).code, 0);
  }
  const fs::path p1 = parts / "sweep.part-1-of-3.csv", p2 = parts / "sweep.part-2-of-3.csv",
                 p3 = parts / "sweep.part-3-of-3.csv";
  const std::string text1 = slurp(p1);

  // A part missing; a part twice; a folder without parts; a path that is neither.
  expect_refused(dir, {p1, p3}, "1 of 3 parts missing: part 2");
  expect_refused(dir, {parts, p2}, "part 2 of 3 given twice");
  fs::create_directories(dir.path() / "empty");
  expect_refused(dir, {dir.path() / "empty"}, "no sweep.part-I-of-N.csv file in this folder");
  expect_refused(dir, {dir.path() / "nowhere"}, "expected a folder of sweep.part-I-of-N.csv");

  // Parts of other sweeps: another seed, another mission, other arguments, another N.
  const fs::path other = dir.path() / "other";
  ASSERT_EQ(run(sweep_args(mission, other / "seed", {"--shard", "2/3", "--seed", "9"})).code, 0);
  expect_refused(dir, {p1, other / "seed" / "sweep.part-2-of-3.csv", p3},
                 "belongs to another sweep than " + p1.string() + ": seed 9 (expected 1)");
  const fs::path mission2 = dir.write("fig4b.json", fig4_mission(301));
  ASSERT_EQ(run(sweep_args(mission2, other / "mission", {"--shard", "3/3"})).code, 0);
  expect_refused(dir, {p1, p2, other / "mission" / "sweep.part-3-of-3.csv"},
                 "mission_sha256 " + uavplan::app::sha256_hex(fig4_mission(301)) + " (expected " +
                     uavplan::app::sha256_hex(fig4_mission()) + ")");
  std::vector<std::string> fewer = sweep_args(mission, other / "trials", {"--shard", "2/3"});
  fewer[5] = "5";
  ASSERT_EQ(run(fewer).code, 0);
  expect_refused(dir, {p1, other / "trials" / "sweep.part-2-of-3.csv", p3},
                 "trials 5 (expected 4)");
  ASSERT_EQ(run(sweep_args(mission, other / "n", {"--shard", "2/2"})).code, 0);
  expect_refused(dir, {p1, other / "n"}, "number of parts 2 (expected 3)");

  // Edited parts: a trial deleted, repeated, moved to another part; a renamed file; garbage.
  const fs::path edited = dir.path() / "edited" / "sweep.part-1-of-3.csv";
  fs::create_directories(edited.parent_path());
  const auto lines = [&] {
    std::vector<std::string> v;
    std::istringstream in(text1);
    for (std::string l; std::getline(in, l);) v.push_back(l);
    return v;
  }();
  ASSERT_GT(lines.size(), 5U);
  const auto join = [](const std::vector<std::string>& v) {
    std::string s;
    for (const auto& l : v) s += l + "\n";
    return s;
  };
  auto deleted = lines;
  deleted.erase(deleted.begin() + 3);  // the second trial: n = 2, trial 3
  spit(edited, join(deleted));
  expect_refused(dir, {edited, p2, p3}, "trial 3 of n = 2 missing");
  auto repeated = lines;
  repeated.push_back(lines[4]);
  spit(edited, join(repeated));
  expect_refused(
      dir, {edited, p2, p3},
      edited.string() + ":" + std::to_string(repeated.size()) + ": trial 2 of n = 3 twice");
  auto moved = lines;
  moved[2] = "2,1" + moved[2].substr(3);  // trial 1 of n = 2 is job 1: part 2's
  spit(edited, join(moved));
  expect_refused(dir, {edited, p2, p3}, ":3: trial 1 of n = 2 belongs to part 2, not to part 1");
  auto outside = lines;
  outside[2] = "2,4" + outside[2].substr(3);
  spit(edited, join(outside));
  expect_refused(dir, {edited, p2, p3}, ":3: trial 4 of n = 2 is outside the sweep");
  auto garbage = lines;
  garbage[5] = "2,x,0,0,0,0,0,0.5,0";
  spit(edited, join(garbage));
  expect_refused(dir, {edited, p2, p3}, edited.string() + ":6: expected 9 fields");
  spit(edited, text1.substr(0, text1.size() - 3));
  expect_refused(dir, {edited, p2, p3}, "expected lines ending in a line feed");
  auto header = lines;
  header[0] = "# uavplan sweep part=1/3";
  spit(edited, join(header));
  expect_refused(dir, {edited, p2, p3}, edited.string() + ":1: expected the identity line");
  spit(edited, slurp(p2));
  expect_refused(dir, {edited, p1, p3},
                 "the file name says part 1 of 3 but its identity line says part=2/3");
}

}  // namespace
