#include "render/detail/figure.hpp"

#include <algorithm>
#include <cstdio>

namespace uavplan::render::detail {

bool paper_radio(const mission::Mission& m) {
  return m.radio.model == channel::RadioModel::free_space &&
         std::none_of(m.base_stations.begin(), m.base_stations.end(),
                      [](const channel::BaseStation& b) { return b.antenna.has_value(); });
}

double fig_scale(const FigureOptions& o) {
  return std::min(o.width_px / 1000.0, o.height_px / 750.0);
}

Axes standard_axes(const FigureOptions& o, double right_extra) {
  const double s = fig_scale(o);
  Axes a;
  a.left = 95.0 * s;
  a.right = o.width_px - (30.0 + right_extra) * s;
  a.top = 62.0 * s;
  a.bottom = o.height_px - 78.0 * s;
  return a;
}

std::string fmt(const char* f, double v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

}  // namespace uavplan::render::detail
