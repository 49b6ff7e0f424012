// mission — the mission as typed values (SPEC "Mission file"), with every optional field's
// default, and the strict reader that turns a JSON file into one or into a precise error.
//
// The value types here are what every layer above the leaves consumes; the JSON reading
// (nlohmann-json, private) lives in mission_io.cpp (API: mission_io.hpp). Defaults and their
// sources in the paper are listed in docs/mission.md ("Defaults"), linked from README.md.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "channel/channel.hpp"
#include "geometry/grid.hpp"
#include "geometry/shapes.hpp"
#include "mission/geo.hpp"
#include "mission/uav_model.hpp"
#include "util/input_error.hpp"

namespace uavplan::mission {

/// Coarse-layer reward table (paper §IV / Algorithm 1).
struct CoarseRewards {
  double power_station{1.0};
  double regular{-0.1};
  double destination{1000.0};
  double no_fly{-30.0};
};

enum class CoarseMethod { paper, energy, exact };
enum class FineMethod { q, exact };
const char* to_string(CoarseMethod m);
const char* to_string(FineMethod m);
std::optional<CoarseMethod> coarse_method_from_string(const std::string& s);
std::optional<FineMethod> fine_method_from_string(const std::string& s);

/// SPEC mission `coarse`: method and the paper's learning parameters.
struct CoarseConfig {
  CoarseMethod method{CoarseMethod::energy};
  std::int64_t episodes{100000};  ///< paper: N = 100 000
  double gamma{0.9};              ///< paper: γ = 0.9
  double alpha{0.1};              ///< paper: α = 0.1 (decayed per (s, a))
  CoarseRewards rewards;
};

/// SPEC mission `fine`.
struct FineConfig {
  FineMethod method{FineMethod::q};
};

/// Row counts of one station file, for `validate`'s summary (mission/station_file.hpp reads
/// them). rows = kept + other_radio + outside + duplicate.
struct StationFileCounts {
  std::size_t rows{0};  ///< data rows (the header and empty lines not counted)
  std::size_t kept{0};
  std::size_t other_radio{0};
  std::size_t outside{0};
  std::size_t duplicate{0};
  bool header{false};  ///< the file started with the header row
  friend bool operator==(const StationFileCounts&, const StationFileCounts&) = default;
};

/// One entry of SPEC `station_files`, as read: the file (resolved against the mission's folder)
/// and what became of its rows. Its towers are in Mission::base_stations.
struct StationFileSource {
  std::filesystem::path path;
  std::string format{"opencellid"};
  StationFileCounts counts;
};

/// One UAV of SPEC `fleet` ("Several UAVs sharing power stations"): it waits on the ground at
/// its start pad from depart_s on (it may take off later) and flies to its destination. Every UAV
/// of a fleet has the mission's `uav` parameters.
struct FleetUav {
  std::string id;             ///< unique within the fleet
  geometry::MacroCell start;  ///< a power station (its pad), left with a full battery
  geometry::MacroCell destination;
  double depart_s{0.0};  ///< earliest take-off, seconds of mission time
  friend bool operator==(const FleetUav&, const FleetUav&) = default;
};

/// A whole mission, validated: every cell inside the grid, sizes bounded, values finite.
struct Mission {
  std::string name{"mission"};
  std::uint64_t seed{1};
  geometry::GridSpec grid;
  UavParams uav;
  geometry::MacroCell start{1, 1};
  geometry::MacroCell destination{14, 14};
  std::vector<geometry::MacroCell> power_stations;  ///< as listed; the start is one implicitly
  /// Pads of each power_stations entry (same order and length; SPEC `{ "cell", "pads" }`,
  /// default 1). Only fleets use them: one UAV never competes for a pad.
  std::vector<int> power_station_pads;
  /// SPEC `fleet`: several UAVs instead of one; empty for a one-UAV mission. With a fleet,
  /// `start` and `destination` are the first UAV's (so that single-UAV code paths such as
  /// `validate` keep working) and every UAV's start is a power station.
  std::vector<FleetUav> fleet;
  std::vector<geometry::MacroCell> no_fly_cells;
  std::vector<geometry::NoFlyZone> no_fly_zones;
  std::vector<geometry::Box> obstacles;
  std::optional<std::filesystem::path> octomap_path;  ///< resolved against the mission's folder
  channel::RadioParams radio;
  /// Listed stations first, then the towers kept from station_files, in file order.
  std::vector<channel::BaseStation> base_stations;
  /// SPEC `origin`: the WGS84 position of the area's corner (none: a mission in metres only).
  std::optional<GeoOrigin> origin;
  std::vector<StationFileSource> station_files;  ///< SPEC `station_files`, in mission order
  CoarseConfig coarse;
  FineConfig fine;
  std::filesystem::path source;  ///< the file it was read from (empty when built in code)

  /// True when the cell is the start or listed as a power station.
  bool is_power_station(const geometry::MacroCell& c) const;
  /// True when the cell is listed in no_fly_cells.
  bool is_no_fly_cell(const geometry::MacroCell& c) const;
  /// Pads at the cell: its power_station_pads entry when listed, else 1 (a start or destination
  /// pad that is not listed as a station holds one UAV at a time).
  int pads_at(const geometry::MacroCell& c) const;
  /// The mission as one mission per UAV: for a fleet, a copy with that UAV's start and
  /// destination (and no fleet), every fleet start appended to power_stations (one pad) unless
  /// listed; for a one-UAV mission, itself.
  Mission for_uav(std::size_t index) const;
};

/// True for missions above every size the reader accepted before the lazy fine level: more than 11
/// 000 base stations (the reader's old limits: 1 000 listed + 10 000 from station files) or more
/// than 250 000 macro cells (500 × 500). `validate` adds its memory line and progress and budgets
/// its coverage lattice by the stations a sample looks at, and the images downsample, only for
/// these: every output of a smaller mission stays byte-identical.
bool large_mission(const Mission& m);

/// A rejected input (file, JSON pointer, expectation): util's one type, under the name the
/// readers of this layer document.
using InputError = util::InputError;

}  // namespace uavplan::mission
