// render/detail/contour — the outline of a yes/no raster by marching squares (the coverage
// map's min_snr_db contour). A pure function: no drawing, so that it can be tested on its own.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace uavplan::render::detail {

/// A straight piece of a contour in sample coordinates: sample (i, j) sits at (i, j).
struct ContourSegment {
  double x0{0}, y0{0}, x1{0}, y1{0};
  friend bool operator==(const ContourSegment&, const ContourSegment&) = default;
};

/// Marching squares over an nx × ny mask (row-major, mask[j·nx + i], nonzero = inside): for every
/// square of four neighbouring samples whose corners are not all alike, the segment(s) between
/// the midpoints of the square's edges that separate inside from outside — one, or two for the
/// saddles (diagonal corners alike), each cutting off its inside corner. Squares in row-major
/// order (j, then i). Throws std::invalid_argument unless mask.size() == nx·ny (nx, ny ≥ 0).
std::vector<ContourSegment> marching_squares(std::span<const std::uint8_t> mask, int nx, int ny);

}  // namespace uavplan::render::detail
