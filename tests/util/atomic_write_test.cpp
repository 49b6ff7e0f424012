#include "util/atomic_write.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

namespace uavplan::util {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const char* name) {
  const fs::path d = fs::path(UAVPLAN_BINARY_DIR) / "util-test" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

TEST(AtomicWrite, ReplacesTheFileWholeAndLeavesNoTemporary) {
  const fs::path d = fresh_dir("replace");
  const fs::path f = d / "out.csv";
  write_file_atomic(f, "first\n");
  write_file_atomic(f, std::string(100000, 'x'));
  EXPECT_EQ(slurp(f), std::string(100000, 'x'));
  EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator{}), 1);
  struct stat st {};
  ASSERT_EQ(::stat(f.c_str(), &st), 0);
  const mode_t mask = ::umask(0);
  ::umask(mask);
  EXPECT_EQ(st.st_mode & 0777, static_cast<mode_t>(0644) & ~mask);  // not mkstemp's 0600
}

TEST(AtomicWrite, AFailureNamesTheFileAndLeavesTheOldOneUntouched) {
  const fs::path d = fresh_dir("fail");
  try {
    write_file_atomic(d / "missing-folder" / "p.json", "x", "plan ");
    FAIL();
  } catch (const std::system_error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("cannot write plan "));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("missing-folder/p.json"));
  }
  // A directory in the way: the rename fails, the directory stays, no temporary is left.
  fs::create_directory(d / "taken");
  EXPECT_THROW(write_file_atomic(d / "taken", "x"), std::system_error);
  EXPECT_TRUE(fs::is_directory(d / "taken"));
  EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator{}), 1);
}

}  // namespace
}  // namespace uavplan::util
