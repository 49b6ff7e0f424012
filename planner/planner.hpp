// planner — the two-level loop of the paper's hierarchy (§I-A "coarse 2D planner on large cells in
// each of which there is a fine 3D planner", §III): derive the coarse macro map from the fine
// voxel maps (a macro move is open only when the fine free space connects the shared face, as
// HPA*'s entrances; its energy and time come from fine shortest paths hub to hub), choose the
// route and recharge stops with the coarse method, refine every macro cell of the route with the
// fine method (entry where the previous cell left off, exit toward the next, over the pad at
// recharge stops, landing at the destination), smooth, stitch, account battery and time along the
// real trajectory, and feed true costs back to the coarse level when a refinement fails or breaks
// the battery constraint (a bounded number of re-plans).
//
// Units: energy in full batteries, time in seconds, metres, world frame.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "coarse/coarse.hpp"
#include "geometry/grid.hpp"
#include "mission/mission.hpp"
#include "plan/plan.hpp"

namespace uavplan::planner {

struct FineWorld;    // planner/macro_costs.hpp
struct ReusedWorld;  // planner/incremental_world.hpp

/// A UAV already in the air (re-planning, planner/replan.hpp): where it is, its battery there and
/// the mission time. The plan then starts at this point instead of the take-off.
struct AirborneStart {
  Eigen::Vector3d position_m{0.0, 0.0, 0.0};  ///< world frame; its macro cell is the coarse start
  double battery{1.0};                        ///< full batteries, on leaving the point
  double t_s{0.0};                            ///< mission time on leaving the point
};

/// How much of the grid the plan's Fig. 2 policy covers, and so how much of the fine level is
/// built (README "Cost model").
enum class PolicyScope : std::uint8_t {
  /// `full` on grids of at most kAutoFullPolicyCells cells, `route` above.
  automatic,
  /// The policy from every cell (SPEC `coarse.policy`, paper Fig. 2): every macro cell's voxel
  /// map and hub fields are built up front (the eager planner), cost ∝ area.
  full,
  /// No whole-grid policy (`coarse.policy` empty): with the exact and energy coarse methods the
  /// fine level is built lazily along the search (planner/lazy_world.hpp), cost ∝ the corridor
  /// the search touches. The paper learner needs every cell and stays eager.
  route,
};
/// "auto", "full", "route".
const char* to_string(PolicyScope p);

/// `automatic` means `full` up to this many macro cells (50 × 50: the eager plan takes seconds
/// there; every mission of data/ and of the tests is below it, so their outputs are unchanged).
inline constexpr int kAutoFullPolicyCells = 2500;
/// Default bound of the lazy fine level's cache: 65 536 cells ≈ 1.1 GiB with the default
/// 20 × 20 × 5 fine grid (≈ 17 KB a cell).
inline constexpr std::size_t kDefaultLazyCacheCells = 65536;

/// What the lazy fine level did (PlannerStats::lazy; all 0 for an eager plan).
struct LazyFineStats {
  bool used{false};
  std::int64_t cells_built{0};    ///< voxel map + hub fields computed, rebuilds included
  std::int64_t cells_rebuilt{0};  ///< of those, cells built again after eviction
  std::int64_t cells_probed{0};   ///< pad-column probes for the lower bounds (every cell)
  std::int64_t moves_evaluated{0};
  std::int64_t labels_settled{0};  ///< coarse search, over all attempts
  std::int64_t labels_pushed{0};   ///< ... and the labels and pending moves it queued
  std::int64_t pending_pushed{0};
  std::size_t cache_capacity_cells{0};
  std::size_t cache_peak_cells{0};
  std::size_t cache_peak_bytes{0};
};

/// How a plan is made. Defaults come from the mission (method, seed) when the CLI does not say.
struct PlannerOptions {
  mission::CoarseMethod coarse_method{mission::CoarseMethod::energy};
  mission::FineMethod fine_method{mission::FineMethod::q};
  std::uint64_t seed{1};
  bool coarse_only{false};  ///< SPEC --coarse-only: route, recharge stops, policy; no trajectory
  bool smooth{true};        ///< shortcut + NLopt smoothing of every macro cell's voxel path
  int max_replans{8};       ///< coarse re-plans after failed refinements / battery overruns
  unsigned threads{0};      ///< 0 = hardware concurrency (results do not depend on it)
  /// Called with a stage name and a fraction in [0, 1] of that stage (progress on stderr).
  std::function<void(std::string_view stage, double fraction)> progress;
  /// Re-planning: start mid-air (supported with the energy and exact coarse methods, not with
  /// coarse_only; std::invalid_argument otherwise). The trajectory then begins at the point (no
  /// take-off), flies straight to the nearest free voxel of its macro cell that a free segment
  /// reaches, and continues with the normal refinement.
  std::optional<AirborneStart> airborne{};
  /// Energy learner: battery quantum (0 = auto, coarse::EnergyModelParams::quantum).
  double coarse_energy_quantum{0.0};
  /// Energy learner warm start: Q table of an earlier solve with the same grid and quantum
  /// (coarse::EnergyParams::warm_q). Coarse re-plans after feedback then warm-start from the
  /// previous attempt's table too. Empty = cold start (the behaviour of a fresh plan).
  std::vector<double> coarse_warm_q{};
  /// `uavplan plan --policy`: see PolicyScope. The default keeps every plan of a grid up to
  /// kAutoFullPolicyCells cells byte-identical to the eager planner's.
  PolicyScope policy{PolicyScope::automatic};
  /// `uavplan plan --eager`: build every macro cell's fine level up front even when the policy
  /// scope is `route` (for comparison and the bench; the policy is then still left out).
  bool eager{false};
  /// Lazy fine level: at most this many cells' voxel maps and hub fields stay cached.
  std::size_t lazy_cache_cells{kDefaultLazyCacheCells};
  /// Incremental re-planning (planner/incremental_world.hpp): take the voxel maps and hub fields
  /// of an earlier plan's fine world for every cell it does not mark for rebuilding, instead of
  /// building them. The result is the same as without it when the marked cells include every
  /// cell whose voxel map differs (planner/replan.hpp: touched_cells). Null: build every cell.
  std::shared_ptr<const ReusedWorld> reuse_world{};
  /// Return the fine world in PlannerResult::world (for a later incremental re-plan).
  bool keep_world{false};
};

/// The policy scope `options` resolves to on grid `g` (automatic → full or route).
PolicyScope resolved_policy(const PlannerOptions& options, const geometry::GridSpec& g);
/// True when plan_mission builds the fine level lazily for these options and grid (never with
/// reuse_world or keep_world: incremental re-planning needs the whole fine world).
bool plans_lazily(const PlannerOptions& options, const geometry::GridSpec& g);

/// Options from the mission's own `coarse.method`, `fine.method` and `seed`.
PlannerOptions options_from_mission(const mission::Mission& m);

/// Where the time went (for the bench and `plan -v`).
struct PlannerStats {
  double voxel_maps_s{0.0};
  double coarse_map_s{0.0};
  double coarse_s{0.0};
  double refine_s{0.0};
  double smooth_s{0.0};
  int replans{0};
  int refined_cells{0};
  int fine_fallbacks{0};  ///< fine learner queries that did not converge and were solved exactly
  std::int64_t coarse_episodes{0};  ///< learner episodes over all coarse attempts
  double energy_before_smoothing{0.0};
  double energy_after_smoothing{0.0};
  LazyFineStats lazy;              ///< the lazy fine level (lazy.used), else zeros
  std::vector<std::string> notes;  ///< cells made no-fly, stations unusable, re-plan causes
  std::size_t cells_built{0};      ///< voxel maps built (the others taken from reuse_world)
};

/// A plan with what produced it: the coarse answer (deltas for Fig. 3) and the map it ran on.
struct PlannerResult {
  plan::Plan plan;
  coarse::CoarseResult coarse;
  PlannerStats stats;
  /// With PlannerOptions::keep_world: the fine world the plan was made on (voxel maps and hub
  /// fields of every cell); null for coarse-only plans and plans that stopped before it.
  std::shared_ptr<const FineWorld> world;
};

/// Plans the mission. Infeasible missions come back as plan.feasible = false with a reason naming
/// the cell or the constraint; only misuse throws.
PlannerResult plan_mission(const mission::Mission& m, const PlannerOptions& options);

}  // namespace uavplan::planner
