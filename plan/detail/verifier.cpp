#include "plan/detail/verifier.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>

#include "plan/detail/models.hpp"

namespace uavplan::plan::detail {

using geometry::MacroCell;
using Vec3 = Eigen::Vector3d;

std::string num(double v) {
  std::array<char, 64> buf{};
  const auto res =
      std::to_chars(buf.data(), buf.data() + buf.size(), v, std::chars_format::general, 7);
  return std::string(buf.data(), res.ptr);
}
std::string cell_text(const MacroCell& c) {
  // Appended piecewise: GCC 12 warns falsely (-Wrestrict) on "[" + std::to_string(...).
  std::string s(1, '[');
  return s.append(std::to_string(c.row)).append(", ").append(std::to_string(c.col)).append("]");
}
std::string point_text(const Vec3& p) {
  std::string s(1, '(');
  return s.append(num(p.x()))
      .append(", ")
      .append(num(p.y()))
      .append(", ")
      .append(num(p.z()))
      .append(")");
}

Violation viol(ViolationKind kind, std::string message) {
  Violation v;
  v.kind = kind;
  v.message = std::move(message);
  return v;
}

Verifier::Verifier(const mission::Mission& m, const Plan& p, const VerifyOptions& o,
                   double start_time_s)
    : m_(m), p_(p), o_(o), start_time_s_(start_time_s), g_(m.grid), box_bins_(g_), zone_bins_(g_) {
  no_fly_.assign(g_.macro_count(), 0);
  for (const MacroCell& c : m.no_fly_cells) {
    if (geometry::contains(g_, c)) no_fly_[geometry::macro_index(g_, c)] = 1;
  }
  ps_.assign(g_.macro_count(), 0);
  for (const MacroCell& c : m.power_stations) {
    if (geometry::contains(g_, c)) ps_[geometry::macro_index(g_, c)] = 1;
  }
  if (geometry::contains(g_, m.start)) ps_[geometry::macro_index(g_, m.start)] = 1;
  max_alt_m_ = g_.altitudes_m.empty()
                   ? 0.0
                   : *std::max_element(g_.altitudes_m.begin(), g_.altitudes_m.end());
  r_ = m.uav.safety_radius_m;
  paper_radio_ = m.radio.model == channel::RadioModel::free_space &&
                 std::none_of(m.base_stations.begin(), m.base_stations.end(),
                              [](const channel::BaseStation& s) { return s.antenna.has_value(); });
  for (std::size_t i = 0; i < m.obstacles.size(); ++i) {
    const auto& b = m.obstacles[i];
    box_bins_.add(static_cast<int>(i), b.min_m.x(), b.min_m.y(), b.max_m.x(), b.max_m.y(), r_);
  }
  for (std::size_t i = 0; i < m.no_fly_zones.size(); ++i) {
    const auto& z = m.no_fly_zones[i];
    zone_bins_.add(static_cast<int>(i), z.center_m.x() - z.radius_m, z.center_m.y() - z.radius_m,
                   z.center_m.x() + z.radius_m, z.center_m.y() + z.radius_m, 0.0);
  }
  if (o.station_index && paper_radio_ && !m.radio.min_sinr_db && !m.base_stations.empty()) {
    station_index_ = std::make_unique<StationIndex>(m.base_stations, m.radio);
  }
  if (m.octomap_path) octomap_ = std::make_unique<OctomapObstacles>(*m.octomap_path);
}

VerifyReport Verifier::run() {
  rep_.coarse_only = p_.coarse_only;
  rep_.waypoints = p_.trajectory.size();
  if (!p_.feasible) {
    add(viol(ViolationKind::infeasible, "the plan says the mission is infeasible" +
                                            (p_.reason.empty() ? std::string() : ": " + p_.reason) +
                                            "; nothing to verify"));
    return std::move(rep_);
  }
  if (p_.mission != m_.name) {
    add(viol(ViolationKind::mission_mismatch,
             "plan is for mission \"" + p_.mission + "\", the mission is \"" + m_.name + "\""));
  }
  check_route();
  check_policy();
  if (p_.coarse_only) {
    check_coarse_accounting();
  } else {
    check_trajectory();
  }
  return std::move(rep_);
}

bool Verifier::cell_in_window(const MacroCell& c) const {
  if (!windowed() || p_.trajectory.empty() || p_.coarse_only) return true;
  for (const Waypoint& w : p_.trajectory) {
    if (!after_from(w.t_s) || !before_until(w.t_s)) continue;
    const auto wc = macro_cell_at(g_, w.position_m.x(), w.position_m.y());
    if (wc && *wc == c) return true;
  }
  return false;
}

}  // namespace uavplan::plan::detail
