// The mission reader on SPEC "Several UAVs sharing power stations": `fleet` entries, stations
// with pads, uav.separation_m, and one clear error (file, JSON pointer, expectation) for each
// kind of bad fleet input.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "mission/mission_io.hpp"

namespace {

using uavplan::mission::InputError;
using uavplan::mission::Mission;
using uavplan::mission::parse_mission;
namespace geometry = uavplan::geometry;

constexpr const char* kFleet = R"({
  "uav": { "separation_m": 45, "recharge_s": 120 },
  "fleet": [ { "id": "u1", "start": [1, 1], "destination": [14, 14] },
             { "id": "u2", "start": [2, 2], "destination": [14, 10], "depart_s": 30 } ],
  "power_stations": [[1, 1], { "cell": [8, 7], "pads": 2 }, [14, 14]]
})";

std::string error_of(const std::string& text) {
  try {
    (void)parse_mission(text, "f.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(FleetMission, ReadsUavsPadsAndSeparation) {
  const Mission m = parse_mission(kFleet, "f.json");
  ASSERT_EQ(m.fleet.size(), 2u);
  EXPECT_EQ(m.fleet[0].id, "u1");
  EXPECT_EQ(m.fleet[0].start, (geometry::MacroCell{1, 1}));
  EXPECT_EQ(m.fleet[0].destination, (geometry::MacroCell{14, 14}));
  EXPECT_EQ(m.fleet[0].depart_s, 0.0);
  EXPECT_EQ(m.fleet[1].depart_s, 30.0);
  // start / destination are the first UAV's.
  EXPECT_EQ(m.start, m.fleet[0].start);
  EXPECT_EQ(m.destination, m.fleet[0].destination);
  EXPECT_EQ(m.uav.separation_m, 45.0);
  ASSERT_EQ(m.power_stations.size(), 3u);
  EXPECT_EQ(m.power_station_pads, (std::vector<int>{1, 2, 1}));
  EXPECT_EQ(m.pads_at({8, 7}), 2);
  EXPECT_EQ(m.pads_at({14, 10}), 1);        // a destination that is no listed station: one pad
  EXPECT_TRUE(m.is_power_station({2, 2}));  // every UAV's start is a station
  EXPECT_FALSE(m.is_power_station({14, 10}));
  const Mission u2 = m.for_uav(1);
  EXPECT_TRUE(u2.fleet.empty());
  EXPECT_EQ(u2.start, (geometry::MacroCell{2, 2}));
  EXPECT_EQ(u2.destination, (geometry::MacroCell{14, 10}));
}

TEST(FleetMission, DefaultsWithoutAFleet) {
  const Mission m = parse_mission(R"({"start": [1, 1], "destination": [3, 3],
                                      "power_stations": [[2, 2]]})",
                                  "m.json");
  EXPECT_TRUE(m.fleet.empty());
  EXPECT_EQ(m.uav.separation_m, 30.0);
  EXPECT_EQ(m.power_station_pads, (std::vector<int>{1}));
  EXPECT_EQ(m.for_uav(0).start, m.start);
}

TEST(FleetMission, BadInputNamesThePointer) {
  EXPECT_EQ(error_of(R"({"fleet": []})"),
            "f.json: /fleet: expected at least one UAV { id, start, destination, depart_s }, "
            "got []");
  EXPECT_EQ(error_of(R"({"start": [1, 1], "fleet": [{"id": "a", "start": [1, 1],
                        "destination": [2, 2]}]})"),
            "f.json: /start: expected no /start with a /fleet (each UAV has its own start and "
            "destination)");
  EXPECT_EQ(error_of(R"({"fleet": [{"id": "a", "start": [1, 1], "destination": [2, 2]},
                                   {"id": "a", "start": [3, 3], "destination": [4, 4]}]})"),
            "f.json: /fleet/1/id: expected a unique UAV id, got \"a\" again (first at "
            "/fleet/0/id)");
  EXPECT_EQ(error_of(R"({"fleet": [{"id": "a", "start": [1, 1], "destination": [1, 1]}]})"),
            "f.json: /fleet/0/destination: expected a cell other than the UAV's start [1, 1], "
            "got [1, 1]");
  EXPECT_THAT(error_of(R"({"fleet": [{"id": "a", "start": [1, 1], "destination": [2, 2],
                                      "depart_s": -1}]})"),
              ::testing::StartsWith("f.json: /fleet/0/depart_s: expected a number in [0, "));
  EXPECT_THAT(error_of(R"({"fleet": [{"id": "a", "start": [1, 1], "destinaton": [2, 2]}]})"),
              ::testing::StartsWith("f.json: /fleet/0"));
  EXPECT_THAT(error_of(R"({"fleet": [{"id": "a", "start": [1, 1], "destination": [2, 2]}],
                          "no_fly_cells": [[2, 2]]})"),
              ::testing::HasSubstr("/no_fly_cells/0: expected a cell other than the destination "
                                   "[2, 2] of UAV \"a\" (/fleet/0/destination)"));
  EXPECT_THAT(error_of(R"({"start": [1, 1], "destination": [2, 2],
                          "power_stations": [{"cell": [3, 3], "pads": 0}]})"),
              ::testing::StartsWith("f.json: /power_stations/0/pads: expected an integer in [1, "));
  EXPECT_THAT(error_of(R"({"start": [1, 1], "destination": [2, 2],
                          "power_stations": [{"pads": 2}]})"),
              ::testing::StartsWith("f.json: /power_stations/0: expected a power station"));
  EXPECT_THAT(error_of(R"({"start": [1, 1], "destination": [2, 2],
                          "uav": {"separation_m": "far"}})"),
              ::testing::StartsWith("f.json: /uav/separation_m: expected a number"));
}

}  // namespace
