// export/detail/common — what both exporters share: the geo frame (or the /origin error), the
// WGS84 text of a world point, the pads of the power stations and the corners of a no-fly cell.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "export/export.hpp"
#include "geometry/grid.hpp"
#include "mission/geo.hpp"
#include "mission/mission.hpp"

namespace uavplan::exporter::detail {

/// Decimals of latitudes/longitudes (1e-10° ≈ 0.01 mm) and of heights (0.1 mm).
inline constexpr int kDegreeDecimals = 10;
inline constexpr int kMetreDecimals = 4;

/// The mission's frame; mission::InputError naming /origin when options.origin is absent.
mission::GeoFrame require_frame(const mission::Mission& mission, const ExportOptions& options);

/// The file name messages use for the mission / the plan.
std::string mission_name(const mission::Mission& mission);
std::string plan_name(const ExportOptions& options);

/// World-frame centre of the pad of a macro cell (where the planner takes off and lands).
Eigen::Vector2d pad_center_W(const geometry::GridSpec& grid, const geometry::MacroCell& cell);

/// Power-station pads: the start first, then power_stations in order, each cell once.
std::vector<geometry::MacroCell> power_station_cells(const mission::Mission& mission);

/// A no-fly cell's corners counter-clockwise from the south-west one (x east, y north).
std::vector<Eigen::Vector2d> cell_corners_ccw(const geometry::GridSpec& grid,
                                              const geometry::MacroCell& cell);

}  // namespace uavplan::exporter::detail
