// planner/refine — refinement of one coarse route by the fine level: every macro cell of the route
// is flown with the fine method from where the previous cell left off to the face toward the next
// (over the pad at recharge stops, down to the ground at the destination).
// Units: metres, world frame.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fine/fine_planner.hpp"
#include "geometry/grid.hpp"
#include "mission/mission.hpp"
#include "planner/macro_costs.hpp"
#include "planner/planner.hpp"

namespace uavplan::planner {

// ---------------------------------------------------------------------------------------------
// Refinement of one coarse route.

struct Piece {
  geometry::MacroCell cell;
  int route_index{0};
  std::vector<Eigen::Vector3d> points;  // world frame
  bool ends_in_recharge{false};
};

enum class RefineFailure { none, move_blocked, takeoff, landing };

struct Refinement {
  RefineFailure failure{RefineFailure::none};
  int failed_index{-1};  // route index whose outgoing move must be closed (move_blocked)
  std::string reason;
  std::vector<Piece> pieces;
  int fallbacks{0};
};

class RouteRefiner {
 public:
  RouteRefiner(const mission::Mission& m, const FineWorld& fw, const PlannerOptions& opt)
      : m_(m), fw_(fw), opt_(opt), g_(m.grid) {}

  // first_entry: re-planning mid-air, the voxel where the UAV joins the grid in cells[0].
  Refinement refine(const std::vector<geometry::MacroCell>& cells,
                    const std::vector<bool>& recharge,
                    const std::optional<geometry::Voxel>& first_entry = std::nullopt);

 private:
  fine::FinePath solve(const fine::FineVoxelMap& map, const fine::FineQuery& q, std::size_t i,
                       std::uint64_t part);

  const mission::Mission& m_;
  const FineWorld& fw_;
  const PlannerOptions& opt_;
  const geometry::GridSpec& g_;
  int fallbacks_{0};
};

}  // namespace uavplan::planner
