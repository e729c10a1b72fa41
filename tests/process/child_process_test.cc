// Starting helper programs: exit codes, redirection, working folder,
// environment, and clear errors when a program cannot start.
#include "bench/process/child_process.h"

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

#include "tests/support/test_paths.h"

namespace herdbench::process {
namespace {

std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

ChildSpec Command(std::vector<std::string> argv) {
  ChildSpec spec;
  spec.argv = std::move(argv);
  return spec;
}

TEST(ChildProcess, ReturnsTheExitCode) {
  EXPECT_EQ(RunChild(Command({"sh", "-c", "exit 0"})), 0);
  EXPECT_EQ(RunChild(Command({"sh", "-c", "exit 7"})), 7);
}

TEST(ChildProcess, ReportsASignalAs128PlusItsNumber) {
  EXPECT_EQ(RunChild(Command({"sh", "-c", "kill -TERM $$"})), 128 + SIGTERM);
}

TEST(ChildProcess, RedirectsAndSetsFolderAndEnvironment) {
  const std::string dir = testing::MakeTempDir("gate-child");
  ChildSpec spec;
  spec.argv = {"/bin/sh", "-c",
               "pwd; echo \"[$HERDBENCH_X][$HOME]\"; echo e >&2"};
  spec.working_directory = "/";
  spec.environment = std::vector<std::string>{"HERDBENCH_X=1"};
  spec.stdout_path = dir + "/out.txt";
  spec.stderr_path = dir + "/err.txt";
  ASSERT_EQ(RunChild(spec), 0);
  EXPECT_EQ(Slurp(dir + "/out.txt"), "/\n[1][]\n");
  EXPECT_EQ(Slurp(dir + "/err.txt"), "e\n");
  std::filesystem::remove_all(dir);
}

TEST(ChildProcess, ThrowsWhenTheProgramCannotStart) {
  EXPECT_THROW(RunChild(Command({"/nonexistent/program"})), ChildError);
  EXPECT_THROW(RunChild(Command({"herdbench-no-such-program-on-path"})),
               ChildError);
  EXPECT_THROW(RunChild({}), ChildError);
}

TEST(ChildProcess, FindsProgramsOnPath) {
  const std::string sh = FindOnPath("sh");
  ASSERT_FALSE(sh.empty());
  EXPECT_EQ(sh.front(), '/');
  EXPECT_EQ(FindOnPath("herdbench-no-such-program-on-path"), "");
}

TEST(ChildProcess, KnowsTheRunningExecutablesFolder) {
  EXPECT_TRUE(std::filesystem::is_directory(CurrentExecutableDirectory()));
}

}  // namespace
}  // namespace herdbench::process
