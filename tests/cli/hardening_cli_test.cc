// End-to-end hardening of `herdbench` (issue 12): inputs that used to hang,
// crash, write outside the output folder or leave half-written and stale
// files; the outputs replaced as a pair; flat memory on long runs. Every
// command runs under a generous hang and memory guard.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "tests/support/bounded_run.h"
#include "tests/support/test_paths.h"

namespace herdbench {
namespace {

namespace fs = std::filesystem;
using testing::BoundedResult;

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

BoundedResult Herdbench(const std::vector<std::string>& args,
                        const std::vector<std::string>& env = {}, const std::string& cwd = "",
                        double seconds = 120, long max_rss_mb = 2048) {
  return testing::RunCommandBounded(testing::CliPath(), args, seconds, max_rss_mb, env, cwd);
}

/// A pid that certainly belongs to no process: a child that has exited.
long DeadPid() {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(0);
  ::waitpid(pid, nullptr, 0);
  return pid;
}

std::vector<std::string> TempEntries(const std::string& folder) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(folder, ec)) {
    const std::string name = e.path().filename().string();
    if (name.find(".tmp.") != std::string::npos || name.find(".old.") != std::string::npos) {
      out.push_back(name);
    }
  }
  return out;
}

class CliHardening : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::MakeTempDir(
        std::string("hardening-") +
        ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  void ExpectExit2(const BoundedResult& r, const std::vector<std::string>& needles) {
    EXPECT_TRUE(r.finished) << "timed out: " << r.timed_out << ", too big: " << r.too_big;
    EXPECT_EQ(r.exit_code, 2) << r.output;
    for (const std::string& needle : needles) {
      EXPECT_NE(r.output.find(needle), std::string::npos) << needle << " in: " << r.output;
    }
  }
  std::string dir_;
};

TEST_F(CliHardening, StrayCommaScenarioIsAnErrorNotAHang) {
  const std::string path = dir_ + "/c.yaml";
  std::ofstream(path) << ",";
  ExpectExit2(Herdbench({"simulate", path, "--out", dir_ + "/out"}, {}, "", 60, 1024),
              {"c.yaml", "line 1"});
  EXPECT_FALSE(fs::exists(dir_ + "/out"));
  // `list` reads every scenario of the folder: it reports the file.
  const BoundedResult list =
      Herdbench({"list"}, {"HERDBENCH_SCENARIOS=" + dir_}, "", 60, 1024);
  EXPECT_TRUE(list.finished) << list.timed_out;
  EXPECT_EQ(list.exit_code, 0) << list.output;
  EXPECT_NE(list.output.find("INVALID"), std::string::npos) << list.output;
}

TEST_F(CliHardening, InvalidUtf8NameLeavesTheOlderRunIntact) {
  const std::string out = dir_ + "/out";
  ASSERT_EQ(Herdbench({"simulate", "paper/table1-inverse", "--set", "duration=0.2", "--out", out})
                .exit_code,
            0);
  const std::string csv = ReadFile(out + "/trajectory.csv");
  const std::string summary = ReadFile(out + "/summary.json");
  ExpectExit2(Herdbench({"simulate", "paper/table1-inverse", "--set", "duration=0.1", "--set",
                         "name=bad\xff", "--out", out}),
              {"field 'name'", "UTF-8"});
  EXPECT_EQ(ReadFile(out + "/trajectory.csv"), csv);
  EXPECT_EQ(ReadFile(out + "/summary.json"), summary);
  EXPECT_TRUE(TempEntries(dir_).empty());
}

TEST_F(CliHardening, BadSolverOptionCreatesNoFolder) {
  const std::string out = dir_ + "/new/run";
  ExpectExit2(Herdbench({"simulate", "paper/table1-inverse", "--set",
                         "solver.options.lm.lambda=-1", "--out", out}),
              {"solver.options.lm.lambda"});
  EXPECT_FALSE(fs::exists(dir_ + "/new"));
}

TEST_F(CliHardening, EmptyFlagValueIsRefused) {
  ExpectExit2(Herdbench({"simulate", "paper/table1-inverse", "--solver", "", "--out",
                         dir_ + "/out"}),
              {"solver.name"});
  EXPECT_FALSE(fs::exists(dir_ + "/out"));
}

TEST_F(CliHardening, ScenarioNameCannotLeaveTheOutFolder) {
  const BoundedResult r = Herdbench(
      {"simulate", "paper/table1-inverse", "--set", "name=..", "--set", "duration=0.05"}, {},
      dir_);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(fs::exists(dir_ + "/implicit-lm"));
  EXPECT_TRUE(fs::exists(dir_ + "/out/_../implicit-lm/summary.json")) << r.output;
}

TEST_F(CliHardening, UnknownCommandIsNamed) {
  ExpectExit2(Herdbench({"simulat"}), {"unknown command 'simulat'", "simulate"});
}

TEST_F(CliHardening, HugeGainIsAFailedRunNotASuccess) {
  const std::string out = dir_ + "/out";
  const BoundedResult r =
      Herdbench({"simulate", "paper/table1-inverse", "--solver", "lm", "--set",
                 "controller.K_f=1e308", "--set", "duration=0.05", "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("FAILED"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("non-finite"), std::string::npos) << r.output;
  const auto summary = nlohmann::json::parse(ReadFile(out + "/summary.json"));
  EXPECT_FALSE(summary["success"].get<bool>());
  EXPECT_EQ(summary["run_status"], "non_finite_state");
  const std::string csv = ReadFile(out + "/trajectory.csv");
  EXPECT_NE(csv.find(",non_finite,nan\n"), std::string::npos);
}

TEST_F(CliHardening, OneHugeSampleIsQuickAndSmall) {
  const std::string out = dir_ + "/out";
  const BoundedResult r = Herdbench(
      {"simulate", "paper/table1-inverse", "--set", "T=1e6", "--set", "duration=1e6", "--out",
       out},
      {}, "", 60, 1024);
  ASSERT_TRUE(r.finished) << r.timed_out;
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_LT(fs::file_size(out + "/summary.json"), 10000u);
}

TEST_F(CliHardening, RunsThatCannotFitAreRefusedAtOnce) {
  ExpectExit2(Herdbench({"simulate", "paper/table1-inverse", "--set", "T=1e-6", "--set",
                         "duration=2000", "--out", dir_ + "/out"},
                        {}, "", 60, 1024),
              {"field 'duration'", "samples"});
  EXPECT_FALSE(fs::exists(dir_ + "/out"));
}

TEST_F(CliHardening, StaleTemporariesOfDeadProcessesAreRemoved) {
  const std::string out = dir_ + "/out";
  const long dead = DeadPid();
  fs::create_directories(out);
  fs::create_directories(dir_ + "/.out.tmp." + std::to_string(dead));
  std::ofstream(dir_ + "/.out.tmp." + std::to_string(dead) + "/trajectory.csv") << "t\n";
  std::ofstream(out + "/.trajectory.csv.tmp." + std::to_string(dead)) << "t\n";
  std::ofstream(dir_ + "/.other.tmp." + std::to_string(dead)) << "not ours";
  ASSERT_EQ(Herdbench({"simulate", "paper/table1-inverse", "--set", "duration=0.05", "--out",
                       out})
                .exit_code,
            0);
  EXPECT_FALSE(fs::exists(dir_ + "/.out.tmp." + std::to_string(dead)));
  EXPECT_FALSE(fs::exists(out + "/.trajectory.csv.tmp." + std::to_string(dead)));
  EXPECT_TRUE(fs::exists(dir_ + "/.other.tmp." + std::to_string(dead)));  // not ours
  EXPECT_TRUE(fs::exists(out + "/summary.json"));
}

TEST_F(CliHardening, OutputsAreReplacedAsAPair) {
  const std::string out = dir_ + "/out";
  ASSERT_EQ(Herdbench({"simulate", "paper/table1-inverse", "--set", "duration=0.1", "--out", out})
                .exit_code,
            0);
  ASSERT_EQ(Herdbench({"simulate", "paper/table1-inverse", "--set", "duration=0.2", "--out", out})
                .exit_code,
            0);
  const auto summary = nlohmann::json::parse(ReadFile(out + "/summary.json"));
  EXPECT_EQ(summary["steps"], 20);
  std::ifstream csv(out + "/trajectory.csv");
  int rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_EQ(rows, 1 + 20 + 1);
  EXPECT_TRUE(TempEntries(dir_).empty());
  EXPECT_TRUE(TempEntries(out).empty());
  // A folder that holds other files keeps them.
  std::ofstream(out + "/notes.txt") << "mine";
  ASSERT_EQ(Herdbench({"simulate", "paper/table1-inverse", "--set", "duration=0.1", "--out", out})
                .exit_code,
            0);
  EXPECT_EQ(ReadFile(out + "/notes.txt"), "mine");
  EXPECT_EQ(nlohmann::json::parse(ReadFile(out + "/summary.json"))["steps"], 10);
}

TEST_F(CliHardening, InterruptedRunLeavesNoTemporaryAndKeepsTheOlderRun) {
  const std::string out = dir_ + "/out";
  ASSERT_EQ(Herdbench({"simulate", "paper/table1-inverse", "--set", "duration=0.1", "--out", out})
                .exit_code,
            0);
  const std::string summary = ReadFile(out + "/summary.json");
  const pid_t pid = ::fork();
  if (pid == 0) {
    const std::string cli = testing::CliPath();
    ::execl(cli.c_str(), cli.c_str(), "simulate", "paper/table1-inverse", "--set",
            "duration=100000", "--set", "T=0.1", "--out", out.c_str(),
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Wait until its temporary folder exists (the run is under way), then
  // interrupt it.
  const std::string temp = dir_ + "/.out.tmp." + std::to_string(pid);
  for (int i = 0; i < 600 && !fs::exists(temp + "/trajectory.csv"); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  EXPECT_TRUE(fs::exists(temp)) << "the run never started";
  ::kill(pid, SIGINT);
  int status = 0;
  ::waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status)) << status;
  EXPECT_FALSE(fs::exists(temp));
  EXPECT_EQ(ReadFile(out + "/summary.json"), summary);
}

TEST_F(CliHardening, MemoryDoesNotGrowWithTheNumberOfSamples) {
  // Peak resident memory of a short and a 100x longer run: the trajectory
  // is streamed to disk, so the long run needs hardly more. (The sanitizer's
  // quarantine of freed memory is kept small so it does not count.)
  const std::vector<std::string> env = {"ASAN_OPTIONS=quarantine_size_mb=8:detect_leaks=0"};
  const BoundedResult short_run = Herdbench(
      {"simulate", "paper/table1-inverse", "--set", "duration=10", "--out", dir_ + "/short"},
      env, "", 600, 4096);
  const BoundedResult long_run = Herdbench(
      {"simulate", "paper/table1-inverse", "--set", "duration=1000", "--out", dir_ + "/long"},
      env, "", 600, 4096);
  ASSERT_EQ(short_run.exit_code, 0) << short_run.output;
  ASSERT_EQ(long_run.exit_code, 0) << long_run.output;
  // 1000 samples vs 100000 samples; ~1 KB per sample kept in memory
  // would add about 100 MB.
  EXPECT_LT(long_run.peak_rss_kb - short_run.peak_rss_kb, 30 * 1024)
      << short_run.peak_rss_kb << " kB vs " << long_run.peak_rss_kb << " kB";
}

}  // namespace
}  // namespace herdbench
