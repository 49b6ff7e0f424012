// planner/replan_state — what `uavplan plan --save-state FILE` keeps beside a plan so that
// `uavplan replan --state FILE` does not plan the original mission again (docs/replan.md): the
// coarse energy learner's Q table and battery quantum (the warm start) and the fine world the
// plan was made on (every cell's voxel map and hub fields, reused for the cells an update does
// not touch), with a fingerprint of the mission and a digest of the plan it belongs to.
//
// File format (binary, version 1, the writing machine's byte order, checked on reading):
//   "UAVPLAN-STATE\n\0\0" (16 bytes) · u32 version · u32 0x01020304 (byte order)
//   · string mission fingerprint · u64 plan digest · f64 energy quantum · u64 n · f64 q[n]
//   · grid (u32 rows, cols, fine rows, fine cols, levels; f64 cell_m, altitudes[levels])
//   · per cell in macro_index order: u8 reasons[v], u8 moves[v], u8 ground[fine rows · cols]
//   · per cell: voxel list hub, voxel list pad_free, face field from_hub, face field to_hub,
//     u8 takeoff_ok, u8 landing_ok
//   · u32 0x454E4421 ("END!")
// strings and lists carry a u64 length; a voxel is three i32 (row, col, level); a face field four
// faces of (u64 n, f64 energy[n], f64 time_s[n]). ~10 MB for the default mission.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "mission/mission.hpp"
#include "plan/plan.hpp"
#include "planner/planner.hpp"
#include "planner/replan.hpp"

namespace uavplan::planner {

inline constexpr std::uint32_t kReplanStateVersion = 1;

/// Everything of a mission a plan depends on, one item per line, numbers exact (hexadecimal
/// floating point): name, seed, grid, UAV, cells, zones, boxes, the OctoMap file (path, size and
/// a digest of its bytes), radio, base stations, coarse and fine settings. Equal fingerprints:
/// the planner sees the same mission (the file may differ in layout, comments, key order).
std::string mission_fingerprint(const mission::Mission& m);

/// A 64-bit FNV-1a digest of plan::plan_to_json(p): identifies the plan a state belongs to.
std::uint64_t plan_digest(const plan::Plan& p);

/// The state of a plan: r must come from plan_mission(m, options) with options.keep_world and
/// hold a feasible full plan (std::invalid_argument otherwise).
std::string state_to_bytes(const mission::Mission& m, const PlannerResult& r);

/// A state read back: the warm start (q, quantum, world) and what it belongs to.
struct ReplanState {
  std::string mission_fingerprint;
  std::uint64_t plan_digest{0};
  WarmStart warm;  ///< reproduced stays empty
};

/// Parses a state file's bytes; mission::InputError(source, "", expectation) for anything that is
/// not a complete version-1 state (another file, truncated, another byte order, sizes that do
/// not fit the grid it declares).
ReplanState parse_state(std::string_view bytes, const std::filesystem::path& source);
/// parse_state on a file (InputError for a missing or unreadable file too).
ReplanState read_state(const std::filesystem::path& file);

/// The warm start of a state checked against the mission and the plan a re-plan starts from:
/// mission::InputError naming `source` when the mission's fingerprint (the first line that
/// differs) or the plan's digest is not the state's, or the grid differs (the voxel maps' own
/// copy of it included), or a Q table comes without a positive finite battery quantum.
WarmStart checked_warm_start(ReplanState state, const mission::Mission& m, const plan::Plan& p,
                             const std::filesystem::path& source);

}  // namespace uavplan::planner
