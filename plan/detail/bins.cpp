#include "plan/detail/bins.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace uavplan::plan::detail {

void Bins::add(int i, double x_lo, double y_lo, double x_hi, double y_hi, double margin_m) {
  const auto range = [&](double lo, double hi, int n) {
    const double a = std::floor((lo - margin_m) / g_.cell_m);
    const double b = std::floor((hi + margin_m) / g_.cell_m);
    return std::pair<int, int>{
        static_cast<int>(std::clamp(a, 0.0, n - 1.0)),
        b < 0.0 || a > n - 1.0 ? -1 : static_cast<int>(std::min(b, n - 1.0))};
  };
  const auto [c0, c1] = range(x_lo, x_hi, g_.cols);
  const auto [r0, r1] = range(y_lo, y_hi, g_.rows);
  for (int r = r0; r <= r1; ++r) {
    for (int c = c0; c <= c1; ++c) bins_[geometry::macro_index(g_, {r, c})].push_back(i);
  }
}

std::vector<int> Bins::query(double x_lo, double y_lo, double x_hi, double y_hi) const {
  std::vector<int> out;
  const auto range = [&](double lo, double hi, int n) {
    return std::pair<int, int>{
        static_cast<int>(std::clamp(std::floor(lo / g_.cell_m), 0.0, n - 1.0)),
        static_cast<int>(std::clamp(std::floor(hi / g_.cell_m), 0.0, n - 1.0))};
  };
  if (!(std::isfinite(x_lo) && std::isfinite(y_lo) && std::isfinite(x_hi) && std::isfinite(y_hi))) {
    return out;
  }
  const auto [c0, c1] = range(x_lo, x_hi, g_.cols);
  const auto [r0, r1] = range(y_lo, y_hi, g_.rows);
  for (int r = r0; r <= r1; ++r) {
    for (int c = c0; c <= c1; ++c) {
      const auto& b = bins_[geometry::macro_index(g_, {r, c})];
      out.insert(out.end(), b.begin(), b.end());
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace uavplan::plan::detail
