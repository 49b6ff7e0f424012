// make_scale_mission — writes a scale mission (bench/planner/scale_mission.hpp) as a mission file.
// Usage: make_scale_mission N [SEED] [-o FILE] [--coarse paper|energy|exact] [--ps P] [--no-fly P]
//        [--lattice M] [--tx-dbm P]
// The same N and seed give the same file, byte for byte. Standard library only.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

#include "bench/planner/scale_mission.hpp"

int main(int argc, char** argv) {
  uavplan::bench::ScaleSpec s;
  std::string out;
  int positional = 0;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto next = [&]() -> std::string {
        if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
        return argv[++i];
      };
      if (a == "-o") {
        out = next();
      } else if (a == "--coarse") {
        s.coarse_method = next();
      } else if (a == "--ps") {
        s.power_station_p = std::stod(next());
      } else if (a == "--no-fly") {
        s.no_fly_p = std::stod(next());
      } else if (a == "--tx-dbm") {
        s.tx_power_dbm = std::stod(next());
      } else if (a == "--lattice") {
        s.lattice_m = std::stod(next());
      } else if (positional == 0) {
        s.n = std::stoi(a);
        ++positional;
      } else if (positional == 1) {
        s.seed = std::stoull(a);
        ++positional;
      } else {
        throw std::invalid_argument("unexpected argument " + a);
      }
    }
    if (positional == 0 || s.n < 4 || s.n > 2000 || !(s.lattice_m > 0.0))
      throw std::invalid_argument("expected N in [4, 2000] and a positive lattice");
  } catch (const std::exception& e) {
    std::cerr << "make_scale_mission: " << e.what()
              << "\nusage: make_scale_mission N [SEED] [-o FILE] [--coarse METHOD] [--ps P] "
                 "[--no-fly P] [--lattice M] [--tx-dbm P]\n";
    return 2;
  }
  const std::string json = uavplan::bench::scale_mission_json(s);
  if (out.empty()) {
    std::cout << json;
  } else {
    std::ofstream f(out, std::ios::binary);
    f << json;
    if (!f) {
      std::cerr << "make_scale_mission: cannot write " << out << '\n';
      return 2;
    }
  }
  return 0;
}
