// The mission reader on good input: defaults applied field by field (mission.hpp's initialisers),
// SPEC's example read value by value, relative octomap paths resolved against the mission's
// folder, InputError's parts, and the battery range in macro moves (SPEC --coarse-only).
#include "mission/mission_io.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "geometry/world.hpp"
#include "tests/mission/test_support.hpp"

namespace {

using nlohmann::json;
using uavplan::mission::InputError;
using uavplan::mission::Mission;
using uavplan::mission::parse_mission;
using uavplan::mission::read_mission;
using uavplan::testing::spec_example;
using uavplan::testing::TempDir;
namespace geometry = uavplan::geometry;

TEST(MissionReader, OnlyTheEndpointsGivenTakesEveryDefault) {
  const Mission m = parse_mission(R"({"start": [1, 1], "destination": [14, 14]})", "m.json");
  const Mission d;  // mission.hpp's initialisers are the documented defaults
  EXPECT_EQ(m.name, "mission");
  EXPECT_EQ(m.seed, 1u);
  EXPECT_EQ(m.grid.rows, 20);
  EXPECT_EQ(m.grid.cols, 20);
  EXPECT_EQ(m.grid.cell_m, 800.0);
  EXPECT_EQ(m.grid.fine_rows, 20);
  EXPECT_EQ(m.grid.fine_cols, 20);
  EXPECT_EQ(m.grid.altitudes_m, (std::vector<double>{40, 60, 80, 100, 120}));
  EXPECT_EQ(m.uav.speed_mps, 800.0 / 60.0);
  EXPECT_EQ(m.uav.endurance_s, 600.0);
  EXPECT_EQ(m.uav.min_battery, 0.0);
  EXPECT_EQ(m.uav.climb_s_per_m, d.uav.climb_s_per_m);
  EXPECT_EQ(m.uav.safety_radius_m, d.uav.safety_radius_m);
  EXPECT_EQ(m.uav.recharge_s, 0.0);
  EXPECT_EQ(m.start, (geometry::MacroCell{1, 1}));
  EXPECT_EQ(m.destination, (geometry::MacroCell{14, 14}));
  EXPECT_TRUE(m.power_stations.empty());
  EXPECT_TRUE(m.no_fly_cells.empty());
  EXPECT_TRUE(m.no_fly_zones.empty());
  EXPECT_TRUE(m.obstacles.empty());
  EXPECT_FALSE(m.octomap_path.has_value());
  EXPECT_EQ(m.radio.carrier_hz, 2e9);
  EXPECT_EQ(m.radio.bandwidth_hz, 2e7);
  EXPECT_EQ(m.radio.noise_dbm, -94.0);
  EXPECT_EQ(m.radio.min_snr_db, 10.0);
  EXPECT_FALSE(m.radio.min_sinr_db.has_value());
  EXPECT_TRUE(m.base_stations.empty());
  EXPECT_EQ(m.coarse.method, uavplan::mission::CoarseMethod::energy);
  EXPECT_EQ(m.coarse.episodes, 100000);  // paper: N = 100 000
  EXPECT_EQ(m.coarse.gamma, 0.9);        // paper: γ = 0.9
  EXPECT_EQ(m.coarse.alpha, 0.1);        // paper: α = 0.1
  EXPECT_EQ(m.coarse.rewards.power_station, 1.0);
  EXPECT_EQ(m.coarse.rewards.regular, -0.1);
  EXPECT_EQ(m.coarse.rewards.destination, 1000.0);
  EXPECT_EQ(m.coarse.rewards.no_fly, -30.0);
  EXPECT_EQ(m.fine.method, uavplan::mission::FineMethod::q);
  EXPECT_EQ(m.source, std::filesystem::path("m.json"));
}

TEST(MissionReader, PartialObjectsKeepTheOtherDefaults) {
  const Mission m = parse_mission(
      R"({"start": [1, 1], "destination": [14, 14], "uav": {"speed_mps": 10},
          "grid": {"fine": {"cols": 8}}, "coarse": {"rewards": {"no_fly": -50}},
          "base_stations": [{"id": "x", "position_m": [1, 2, 3]}]})",
      "m.json");
  EXPECT_EQ(m.uav.speed_mps, 10.0);
  EXPECT_EQ(m.uav.endurance_s, 600.0);
  EXPECT_EQ(m.grid.fine_cols, 8);
  EXPECT_EQ(m.grid.fine_rows, 20);
  EXPECT_EQ(m.grid.rows, 20);
  EXPECT_EQ(m.coarse.rewards.no_fly, -50.0);
  EXPECT_EQ(m.coarse.rewards.destination, 1000.0);
  ASSERT_EQ(m.base_stations.size(), 1u);
  EXPECT_EQ(m.base_stations[0].type, uavplan::channel::StationType::ground);
  EXPECT_EQ(m.base_stations[0].tx_power_dbm, 20.0);
  EXPECT_EQ(m.base_stations[0].position_m, Eigen::Vector3d(1, 2, 3));
}

TEST(MissionReader, SpecExampleValueByValue) {
  const Mission m = parse_mission(spec_example().dump(), "spec.json");
  EXPECT_EQ(m.name, "paper-16km");
  EXPECT_EQ(m.uav.speed_mps, 13.333333333333334);
  EXPECT_EQ(m.power_stations, (std::vector<geometry::MacroCell>{{1, 1}, {2, 2}, {14, 14}}));
  EXPECT_EQ(m.no_fly_cells, (std::vector<geometry::MacroCell>{{13, 15}}));
  ASSERT_EQ(m.no_fly_zones.size(), 1u);
  EXPECT_EQ(m.no_fly_zones[0].center_m, Eigen::Vector2d(5200, 9100));
  EXPECT_EQ(m.no_fly_zones[0].radius_m, 600.0);
  EXPECT_EQ(m.no_fly_zones[0].top_m, 500.0);
  ASSERT_EQ(m.obstacles.size(), 1u);
  EXPECT_EQ(m.obstacles[0].min_m, Eigen::Vector3d(1000, 1000, 0));
  EXPECT_EQ(m.obstacles[0].max_m, Eigen::Vector3d(1040, 1080, 70));
  ASSERT_EQ(m.base_stations.size(), 2u);
  EXPECT_EQ(m.base_stations[1].id, "a1");
  EXPECT_EQ(m.base_stations[1].type, uavplan::channel::StationType::aerial);
  EXPECT_EQ(m.base_stations[1].position_m, Eigen::Vector3d(9000, 6000, 300));
  EXPECT_TRUE(m.is_power_station({1, 1}));
  EXPECT_TRUE(m.is_no_fly_cell({13, 15}));
}

TEST(MissionReader, EnumsAndOptionalSinr) {
  json j = spec_example();
  j["coarse"]["method"] = "paper";
  j["fine"]["method"] = "exact";
  j["radio"]["min_sinr_db"] = -3.5;
  j["base_stations"][0]["type"] = "aerial";
  const Mission m = parse_mission(j.dump(), "m.json");
  EXPECT_EQ(m.coarse.method, uavplan::mission::CoarseMethod::paper);
  EXPECT_EQ(m.fine.method, uavplan::mission::FineMethod::exact);
  ASSERT_TRUE(m.radio.min_sinr_db.has_value());
  EXPECT_EQ(*m.radio.min_sinr_db, -3.5);
  EXPECT_EQ(m.base_stations[0].type, uavplan::channel::StationType::aerial);
  j["coarse"]["method"] = "exact";
  EXPECT_EQ(parse_mission(j.dump(), "m.json").coarse.method, uavplan::mission::CoarseMethod::exact);
}

TEST(MissionReader, LargestSeedAndBoundaryValuesAccepted) {
  const Mission m = parse_mission(
      R"({"seed": 18446744073709551615, "grid": {"rows": 2000, "cols": 1, "cell_m": 100000,
          "fine": {"rows": 1, "cols": 200, "altitudes_m": [0.001, 10000]}},
          "start": [0, 0], "destination": [1999, 0], "uav": {"min_battery": 0.999}})",
      "m.json");
  EXPECT_EQ(m.seed, std::numeric_limits<std::uint64_t>::max());
  EXPECT_EQ(m.grid.rows, 2000);
  EXPECT_EQ(m.grid.altitudes_m.back(), 10000.0);
  EXPECT_EQ(m.destination, (geometry::MacroCell{1999, 0}));
}

TEST(MissionReader, RelativeOctomapResolvedAgainstMissionFolder) {
  TempDir dir;
  std::filesystem::create_directories(dir.path() / "maps");
  const geometry::Box box{{10, 10, 0}, {12, 12, 4}};
  geometry::write_boxes_octomap(dir.path() / "maps/world.bt", {&box, 1}, 1.0);
  json j = spec_example();
  j["octomap"] = "../maps/world.bt";
  const auto file = dir.write("missions/m.json", j.dump());
  const Mission m = read_mission(file);
  ASSERT_TRUE(m.octomap_path.has_value());
  EXPECT_EQ(*m.octomap_path, dir.path() / "maps/world.bt");
  EXPECT_EQ(m.source, file);
}

TEST(MissionReader, AbsoluteOctomapKeptAsIs) {
  TempDir dir;
  const auto bt = dir.path() / "w.bt";
  const geometry::Box box{{10, 10, 0}, {12, 12, 4}};
  geometry::write_boxes_octomap(bt, {&box, 1}, 1.0);
  json j = spec_example();
  j["octomap"] = bt.string();
  const Mission m = parse_mission(j.dump(), "/nonexistent/folder/m.json");
  ASSERT_TRUE(m.octomap_path.has_value());
  EXPECT_EQ(*m.octomap_path, bt);
}

TEST(MissionReader, ACorruptOctomapIsBadInputAtReadTime) {
  TempDir dir;
  const auto bt = dir.write("w.bt", "# Octomap OcTree binary file\nthis is not one\n");
  json j = spec_example();
  j["octomap"] = "w.bt";
  const auto file = dir.write("m.json", j.dump());
  try {
    (void)read_mission(file);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.pointer(), "/octomap");
    EXPECT_EQ(e.message(), "expected an OctoMap .bt or .ot file, got \"w.bt\" (resolved to " +
                               bt.string() + "): not a readable OctoMap binary (.bt) file");
  }
  j["octomap"] = dir.write("w.txt", "x").string();
  try {
    (void)parse_mission(j.dump(), file);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.pointer(), "/octomap");
    EXPECT_THAT(e.message(), ::testing::EndsWith(": a file name ending in neither .bt nor .ot"));
  }
}

TEST(MissionReader, StartAndDestinationAreRequired) {
  json j = spec_example();
  j.erase("destination");
  try {
    (void)parse_mission(j.dump(), "m.json");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "m.json: /destination: required field missing");
  }
  j.erase("start");
  try {
    (void)parse_mission(j.dump(), "m.json");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "m.json: /start: required field missing");
  }
}

TEST(MissionReader, RadioModelThresholdAndSectorAntennas) {
  json j = spec_example();
  j["radio"]["model"] = "3gpp-rma-av";
  j["radio"]["min_coverage_probability"] = 0.95;
  j["base_stations"][0]["antenna"] = {
      {"type", "3gpp-sector"}, {"azimuth_deg", 120}, {"downtilt_deg", 8}, {"elements", 4}};
  j["base_stations"][1]["antenna"] = {{"type", "3gpp-sector"}};
  const Mission m = parse_mission(j.dump(), "m.json");
  EXPECT_EQ(m.radio.model, uavplan::channel::RadioModel::rma_av);
  EXPECT_EQ(m.radio.min_coverage_probability, 0.95);
  ASSERT_TRUE(m.base_stations[0].antenna.has_value());
  EXPECT_EQ(m.base_stations[0].antenna->azimuth_deg, 120.0);
  EXPECT_EQ(m.base_stations[0].antenna->downtilt_deg, 8.0);
  EXPECT_EQ(m.base_stations[0].antenna->elements, 4);
  ASSERT_TRUE(m.base_stations[1].antenna.has_value());  // SPEC defaults: 0°, 10°, 8 elements
  EXPECT_EQ(m.base_stations[1].antenna->azimuth_deg, 0.0);
  EXPECT_EQ(m.base_stations[1].antenna->downtilt_deg, 10.0);
  EXPECT_EQ(m.base_stations[1].antenna->elements, 8);
  EXPECT_FALSE(parse_mission(spec_example().dump(), "m.json").base_stations[0].antenna);

  const auto error_of = [](const json& doc) {
    try {
      (void)parse_mission(doc.dump(), "m.json");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  json bad = spec_example();
  bad["radio"]["model"] = "3gpp-uma";
  EXPECT_EQ(error_of(bad),
            "m.json: /radio/model: expected \"free_space\", \"3gpp-uma-av\", \"3gpp-umi-av\" or "
            "\"3gpp-rma-av\", got \"3gpp-uma\"");
  bad = spec_example();
  bad["radio"]["min_coverage_probability"] = 0;
  EXPECT_EQ(error_of(bad),
            "m.json: /radio/min_coverage_probability: expected a number in (0, 1], got 0");
  bad = spec_example();
  bad["base_stations"][0]["antenna"] = {{"type", "dipole"}};
  EXPECT_EQ(error_of(bad),
            "m.json: /base_stations/0/antenna/type: expected \"3gpp-sector\", got \"dipole\"");
  bad = spec_example();
  bad["base_stations"][0]["antenna"] = {{"type", "3gpp-sector"}, {"elements", 0}};
  EXPECT_EQ(error_of(bad),
            "m.json: /base_stations/0/antenna/elements: expected an integer in [1, 64], got 0");
}

TEST(MissionReader, InputErrorCarriesFilePointerAndMessage) {
  try {
    parse_mission(R"({"uav": {"speed_mps": -1}})", "dir/m.json");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "dir/m.json");
    EXPECT_EQ(e.pointer(), "/uav/speed_mps");
    EXPECT_EQ(e.message(), "expected a number in (0, 1000] m/s, got -1");
    EXPECT_EQ(std::string(e.what()),
              "dir/m.json: /uav/speed_mps: expected a number in (0, 1000] m/s, got -1");
  }
}

TEST(MissionReader, ParseErrorHasEmptyPointer) {
  try {
    parse_mission("{\"a\":", "m.json");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.pointer(), "");
    EXPECT_EQ(e.message().rfind("not valid JSON: parse error at line 1, column 6:", 0), 0u)
        << e.message();
  }
}

TEST(MissionReader, ReadMissionMatchesParseMission) {
  TempDir dir;
  const auto file = dir.write("m.json", spec_example().dump());
  const Mission a = read_mission(file);
  const Mission b = parse_mission(spec_example().dump(), file);
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.power_stations, b.power_stations);
  EXPECT_EQ(a.source, b.source);
}

TEST(BatteryRange, PaperValuesGiveTenMoves) {
  Mission m;  // 800/60 m/s, 600 s, 800 m cells
  EXPECT_EQ(uavplan::mission::battery_range_moves(m.uav, m.grid.cell_m), 10);
  EXPECT_NEAR(uavplan::mission::battery_range_cells(m.uav, m.grid.cell_m), 10.0, 1e-12);
}

TEST(BatteryRange, SpecRoundedSpeedGivesNine) {
  Mission m;
  m.uav.speed_mps = 13.333;  // 7999.8 m per charge
  EXPECT_EQ(uavplan::mission::battery_range_moves(m.uav, m.grid.cell_m), 9);
  EXPECT_NEAR(uavplan::mission::battery_range_cells(m.uav, m.grid.cell_m), 9.99975, 1e-12);
}

TEST(BatteryRange, MinBatteryReservesPartOfTheCharge) {
  Mission m;
  m.uav.min_battery = 0.3;  // 70 % of 10 cells
  EXPECT_EQ(uavplan::mission::battery_range_moves(m.uav, m.grid.cell_m), 7);
  m.uav.min_battery = 0.35;
  EXPECT_EQ(uavplan::mission::battery_range_moves(m.uav, m.grid.cell_m), 6);
}

}  // namespace
