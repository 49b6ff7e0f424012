// plan/detail/bins — the verifier's per-macro-cell bins of boxes and zones, so that a sample
// looks only at nearby shapes. Units: metres, world frame.
#pragma once

#include <vector>

#include "geometry/grid.hpp"

namespace uavplan::plan::detail {

class Bins {
 public:
  Bins(const geometry::GridSpec& g) : g_(g), bins_(g.macro_count()) {}

  /// Adds item i covering [lo, hi] in (x, y), grown by margin_m.
  void add(int i, double x_lo, double y_lo, double x_hi, double y_hi, double margin_m);

  /// Items of every macro cell overlapping the (x, y) rectangle [lo, hi], each once, sorted.
  std::vector<int> query(double x_lo, double y_lo, double x_hi, double y_hi) const;

 private:
  const geometry::GridSpec& g_;
  std::vector<std::vector<int>> bins_;
};

}  // namespace uavplan::plan::detail
