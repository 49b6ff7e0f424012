// Test support shared by tests/mission and tests/app: a scratch folder per test and the SPEC
// example mission as a JSON value to mutate.
#pragma once

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace uavplan::testing {

/// A fresh folder under the system temp dir, removed with everything in it on destruction.
class TempDir {
 public:
  TempDir() {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            ("uavplan-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }

  /// Writes `text` to path()/name (creating sub-folders) and returns the file's path.
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    const auto p = path_ / name;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }

 private:
  std::filesystem::path path_;
};

/// SPEC's example mission (without the optional octomap), valid as it stands.
inline nlohmann::json spec_example() {
  return nlohmann::json::parse(R"({
  "name": "paper-16km",
  "seed": 1,
  "grid":  { "rows": 20, "cols": 20, "cell_m": 800,
             "fine": { "rows": 20, "cols": 20, "altitudes_m": [40, 60, 80, 100, 120] } },
  "uav":   { "speed_mps": 13.333333333333334, "endurance_s": 600, "min_battery": 0.0,
             "climb_s_per_m": 0.05, "safety_radius_m": 2.0, "recharge_s": 0 },
  "start": [1, 1],
  "destination": [14, 14],
  "power_stations": [[1, 1], [2, 2], [14, 14]],
  "no_fly_cells": [[13, 15]],
  "no_fly_zones": [ { "center_m": [5200, 9100], "radius_m": 600, "top_m": 500 } ],
  "obstacles":    [ { "min_m": [1000, 1000, 0], "max_m": [1040, 1080, 70] } ],
  "radio": { "carrier_hz": 2.0e9, "bandwidth_hz": 2.0e7, "noise_dbm": -94.0,
             "min_snr_db": 10.0, "min_sinr_db": null },
  "base_stations": [
    { "id": "g1", "type": "ground", "position_m": [2400, 2400, 25], "tx_power_dbm": 20 },
    { "id": "a1", "type": "aerial", "position_m": [9000, 6000, 300], "tx_power_dbm": 20 }
  ],
  "coarse": { "method": "energy", "episodes": 100000, "gamma": 0.9, "alpha": 0.1,
              "rewards": { "power_station": 1, "regular": -0.1, "destination": 1000, "no_fly": -30 } },
  "fine":   { "method": "q" }
})");
}

}  // namespace uavplan::testing
