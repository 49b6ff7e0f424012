#include "mission/mission.hpp"

#include <algorithm>

namespace uavplan::mission {

const char* to_string(CoarseMethod m) {
  switch (m) {
    case CoarseMethod::paper:
      return "paper";
    case CoarseMethod::energy:
      return "energy";
    case CoarseMethod::exact:
      return "exact";
  }
  return "?";
}

const char* to_string(FineMethod m) { return m == FineMethod::q ? "q" : "exact"; }

std::optional<CoarseMethod> coarse_method_from_string(const std::string& s) {
  if (s == "paper") return CoarseMethod::paper;
  if (s == "energy") return CoarseMethod::energy;
  if (s == "exact") return CoarseMethod::exact;
  return std::nullopt;
}

std::optional<FineMethod> fine_method_from_string(const std::string& s) {
  if (s == "q") return FineMethod::q;
  if (s == "exact") return FineMethod::exact;
  return std::nullopt;
}

bool Mission::is_power_station(const geometry::MacroCell& c) const {
  return c == start ||
         std::find(power_stations.begin(), power_stations.end(), c) != power_stations.end();
}

bool Mission::is_no_fly_cell(const geometry::MacroCell& c) const {
  return std::find(no_fly_cells.begin(), no_fly_cells.end(), c) != no_fly_cells.end();
}

bool large_mission(const Mission& m) {
  constexpr std::size_t kOldMaxStations = 11'000;
  constexpr std::size_t kLargeCells = 250'000;
  return m.base_stations.size() > kOldMaxStations || m.grid.macro_count() > kLargeCells;
}

}  // namespace uavplan::mission
