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
  if (c == start ||
      std::find(power_stations.begin(), power_stations.end(), c) != power_stations.end()) {
    return true;
  }
  return std::any_of(fleet.begin(), fleet.end(), [&c](const FleetUav& u) { return u.start == c; });
}

bool Mission::is_no_fly_cell(const geometry::MacroCell& c) const {
  return std::find(no_fly_cells.begin(), no_fly_cells.end(), c) != no_fly_cells.end();
}

bool large_mission(const Mission& m) {
  constexpr std::size_t kOldMaxStations = 11'000;
  constexpr std::size_t kLargeCells = 250'000;
  return m.base_stations.size() > kOldMaxStations || m.grid.macro_count() > kLargeCells;
}

int Mission::pads_at(const geometry::MacroCell& c) const {
  for (std::size_t i = 0; i < power_stations.size(); ++i) {
    if (power_stations[i] == c) return i < power_station_pads.size() ? power_station_pads[i] : 1;
  }
  return 1;
}

Mission Mission::for_uav(std::size_t index) const {
  if (fleet.empty()) return *this;
  Mission one = *this;
  one.fleet.clear();
  // Every UAV's start is a power station (docs/fleet.md), for the others too.
  for (const FleetUav& u : fleet) {
    if (std::find(one.power_stations.begin(), one.power_stations.end(), u.start) ==
        one.power_stations.end()) {
      one.power_stations.push_back(u.start);
      one.power_station_pads.push_back(1);
    }
  }
  one.start = fleet.at(index).start;
  one.destination = fleet.at(index).destination;
  return one;
}

}  // namespace uavplan::mission
