#include "export/detail/common.hpp"

#include <algorithm>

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

void write_qgc(const QgcExport& legs, const std::filesystem::path& dir) {
  for (const QgcLeg& leg : legs.legs) util::write_file_atomic(dir / leg.file_name, leg.text);
}

void write_geojson(const std::string& text, const std::filesystem::path& dir) {
  util::write_file_atomic(dir / "plan.geojson", text);
}

}  // namespace uavplan::exporter
