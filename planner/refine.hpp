// planner/refine — refinement of one coarse route by the fine level: every macro cell of the
// route is flown with the fine method (fine/fine_planner.hpp) from where the previous cell left
// off to the face toward the next, over the pad at recharge stops, down to the ground at the
// destination. A backward pass first narrows every cell's exits to the entrances from which the
// rest of the route still refines, so that the forward pass never walks into a dead end.
// Units: metres, world frame.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "fine/fine_planner.hpp"
#include "geometry/grid.hpp"
#include "mission/mission.hpp"
#include "planner/coarse_adapter.hpp"
#include "planner/macro_costs.hpp"

namespace uavplan::planner {

/// The refined path through one macro cell of the route (or the straight segment of a mid-air
/// start to its entry voxel).
struct Piece {
  geometry::MacroCell cell;
  int route_index{0};
  std::vector<Eigen::Vector3d> points;  ///< world frame
  bool ends_in_recharge{false};
};

/// Why a route did not refine.
enum class RefineFailure { none, move_blocked, takeoff, landing };

struct Refinement {
  RefineFailure failure{RefineFailure::none};
  int failed_index{-1};  ///< route index whose outgoing move must be closed (move_blocked)
  std::string reason;
  std::vector<Piece> pieces;  ///< in flying order (failure: what was refined so far)
};

/// Refines routes on one fine world; each fine query gets its own seed from `seed`, the route
/// index and the query's part within the cell (deterministic, independent of threads).
class RouteRefiner {
 public:
  RouteRefiner(const FineWorld& fw, const mission::UavParams& uav, mission::FineMethod method,
               std::uint64_t seed)
      : fw_(fw), uav_(uav), method_(method), seed_(seed) {}

  /// Refines the route. With a mid-air start (fw.air) the route begins in the air cell at the
  /// entry voxel, and the first piece is the straight segment from the UAV's position to it.
  Refinement refine(const RouteCells& route);

  /// Fine learner queries so far that did not converge and were solved exactly instead.
  int fallbacks() const { return fallbacks_; }

 private:
  /// Per route position: the exits toward the next cell and the pad voxels of a recharge stop
  /// from which the rest of the route refines.
  struct Targets {
    std::vector<std::vector<geometry::Voxel>> exits, pads;
  };
  // 1. Backward pass; false (with out's failure) when some cell cannot connect on.
  bool backward_pass(const RouteCells& route, Targets& t, Refinement& out) const;
  // 2. Forward pass: fly each cell from where the previous one left off.
  void forward_pass(const RouteCells& route, const Targets& t, Refinement& out);
  fine::FinePath solve(const fine::FineVoxelMap& map, const fine::FineQuery& q, std::size_t i,
                       std::uint64_t part);

  const FineWorld& fw_;
  mission::UavParams uav_;
  mission::FineMethod method_;
  std::uint64_t seed_;
  int fallbacks_{0};
};

}  // namespace uavplan::planner
