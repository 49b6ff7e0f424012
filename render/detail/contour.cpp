#include "render/detail/contour.hpp"

#include <stdexcept>

namespace uavplan::render::detail {

std::vector<ContourSegment> marching_squares(std::span<const std::uint8_t> mask, int nx, int ny) {
  if (nx < 0 || ny < 0 || mask.size() != static_cast<std::size_t>(nx) * ny) {
    throw std::invalid_argument("marching_squares: mask size is not nx * ny");
  }
  std::vector<ContourSegment> out;
  for (int j = 0; j + 1 < ny; ++j) {
    for (int i = 0; i + 1 < nx; ++i) {
      const auto at = [&](int di, int dj) {
        return mask[static_cast<std::size_t>(j + dj) * nx + i + di] != 0;
      };
      // Corners: 1 top-left (i, j), 2 top-right, 4 bottom-right, 8 bottom-left.
      const int code =
          (at(0, 0) ? 1 : 0) | (at(1, 0) ? 2 : 0) | (at(1, 1) ? 4 : 0) | (at(0, 1) ? 8 : 0);
      if (code == 0 || code == 15) continue;
      // Edge midpoints: top (0), right (1), bottom (2), left (3).
      const double ex[4] = {i + 0.5, i + 1.0, i + 0.5, static_cast<double>(i)};
      const double ey[4] = {static_cast<double>(j), j + 0.5, j + 1.0, j + 0.5};
      const auto seg = [&](int e0, int e1) { out.push_back({ex[e0], ey[e0], ex[e1], ey[e1]}); };
      switch (code) {
        case 1:
        case 14:
          seg(3, 0);
          break;
        case 2:
        case 13:
          seg(0, 1);
          break;
        case 3:
        case 12:
          seg(3, 1);
          break;
        case 4:
        case 11:
          seg(1, 2);
          break;
        case 6:
        case 9:
          seg(0, 2);
          break;
        case 7:
        case 8:
          seg(3, 2);
          break;
        case 5:
          seg(3, 0);
          seg(1, 2);
          break;
        case 10:
          seg(0, 1);
          seg(3, 2);
          break;
        default:
          break;
      }
    }
  }
  return out;
}

}  // namespace uavplan::render::detail
