// The layering rule of DESIGN.md ("one library per layer folder, dependencies point down only"),
// as a check over the source tree: every `#include "layer/…"` in a layer folder must name a
// layer at or below its own in the layer order, never another layer's detail/, and only a layer
// that the folder's CMake target links (directly or through the uavplan:: libraries it links,
// read from the folders' CMakeLists.txt). tests/, bench/ and fuzz/ are not layers: they may
// include anything. Used by the Style.Layering test.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace uavplan::style {

/// One broken rule: where, and a message that names the file, the line and the rule.
struct LayeringFinding {
  std::string file;  ///< relative to the source root, e.g. "render/policy_map.cpp"
  int line{0};
  std::string message;  ///< "render/render.hpp:27: includes plan/plan.hpp: ..."
};

/// Checks every *.hpp / *.cpp / *.h under root/<layer>/ for each layer of `order` (leaves first)
/// that exists as a folder. Layers of the order without a folder (planned ones) are skipped.
std::vector<LayeringFinding> check_layering(const std::filesystem::path& root,
                                            const std::vector<std::string>& order);

}  // namespace uavplan::style
