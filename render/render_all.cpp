// render_all: the standard set of images of a plan.
#include <algorithm>
#include <filesystem>
#include <vector>

#include "render/render.hpp"

namespace uavplan::render {

std::vector<std::filesystem::path> render_all(const mission::Mission& m, const plan::Plan& plan,
                                              const std::filesystem::path& dir,
                                              const RenderAllOptions& o) {
  if (plan.is_fleet()) return render_fleet_all(m, plan, dir, o);
  std::filesystem::create_directories(dir);
  std::vector<std::filesystem::path> out;
  RenderOptions v = o.view3d;
  v.view = View::overview;
  out.push_back(dir / "3d_overview.png");
  render_mission_3d(m, &plan, v, out.back());
  v.view = View::top;
  out.push_back(dir / "3d_top.png");
  render_mission_3d(m, &plan, v, out.back());
  out.push_back(dir / "policy.png");
  FigureOptions sq = o.figures;
  sq.height_px = std::max(sq.height_px, sq.width_px * 4 / 5);
  render_policy_map(m, plan.policy, plan.route, sq, out.back());
  if (!plan.trajectory.empty() || !plan.route.empty()) {
    out.push_back(dir / "battery.png");
    render_battery(m, plan, o.figures, out.back());
  }
  if (!m.base_stations.empty()) {
    const auto& alts = m.grid.altitudes_m;
    const double alt = o.coverage_altitude_m.value_or(alts.empty() ? 100.0 : alts[alts.size() / 2]);
    out.push_back(dir / "coverage.png");
    render_coverage_map(m, alt, o.figures, out.back());
  }
  if (!o.deltas.empty()) {
    out.push_back(dir / "convergence.png");
    render_convergence(o.deltas, o.convergence_episode, o.figures, out.back());
  }
  if (!plan.trajectory.empty()) {
    out.push_back(dir / "legs.png");
    render_leg_map(m, plan, o.figures, out.back());
  }
  return out;
}

}  // namespace uavplan::render
