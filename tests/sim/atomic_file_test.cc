// CheckOutputFile and WriteFileAtomically: a bad output path is refused
// before any work, with the path in the message, and nothing is left behind.
#include "sim/atomic_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/support/test_paths.h"

namespace herdbench {
namespace {

namespace fs = std::filesystem;

std::string ErrorOf(const std::string& path) {
  try {
    CheckOutputFile(path);
  } catch (const OutputError& e) {
    return e.what();
  }
  return "";
}

TEST(CheckOutputFile, AcceptsAWritableFolderAndLeavesItEmpty) {
  const std::string dir = testing::MakeTempDir("check-output-ok");
  EXPECT_EQ(ErrorOf(dir + "/out.json"), "");
  EXPECT_TRUE(fs::is_empty(dir));
  fs::remove_all(dir);
}

TEST(CheckOutputFile, RefusesAMissingFolderAndAFolderPath) {
  const std::string dir = testing::MakeTempDir("check-output-bad");
  const std::string missing = ErrorOf(dir + "/missing/out.json");
  EXPECT_NE(missing.find("missing/out.json"), std::string::npos) << missing;
  EXPECT_NE(missing.find("does not exist"), std::string::npos) << missing;
  const std::string folder = ErrorOf(dir);
  EXPECT_NE(folder.find("it is a folder"), std::string::npos) << folder;
  EXPECT_TRUE(fs::is_empty(dir));
  fs::remove_all(dir);
}

TEST(WriteFileAtomically, ReplacesTheFileAndLeavesNoTemporary) {
  const std::string dir = testing::MakeTempDir("atomic-write");
  const std::string file = dir + "/a.txt";
  WriteFileAtomically(file, "first");
  WriteFileAtomically(file, "second");
  std::stringstream text;
  text << std::ifstream(file).rdbuf();
  EXPECT_EQ(text.str(), "second");
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace herdbench
