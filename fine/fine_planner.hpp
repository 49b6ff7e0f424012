// fine/fine_planner — the two solvers of the fine MDP (fine/fine_mdp.hpp) behind one interface:
// `exact` (Dijkstra on energy over voxels, multi-source / multi-goal; the reference) and `q`
// (a tabular Q-learner, seeded, with an episode budget and a convergence test); beside them the
// least-energy field over the same moves from (or to) a seed set, which prices macro moves.
//
// The Q-learner (why it reliably gets the exact optimum): the MDP is deterministic and episodic,
// so it uses α = 1 and γ = 1 (the sample backup then equals the expected one) and reward =
// −energy. Q starts optimistic: Q0(s, a) = −(cost(s, a) + h(s')), h an obstacle-blind lower bound
// of the energy from s' to the goal set (Manhattan length in metres, horizontal and vertical —
// moves are axis-aligned — plus the climb where the goal is higher, plus the terminal energy).
// Backups of optimistic values stay optimistic, so when a purely greedy episode reaches a goal
// without changing any Q value, its path costs exactly −max Q(start) ≤ the optimum: it IS optimal.
// That is the convergence test. Episodes start from the start set, act ε-greedily (ε decays as
// ε0/(1 + episode/τ)); every `greedy_every`-th episode and every episode after ε falls below 1e-3
// is greedy. Before learning, a backward flood fill decides reachability: "no crossing" then needs
// no learning, and actions into states that cannot reach the goal are masked (reachability, not
// values: no warm start). Units: energy in batteries, time in seconds, metres.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "fine/fine_mdp.hpp"
#include "mission/mission.hpp"

namespace uavplan::fine {

enum class FineStatus { found, no_crossing };
/// "found" / "no crossing".
const char* to_string(FineStatus s);

/// A solved query.
struct FinePath {
  FineStatus status{FineStatus::no_crossing};
  std::vector<geometry::Voxel> voxels;  ///< first = start voxel (level 0 pad after take-off)
  std::vector<geometry::Move> moves;    ///< moves[i] leads voxels[i] → voxels[i+1]
  bool takeoff{false};                  ///< waypoints start on the ground below voxels.front()
  bool land{false};                     ///< waypoints end on the ground below voxels.back()
  double energy{0.0};                   ///< batteries, take-off/landing included
  double time_s{0.0};
  double length_m{0.0};
  std::vector<Eigen::Vector3d> waypoints_W;  ///< ground point?, voxel centres, ground point?
  // Learner diagnostics (0 / true for exact).
  std::int64_t episodes{0};
  std::int64_t steps{0};
  bool converged{true};
};

/// Dijkstra on energy (ties broken by voxel index: deterministic). The reference.
FinePath solve_exact(const FineVoxelMap& map, const FineQuery& query,
                     const mission::UavParams& uav);

/// Which way an energy field runs: from the seeds along the moves, or to the seeds against them.
enum class FieldDirection { forward, backward };

/// A state where an energy field starts (forward) or ends (backward), with the energy and time
/// already spent there (e.g. the take-off, or the landing still to come).
struct FieldSeed {
  std::size_t state;
  double energy;
  double time_s;
};

/// Least energy over the MDP's allowed moves per state, with the time along that least-energy
/// path; +inf where no path exists. The query's start and goal play no part (only the moves do).
struct EnergyField {
  std::vector<double> energy;
  std::vector<double> time_s;
};

/// Dijkstra on energy: forward, the least energy from any seed to every state; backward, from
/// every state to any seed. Ties keep the first label settled (deterministic). Time per SPEC
/// (length / speed, mission/uav_model.hpp).
EnergyField energy_field(const FineMdp& mdp, std::span<const FieldSeed> seeds,
                         FieldDirection direction);

/// Q-learner parameters (defaults chosen by the quality study in docs/fine.md).
struct FineQParams {
  std::int64_t max_episodes{20000};       ///< budget
  std::int64_t max_steps_per_episode{0};  ///< 0 = 4 × number of voxels
  double epsilon0{0.2};                   ///< initial exploration rate
  double epsilon_tau_episodes{20.0};      ///< ε = ε0 / (1 + episode/τ)
  int greedy_every{4};                    ///< every n-th episode is greedy (convergence test)
  double tolerance{1e-12};                ///< a Q change ≤ this counts as no change
};

/// Learn the query with the Q-learner; same result type and statuses as solve_exact. When the
/// budget runs out before convergence, returns the greedy path of the current Q (converged =
/// false) or no_crossing-with-converged=false if the greedy rollout does not reach the goal.
/// Throws std::invalid_argument for bad parameters.
FinePath solve_q(const FineVoxelMap& map, const FineQuery& query, const mission::UavParams& uav,
                 const FineQParams& params, std::uint64_t seed);

/// `fine.method`: q or exact.
FinePath solve_fine(const FineVoxelMap& map, const FineQuery& query, const mission::UavParams& uav,
                    mission::FineMethod method, const FineQParams& params, std::uint64_t seed);

/// Check a path against the map and query: consecutive moves allowed, start/goal honoured,
/// energy/time/length recomputed; returns "" when valid, else the first problem.
std::string check_path(const FineVoxelMap& map, const FineQuery& query,
                       const mission::UavParams& uav, const FinePath& path);

}  // namespace uavplan::fine
