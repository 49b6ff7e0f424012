// Writes the export fixture's QGroundControl legs (export_fixtures.hpp) to the folder given as
// the only argument, for mavlink_check.mjs (ctest Export.MavlinkCheck).
#include <cstdio>
#include <exception>
#include <filesystem>

#include "export/export.hpp"
#include "tests/export/export_fixtures.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: write_example_legs DIR\n");
    return 2;
  }
  try {
    const auto m = uavplan::testing::export_mission();
    const auto legs = uavplan::exporter::export_qgc(m, uavplan::testing::export_plan(m),
                                                    uavplan::testing::export_options());
    uavplan::exporter::write_qgc(legs, argv[1]);
    std::printf("wrote %zu legs to %s\n", legs.legs.size(), argv[1]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "write_example_legs: %s\n", e.what());
    return 1;
  }
  return 0;
}
