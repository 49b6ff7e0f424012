// `export --format octomap`: the fine no-fly voxels of the route's macro cells as one OctoMap
// binary tree. The planner keeps its dense per-cell arrays (fine/voxel_map.hpp: faster to
// search); this makes the paper's sub-grids visible in octovis and readable by any OctoMap tool.
#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "export/detail/common.hpp"
#include "export/export.hpp"
#include "fine/free_space.hpp"
#include "fine/voxel_map.hpp"
#include "util/atomic_write.hpp"

namespace uavplan::exporter {

std::vector<double> altitude_slab_bounds_m(const geometry::GridSpec& grid) {
  const auto& z = grid.altitudes_m;
  if (z.empty()) throw std::invalid_argument("altitude_slab_bounds_m: no altitudes");
  std::vector<double> b;
  b.reserve(z.size() + 1);
  // Halfway between consecutive levels; the outer slabs as thick as their inner neighbour's
  // half-gap (a single level: one fine cell, the horizontal size); never below the ground.
  const double first_half = z.size() > 1 ? 0.5 * (z[1] - z[0]) : 0.5 * grid.fine_cell_x_m();
  const double last_half =
      z.size() > 1 ? 0.5 * (z[z.size() - 1] - z[z.size() - 2]) : 0.5 * grid.fine_cell_x_m();
  b.push_back(std::max(0.0, z.front() - first_half));
  for (std::size_t k = 1; k < z.size(); ++k) b.push_back(0.5 * (z[k - 1] + z[k]));
  b.push_back(z.back() + last_half);
  return b;
}

geometry::Box export_voxel_box_W(const geometry::GridSpec& grid, const geometry::MacroCell& cell,
                                 const geometry::Voxel& v) {
  const std::vector<double> slab = altitude_slab_bounds_m(grid);
  const Eigen::Vector2d o = geometry::macro_origin_W(grid, cell);
  const double fx = grid.fine_cell_x_m(), fy = grid.fine_cell_y_m();
  geometry::Box b;
  b.min_m = {o.x() + v.col * fx, o.y() + v.row * fy, slab[static_cast<std::size_t>(v.level)]};
  b.max_m = {o.x() + (v.col + 1) * fx, o.y() + (v.row + 1) * fy,
             slab[static_cast<std::size_t>(v.level) + 1]};
  return b;
}

namespace {

constexpr double kLatticeTolerance_m = 1e-6;
/// Above this many leaves per voxel an exact lattice is not worth its size: approximate.
constexpr double kMaxLeavesPerVoxel = 4096.0;
/// OctoMap keys are 16-bit, centred on the origin: |coordinate| < 2^15 · resolution.
constexpr double kKeyHalfRange = 32768.0;

/// The lattice: the largest resolution on whose planes every voxel boundary lies (gcd in whole
/// millimetres of the fine cell sizes, the macro cell size and the slab bounds), or — when there
/// is none worth having — a quarter of the thinnest voxel dimension with boundaries snapped.
struct Lattice {
  double resolution_m{0.0};
  bool exact{false};
  double max_error_m{0.0};
};

Lattice choose_lattice(const geometry::GridSpec& grid) {
  std::vector<double> values{grid.fine_cell_x_m(), grid.fine_cell_y_m(), grid.cell_m};
  for (double b : altitude_slab_bounds_m(grid)) values.push_back(b);
  long long g = 0;
  bool on_mm = true;
  for (double v : values) {
    const double mm = v * 1000.0;
    const long long r = std::llround(mm);
    if (std::abs(mm - static_cast<double>(r)) > kLatticeTolerance_m * 1000.0) on_mm = false;
    g = std::gcd(g, r);
  }
  const std::vector<double> slab = altitude_slab_bounds_m(grid);
  double thinnest = std::min(grid.fine_cell_x_m(), grid.fine_cell_y_m());
  for (std::size_t k = 0; k + 1 < slab.size(); ++k)
    thinnest = std::min(thinnest, slab[k + 1] - slab[k]);
  if (on_mm && g > 0) {
    const double r = static_cast<double>(g) / 1000.0;
    double leaves = 0.0;
    for (std::size_t k = 0; k + 1 < slab.size(); ++k)
      leaves = std::max(leaves, (grid.fine_cell_x_m() / r) * (grid.fine_cell_y_m() / r) *
                                    ((slab[k + 1] - slab[k]) / r));
    if (leaves <= kMaxLeavesPerVoxel) return {r, true, 0.0};
  }
  Lattice l{thinnest / 4.0, false, 0.0};
  for (double v : values) {
    const double snapped = std::round(v / l.resolution_m) * l.resolution_m;
    l.max_error_m = std::max(l.max_error_m, std::abs(snapped - v));
  }
  return l;
}

/// Key range [first, last) along one axis of the leaves whose centres lie in [lo, hi) after
/// snapping the bounds to the lattice.
std::pair<long, long> leaf_range(double lo, double hi, double res) {
  return {std::lround(lo / res), std::lround(hi / res)};
}

}  // namespace

std::string octomap_binary_bytes(octomap::OcTree& tree) {
  // OcTree::writeBinary's bytes, without the " done." its library build prints on stderr (C
  // stdio, not redirectable): the same max-likelihood conversion, header lines and node data.
  tree.toMaxLikelihood();
  tree.prune();
  std::ostringstream s;
  s << "# Octomap OcTree binary file\n# (feel free to add / change comments, but leave the first "
       "line as it is!)\n#\n";
  s << "id " << tree.getTreeType() << '\n';
  s << "size " << tree.size() << '\n';
  s << "res " << tree.getResolution() << '\n';
  s << "data\n";
  tree.writeBinaryData(s);
  if (!s) throw std::runtime_error("octomap: writing the tree failed");
  return s.str();
}

OctomapExport export_octomap(const mission::Mission& mission, const plan::Plan& plan,
                             const ExportOptions& options) {
  if (plan.route.empty()) {
    throw mission::InputError(detail::plan_name(options), "/route",
                              "expected a plan with a coarse route (the route's macro cells are "
                              "what the OctoMap shows), got an empty route");
  }
  const geometry::GridSpec& grid = mission.grid;
  OctomapExport out;
  for (const auto& st : plan.route)
    if (std::find(out.cells.begin(), out.cells.end(), st.cell) == out.cells.end())
      out.cells.push_back(st.cell);

  const Lattice lat = choose_lattice(grid);
  out.resolution_m = lat.resolution_m;
  out.exact = lat.exact;
  out.max_boundary_error_m = lat.max_error_m;
  const double reach = std::max({grid.width_m(), grid.height_m(), grid.altitudes_m.back() * 2});
  if (reach >= kKeyHalfRange * lat.resolution_m) {
    throw mission::InputError("--format", "",
                              "octomap: the area (" + std::to_string(reach) +
                                  " m) exceeds OctoMap's key range at resolution " +
                                  std::to_string(lat.resolution_m) + " m (2^15 leaves a side)");
  }

  const fine::FreeSpace space(mission, fine::make_world(mission), fine::make_coverage(mission));
  const std::vector<fine::FineVoxelMap> maps = fine::build_voxel_maps(space, out.cells);

  octomap::OcTree tree(lat.resolution_m);
  const float occupied = tree.getClampingThresMaxLog();
  const float free = tree.getClampingThresMinLog();
  const double res = lat.resolution_m;
  for (const auto& map : maps) {
    for (int level = 0; level < static_cast<int>(grid.altitudes_m.size()); ++level) {
      for (int row = 0; row < grid.fine_rows; ++row) {
        for (int col = 0; col < grid.fine_cols; ++col) {
          const geometry::Voxel v{row, col, level};
          const bool blocked = !map.free(v);
          (blocked ? out.occupied_voxels : out.free_voxels) += 1;
          const geometry::Box b = export_voxel_box_W(grid, map.cell, v);
          const auto [i0, i1] = leaf_range(b.min_m.x(), b.max_m.x(), res);
          const auto [j0, j1] = leaf_range(b.min_m.y(), b.max_m.y(), res);
          const auto [k0, k1] = leaf_range(b.min_m.z(), b.max_m.z(), res);
          for (long i = i0; i < i1; ++i)
            for (long j = j0; j < j1; ++j)
              for (long k = k0; k < k1; ++k) {
                const octomap::point3d c(static_cast<float>((static_cast<double>(i) + 0.5) * res),
                                         static_cast<float>((static_cast<double>(j) + 0.5) * res),
                                         static_cast<float>((static_cast<double>(k) + 0.5) * res));
                tree.setNodeValue(tree.coordToKey(c), blocked ? occupied : free, true);
              }
        }
      }
    }
  }
  tree.updateInnerOccupancy();
  out.bytes = octomap_binary_bytes(tree);
  out.leaves = tree.getNumLeafNodes();  // as written: max-likelihood and pruned
  return out;
}

void write_octomap(const OctomapExport& e, const std::filesystem::path& dir) {
  util::write_file_atomic(dir / "route.bt", e.bytes);
}

}  // namespace uavplan::exporter
