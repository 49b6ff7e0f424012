// Colour maps shared by the 3D image and the figures: matplotlib's "plasma" (battery) and
// "viridis" (SNR), as 11 control points interpolated linearly in sRGB (a visually faithful
// approximation of the 256-entry tables).
#include <algorithm>
#include <array>
#include <cmath>

#include "render/render.hpp"

namespace uavplan::render {
namespace {

using Table = std::array<Rgb8, 11>;

Rgb8 lookup(const Table& t, double x) {
  if (!std::isfinite(x)) x = 0.0;
  x = std::clamp(x, 0.0, 1.0) * 10.0;
  const auto i = std::min(9, static_cast<int>(std::floor(x)));
  const double f = x - i;
  const Rgb8& a = t[static_cast<std::size_t>(i)];
  const Rgb8& b = t[static_cast<std::size_t>(i + 1)];
  auto mix = [f](std::uint8_t p, std::uint8_t q) {
    return static_cast<std::uint8_t>(std::lround(p + f * (q - p)));
  };
  return {mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b)};
}

constexpr Table kPlasma{{{13, 8, 135},
                         {65, 4, 157},
                         {106, 0, 168},
                         {143, 13, 164},
                         {177, 42, 144},
                         {204, 71, 120},
                         {225, 100, 98},
                         {242, 132, 75},
                         {252, 166, 54},
                         {252, 206, 37},
                         {240, 249, 33}}};

constexpr Table kViridis{{{68, 1, 84},
                          {72, 36, 117},
                          {65, 68, 135},
                          {53, 95, 141},
                          {42, 120, 142},
                          {33, 145, 140},
                          {34, 168, 132},
                          {68, 191, 112},
                          {122, 209, 81},
                          {189, 223, 38},
                          {253, 231, 37}}};

}  // namespace

Rgb8 battery_color(double battery) { return lookup(kPlasma, battery); }
Rgb8 viridis(double t) { return lookup(kViridis, t); }

}  // namespace uavplan::render
