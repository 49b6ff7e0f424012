#include "fine/fine_mdp.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <stdexcept>

namespace uavplan::fine {

using geometry::FineCell;
using geometry::GridSpec;
using geometry::Move;
using geometry::Voxel;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void check_uav(const mission::UavParams& uav) {
  if (!(uav.speed_mps > 0.0) || !(uav.endurance_s > 0.0) || !(uav.climb_s_per_m >= 0.0) ||
      !std::isfinite(uav.speed_mps) || !std::isfinite(uav.endurance_s) ||
      !std::isfinite(uav.climb_s_per_m)) {
    throw std::invalid_argument(
        "fine: uav needs speed_mps > 0, endurance_s > 0 and climb_s_per_m >= 0");
  }
}

}  // namespace

FineMdp::FineMdp(const FineVoxelMap& map, const FineQuery& query, const mission::UavParams& uav)
    : map_(&map), query_(query), uav_(uav) {
  check_uav(uav);
  const GridSpec& g = map.grid;
  if (g.levels() == 0 || map.reasons.size() != g.voxels_per_macro()) {
    throw std::invalid_argument("FineMdp: the map does not match its grid");
  }
  if (!query.takeoff && query.start.empty()) {
    throw std::invalid_argument("FineMdp: the query needs start voxels or takeoff");
  }
  if (!query.land && query.goal.empty()) {
    throw std::invalid_argument("FineMdp: the query needs goal voxels or land");
  }
  for (const auto* list : {&query.start, &query.goal}) {
    for (const Voxel& v : *list) {
      if (!geometry::contains(g, v)) {
        throw std::invalid_argument("FineMdp: a start or goal voxel is outside the fine grid");
      }
    }
  }
  const std::size_t n = g.voxels_per_macro();
  cost_.assign(n * 6, kInf);
  for (std::size_t s = 0; s < n; ++s) {
    const Voxel v = geometry::voxel_from_index(g, s);
    const Eigen::Vector3d a = geometry::voxel_center_M(g, v);
    for (int act = 0; act < 6; ++act) {
      const auto m = static_cast<Move>(act);
      const Voxel t = geometry::neighbour(v, m);
      if (!geometry::contains(g, t) || !map.can_move(v, m)) continue;
      cost_[s * 6 + static_cast<std::size_t>(act)] =
          mission::segment_energy(uav, a, geometry::voxel_center_M(g, t));
    }
  }
  goal_cost_.assign(n, -1.0);
  if (query.land) {
    const double e = mission::landing_energy(uav, g.altitudes_m.at(0));
    for (const Voxel& v : pad_column(g)) {
      if (v.level == 0 && map.ground_link({v.row, v.col}))
        goal_cost_[geometry::voxel_index(g, v)] = e;
    }
  } else {
    for (const Voxel& v : query.goal) goal_cost_[geometry::voxel_index(g, v)] = 0.0;
  }
  std::vector<double> src(n, kInf);
  if (query.takeoff) {
    const double e = mission::takeoff_energy(uav, g.altitudes_m.at(0));
    for (const Voxel& v : pad_column(g)) {
      if (v.level == 0 && map.ground_link({v.row, v.col})) src[geometry::voxel_index(g, v)] = e;
    }
  } else {
    for (const Voxel& v : query.start) src[geometry::voxel_index(g, v)] = 0.0;
  }
  for (std::size_t s = 0; s < n; ++s) {
    if (src[s] < kInf) sources_.emplace_back(s, src[s]);
  }
}

bool FineMdp::allowed(std::size_t s, int a) const {
  return cost_[s * 6 + static_cast<std::size_t>(a)] < kInf;
}

std::size_t FineMdp::next(std::size_t s, int a) const {
  const GridSpec& g = map_->grid;
  return geometry::voxel_index(
      g, geometry::neighbour(geometry::voxel_from_index(g, s), static_cast<Move>(a)));
}

std::optional<double> FineMdp::terminal_cost(std::size_t s) const {
  if (goal_cost_[s] < 0.0) return std::nullopt;
  return goal_cost_[s];
}

FineMdp::Step FineMdp::step(std::size_t s, int a) const {
  if (!allowed(s, a)) throw std::invalid_argument("FineMdp::step: action not allowed");
  const std::size_t s1 = next(s, a);
  return {s1, -cost(s, a), is_goal(s1)};
}

std::vector<std::uint8_t> FineMdp::can_reach_goal() const {
  return fine::can_reach_goal(*map_, query_.goal, query_.land);
}

std::vector<std::uint8_t> can_reach_goal(const FineVoxelMap& map, std::span<const Voxel> goal,
                                         bool land) {
  const GridSpec& g = map.grid;
  const std::size_t n = map.voxel_count();
  std::vector<std::uint8_t> reach(n, 0);
  std::deque<std::size_t> queue;
  const auto add_goal = [&](const Voxel& v) {
    const std::size_t s = geometry::voxel_index(g, v);
    if (reach[s]) return;
    reach[s] = 1;
    queue.push_back(s);
  };
  if (land) {
    for (const Voxel& v : pad_column(g)) {
      if (v.level == 0 && map.ground_link({v.row, v.col})) add_goal(v);
    }
  } else {
    for (const Voxel& v : goal) {
      if (!geometry::contains(g, v)) {
        throw std::invalid_argument("can_reach_goal: a goal voxel is outside the fine grid");
      }
      add_goal(v);
    }
  }
  // Backward flood fill: p reaches when some flyable move p → t inside the cell has t reaching.
  while (!queue.empty()) {
    const std::size_t t = queue.front();
    queue.pop_front();
    const Voxel vt = geometry::voxel_from_index(g, t);
    for (int a = 0; a < 6; ++a) {
      const auto m = static_cast<Move>(a);
      const Voxel vp = geometry::neighbour(vt, opposite(m));  // p such that p --m--> t
      if (!geometry::contains(g, vp)) continue;
      const std::size_t p = geometry::voxel_index(g, vp);
      if (reach[p] || !map.can_move(vp, m)) continue;
      reach[p] = 1;
      queue.push_back(p);
    }
  }
  return reach;
}

}  // namespace uavplan::fine
