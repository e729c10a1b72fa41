// `herdbench baseline` end to end: flag errors exit 2, a missing valgrind
// exits 3 with a message saying so, and the instruction counts are written
// as Google Benchmark entries that repeat exactly.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "bench/process/child_process.h"
#include <herdbench/solvers/solver_registry.h>
#include "tests/support/test_paths.h"

namespace herdbench::gate {
namespace {

using process::ChildSpec;
using process::FindOnPath;
using process::RunChild;

namespace fs = std::filesystem;

struct Outcome {
  int exit_code = -1;
  std::string out, err;
};

std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class BaselineCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::MakeTempDir("gate-baseline");
    ASSERT_TRUE(fs::exists(testing::CliPath()))
        << "build the herdbench target first: " << testing::CliPath();
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }

  Outcome Baseline(std::vector<std::string> args,
                   std::optional<std::vector<std::string>> env = {}) {
    ChildSpec spec;
    spec.argv = {testing::CliPath(), "baseline"};
    spec.argv.insert(spec.argv.end(), args.begin(), args.end());
    spec.stdout_path = dir_ + "/stdout.txt";
    spec.stderr_path = dir_ + "/stderr.txt";
    spec.environment = std::move(env);
    Outcome o;
    o.exit_code = RunChild(spec);
    o.out = Slurp(spec.stdout_path);
    o.err = Slurp(spec.stderr_path);
    return o;
  }

  std::string dir_;
};

TEST_F(BaselineCli, BadFlagsExitTwo) {
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"--instructions-only", "--skip-instructions"},
           {"--solvers", "lm,no-such-solver"},
           {"--no-such-flag"}}) {
    const Outcome o = Baseline(args);
    EXPECT_EQ(o.exit_code, 2) << args.front() << "\n" << o.out << o.err;
    EXPECT_FALSE(o.err.empty());
  }
  EXPECT_NE(
      Baseline({"--solvers", "no-such-solver"}).err.find("no-such-solver"),
      std::string::npos);
}

TEST_F(BaselineCli, MissingValgrindExitsThreeAndSaysSo) {
  const std::string out = dir_ + "/b.json";
  const Outcome o =
      Baseline({"--instructions-only", "--solvers", "lm", "--out", out},
               std::vector<std::string>{"PATH=/nonexistent"});
  EXPECT_EQ(o.exit_code, 3) << o.out << o.err;
  EXPECT_NE(o.err.find("valgrind not found"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(BaselineCli, WritesInstructionCountsThatRepeat) {
#if defined(HERDBENCH_SANITIZED)
  GTEST_SKIP() << "sanitizer builds cannot run under valgrind";
#endif
  if (FindOnPath("valgrind").empty()) GTEST_SKIP() << "valgrind not installed";
  std::vector<std::uint64_t> counts;
  for (int run = 0; run < 2; ++run) {
    const std::string out = dir_ + "/sub/b" + std::to_string(run) + ".json";
    const Outcome o =
        Baseline({"--instructions-only", "--solvers", "lm", "--out", out});
    ASSERT_EQ(o.exit_code, 0) << o.out << o.err;
    const auto j = nlohmann::json::parse(Slurp(out));
    ASSERT_EQ(j["benchmarks"].size(), 1u);
    const auto& e = j["benchmarks"][0];
    EXPECT_EQ(e["name"], "instructions/lm");
    EXPECT_EQ(e["run_type"], "iteration");
    EXPECT_EQ(e["solves"], 20);
    EXPECT_GT(e["instructions"].get<std::uint64_t>(), 100000u);
    counts.push_back(e["instructions"].get<std::uint64_t>());
    EXPECT_NE(
        j["context"]["instructions_tool"].get<std::string>().find("valgrind"),
        std::string::npos);
    EXPECT_FALSE(
        j["context"]["instructions_workload"].get<std::string>().empty());
    // The program's name, not its path on this machine.
    EXPECT_EQ(j["context"]["executable"], "herdbench-workload");
  }
  EXPECT_EQ(counts[0], counts[1]);
}

TEST_F(BaselineCli, ListsBackendsNotBuiltInWithoutAnEntry) {
#if defined(HERDBENCH_SANITIZED)
  GTEST_SKIP() << "sanitizer builds cannot run under valgrind";
#endif
  if (FindOnPath("valgrind").empty()) GTEST_SKIP() << "valgrind not installed";
  std::string missing;
  for (const std::string& name : RegisteredSolverNames()) {
    if (!MakeRootSolver(name)->available()) missing = name;
  }
  if (missing.empty()) GTEST_SKIP() << "every backend is built in";
  const std::string out = dir_ + "/b.json";
  const Outcome o = Baseline(
      {"--instructions-only", "--solvers", "lm," + missing, "--out", out});
  ASSERT_EQ(o.exit_code, 0) << o.out << o.err;
  EXPECT_NE(o.out.find("instructions/" + missing), std::string::npos);
  EXPECT_NE(o.out.find("skipped (not built in)"), std::string::npos);
  const auto j = nlohmann::json::parse(Slurp(out));
  ASSERT_EQ(j["benchmarks"].size(), 1u);
  EXPECT_EQ(j["benchmarks"][0]["name"], "instructions/lm");
}

}  // namespace
}  // namespace herdbench::gate
