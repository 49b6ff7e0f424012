#include "geometry/shapes.hpp"

#include <algorithm>
#include <array>
#include <cstddef>

namespace uavplan::geometry {

double segment_box_distance_m(const Box& b, const Eigen::Vector3d& p0, const Eigen::Vector3d& p1) {
  // Along p(t) = p0 + t·d, t ∈ [0, 1], the squared distance to the box is
  //   f(t) = Σ_k max(lo_k − p_k(t), 0, p_k(t) − hi_k)²,
  // convex and piecewise quadratic: on each piece every axis is below, inside or above its slab.
  // The pieces end where a coordinate crosses a face plane (≤ 6 breakpoints), so minimising the
  // quadratic of each piece in closed form gives the exact minimum.
  const Eigen::Vector3d d = p1 - p0;
  std::array<double, 8> ts{};
  std::size_t n = 0;
  ts[n++] = 0.0;
  for (int k = 0; k < 3; ++k) {
    if (d[k] == 0.0) continue;  // parallel to the faces of this axis: no breakpoint
    const std::array<double, 2> planes{b.min_m[k], b.max_m[k]};
    for (const double plane : planes) {
      const double t = (plane - p0[k]) / d[k];
      if (!(t > 0.0 && t < 1.0)) continue;
      // Insertion into the sorted prefix (at most 8 values; std::sort trips GCC 12's
      // -Warray-bounds on so small an array).
      std::size_t j = n++;
      for (; j > 0 && ts[j - 1] > t; --j) ts[j] = ts[j - 1];
      ts[j] = t;
    }
  }
  ts[n++] = 1.0;
  // The ends exactly as points (for a degenerate segment the only value).
  double best = std::min(distance_to_box_m(b, p0), distance_to_box_m(b, p1));
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double t0 = ts[i], t1 = ts[i + 1];
    // Which face plane each axis measures from on this piece (none when inside the slab).
    const double tm = 0.5 * (t0 + t1);
    double a2 = 0.0, a1 = 0.0;  // f(t) = a2·t² + 2·a1·t + const on the piece
    for (int k = 0; k < 3; ++k) {
      const double x = p0[k] + tm * d[k];
      double plane = 0.0;
      if (x < b.min_m[k]) {
        plane = b.min_m[k];
      } else if (x > b.max_m[k]) {
        plane = b.max_m[k];
      } else {
        continue;
      }
      a2 += d[k] * d[k];
      a1 += d[k] * (p0[k] - plane);
    }
    const double t = a2 > 0.0 ? std::clamp(-a1 / a2, t0, t1) : tm;
    best = std::min(best, distance_to_box_m(b, p0 + t * d));
  }
  return best;
}

}  // namespace uavplan::geometry
