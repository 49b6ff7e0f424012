// Writes the missions of the planner's studies as files, for scripts/plan-digests.sh: the random
// missions of planner_random_test.cpp (random-SEED.json, seeds 1..100) and the small fixture of
// planner_fixtures.hpp (small.json). Usage: write_random_missions DIR
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "planner_fixtures.hpp"
#include "random_missions.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: write_random_missions DIR\n");
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  std::filesystem::create_directories(dir);
  const auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name, std::ios::binary) << text;
  };
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    write("random-" + std::to_string(seed) + ".json", uavplan::fixtures::random_mission_json(seed));
  }
  write("small.json", uavplan::fixtures::small_mission_json());
  return 0;
}
