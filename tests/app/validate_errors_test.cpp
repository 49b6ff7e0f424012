// Bad missions through the whole CLI (run_cli in-process): each case asserts exit status 2 and
// the one-line message `FILE: /json/pointer: expected ..., got ...` (exactly, or for the JSON
// parser's own wording its pointer and key phrases). SPEC "Command line": bad input gets exit 2
// and one clear message naming the file, the field and what was expected.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli.hpp"
#include "tests/app/cli_support.hpp"
#include "tests/mission/test_support.hpp"

namespace {

using nlohmann::json;
using uavplan::testing::CliResult;
using uavplan::testing::run;
using uavplan::testing::spec_example;
using uavplan::testing::TempDir;

/// A mutation of SPEC's example mission, or raw text.
struct Case {
  std::string name;
  std::function<std::string()> text;
  std::string message;                 ///< what follows "FILE: " (exact unless phrases are given)
  std::vector<std::string> phrases{};  ///< when non-empty: the line must start with `message`
                                       ///< and contain every phrase
};

// Without this GoogleTest prints each case as a hex dump, and ctest's test list becomes unreadable.
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

std::function<std::string()> mutate(std::function<void(json&)> f) {
  return [f] {
    json m = spec_example();
    f(m);
    return m.dump(2);
  };
}
std::function<std::string()> raw(std::string text) {
  return [text] { return text; };
}

std::vector<Case> cases() {
  return {
      // --- not a JSON object
      {"Empty", raw(""), "empty file, expected a JSON object (a mission)"},
      {"OnlyWhitespace", raw(" \n\t "), "empty file, expected a JSON object (a mission)"},
      {"NotJson",
       raw("hello"),
       "not valid JSON: parse error at line 1, column 1:",
       {"invalid literal", "(byte 1)"}},
      {"Truncated",
       raw(R"({"name": "x", "grid": {"rows": 20)"),
       "not valid JSON: parse error at line 1, column 34:",
       {"unexpected end of input", "(byte 34)"}},
      {"TrailingGarbage",
       raw(R"({"seed": 1} x)"),
       "not valid JSON: parse error at line 1, column 13:",
       {"expected end of input", "(byte 13)"}},
      {"NanLiteral",
       raw(R"({"uav": {"speed_mps": NaN}})"),
       "not valid JSON: parse error",
       {"(byte 23)"}},
      {"InfinityLiteral",
       raw(R"({"uav": {"speed_mps": Infinity}})"),
       "not valid JSON: parse error",
       {"(byte 23)"}},
      {"Comment", raw("{ // no comments in JSON\n}"), "not valid JSON: parse error", {"(byte 3)"}},
      {"TopLevelArray", raw("[1, 2]"),
       "expected a JSON object (a mission) at the top level, got [1,2]"},
      {"TopLevelString", raw(R"("mission")"),
       "expected a JSON object (a mission) at the top level, got \"mission\""},
      {"DuplicateKey", raw(R"({"seed": 1, "seed": 2})"),
       "/seed: expected each field once, got \"seed\" twice"},
      {"DuplicateNestedKey", raw(R"({"base_stations": [{"id": "a", "position_m": [0, 0, 1]},
                                   {"id": "b", "id": "c"}]})"),
       "/base_stations/1/id: expected each field once, got \"id\" twice"},
      {"TooDeep", raw(R"({"name": )" + std::string(40, '[') + std::string(40, ']') + "}"),
       "/name/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0: expected at most 32 "
       "levels of nested arrays/objects, got more"},
      // --- unknown fields
      {"UnknownFieldSuggestion", mutate([](json& m) { m["uav"]["sped_mps"] = 1; }),
       "/uav/sped_mps: unknown field; did you mean \"speed_mps\"?"},
      {"UnknownTopLevelSuggestion", mutate([](json& m) {
         m["destinaton"] = json::array({2, 2});
       }),
       "/destinaton: unknown field; did you mean \"destination\"?"},
      {"UnknownFieldList", mutate([](json& m) { m["fine"]["learning_rate"] = 0.5; }),
       "/fine/learning_rate: unknown field; expected one of: method"},
      {"UnknownFieldEscaped", mutate([](json& m) { m["radio"]["a/b~c"] = 1; }),
       "/radio/a~1b~0c: unknown field; expected one of: carrier_hz, bandwidth_hz, noise_dbm, "
       "min_snr_db, min_sinr_db, model, min_coverage_probability"},
      // --- wrong types, NaN-ish and out-of-range numbers
      {"SpeedString", mutate([](json& m) { m["uav"]["speed_mps"] = "fast"; }),
       "/uav/speed_mps: expected a number in (0, 1000] m/s, got \"fast\""},
      {"SpeedHuge", raw(R"({"uav": {"speed_mps": 1e400}})"),
       "/uav/speed_mps: expected a finite number (magnitude at most 1.7976931348623157e308), got "
       "1e400"},
      {"HugeNumberInArray", raw(R"({"grid": {"fine": {"altitudes_m": [40, -1e999]}}})"),
       "/grid/fine/altitudes_m/1: expected a finite number (magnitude at most "
       "1.7976931348623157e308), got -1e999"},
      {"SpeedZero", mutate([](json& m) { m["uav"]["speed_mps"] = 0; }),
       "/uav/speed_mps: expected a number in (0, 1000] m/s, got 0"},
      {"EnduranceNegative", mutate([](json& m) { m["uav"]["endurance_s"] = -600; }),
       "/uav/endurance_s: expected a number in (0, 10000000] s, got -600"},
      {"MinBatteryOne", mutate([](json& m) { m["uav"]["min_battery"] = 1.0; }),
       "/uav/min_battery: expected a number in [0, 1) (fraction of a full battery), got 1.0"},
      {"SpecTxPowerExample", mutate([](json& m) {
         m["base_stations"].push_back({{"id", "g2"}, {"position_m", {0, 0, 25}}});
         m["base_stations"].push_back(
             {{"id", "g3"}, {"position_m", {0, 100, 25}}, {"tx_power_dbm", "abc"}});
       }),
       "/base_stations/3/tx_power_dbm: expected a number in [-30, 60] dBm, got \"abc\""},
      {"TxPowerBool", mutate([](json& m) { m["base_stations"][0]["tx_power_dbm"] = true; }),
       "/base_stations/0/tx_power_dbm: expected a number in [-30, 60] dBm, got true"},
      {"MinSinrString", mutate([](json& m) { m["radio"]["min_sinr_db"] = "high"; }),
       "/radio/min_sinr_db: expected null or a number in [-50, 100] dB, got \"high\""},
      {"CarrierNull", mutate([](json& m) { m["radio"]["carrier_hz"] = nullptr; }),
       "/radio/carrier_hz: expected a number in [1000000, 1000000000000] Hz, got null"},
      {"GridNotObject", mutate([](json& m) { m["grid"] = 5; }),
       "/grid: expected an object (fields: rows, cols, cell_m, fine), got 5"},
      {"SeedNegative", mutate([](json& m) { m["seed"] = -1; }),
       "/seed: expected a non-negative integer (at most 18446744073709551615), got -1"},
      {"SeedFraction", mutate([](json& m) { m["seed"] = 1.5; }),
       "/seed: expected a non-negative integer (at most 18446744073709551615), got 1.5"},
      {"NameEmpty", mutate([](json& m) { m["name"] = ""; }),
       "/name: expected a non-empty string of at most 200 bytes, got \"\""},
      // --- sizes
      {"RowsZero", mutate([](json& m) { m["grid"]["rows"] = 0; }),
       "/grid/rows: expected an integer in [1, 2000], got 0"},
      {"RowsFraction", mutate([](json& m) { m["grid"]["rows"] = 20.5; }),
       "/grid/rows: expected an integer in [1, 2000], got 20.5"},
      {"RowsString", mutate([](json& m) { m["grid"]["rows"] = "20"; }),
       "/grid/rows: expected an integer in [1, 2000], got \"20\""},
      {"GridMillionByMillion", mutate([](json& m) {
         m["grid"]["rows"] = 1000000;
         m["grid"]["cols"] = 1000000;
       }),
       "/grid/rows: expected an integer in [1, 2000], got 1000000"},
      {"RowsHugeInteger", raw(R"({"grid": {"rows": 123456789012345678901234567890}})"),
       "/grid/rows: expected an integer in [1, 2000], got 1.2345678901234568e+29"},
      {"TooManyVoxels", mutate([](json& m) {
         m["grid"] = {{"rows", 2000},
                      {"cols", 2000},
                      {"cell_m", 10},
                      {"fine", {{"rows", 200}, {"cols", 200}, {"altitudes_m", {10, 20}}}}};
       }),
       "/grid: expected at most 8000000000 fine voxels in total "
       "(rows·cols·fine.rows·fine.cols·altitudes), got 320000000000"},
      {"FineColsTooMany", mutate([](json& m) { m["grid"]["fine"]["cols"] = 201; }),
       "/grid/fine/cols: expected an integer in [1, 200], got 201"},
      {"CellSizeNegative", mutate([](json& m) { m["grid"]["cell_m"] = -800; }),
       "/grid/cell_m: expected a number in [1, 100000] m, got -800"},
      // --- altitudes
      {"AltitudesNotIncreasing", mutate([](json& m) {
         m["grid"]["fine"]["altitudes_m"] = {40, 60, 60};
       }),
       "/grid/fine/altitudes_m/2: expected an altitude above the previous one (60 m): altitudes "
       "must be strictly increasing, got 60"},
      {"AltitudesDecreasing", mutate([](json& m) {
         m["grid"]["fine"]["altitudes_m"] = {80, 40};
       }),
       "/grid/fine/altitudes_m/1: expected an altitude above the previous one (80 m): altitudes "
       "must be strictly increasing, got 40"},
      {"AltitudeZero", mutate([](json& m) {
         m["grid"]["fine"]["altitudes_m"] = {0, 40};
       }),
       "/grid/fine/altitudes_m/0: expected a number in (0, 10000] m, got 0"},
      {"AltitudesEmpty", mutate([](json& m) { m["grid"]["fine"]["altitudes_m"] = json::array(); }),
       "/grid/fine/altitudes_m: expected an array of 1 to 32 altitudes in (0, 10000] m, strictly "
       "increasing, got []"},
      {"AltitudesTooMany", mutate([](json& m) {
         json a = json::array();
         for (int k = 1; k <= 33; ++k) a.push_back(10 * k);
         m["grid"]["fine"]["altitudes_m"] = a;
       }),
       "/grid/fine/altitudes_m: expected an array of 1 to 32 altitudes in (0, 10000] m, strictly "
       "increasing, got an array of 33 elements"},
      // --- cells
      {"StartRowOutOfRange", mutate([](json& m) {
         m["start"] = {20, 1};
       }),
       "/start/0: expected an integer in [0, 19], got 20"},
      {"DestinationColNegative", mutate([](json& m) {
         m["destination"] = {3, -1};
       }),
       "/destination/1: expected an integer in [0, 19], got -1"},
      {"StartWrongShape", mutate([](json& m) { m["start"] = {1}; }),
       "/start: expected a cell [row, col] with row in [0, 19] and col in [0, 19], got [1]"},
      {"PowerStationOutOfRange", mutate([](json& m) {
         m["power_stations"][1] = {2, 20};
       }),
       "/power_stations/1/1: expected an integer in [0, 19], got 20"},
      {"MissingStart", raw(R"({"grid": {"rows": 5, "cols": 5}})"),
       "/start: required field missing"},
      {"MissingDestination", raw(R"({"grid": {"rows": 5, "cols": 5}, "start": [0, 0]})"),
       "/destination: required field missing"},
      {"StartOnNoFlyCell", mutate([](json& m) {
         m["no_fly_cells"].push_back({1, 1});
       }),
       "/no_fly_cells/1: expected a cell other than the start [1, 1], got [1, 1]"},
      {"DestinationOnNoFlyCell", mutate([](json& m) {
         m["no_fly_cells"] = {{14, 14}};
       }),
       "/no_fly_cells/0: expected a cell other than the destination [14, 14], got [14, 14]"},
      {"DestinationIsStart", mutate([](json& m) {
         m["destination"] = {1, 1};
       }),
       "/destination: expected a cell other than the start [1, 1], got [1, 1]"},
      {"DuplicatePowerStation", mutate([](json& m) {
         m["power_stations"].push_back({2, 2});
       }),
       "/power_stations/3: expected each cell once, got [2, 2] again (first at /power_stations/1)"},
      {"DuplicateNoFlyCell", mutate([](json& m) {
         m["no_fly_cells"].push_back({13, 15});
       }),
       "/no_fly_cells/1: expected each cell once, got [13, 15] again (first at /no_fly_cells/0)"},
      {"PowerStationOnNoFlyCell", mutate([](json& m) {
         m["power_stations"].push_back({13, 15});
       }),
       "/power_stations/3: expected a cell that is not a no-fly cell, got [13, 15] (listed in "
       "/no_fly_cells)"},
      // --- stations, zones, obstacles, enums
      {"DuplicateStationId", mutate([](json& m) { m["base_stations"][1]["id"] = "g1"; }),
       "/base_stations/1/id: expected a unique station id, got \"g1\" again (first at "
       "/base_stations/0/id)"},
      {"StationTypeBad", mutate([](json& m) { m["base_stations"][0]["type"] = "satellite"; }),
       "/base_stations/0/type: expected \"ground\" or \"aerial\", got \"satellite\""},
      {"StationMissingId", mutate([](json& m) { m["base_stations"][0].erase("id"); }),
       "/base_stations/0: missing required field \"id\""},
      {"StationPositionShort", mutate([](json& m) {
         m["base_stations"][0]["position_m"] = {1, 2};
       }),
       "/base_stations/0/position_m: expected a point [x, y, z] (x, y in [-10000000, 10000000] m, "
       "z in [0, 100000] m), got [1,2]"},
      {"StationBelowGround", mutate([](json& m) {
         m["base_stations"][0]["position_m"] = {1, 2, -3};
       }),
       "/base_stations/0/position_m/2: expected a number in [0, 100000] m, got -3"},
      {"CoarseMethodBad", mutate([](json& m) { m["coarse"]["method"] = "sarsa"; }),
       "/coarse/method: expected \"paper\", \"energy\" or \"exact\", got \"sarsa\""},
      {"FineMethodBad", mutate([](json& m) { m["fine"]["method"] = 1; }),
       "/fine/method: expected \"q\" or \"exact\", got 1"},
      {"EpisodesZero", mutate([](json& m) { m["coarse"]["episodes"] = 0; }),
       "/coarse/episodes: expected an integer in [1, 1000000000], got 0"},
      {"RewardNotNumber", mutate([](json& m) { m["coarse"]["rewards"]["no_fly"] = {-30}; }),
       "/coarse/rewards/no_fly: expected a number in [-1000000000, 1000000000], got [-30]"},
      {"ZoneRadiusZero", mutate([](json& m) { m["no_fly_zones"][0]["radius_m"] = 0; }),
       "/no_fly_zones/0/radius_m: expected a number in (0, 1000000] m, got 0"},
      {"ZoneMissingTop", mutate([](json& m) { m["no_fly_zones"][0].erase("top_m"); }),
       "/no_fly_zones/0: missing required field \"top_m\""},
      {"ObstacleInverted", mutate([](json& m) {
         m["obstacles"][0]["max_m"] = {1040, 900, 70};
       }),
       "/obstacles/0/max_m/1: expected a value ≥ min_m[1] = 1000 m, got 900"},
      {"ObstaclesNotArray", mutate([](json& m) {
         m["obstacles"] = {{"min_m", 1}};
       }),
       "/obstacles: expected an array of at most 100000 boxes, got {\"min_m\":1}"},
  };
}

class BadMission : public ::testing::TestWithParam<Case> {};

TEST_P(BadMission, ExitsTwoWithOneLineNamingFileFieldAndExpectation) {
  const Case& c = GetParam();
  TempDir dir;
  const auto file = dir.write("m.json", c.text());
  const CliResult r = run({"validate", file.string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out, "");
  const std::string prefix = file.string() + ": ";
  if (c.phrases.empty()) {
    EXPECT_EQ(r.err, prefix + c.message + "\n");
  } else {
    EXPECT_EQ(r.err.rfind(prefix + c.message, 0), 0u) << r.err;
    for (const auto& p : c.phrases)
      EXPECT_NE(r.err.find(p), std::string::npos) << p << " in " << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, BadMission, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& p) { return p.param.name; });

// --- files that are not there, not files, not readable

TEST(BadMissionFile, MissingFile) {
  TempDir dir;
  const auto file = dir.path() / "nope.json";
  const CliResult r = run({"validate", file.string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, file.string() + ": cannot open the mission file: no such file\n");
}

TEST(BadMissionFile, DirectoryInsteadOfFile) {
  TempDir dir;
  const CliResult r = run({"validate", dir.path().string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, dir.path().string() + ": is a directory, expected a mission JSON file\n");
}

TEST(BadMissionFile, UnreadableFile) {
  if (::geteuid() == 0) GTEST_SKIP() << "root reads files whatever their mode";
  TempDir dir;
  const auto file = dir.write("m.json", "{}");
  std::filesystem::permissions(file, std::filesystem::perms::none);
  const CliResult r = run({"validate", file.string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err,
            file.string() + ": cannot read the mission file: permission denied or I/O error\n");
}

TEST(BadMissionFile, OctomapMissing) {
  TempDir dir;
  json m = spec_example();
  m["octomap"] = "maps/world.bt";
  const auto file = dir.write("m.json", m.dump());
  const CliResult r = run({"validate", file.string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, file.string() +
                       ": /octomap: expected an existing OctoMap file (relative to the mission's "
                       "folder), got \"maps/world.bt\" (resolved to " +
                       (dir.path() / "maps/world.bt").string() + "): no such file\n");
}

TEST(BadMissionFile, OctomapIsADirectory) {
  TempDir dir;
  std::filesystem::create_directories(dir.path() / "maps");
  json m = spec_example();
  m["octomap"] = "maps";
  const auto file = dir.write("m.json", m.dump());
  const CliResult r = run({"validate", file.string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, file.string() +
                       ": /octomap: expected an OctoMap file, got \"maps\" (resolved to " +
                       (dir.path() / "maps").string() + "): a directory\n");
}

TEST(BadMissionFile, CorruptOctomapIsExitTwoForEveryCommandThatReadsTheMission) {
  TempDir dir;
  const auto bt = dir.write("w.bt", "not an octree");
  json m = spec_example();
  m["octomap"] = "w.bt";
  const auto file = dir.write("m.json", m.dump());
  const auto plan = dir.write("p.json", "{}");
  const std::string line = file.string() +
                           ": /octomap: expected an OctoMap .bt or .ot file, got \"w.bt\" "
                           "(resolved to " +
                           bt.string() + "): not a readable OctoMap binary (.bt) file\n";
  const std::vector<std::vector<std::string>> commands = {
      {"validate", file.string()},
      {"plan", file.string(), "-o", (dir.path() / "out.json").string()},
      {"verify", file.string(), plan.string()},
      {"render", file.string(), plan.string(), "-o", (dir.path() / "img").string()}};
  for (const auto& args : commands) {
    const CliResult r = run(args);
    EXPECT_EQ(r.code, 2) << args[0];
    EXPECT_EQ(r.err, line) << args[0];
  }
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "out.json"));
}

TEST(BadMissionFile, OctomapEmptyString) {
  TempDir dir;
  json m = spec_example();
  m["octomap"] = "";
  const auto file = dir.write("m.json", m.dump());
  const CliResult r = run({"validate", file.string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, file.string() +
                       ": /octomap: expected a non-empty string of at most 4096 bytes, got \"\"\n");
}

// --- usage errors: exit 2 with one line; --help exits 0

TEST(Usage, NoArgumentsIsAUsageError) {
  const CliResult r = run({});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err.rfind("uavplan: usage error: ", 0), 0u) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1);
}

TEST(Usage, UnknownSubcommand) {
  const CliResult r = run({"fly", "m.json"});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err.rfind("uavplan: usage error: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("unknown subcommand \"fly\"; expected one of: validate"), std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1);
}

TEST(Usage, ValidateWithoutMission) {
  const CliResult r = run({"validate"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("MISSION"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1);
}

TEST(Usage, ValidateWithExtraArgument) {
  const CliResult r = run({"validate", "a.json", "b.json"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("b.json"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1);
}

TEST(Usage, UnknownOption) {
  const CliResult r = run({"validate", "--frobnicate", "a.json"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--frobnicate"), std::string::npos) << r.err;
}

TEST(Usage, HelpExitsZeroAndListsValidate) {
  const CliResult r = run({"--help"});
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("validate"), std::string::npos) << r.out;
  EXPECT_EQ(r.err, "");
}

TEST(Usage, SubcommandHelpExitsZero) {
  const CliResult r = run({"validate", "--help"});
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("MISSION"), std::string::npos) << r.out;
}

}  // namespace
