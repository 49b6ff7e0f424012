// Checks shared by the incremental re-planning tests: which cells' voxel maps differ between two
// missions (every map built both ways), and that two fine worlds hold the same maps and fields.
#pragma once

#include <gtest/gtest.h>

#include <cstddef>
#include <vector>

#include "fine/free_space.hpp"
#include "fine/voxel_map.hpp"
#include "mission/mission.hpp"
#include "planner/macro_costs.hpp"

namespace uavplan::tests {

inline bool same_map(const fine::FineVoxelMap& a, const fine::FineVoxelMap& b) {
  return a.cell == b.cell && a.reasons == b.reasons && a.moves == b.moves && a.ground == b.ground;
}

/// macro_index of every cell whose voxel map differs between the two missions.
inline std::vector<std::size_t> changed_maps(const mission::Mission& a, const mission::Mission& b) {
  const fine::FreeSpace sa(a, fine::make_world(a), fine::make_coverage(a));
  const fine::FreeSpace sb(b, fine::make_world(b), fine::make_coverage(b));
  const auto ma = fine::build_all_voxel_maps(sa, 2), mb = fine::build_all_voxel_maps(sb, 2);
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < ma.size(); ++i) {
    if (!same_map(ma[i], mb[i])) out.push_back(i);
  }
  return out;
}

inline void expect_same_face_field(const planner::FaceField& a, const planner::FaceField& b,
                                   std::size_t cell) {
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(a.energy[k], b.energy[k]) << "cell index " << cell << " face " << k;
    EXPECT_EQ(a.time_s[k], b.time_s[k]) << "cell index " << cell << " face " << k;
  }
}

/// Same maps and hub fields in every cell, and the same mid-air entry.
inline void expect_same_world(const planner::FineWorld& a, const planner::FineWorld& b) {
  ASSERT_EQ(a.maps.size(), b.maps.size());
  ASSERT_EQ(a.fields.size(), b.fields.size());
  for (std::size_t i = 0; i < a.maps.size(); ++i) {
    EXPECT_TRUE(same_map(a.maps[i], b.maps[i])) << "cell index " << i;
    const planner::CellFields &fa = a.fields[i], &fb = b.fields[i];
    EXPECT_EQ(fa.hub, fb.hub) << "cell index " << i;
    EXPECT_EQ(fa.pad_free, fb.pad_free) << "cell index " << i;
    expect_same_face_field(fa.from_hub, fb.from_hub, i);
    expect_same_face_field(fa.to_hub, fb.to_hub, i);
    EXPECT_EQ(fa.takeoff_ok, fb.takeoff_ok) << "cell index " << i;
    EXPECT_EQ(fa.landing_ok, fb.landing_ok) << "cell index " << i;
  }
  EXPECT_EQ(a.air.has_value(), b.air.has_value());
  if (a.air && b.air) {
    EXPECT_EQ(a.air->voxel, b.air->voxel);
    EXPECT_EQ(a.air->energy, b.air->energy);
  }
}

}  // namespace uavplan::tests
