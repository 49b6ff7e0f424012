#include "fine/smoothing.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <nlopt.hpp>
#include <stdexcept>

#include "mission/uav_model.hpp"

namespace uavplan::fine {

double path_energy(std::span<const Eigen::Vector3d> pts, const mission::UavParams& uav) {
  double e = 0.0;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i)
    e += mission::segment_energy(uav, pts[i], pts[i + 1]);
  return e;
}

double path_length_m(std::span<const Eigen::Vector3d> pts) {
  double l = 0.0;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) l += (pts[i + 1] - pts[i]).norm();
  return l;
}

double path_time_s(std::span<const Eigen::Vector3d> pts, const mission::UavParams& uav) {
  return mission::flight_time_s(uav, path_length_m(pts));
}

geometry::Box macro_bounds_W(const geometry::GridSpec& grid, const geometry::MacroCell& cell,
                             double top_m) {
  const Eigen::Vector2d o = geometry::macro_origin_W(grid, cell);
  return {Eigen::Vector3d(o.x(), o.y(), 0.0),
          Eigen::Vector3d(o.x() + grid.cell_m, o.y() + grid.cell_m, top_m)};
}

namespace {

const char* result_name(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS:
      return "success";
    case nlopt::STOPVAL_REACHED:
      return "stopval_reached";
    case nlopt::FTOL_REACHED:
      return "ftol_reached";
    case nlopt::XTOL_REACHED:
      return "xtol_reached";
    case nlopt::MAXEVAL_REACHED:
      return "maxeval_reached";
    case nlopt::MAXTIME_REACHED:
      return "maxtime_reached";
    default:
      return "failure";
  }
}

struct Problem {
  const FreeSpace* space;
  const mission::UavParams* uav;
  std::vector<Eigen::Vector3d> pts;  // endpoints fixed, interior overwritten from x
  int evaluations{0};
};

/// Objective: SPEC energy of the polyline, +inf (as a huge value: SBPLX needs finite numbers)
/// when a segment is not free, so the best point NLopt keeps is always feasible.
double objective(unsigned n, const double* x, double* grad, void* data) {
  (void)grad;  // derivative-free
  auto* p = static_cast<Problem*>(data);
  ++p->evaluations;
  for (unsigned i = 0; i < n / 3; ++i) {
    p->pts[i + 1] = Eigen::Vector3d(x[3 * i], x[3 * i + 1], x[3 * i + 2]);
  }
  for (std::size_t i = 0; i + 1 < p->pts.size(); ++i) {
    if (!p->space->segment_free(p->pts[i], p->pts[i + 1])) return 1e9;
  }
  return path_energy(p->pts, *p->uav);
}

}  // namespace

SmoothResult smooth_path(std::span<const Eigen::Vector3d> waypoints_W, const FreeSpace& space,
                         const mission::UavParams& uav, const SmoothParams& params,
                         const std::optional<geometry::Box>& bounds_W) {
  if (waypoints_W.size() < 2) throw std::invalid_argument("smooth_path: needs at least 2 points");
  for (std::size_t i = 0; i + 1 < waypoints_W.size(); ++i) {
    if (!space.segment_free(waypoints_W[i], waypoints_W[i + 1])) {
      throw std::invalid_argument("smooth_path: input segment " + std::to_string(i) +
                                  " is not free");
    }
  }
  if (params.max_evaluations < 0 || !(params.xtol_m > 0.0) || !(params.initial_step_m > 0.0)) {
    throw std::invalid_argument(
        "smooth_path: needs max_evaluations >= 0, xtol_m > 0, initial_step_m > 0");
  }
  SmoothResult res;
  res.energy_before = path_energy(waypoints_W, uav);
  std::vector<Eigen::Vector3d> pts;
  // 0. Drop repeated and collinear-interior points: same polyline, fewer variables.
  for (const Eigen::Vector3d& p : waypoints_W) {
    if (!pts.empty() && (p - pts.back()).norm() < 1e-9) continue;
    if (pts.size() >= 2) {
      const Eigen::Vector3d d1 = pts.back() - pts[pts.size() - 2];
      const Eigen::Vector3d d2 = p - pts.back();
      if (d1.cross(d2).norm() <= 1e-9 * d1.norm() * d2.norm() && d1.dot(d2) > 0.0 &&
          space.segment_free(pts[pts.size() - 2], p)) {
        pts.back() = p;
        continue;
      }
    }
    pts.push_back(p);
  }
  if (pts.size() == 1) pts.push_back(pts.front());
  // 1. Greedy shortcutting: from each kept point jump to the farthest point with a free straight
  //    segment. A straight segment is never longer and never climbs more than the sub-path it
  //    replaces, so energy cannot rise.
  if (params.shortcut && pts.size() > 2) {
    std::vector<Eigen::Vector3d> cut{pts.front()};
    std::size_t i = 0;
    while (i + 1 < pts.size()) {
      std::size_t j = pts.size() - 1;
      while (j > i + 1 && !space.segment_free(pts[i], pts[j])) --j;
      cut.push_back(pts[j]);
      i = j;
    }
    pts = std::move(cut);
  }
  res.nlopt_result = "skipped";
  // 2. NLopt over the interior points.
  const std::size_t interior = pts.size() - 2;
  if (params.use_nlopt && interior > 0 && params.max_evaluations > 0) {
    const auto dim = static_cast<unsigned>(3 * interior);
    nlopt::opt opt(nlopt::LN_SBPLX, dim);
    std::vector<double> x(dim), lo(dim), hi(dim);
    for (std::size_t i = 0; i < interior; ++i) {
      for (int k = 0; k < 3; ++k) {
        x[3 * i + static_cast<std::size_t>(k)] = pts[i + 1][k];
        double l = -std::numeric_limits<double>::infinity();
        double h = std::numeric_limits<double>::infinity();
        if (bounds_W) {
          l = bounds_W->min_m[k];
          h = bounds_W->max_m[k];
        }
        if (k == 2) l = std::max(l, 0.0);  // never below the ground
        lo[3 * i + static_cast<std::size_t>(k)] = std::min(l, pts[i + 1][k]);
        hi[3 * i + static_cast<std::size_t>(k)] = std::max(h, pts[i + 1][k]);
      }
    }
    Problem prob{&space, &uav, pts, 0};
    opt.set_lower_bounds(lo);
    opt.set_upper_bounds(hi);
    opt.set_min_objective(objective, &prob);
    opt.set_xtol_abs(params.xtol_m);
    opt.set_maxeval(params.max_evaluations);
    opt.set_initial_step(params.initial_step_m);
    double f = objective(dim, x.data(), nullptr, &prob);
    const double f0 = f;
    std::vector<double> best = x;
    try {
      const nlopt::result r = opt.optimize(x, f);
      res.nlopt_result = result_name(r);
    } catch (const nlopt::roundoff_limited&) {
      // Often usable: x holds the best point found so far.
      res.roundoff_limited = true;
      res.nlopt_result = "roundoff_limited";
    } catch (const std::exception& e) {
      res.nlopt_result = std::string("exception: ") + e.what();
      x = best;
      f = f0;
    }
    res.evaluations = prob.evaluations;
    // Keep NLopt's point only when it is better and (re-checked) free.
    std::vector<Eigen::Vector3d> cand = pts;
    for (std::size_t i = 0; i < interior; ++i) {
      cand[i + 1] = Eigen::Vector3d(x[3 * i], x[3 * i + 1], x[3 * i + 2]);
    }
    bool ok = f < f0;
    for (std::size_t i = 0; ok && i + 1 < cand.size(); ++i)
      ok = space.segment_free(cand[i], cand[i + 1]);
    if (ok && path_energy(cand, uav) < path_energy(pts, uav)) pts = std::move(cand);
  }
  res.waypoints_W = std::move(pts);
  res.energy_after = path_energy(res.waypoints_W, uav);
  res.length_m = path_length_m(res.waypoints_W);
  res.time_s = path_time_s(res.waypoints_W, uav);
  return res;
}

}  // namespace uavplan::fine
