// A realistic but made-up scene for looking at the images and timing them: the paper's
// 20 × 20 cells of 800 m, start (1,1), destination (14,14), a few power stations, dense no-fly
// cells near the destination, a zone, a few buildings, four ground and one aerial base station,
// and a hand-made trajectory (take-off, climb, 24 macro moves with altitude changes, three
// recharges, landing) whose battery column follows the SPEC energy model. Not a planner output.
#pragma once

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "mission/mission.hpp"
#include "plan/plan.hpp"
#include "render/render.hpp"

namespace uavplan::render::demo {

inline mission::Mission mission() {
  mission::Mission m;
  m.name = "demo-16km";
  m.uav.min_battery = 0.1;
  m.uav.recharge_s = 120.0;
  m.start = {1, 1};
  m.destination = {14, 14};
  m.power_stations = {{1, 1}, {4, 5}, {8, 9}, {11, 12}, {14, 14}, {3, 14}, {16, 4}, {9, 2}};
  m.no_fly_cells = {{13, 15}, {15, 13}, {12, 14}, {13, 12}, {15, 15},
                    {7, 3},   {7, 4},   {3, 10},  {16, 6},  {14, 12}};
  m.no_fly_zones = {{{5200.0, 9100.0}, 600.0, 500.0}, {{13600.0, 4400.0}, 450.0, 150.0}};
  m.obstacles = {{{1000, 1000, 0}, {1040, 1080, 70}},
                 {{6600, 6600, 0}, {6950, 6850, 90}},
                 {{7100, 6450, 0}, {7400, 6650, 55}},
                 {{10300, 9500, 0}, {10600, 9900, 130}},
                 {{3900, 3100, 0}, {4300, 3300, 45}}};
  auto bs = [](std::string id, channel::StationType t, double x, double y, double z, double p) {
    channel::BaseStation s;
    s.id = std::move(id);
    s.type = t;
    s.position_m = {x, y, z};
    s.tx_power_dbm = p;
    return s;
  };
  using channel::StationType;
  m.base_stations = {bs("g1", StationType::ground, 2400, 2400, 25, 30),
                     bs("g2", StationType::ground, 8000, 5600, 30, 28),
                     bs("g3", StationType::ground, 12000, 12000, 25, 30),
                     bs("g4", StationType::ground, 3600, 12400, 25, 26),
                     bs("a1", StationType::aerial, 9000, 9000, 300, 24)};
  return m;
}

inline plan::Plan plan(const mission::Mission& m) {
  plan::Plan p;
  p.mission = m.name;
  p.feasible = true;
  // Route cells (row, col) and the altitude flown on each leg between power stations.
  const std::vector<std::vector<geometry::MacroCell>> legs = {
      {{1, 1}, {1, 2}, {1, 3}, {2, 3}, {3, 3}, {3, 4}, {4, 4}, {4, 5}},
      {{4, 5}, {5, 5}, {6, 5}, {6, 6}, {7, 6}, {7, 7}, {8, 7}, {8, 8}, {8, 9}},
      {{8, 9}, {9, 9}, {9, 10}, {10, 10}, {10, 11}, {11, 11}, {11, 12}},
      {{11, 12}, {11, 13}, {12, 13}, {13, 13}, {13, 14}, {14, 14}}};
  const double alt[] = {60.0, 80.0, 100.0, 60.0};
  std::vector<plan::Waypoint> w;
  auto centre = [&](geometry::MacroCell c, double z) {
    const Eigen::Vector2d q = geometry::macro_center_W(m.grid, c);
    return Eigen::Vector3d(q.x(), q.y(), z);
  };
  w.push_back({0.0, centre(m.start, 0.0), 1.0, plan::WaypointEvent::takeoff});
  for (std::size_t l = 0; l < legs.size(); ++l) {
    w.push_back({0, centre(legs[l].front(), alt[l]), 0, plan::WaypointEvent::none});
    for (std::size_t i = 1; i < legs[l].size(); ++i) {
      // A fine-planner-like wiggle: cross each face a little off the centre line.
      const Eigen::Vector3d a = centre(legs[l][i - 1], alt[l]), b = centre(legs[l][i], alt[l]);
      Eigen::Vector3d mid = 0.5 * (a + b);
      mid += Eigen::Vector3d(b.y() - a.y(), a.x() - b.x(), 0.0).normalized() *
             (i % 2 == 0 ? 90.0 : -70.0);
      w.push_back({0, mid, 0, plan::WaypointEvent::none});
      w.push_back({0, b, 0, plan::WaypointEvent::none});
    }
    if (l + 1 < legs.size()) w.back().event = plan::WaypointEvent::recharge;
  }
  w.push_back({0, centre(m.destination, 0.0), 0, plan::WaypointEvent::land});
  // Time and battery by the SPEC energy model.
  double t = 0, e = 1.0, dist = 0, energy = 0, min_b = 1.0;
  int recharges = 0;
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (i > 0) {
      const Eigen::Vector3d d = w[i].position_m - w[i - 1].position_m;
      const double len = d.norm(), climb = std::max(0.0, d.z());
      const double cost = (len / m.uav.speed_mps + climb * m.uav.climb_s_per_m) / m.uav.endurance_s;
      t += len / m.uav.speed_mps;
      e -= cost;
      dist += len;
      energy += cost;
    }
    w[i].t_s = t;
    w[i].battery = e;
    min_b = std::min(min_b, e);
    if (w[i].event == plan::WaypointEvent::recharge) {
      e = 1.0;
      t += m.uav.recharge_s;
      ++recharges;
    }
  }
  p.trajectory = w;
  p.summary = {t, dist, energy, min_b, recharges, 0};
  // Coarse route with the paper's per-move estimate.
  const double per_move = m.grid.cell_m / (m.uav.speed_mps * m.uav.endurance_s);
  double b = 1.0;
  for (std::size_t l = 0; l < legs.size(); ++l) {
    for (std::size_t i = (l == 0 ? 0 : 1); i < legs[l].size(); ++i) {
      if (i > 0) b -= per_move;
      const bool rc = (i + 1 == legs[l].size()) && l + 1 < legs.size();
      p.route.push_back({legs[l][i], b, rc});
      if (rc) b = 1.0;
    }
  }
  p.summary.coarse_steps = static_cast<int>(p.route.size()) - 1;
  // A plausible policy map: head for the destination, rows first, around no-fly cells.
  for (int r = 0; r < m.grid.rows; ++r) {
    std::string row;
    for (int c = 0; c < m.grid.cols; ++c) {
      const geometry::MacroCell mc{r, c};
      char ch = r < 14 ? 'D' : (r > 14 ? 'U' : (c < 14 ? 'R' : (c > 14 ? 'L' : '*')));
      if (r < 14 && (c < 14) && ((r + c) % 3 == 0)) ch = 'R';
      if (r < 14 && c > 14) ch = (r + c) % 2 ? 'L' : 'D';
      if (m.is_no_fly_cell(mc)) ch = 'X';
      if (mc == m.destination) ch = '*';
      row.push_back(ch);
    }
    p.policy.push_back(row);
  }
  return p;
}

/// A convergence curve shaped like the paper's Fig. 3 (synthetic): noisy decay, then zeros.
inline std::vector<double> deltas(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::lognormal_distribution<double> noise(0.0, 1.2);
  std::vector<double> d(n);
  const auto nd = static_cast<double>(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double x = static_cast<double>(i);
    d[i] = x > 0.35 * nd ? 0.0 : 30.0 * std::exp(-x / (0.04 * nd)) * noise(rng) + 1e-4 * noise(rng);
  }
  return d;
}

/// A sweep shaped like the paper's Fig. 4 (synthetic logistic curves with Wilson-like bands).
inline std::vector<SweepPoint> sweep() {
  std::vector<SweepPoint> v;
  auto logistic = [](double x, double x0, double k) {
    return 1.0 / (1.0 + std::exp(-(x - x0) / k));
  };
  for (int ps = 0; ps <= 40; ps += 2) {
    SweepPoint q;
    q.extra_ps = ps;
    auto band = [](double p, double& lo, double& hi) {
      const double h = 1.96 * std::sqrt(p * (1 - p) / 100.0) + 0.01;
      lo = std::max(0.0, p - h);
      hi = std::min(1.0, p + h);
    };
    q.exact = logistic(ps, 14, 3.0);
    band(q.exact, q.exact_lo, q.exact_hi);
    q.energy = 0.97 * logistic(ps, 15, 3.2);
    band(q.energy, q.energy_lo, q.energy_hi);
    q.paper = 0.9 * logistic(ps, 19, 3.5);
    band(q.paper, q.paper_lo, q.paper_hi);
    q.reachable_fraction = std::min(1.0, logistic(ps, 13, 2.8) + 0.02);
    q.all_reachable = logistic(ps, 22, 3.0);
    v.push_back(q);
  }
  return v;
}

}  // namespace uavplan::render::demo
