#include "export/detail/common.hpp"

#include <algorithm>
#include <string_view>
#include <vector>

#include "export/export.hpp"
#include "util/atomic_write.hpp"

namespace uavplan::exporter {

namespace detail {

std::string mission_name(const mission::Mission& mission) { return mission.source.string(); }

std::string plan_name(const ExportOptions& options) {
  return options.plan_file.empty() ? std::string("<plan>") : options.plan_file.string();
}

mission::GeoFrame require_frame(const mission::Mission& mission, const ExportOptions& options) {
  if (!options.origin)
    throw mission::InputError(mission_name(mission), "/origin",
                              "expected an origin { \"lat_deg\", \"lon_deg\", \"alt_m\" }: "
                              "exporting to WGS84 needs a geo-referenced mission");
  try {
    return mission::GeoFrame(*options.origin);
  } catch (const std::invalid_argument& e) {
    throw mission::InputError(mission_name(mission), "/origin", e.what());
  }
}

Eigen::Vector2d pad_center_W(const geometry::GridSpec& grid, const geometry::MacroCell& cell) {
  const geometry::FineCell pad = geometry::pad_cell(grid);
  return geometry::voxel_center_W(grid, cell, {pad.row, pad.col, 0}).head<2>();
}

std::vector<geometry::MacroCell> power_station_cells(const mission::Mission& mission) {
  std::vector<geometry::MacroCell> cells{mission.start};
  for (const auto& c : mission.power_stations)
    if (std::find(cells.begin(), cells.end(), c) == cells.end()) cells.push_back(c);
  return cells;
}

std::vector<Eigen::Vector2d> cell_corners_ccw(const geometry::GridSpec& grid,
                                              const geometry::MacroCell& cell) {
  const Eigen::Vector2d sw = geometry::macro_origin_W(grid, cell);
  const double s = grid.cell_m;
  return {sw, sw + Eigen::Vector2d(s, 0), sw + Eigen::Vector2d(s, s), sw + Eigen::Vector2d(0, s)};
}

}  // namespace detail

std::vector<LegSpan> battery_legs(const plan::Plan& plan) {
  std::vector<LegSpan> legs;
  if (plan.trajectory.empty()) return legs;
  std::size_t first = 0;
  for (std::size_t i = 1; i < plan.trajectory.size(); ++i) {
    if (plan.trajectory[i].event == plan::WaypointEvent::recharge) {
      legs.push_back({first, i});
      first = i;
    }
  }
  legs.push_back({first, plan.trajectory.size() - 1});
  return legs;
}

namespace {

/// True for the names export_qgc gives legs: "leg-" + two or more digits + ".plan".
bool is_leg_file_name(const std::string& name) {
  constexpr std::string_view prefix = "leg-", suffix = ".plan";
  if (name.size() < prefix.size() + 2 + suffix.size() || !name.starts_with(prefix) ||
      !name.ends_with(suffix))
    return false;
  const std::string_view digits(name.data() + prefix.size(),
                                name.size() - prefix.size() - suffix.size());
  return std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; });
}

}  // namespace

void write_qgc(const QgcExport& legs, const std::filesystem::path& dir) {
  for (const QgcLeg& leg : legs.legs) util::write_file_atomic(dir / leg.file_name, leg.text);
  // An earlier export with more legs left leg files this one does not overwrite: remove them,
  // or an operator loading the folder's legs in order would fly an old leg after the new ones.
  std::vector<std::filesystem::path> stale;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (!is_leg_file_name(name) || !entry.is_regular_file()) continue;
    const bool ours = std::any_of(legs.legs.begin(), legs.legs.end(),
                                  [&](const QgcLeg& leg) { return leg.file_name == name; });
    if (!ours) stale.push_back(entry.path());
  }
  for (const auto& path : stale) std::filesystem::remove(path);
}

void write_geojson(const std::string& text, const std::filesystem::path& dir) {
  util::write_file_atomic(dir / "plan.geojson", text);
}

}  // namespace uavplan::exporter
