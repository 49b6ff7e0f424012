// What test_render and test_render_fleet share: the PNG reader (decodes a PNG the renderer wrote
// with cairo and reads its pixels as render::Rgb8, so that a test can look where the camera or
// the figure layout says things are; one definition of "near") and the 4 × 4 area both draw on.
#pragma once

#include <cairo.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>

#include "mission/mission.hpp"
#include "render/render.hpp"

namespace uavplan::render::test {

/// 4 × 4 cells of 100 m, fine 4 × 4 × {10, 20, 30} m, start (0, 0), destination (3, 3); nothing
/// else (each test adds its stations, cells and boxes).
inline mission::Mission four_by_four(const std::string& name) {
  mission::Mission m;
  m.name = name;
  m.grid.rows = 4;
  m.grid.cols = 4;
  m.grid.cell_m = 100.0;
  m.grid.fine_rows = 4;
  m.grid.fine_cols = 4;
  m.grid.altitudes_m = {10.0, 20.0, 30.0};
  m.start = {0, 0};
  m.destination = {3, 3};
  return m;
}

/// A decoded PNG (owns the cairo surface).
class Png {
 public:
  explicit Png(const std::filesystem::path& p)
      : s_(cairo_image_surface_create_from_png(p.c_str())) {}
  ~Png() { cairo_surface_destroy(s_); }
  Png(const Png&) = delete;
  Png& operator=(const Png&) = delete;
  bool ok() const { return cairo_surface_status(s_) == CAIRO_STATUS_SUCCESS; }
  int width() const { return cairo_image_surface_get_width(s_); }
  int height() const { return cairo_image_surface_get_height(s_); }
  /// The pixel at column x, row y (cairo's ARGB32, alpha dropped).
  Rgb8 at(int x, int y) const {
    const unsigned char* d = cairo_image_surface_get_data(s_);
    const int stride = cairo_image_surface_get_stride(s_);
    std::uint32_t w = 0;
    std::memcpy(&w, d + static_cast<std::ptrdiff_t>(y) * stride + 4 * x, 4);
    return {static_cast<std::uint8_t>(w >> 16), static_cast<std::uint8_t>(w >> 8),
            static_cast<std::uint8_t>(w)};
  }
  /// The pixel that holds the image point p (pixel units, y down).
  Rgb8 at(const Eigen::Vector2d& p) const {
    return at(static_cast<int>(std::floor(p.x())), static_cast<int>(std::floor(p.y())));
  }
  /// Pixels within tol (per channel) of c, in the rows [y0, y1) (all rows by default).
  int count(Rgb8 c, int tol, int y0 = 0, int y1 = -1) const {
    int n = 0;
    for (int y = y0; y < (y1 < 0 ? height() : y1); ++y) {
      for (int x = 0; x < width(); ++x) n += near(at(x, y), c, tol) ? 1 : 0;
    }
    return n;
  }
  /// a and b within tol per channel.
  static bool near(Rgb8 a, Rgb8 b, int tol) {
    return std::abs(a.r - b.r) <= tol && std::abs(a.g - b.g) <= tol && std::abs(a.b - b.b) <= tol;
  }

 private:
  cairo_surface_t* s_;
};

}  // namespace uavplan::render::test
