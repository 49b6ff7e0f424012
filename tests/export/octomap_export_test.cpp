// `export --format octomap`: read the written tree back and find every voxel of the route's
// macro cells in the state its fine voxel map gives it, over the whole box it stands for.
#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <sstream>

#include "export/export.hpp"
#include "export_fixtures.hpp"
#include "fine/free_space.hpp"
#include "fine/voxel_map.hpp"

namespace uavplan::exporter {
namespace {

using testing::export_mission;
using testing::export_options;
using testing::export_plan;

std::unique_ptr<octomap::OcTree> read_back(const OctomapExport& e) {
  std::istringstream in(e.bytes);
  auto tree = std::make_unique<octomap::OcTree>(0.1);
  EXPECT_TRUE(tree->readBinary(in));
  return tree;
}

/// -1 unknown, 0 free, 1 occupied.
int state_at(const octomap::OcTree& t, const Eigen::Vector3d& p) {
  const octomap::OcTreeNode* n = t.search(p.x(), p.y(), p.z());
  if (n == nullptr) return -1;
  return t.isNodeOccupied(n) ? 1 : 0;
}

TEST(OctomapExport, SlabsAreHalfwayBetweenLevelsAndStopAtTheGround) {
  geometry::GridSpec g;  // 800 m cells of 20 × 20 fine cells (40 m)
  g.altitudes_m = {40, 60, 80, 100, 120};
  EXPECT_EQ(altitude_slab_bounds_m(g), (std::vector<double>{30, 50, 70, 90, 110, 130}));
  g.altitudes_m = {50};
  EXPECT_EQ(altitude_slab_bounds_m(g), (std::vector<double>{30, 70}));
  g.altitudes_m = {10, 50};
  EXPECT_EQ(altitude_slab_bounds_m(g), (std::vector<double>{0, 30, 70}));
  const geometry::Box b = export_voxel_box_W(g, {1, 2}, {3, 4, 1});
  EXPECT_EQ(b.min_m, Eigen::Vector3d(2 * 800 + 4 * 40, 800 + 3 * 40, 30));
  EXPECT_EQ(b.max_m, Eigen::Vector3d(2 * 800 + 5 * 40, 800 + 4 * 40, 70));
}

TEST(OctomapExport, EveryRouteVoxelReadsBackInItsStateOverItsWholeBox) {
  const mission::Mission m = export_mission();
  const plan::Plan p = export_plan(m);
  const OctomapExport e = export_octomap(m, p, export_options());
  // gcd(40 m fine cell, 800 m cell, slab bounds 30, 50, …, 130) = 10 m.
  EXPECT_DOUBLE_EQ(e.resolution_m, 10.0);
  EXPECT_TRUE(e.exact);
  EXPECT_EQ(e.max_boundary_error_m, 0.0);
  ASSERT_EQ(e.cells.size(), 12u);  // the route's distinct cells
  EXPECT_EQ(e.occupied_voxels + e.free_voxels, 12u * 20 * 20 * 5);
  // The fixture's stations leave parts of the route uncovered: both states occur.
  EXPECT_GT(e.occupied_voxels, 0u);
  EXPECT_GT(e.free_voxels, 0u);

  const auto tree = read_back(e);
  ASSERT_DOUBLE_EQ(tree->getResolution(), 10.0);
  const fine::FreeSpace space(m, fine::make_world(m), fine::make_coverage(m));
  std::size_t occupied = 0;
  const double inset = 0.25 * e.resolution_m;
  for (const auto& cell : e.cells) {
    const fine::FineVoxelMap map = fine::build_voxel_map(space, cell);
    for (int k = 0; k < 5; ++k)
      for (int r = 0; r < 20; ++r)
        for (int c = 0; c < 20; ++c) {
          const geometry::Voxel v{r, c, k};
          const int want = map.free(v) ? 0 : 1;
          occupied += static_cast<std::size_t>(want);
          const geometry::Box b = export_voxel_box_W(m.grid, cell, v);
          // The centre and the eight corners pulled in by a quarter leaf: the whole box.
          ASSERT_EQ(state_at(*tree, 0.5 * (b.min_m + b.max_m)), want) << geometry::to_string(cell);
          for (int corner = 0; corner < 8; ++corner) {
            const Eigen::Vector3d q((corner & 1) ? b.max_m.x() - inset : b.min_m.x() + inset,
                                    (corner & 2) ? b.max_m.y() - inset : b.min_m.y() + inset,
                                    (corner & 4) ? b.max_m.z() - inset : b.min_m.z() + inset);
            ASSERT_EQ(state_at(*tree, q), want)
                << geometry::to_string(cell) << " corner " << corner;
          }
        }
  }
  EXPECT_EQ(occupied, e.occupied_voxels);
  // Off the route, above the top slab and below the bottom one: unknown.
  EXPECT_EQ(state_at(*tree, {12 * 800 + 400, 12 * 800 + 400, 80}), -1);
  EXPECT_EQ(state_at(*tree, {1 * 800 + 400, 1 * 800 + 400, 135}), -1);
  EXPECT_EQ(state_at(*tree, {1 * 800 + 400, 1 * 800 + 400, 25}), -1);
}

TEST(OctomapExport, WithoutAnExactLatticeTheBoundariesSnapAndSaySo) {
  mission::Mission m = export_mission();
  plan::Plan p = export_plan(m);
  p.route.resize(2);                   // two cells are enough (5 m leaves: 256 a voxel)
  m.grid.altitudes_m = {40, 60.0004};  // bounds 29.9998, 50.0002, 70.0006: no mm lattice
  const OctomapExport e = export_octomap(m, p, export_options());
  EXPECT_FALSE(e.exact);
  EXPECT_DOUBLE_EQ(e.resolution_m, 20.0004 / 4.0);  // a quarter of the thinnest slab
  EXPECT_GT(e.max_boundary_error_m, 0.0);
  EXPECT_LE(e.max_boundary_error_m, 0.5 * e.resolution_m);
  // A mm lattice that would need millions of leaves a voxel is not used either.
  m.grid.altitudes_m = {40, 60.002};  // bounds 29.999, 50.001, 70.003: gcd 1 mm
  EXPECT_FALSE(export_octomap(m, p, export_options()).exact);
}

TEST(OctomapExport, BytesAreWhatOctomapsWriteBinaryWrites) {
  octomap::OcTree a(0.5), b(0.5);
  for (octomap::OcTree* t : {&a, &b}) {
    t->updateNode(1.2f, 3.4f, 5.6f, true);
    t->updateNode(-7.0f, 0.3f, 2.0f, false);
    t->updateNode(100.0f, 100.0f, 1.0f, true);
  }
  std::ostringstream lib;
  ASSERT_TRUE(a.writeBinary(lib));
  EXPECT_EQ(octomap_binary_bytes(b), lib.str());
}

TEST(OctomapExport, APlanWithoutRouteIsRefusedNamingIt) {
  const mission::Mission m = export_mission();
  plan::Plan p = export_plan(m);
  p.route.clear();
  try {
    export_octomap(m, p, export_options());
    FAIL() << "no error";
  } catch (const mission::InputError& err) {
    EXPECT_NE(std::string(err.what()).find("plan.json: /route"), std::string::npos) << err.what();
  }
}

TEST(OctomapExport, SameInputSameBytesWrittenAtomically) {
  const mission::Mission m = export_mission();
  const plan::Plan p = export_plan(m);
  const OctomapExport a = export_octomap(m, p, export_options());
  const OctomapExport b = export_octomap(m, p, export_options());
  EXPECT_EQ(a.bytes, b.bytes);
  const auto dir = std::filesystem::path(::testing::TempDir()) / "octomap-export";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  write_octomap(a, dir);
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& f : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1u);
  EXPECT_EQ(std::filesystem::file_size(dir / "route.bt"), a.bytes.size());
}

}  // namespace
}  // namespace uavplan::exporter
