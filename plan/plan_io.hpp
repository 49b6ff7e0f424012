// plan/plan_io — the plan file of SPEC "Plan file (JSON)": a deterministic writer (the same Plan
// gives the same bytes, on every machine and locale), an atomic file write (temp file in the same
// folder + fsync + rename: readers never see half a plan) and a strict reader whose errors name
// the file, the JSON pointer and what was expected (mission::InputError, like the mission reader).
//
// Layout and number formatting are documented field by field in docs/plan.md. In short: SPEC's
// fields in SPEC's order (mission, feasible, [reason], coarse, [trajectory], summary), then the
// extras "fine" {"method"} and "seed"; one route step / waypoint per line; every double as the
// shortest text that reads back to the same double (std::to_chars), -0 written as 0.
// nlohmann-json is private to plan_io.cpp.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "mission/mission.hpp"
#include "plan/plan.hpp"

namespace uavplan::plan {

/// The plan as SPEC JSON text (ends with a newline). Byte-for-byte deterministic. Throws
/// std::invalid_argument when a number is not finite (JSON has no NaN/inf), naming its pointer.
/// coarse_only plans carry no "trajectory" key.
std::string plan_to_json(const Plan& plan);

/// Writes plan_to_json(plan) to `file` atomically: a temp file `.NAME.tmp-XXXXXX` in the same
/// folder is written, fsync'ed and renamed over `file`; on any failure the temp file is removed,
/// `file` is left as it was (absent or the previous plan) and std::system_error is thrown with a
/// message naming the path.
void write_plan_atomic(const Plan& plan, const std::filesystem::path& file);

/// Reads a plan file. Throws mission::InputError(file, JSON pointer, expectation) for an
/// unreadable file, text that is not JSON or a field of the wrong type, e.g.
/// `p.json: /trajectory/3/battery: expected a number, got "abc"`. Unknown extra fields are
/// allowed (SPEC lets the project add fields). Values are not range-checked here: that is
/// verify_plan's job (a battery of 1.5 is a violation, not bad input).
Plan read_plan(const std::filesystem::path& file);

/// read_plan on text; `source_name` names it in error messages.
Plan parse_plan(std::string_view json_text, const std::filesystem::path& source_name);

}  // namespace uavplan::plan
