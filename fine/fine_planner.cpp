#include "fine/fine_planner.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <random>
#include <sstream>
#include <stdexcept>

#include "mission/uav_model.hpp"

namespace uavplan::fine {

using geometry::GridSpec;
using geometry::Move;
using geometry::Voxel;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Fill a FinePath from the state sequence of a solved query.
FinePath make_path(const FineMdp& mdp, const std::vector<std::size_t>& states) {
  const FineVoxelMap& map = mdp.map();
  const GridSpec& g = map.grid;
  const mission::UavParams& uav = mdp.uav();
  FinePath p;
  p.status = FineStatus::found;
  p.takeoff = mdp.query().takeoff;
  p.land = mdp.query().land;
  for (std::size_t s : states) p.voxels.push_back(geometry::voxel_from_index(g, s));
  double energy = 0.0;
  for (const auto& [s, e] : mdp.sources()) {
    if (s == states.front()) energy = e;
  }
  for (std::size_t i = 0; i + 1 < states.size(); ++i) {
    for (int a = 0; a < 6; ++a) {
      if (mdp.allowed(states[i], a) && mdp.next(states[i], a) == states[i + 1]) {
        p.moves.push_back(static_cast<Move>(a));
        energy += mdp.cost(states[i], a);
        break;
      }
    }
  }
  energy += mdp.terminal_cost(states.back()).value_or(0.0);
  p.energy = energy;
  if (p.takeoff) {
    Eigen::Vector3d q = geometry::voxel_center_W(g, map.cell, p.voxels.front());
    q.z() = 0.0;
    p.waypoints_W.push_back(q);
  }
  for (const Voxel& v : p.voxels) p.waypoints_W.push_back(geometry::voxel_center_W(g, map.cell, v));
  if (p.land) {
    Eigen::Vector3d q = geometry::voxel_center_W(g, map.cell, p.voxels.back());
    q.z() = 0.0;
    p.waypoints_W.push_back(q);
  }
  for (std::size_t i = 0; i + 1 < p.waypoints_W.size(); ++i) {
    p.length_m += (p.waypoints_W[i + 1] - p.waypoints_W[i]).norm();
  }
  p.time_s = mission::flight_time_s(uav, p.length_m);
  return p;
}

/// Obstacle-blind lower bound of the energy from every state to the goal set (terminal cost
/// included): moves are axis-aligned, so any path covers at least the Manhattan displacement,
/// and climbs at least the height difference.
std::vector<double> lower_bounds(const FineMdp& mdp) {
  const GridSpec& g = mdp.map().grid;
  const mission::UavParams& uav = mdp.uav();
  const std::size_t n = mdp.num_states();
  std::vector<std::pair<Eigen::Vector3d, double>> goals;
  for (std::size_t s = 0; s < n; ++s) {
    if (mdp.is_goal(s)) {
      goals.emplace_back(geometry::voxel_center_M(g, geometry::voxel_from_index(g, s)),
                         *mdp.terminal_cost(s));
    }
  }
  std::vector<double> h(n, kInf);
  for (std::size_t s = 0; s < n; ++s) {
    const Eigen::Vector3d p = geometry::voxel_center_M(g, geometry::voxel_from_index(g, s));
    for (const auto& [q, term] : goals) {
      const Eigen::Vector3d d = (q - p).cwiseAbs();
      const double e =
          mission::flight_energy(uav, d.x() + d.y() + d.z(), std::max(0.0, q.z() - p.z())) + term;
      h[s] = std::min(h[s], e);
    }
  }
  return h;
}

}  // namespace

const char* to_string(FineStatus s) { return s == FineStatus::found ? "found" : "no crossing"; }

FinePath solve_exact(const FineVoxelMap& map, const FineQuery& query,
                     const mission::UavParams& uav) {
  const FineMdp mdp(map, query, uav);
  const std::size_t n = mdp.num_states();
  std::vector<double> dist(n, kInf);
  std::vector<std::size_t> parent(n, n);
  using Item = std::pair<double, std::size_t>;  // (energy, state): ties by state index
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  for (const auto& [s, e] : mdp.sources()) {
    if (e < dist[s]) {
      dist[s] = e;
      open.emplace(e, s);
    }
  }
  double best = kInf;
  std::size_t best_goal = n;
  while (!open.empty()) {
    const auto [d, s] = open.top();
    open.pop();
    if (d > dist[s]) continue;
    if (d >= best) break;  // every later total is at least d
    if (mdp.is_goal(s)) {
      // Goals are absorbing (the learner's episode ends there too).
      const double total = d + *mdp.terminal_cost(s);
      if (total < best) {
        best = total;
        best_goal = s;
      }
      continue;
    }
    for (int a = 0; a < 6; ++a) {
      if (!mdp.allowed(s, a)) continue;
      const std::size_t t = mdp.next(s, a);
      const double nd = d + mdp.cost(s, a);
      if (nd < dist[t]) {
        dist[t] = nd;
        parent[t] = s;
        open.emplace(nd, t);
      }
    }
  }
  FinePath out;
  out.takeoff = query.takeoff;
  out.land = query.land;
  if (best_goal == n) return out;
  std::vector<std::size_t> states;
  for (std::size_t s = best_goal; s != n; s = parent[s]) states.push_back(s);
  std::reverse(states.begin(), states.end());
  return make_path(mdp, states);
}

EnergyField energy_field(const FineMdp& mdp, std::span<const FieldSeed> seeds,
                         FieldDirection direction) {
  const GridSpec& g = mdp.map().grid;
  const mission::UavParams& uav = mdp.uav();
  const std::size_t n = mdp.num_states();
  EnergyField f{std::vector<double>(n, kInf), std::vector<double>(n, kInf)};
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  for (const FieldSeed& s : seeds) {
    if (s.energy < f.energy[s.state]) {
      f.energy[s.state] = s.energy;
      f.time_s[s.state] = s.time_s;
      open.push({s.energy, s.state});
    }
  }
  while (!open.empty()) {
    const auto [e, s] = open.top();
    open.pop();
    if (e > f.energy[s]) continue;
    const Voxel vs = geometry::voxel_from_index(g, s);
    for (int a = 0; a < 6; ++a) {
      std::size_t p;  // the state the label extends to: s --a--> p, or p --a--> s backward
      double c;
      if (direction == FieldDirection::forward) {
        if (!mdp.allowed(s, a)) continue;
        p = mdp.next(s, a);
        c = mdp.cost(s, a);
      } else {
        const Voxel vp = geometry::neighbour(vs, opposite(static_cast<Move>(a)));
        if (!geometry::contains(g, vp)) continue;
        p = geometry::voxel_index(g, vp);
        if (!mdp.allowed(p, a)) continue;
        c = mdp.cost(p, a);
      }
      const double e1 = e + c;
      if (e1 < f.energy[p]) {
        f.energy[p] = e1;
        f.time_s[p] =
            f.time_s[s] +
            mission::segment_time_s(uav, geometry::voxel_center_M(g, vs),
                                    geometry::voxel_center_M(g, geometry::voxel_from_index(g, p)));
        open.push({e1, p});
      }
    }
  }
  return f;
}

FinePath solve_q(const FineVoxelMap& map, const FineQuery& query, const mission::UavParams& uav,
                 const FineQParams& params, std::uint64_t seed) {
  if (params.max_episodes < 1 || params.max_steps_per_episode < 0 ||
      !(params.epsilon0 >= 0.0 && params.epsilon0 <= 1.0) || !(params.epsilon_tau_episodes > 0.0) ||
      params.greedy_every < 1 || !(params.tolerance >= 0.0)) {
    throw std::invalid_argument(
        "solve_q: needs max_episodes >= 1, max_steps_per_episode >= 0, epsilon0 in [0, 1], "
        "epsilon_tau_episodes > 0, greedy_every >= 1, tolerance >= 0");
  }
  const FineMdp mdp(map, query, uav);
  const std::size_t n = mdp.num_states();
  FinePath out;
  out.takeoff = query.takeoff;
  out.land = query.land;
  out.converged = true;

  // 1. Reachability (a flood fill, not values): "no crossing" needs no learning, and actions
  //    into states that cannot reach a goal are masked.
  const std::vector<std::uint8_t> reach = mdp.can_reach_goal();
  std::vector<std::pair<std::size_t, double>> sources;
  for (const auto& se : mdp.sources()) {
    if (reach[se.first]) sources.push_back(se);
  }
  if (sources.empty()) return out;
  const auto usable = [&](std::size_t s, int a) {
    return mdp.allowed(s, a) && reach[mdp.next(s, a)];
  };

  // 2. Optimistic initial Q from an admissible, obstacle-blind lower bound.
  const std::vector<double> h = lower_bounds(mdp);
  std::vector<double> q(n * 6, -kInf);
  for (std::size_t s = 0; s < n; ++s) {
    for (int a = 0; a < 6; ++a) {
      if (usable(s, a))
        q[s * 6 + static_cast<std::size_t>(a)] = -(mdp.cost(s, a) + h[mdp.next(s, a)]);
    }
  }
  const auto max_q = [&](std::size_t s) {
    double m = -kInf;
    for (int a = 0; a < 6; ++a) m = std::max(m, q[s * 6 + static_cast<std::size_t>(a)]);
    return m;
  };
  // Value of being in s: 0 more reward at a goal (its terminal cost comes with the transition).
  const auto value = [&](std::size_t s) {
    return mdp.is_goal(s) ? -*mdp.terminal_cost(s) : max_q(s);
  };
  const auto greedy_action = [&](std::size_t s) {
    int best = -1;
    double bq = -kInf;
    for (int a = 0; a < 6; ++a) {
      const double v = q[s * 6 + static_cast<std::size_t>(a)];
      if (usable(s, a) && (best < 0 || v > bq)) {
        best = a;
        bq = v;
      }
    }
    return best;
  };
  const auto greedy_source = [&] {
    std::size_t best = 0;
    double bv = -kInf;
    for (std::size_t i = 0; i < sources.size(); ++i) {
      const double v = -sources[i].second + value(sources[i].first);
      if (v > bv) {
        bv = v;
        best = i;
      }
    }
    return best;
  };

  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const std::int64_t cap = params.max_steps_per_episode > 0 ? params.max_steps_per_episode
                                                            : static_cast<std::int64_t>(4 * n);
  std::vector<std::size_t> trace;
  // 3. Episodes: ε-greedy with decaying ε; greedy ones double as the convergence test.
  for (std::int64_t ep = 0; ep < params.max_episodes; ++ep) {
    const double eps =
        params.epsilon0 / (1.0 + static_cast<double>(ep) / params.epsilon_tau_episodes);
    const bool greedy = eps < 1e-3 || (ep + 1) % params.greedy_every == 0;
    std::size_t si = greedy_source();
    if (!greedy && sources.size() > 1 && unit(rng) < eps) {
      si = std::uniform_int_distribution<std::size_t>(0, sources.size() - 1)(rng);
    }
    std::size_t s = sources[si].first;
    trace.assign(1, s);
    double max_change = 0.0;
    bool reached = mdp.is_goal(s);
    for (std::int64_t t = 0; t < cap && !reached; ++t) {
      int a = greedy_action(s);
      if (!greedy && unit(rng) < eps) {
        int k = 0;
        int choice[6];
        for (int b = 0; b < 6; ++b) {
          if (usable(s, b)) choice[k++] = b;
        }
        a = choice[std::uniform_int_distribution<int>(0, k - 1)(rng)];
      }
      const FineMdp::Step st = mdp.step(s, a);
      // Deterministic, episodic: α = 1, γ = 1.
      double& qsa = q[s * 6 + static_cast<std::size_t>(a)];
      const double target = st.reward + value(st.s1);
      max_change = std::max(max_change, std::abs(target - qsa));
      qsa = target;
      s = st.s1;
      trace.push_back(s);
      reached = st.done;
      ++out.steps;
    }
    out.episodes = ep + 1;
    if (greedy && reached && max_change <= params.tolerance) {
      FinePath p = make_path(mdp, trace);
      p.episodes = out.episodes;
      p.steps = out.steps;
      p.converged = true;
      return p;
    }
  }
  // 4. Budget exhausted: the greedy rollout of the current Q, flagged as not converged.
  out.converged = false;
  std::size_t s = sources[greedy_source()].first;
  trace.assign(1, s);
  for (std::int64_t t = 0; t < cap && !mdp.is_goal(s); ++t) {
    s = mdp.next(s, greedy_action(s));
    trace.push_back(s);
  }
  if (!mdp.is_goal(s)) return out;
  FinePath p = make_path(mdp, trace);
  p.episodes = out.episodes;
  p.steps = out.steps;
  p.converged = false;
  return p;
}

FinePath solve_fine(const FineVoxelMap& map, const FineQuery& query, const mission::UavParams& uav,
                    mission::FineMethod method, const FineQParams& params, std::uint64_t seed) {
  return method == mission::FineMethod::exact ? solve_exact(map, query, uav)
                                              : solve_q(map, query, uav, params, seed);
}

std::string check_path(const FineVoxelMap& map, const FineQuery& query,
                       const mission::UavParams& uav, const FinePath& path) {
  const FineMdp mdp(map, query, uav);
  const GridSpec& g = map.grid;
  if (path.status != FineStatus::found) return "";
  if (path.voxels.empty()) return "found but no voxels";
  if (path.moves.size() + 1 != path.voxels.size()) return "moves and voxels do not match";
  for (const Voxel& v : path.voxels) {
    if (!geometry::contains(g, v)) return "a voxel is outside the fine grid";
  }
  const std::size_t s0 = geometry::voxel_index(g, path.voxels.front());
  double energy = -1.0;
  for (const auto& [s, e] : mdp.sources()) {
    if (s == s0) energy = e;
  }
  if (energy < 0.0) return "the first voxel is not a start";
  if (!path.moves.empty() && mdp.is_goal(s0)) return "the path starts on a goal but moves on";
  for (std::size_t i = 0; i < path.moves.size(); ++i) {
    const std::size_t s = geometry::voxel_index(g, path.voxels[i]);
    const int a = static_cast<int>(path.moves[i]);
    if (!mdp.allowed(s, a)) {
      std::ostringstream os;
      os << "move " << i << " (" << geometry::to_letter(path.moves[i]) << ") is not flyable";
      return os.str();
    }
    if (mdp.next(s, a) != geometry::voxel_index(g, path.voxels[i + 1])) {
      return "move " + std::to_string(i) + " does not lead to the next voxel";
    }
    if (i + 1 < path.moves.size() && mdp.is_goal(mdp.next(s, a))) {
      return "the path passes a goal before its end";
    }
    energy += mdp.cost(s, a);
  }
  const auto term = mdp.terminal_cost(geometry::voxel_index(g, path.voxels.back()));
  if (!term) return "the last voxel is not a goal";
  energy += *term;
  if (std::abs(energy - path.energy) > mission::kBatteryTolerance) {
    return "energy does not match the moves";
  }
  if (path.takeoff != query.takeoff || path.land != query.land)
    return "take-off/landing flags differ";
  const std::size_t expect = path.voxels.size() + (path.takeoff ? 1 : 0) + (path.land ? 1 : 0);
  if (path.waypoints_W.size() != expect) return "waypoints and voxels do not match";
  return "";
}

}  // namespace uavplan::fine
