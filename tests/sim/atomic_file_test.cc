// CheckOutputFile and WriteFileAtomically: a bad output path is refused
// before any work, with the path in the message, and nothing is left behind.
#include <herdbench/sim/output/atomic_file.h>

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <herdbench/sim/output/output_folder.h>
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

/// A pid that belongs to no process: a child that has exited.
long DeadPid() {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(0);
  ::waitpid(pid, nullptr, 0);
  return pid;
}

TEST(WriteFileAtomically, RemovesTemporariesOfDeadProcessesOnly) {
  const std::string dir = testing::MakeTempDir("atomic-stale");
  const std::string dead = dir + "/.a.txt.tmp." + std::to_string(DeadPid());
  const std::string alive = dir + "/.a.txt.tmp." + std::to_string(::getppid());
  const std::string other = dir + "/.b.txt.tmp." + std::to_string(DeadPid());
  for (const std::string& f : {dead, alive, other}) std::ofstream(f) << "x";
  WriteFileAtomically(dir + "/a.txt", "new");
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_TRUE(fs::exists(alive));  // its process may still be writing
  EXPECT_TRUE(fs::exists(other));  // another file's temporary
  fs::remove_all(dir);
}

TEST(PrepareOutputDirectory,
     RefusesAnEmptyPathAndFollowsALinkToAMissingFolder) {
  try {
    PrepareOutputDirectory("");
    ADD_FAILURE() << "an empty path was accepted";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("--out"), std::string::npos)
        << e.what();
  }
  const std::string dir = testing::MakeTempDir("prepare-link");
  fs::create_directory_symlink("made/here", dir + "/link");
  PrepareOutputDirectory(dir + "/link");
  EXPECT_TRUE(fs::is_symlink(dir + "/link"));
  EXPECT_TRUE(fs::is_directory(dir + "/made/here"));
  EXPECT_TRUE(fs::is_empty(dir + "/made/here"));
  fs::remove_all(dir);
}

TEST(ResolveOutputFolder, FollowsLinksAmongTheParentsAndRefusesALoop) {
  const std::string dir = testing::MakeTempDir("resolve-links");
  fs::create_directories(dir + "/real/sub");
  fs::create_directory_symlink(dir + "/real", dir + "/abs");
  fs::create_directory_symlink("abs/sub/../sub", dir + "/rel");
  EXPECT_EQ(ResolveOutputFolder(dir + "/rel/run/"),
            fs::path(dir) / "real/sub/run");
  fs::create_directory_symlink("loop-b", dir + "/loop-a");
  fs::create_directory_symlink("loop-a", dir + "/loop-b");
  EXPECT_THROW(ResolveOutputFolder(dir + "/loop-a"), OutputError);
  EXPECT_EQ(ResolveOutputFolder("/"), fs::path("/"));  // fine for one file
  EXPECT_THROW(ResolveRunOutputFolder("/"), OutputError);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace herdbench
