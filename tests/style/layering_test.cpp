// Style.Layering: the source tree keeps DESIGN.md's layering (tests/style/layering.hpp), and the
// checker itself finds each broken rule in a small synthetic tree.
#include "tests/style/layering.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <sstream>

namespace uavplan::style {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> split(const std::string& csv) {
  std::vector<std::string> out;
  std::istringstream in(csv);
  for (std::string s; std::getline(in, s, ',');) out.push_back(s);
  return out;
}

TEST(Style, Layering) {
  const std::vector<std::string> order = split(UAVPLAN_LAYER_ORDER);
  // The layers CMake builds appear in the order, in the same sequence.
  std::size_t at = 0;
  for (const std::string& l : split(UAVPLAN_LAYERS)) {
    const auto it = std::find(order.begin() + static_cast<std::ptrdiff_t>(at), order.end(), l);
    ASSERT_NE(it, order.end()) << "layer " << l << " of UAVPLAN_LAYERS is not in "
                               << "UAVPLAN_LAYER_ORDER after the previous one";
    at = static_cast<std::size_t>(it - order.begin());
  }
  for (const LayeringFinding& f : check_layering(UAVPLAN_SOURCE_DIR, order)) {
    ADD_FAILURE() << f.message;
  }
}

class LayeringChecker : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::path(UAVPLAN_BINARY_DIR) / ("style-layering-" + std::to_string(::getpid()));
    fs::remove_all(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  void write(const std::string& rel, const std::string& text) {
    fs::create_directories((root_ / rel).parent_path());
    std::ofstream(root_ / rel) << text;
  }
  fs::path root_;
};

TEST_F(LayeringChecker, FindsEachBrokenRuleWithFileAndLine) {
  // Layers a < b < c < d (d links c, c links b, b links a); planned layer p has no folder.
  write("a/CMakeLists.txt", "add_library(uavplan::a ALIAS uavplan_a)\n");
  write("b/CMakeLists.txt",
        "add_library(uavplan::b ALIAS uavplan_b)\ntarget_link_libraries(uavplan_b uavplan::a)\n");
  write("c/CMakeLists.txt",
        "add_library(uavplan::c_lib ALIAS uavplan_c)\n"
        "# c.hpp includes a/ only: no uavplan::a link needed (a comment, not a link)\n");
  write("d/CMakeLists.txt",
        "add_library(uavplan::d ALIAS uavplan_d)\n"
        "target_link_libraries(uavplan_d PUBLIC uavplan::c_lib uavplan::b)\n");
  write("a/a.hpp", "#pragma once\n#include \"a/detail/x.hpp\"\n#include <vector>\n");
  write("a/detail/x.hpp", "#pragma once\n");
  write("b/b.cpp",
        "#include \"b/b.hpp\"\n"                                 // own layer
        "#include \"a/a.hpp\"\n"                                 // down, linked: fine
        "#include \"c/c.hpp\"\n"                                 // line 3: up
        "#include \"a/detail/x.hpp\"\n"                          // line 4: another layer's detail/
        "#include \"tests/t.hpp\"\n");                           // not a layer: ignored
  write("c/c.hpp", "#pragma once\n  #  include \"a/a.hpp\"\n");  // line 2: not linked
  write("d/sub/d.cpp", "#include \"a/a.hpp\"\n");                // through b: fine
  const auto found = check_layering(root_, {"a", "b", "c", "p", "d"});
  ASSERT_EQ(found.size(), 3u);
  EXPECT_EQ(found[0].file, "b/b.cpp");
  EXPECT_EQ(found[0].line, 3);
  EXPECT_EQ(found[0].message,
            "b/b.cpp:3: includes c/c.hpp: points up the layer list (c is above b; b may include "
            "a, b)");
  EXPECT_EQ(found[1].line, 4);
  EXPECT_EQ(found[1].message,
            "b/b.cpp:4: includes a/detail/x.hpp: another layer's detail/ (private to a; use its "
            "public headers)");
  EXPECT_EQ(found[2].file, "c/c.hpp");
  EXPECT_EQ(found[2].line, 2);
  EXPECT_EQ(found[2].message,
            "c/c.hpp:2: includes a/a.hpp: c's library does not link uavplan::a (directly or "
            "through what c/CMakeLists.txt links)");
}

}  // namespace
}  // namespace uavplan::style
