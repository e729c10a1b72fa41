// `herdbench montecarlo` end to end (docs/contracts.md): the file of the
// contract; the same command twice, and with --jobs 1 and 2, gives the same
// bytes except the values of the timing keys the file lists; shards 1/2 and
// 2/2 merged give the unsharded file; bad input exits 2 with a clear message
// and writes nothing.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include <herdbench/sim/build_info.h>
#include <herdbench/sim/montecarlo/monte_carlo_file.h>
#include "tests/support/test_paths.h"

namespace herdbench {
namespace {

namespace fs = std::filesystem;

struct Result {
  int exit_code = -1;
  std::string out, err;
};

Result RunCli(const std::string& args, const std::string& dir) {
  const std::string err_path = dir + "/stderr.txt";
  const std::string command =
      testing::CliPath() + " " + args + " 2>" + err_path;
  Result r;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return r;
  char buffer[4096];
  size_t got;
  while ((got = fread(buffer, 1, sizeof buffer, pipe)) > 0)
    r.out.append(buffer, got);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(err_path);
  std::stringstream s;
  s << in.rdbuf();
  r.err = s.str();
  return r;
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream s(text);
  for (std::string line; std::getline(s, line);) lines.push_back(line);
  return lines;
}

/// The two texts are equal line for line, except on lines that hold one of
/// the file's timing keys (where only the value may differ). Returns how
/// many lines differed.
int ExpectSameButTimings(const std::string& a, const std::string& b) {
  const auto la = Lines(a), lb = Lines(b);
  EXPECT_EQ(la.size(), lb.size());
  int differing = 0;
  for (std::size_t i = 0; i < std::min(la.size(), lb.size()); ++i) {
    if (la[i] == lb[i]) continue;
    ++differing;
    const auto key = la[i].substr(0, la[i].find(':') + 1);
    EXPECT_TRUE(key == "      \"tau_mean_s\":" ||
                key == "    \"median_tau_mean_s\":")
        << "line " << i + 1 << " differs:\n"
        << la[i] << "\n"
        << lb[i];
    EXPECT_EQ(key, lb[i].substr(0, lb[i].find(':') + 1));
  }
  return differing;
}

class MonteCarloCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::MakeTempDir(
        ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  /// Runs montecarlo with `args` into DIR/<out>; returns the file's text.
  std::string Run(const std::string& args, const std::string& out) {
    const Result r =
        RunCli("montecarlo " + args + " --out " + dir_ + "/" + out, dir_);
    EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
    return ReadFile(dir_ + "/" + out + "/montecarlo.json");
  }
  void ExpectBadInput(const std::string& args,
                      const std::vector<std::string>& needles) {
    const std::string out = dir_ + "/bad";
    const Result r = RunCli("montecarlo " + args + " --out " + out, dir_);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.out << r.err;
    for (const std::string& needle : needles) {
      EXPECT_NE(r.err.find(needle), std::string::npos)
          << "missing '" << needle << "' in: " << r.err;
    }
    EXPECT_FALSE(fs::exists(out + "/montecarlo.json")) << args;
  }
  std::string dir_;
};

constexpr const char* kCommand = "paper/table1-exponential --runs 4 --seed 1";

TEST_F(MonteCarloCli, SameCommandSameFileWhateverTheJobs) {
  const std::string first = Run(kCommand, "a");
  const std::string again = Run(kCommand, "b");
  const std::string one_job = Run(std::string(kCommand) + " --jobs 1", "c");
  const std::string two_jobs = Run(std::string(kCommand) + " --jobs 2", "d");
  // Only the 4 rows' tau and its median may differ.
  EXPECT_LE(ExpectSameButTimings(first, again), 5);
  EXPECT_LE(ExpectSameButTimings(first, one_job), 5);
  EXPECT_LE(ExpectSameButTimings(first, two_jobs), 5);

  const auto j = nlohmann::ordered_json::parse(first);
  EXPECT_EQ(j["format"], "herdbench-montecarlo");
  EXPECT_EQ(j["scenario"], "paper/table1-exponential");
  EXPECT_EQ(j["runs"], 4);
  EXPECT_EQ(j["seed"], 1);
  EXPECT_DOUBLE_EQ(j["perturb"].get<double>(), 0.3);  // the default
  EXPECT_EQ(j["settings"]["solver"], "lm");
  // The commit the program was built from, as summary.json records it.
  EXPECT_EQ(j["herdbench_commit"], BuildCommit());
  ASSERT_EQ(j["rows"].size(), 4u);
  for (int i = 0; i < 4; ++i) {
    const auto& row = j["rows"][i];
    EXPECT_EQ(row["run"], i);
    EXPECT_EQ(row["seed"].get<std::uint64_t>(), MonteCarloRunSeed(1, i));
    for (const char* key : {"success", "final_error_max", "settling_time_s",
                            "k_mean", "eta_mean", "tau_mean_s", "failures"}) {
      EXPECT_TRUE(row.contains(key)) << key;
    }
  }
  EXPECT_EQ(j["aggregate"]["runs"], 4);
  EXPECT_EQ(j["aggregate"]["success_ci95"].size(), 2u);
  // The timing keys the test allowed are exactly the ones the file lists.
  EXPECT_EQ(j["timing_keys"],
            nlohmann::ordered_json::array(
                {"rows.tau_mean_s", "aggregate.median_tau_mean_s"}));
}

TEST_F(MonteCarloCli, ShardsMergeIntoTheUnshardedRows) {
  const std::string full = Run(kCommand, "full");
  Run(std::string(kCommand) + " --shard 1/2", "s1");
  Run(std::string(kCommand) + " --shard 2/2 --jobs 1", "s2");
  const auto s1 =
      nlohmann::ordered_json::parse(ReadFile(dir_ + "/s1/montecarlo.json"));
  EXPECT_EQ(s1["shard"]["first_run"], 0);
  EXPECT_EQ(s1["shard"]["end_run"], 2);
  EXPECT_EQ(s1["rows"].size(), 2u);
  MergeMonteCarloFiles(
      {dir_ + "/s2/montecarlo.json", dir_ + "/s1/montecarlo.json"},
      dir_ + "/merged.json");
  EXPECT_LE(ExpectSameButTimings(full, ReadFile(dir_ + "/merged.json")), 5);

  // The same through `herdbench merge`, which tells the files' kind itself.
  const std::string s1_file = dir_ + "/s1/montecarlo.json";
  const std::string s2_file = dir_ + "/s2/montecarlo.json";
  Result r = RunCli("merge " + s1_file + " " + s2_file + " --out " + dir_ +
                        "/merged-cli.json",
                    dir_);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(ReadFile(dir_ + "/merged-cli.json"),
            ReadFile(dir_ + "/merged.json"));
  // Refusals: a missing shard, an overlap, and --results-dir.
  r = RunCli("merge " + s1_file + " --out " + dir_ + "/refused.json", dir_);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("herdbench merge: error:"), std::string::npos) << r.err;
  r = RunCli("merge " + s1_file + " " + s1_file + " " + s2_file + " --out " +
                 dir_ + "/refused.json",
             dir_);
  EXPECT_EQ(r.exit_code, 2);
  r = RunCli("merge " + s1_file + " " + s2_file + " --results-dir " + dir_,
             dir_);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--out FILE"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ + "/refused.json"));
}

TEST_F(MonteCarloCli, ExplicitDesignAndOverridesAreRecorded) {
  const std::string text =
      Run("paper/table1-inverse --runs 2 --seed 3 --perturb 0.1 --controller "
          "explicit --integrator rk4 --set duration=2",
          "e");
  const auto j = nlohmann::ordered_json::parse(text);
  EXPECT_EQ(j["settings"]["controller"], "explicit");
  EXPECT_EQ(j["settings"]["integrator"], "rk4");
  EXPECT_EQ(j["settings"]["solver"], "none");
  EXPECT_EQ(j["settings"]["steps"], 200);
  EXPECT_EQ(j["overrides"], nlohmann::ordered_json::array(
                                {"controller.design=explicit",
                                 "controller.integrator=rk4", "duration=2"}));
  EXPECT_DOUBLE_EQ(j["perturb"].get<double>(), 0.1);
}

TEST_F(MonteCarloCli, ProgressGoesToStderrAndTheSummaryToStdout) {
  const Result r = RunCli(std::string("montecarlo ") + kCommand +
                              " --set duration=2 --out " + dir_ + "/p",
                          dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("[   4/4"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("4 of 4 runs"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("Wilson"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(dir_ + "/p/montecarlo.json"), std::string::npos);
}

TEST_F(MonteCarloCli, BadInputExitsTwoAndWritesNothing) {
  const std::string s = "paper/table1-exponential --set duration=1 ";
  ExpectBadInput(s + "--runs 0 --seed 1", {"--runs", ">= 1"});
  ExpectBadInput(s + "--runs -3 --seed 1", {"--runs"});
  ExpectBadInput(s + "--runs many --seed 1", {"--runs"});
  ExpectBadInput(s + "--seed 1", {"--runs"});  // required
  ExpectBadInput(s + "--runs 4", {"--seed"});  // required
  ExpectBadInput(s + "--runs 4 --seed -1", {"--seed"});
  ExpectBadInput(s + "--runs 4 --seed 1 --perturb -0.5", {"--perturb"});
  ExpectBadInput(s + "--runs 4 --seed 1 --perturb nan", {"--perturb"});
  ExpectBadInput(s + "--runs 4 --seed 1 --shard 3/2", {"--shard", "3/2"});
  ExpectBadInput(s + "--runs 4 --seed 1 --shard 0/2", {"--shard"});
  ExpectBadInput(s + "--runs 4 --seed 1 --shard half", {"--shard"});
  ExpectBadInput(s + "--runs 4 --seed 1 --shard 5/5",
                 {"--shard", "5 shards for 4 runs"});
  ExpectBadInput(s + "--runs 4 --seed 1 --jobs 0", {"--jobs"});
  ExpectBadInput(s + "--runs 4 --seed 1 --run-cpu-limit -1",
                 {"--run-cpu-limit", ">= 0"});
  ExpectBadInput(s + "--runs 4 --seed 1 --run-cpu-limit soon",
                 {"--run-cpu-limit"});
  ExpectBadInput("paper/no-such-scenario --runs 4 --seed 1",
                 {"paper/no-such-scenario"});
  ExpectBadInput(s + "--runs 4 --seed 1 --solver no-such-solver",
                 {"solver.name", "no-such-solver"});
  ExpectBadInput(s + "--runs 4 --seed 1 --set solver.options.lm.lambda=-1",
                 {"solver.options.lm.lambda"});
  ExpectBadInput(s + "--runs 4 --seed 1 --set nonsense", {"--set"});
  // --out is required.
  const Result r = RunCli("montecarlo " + s + "--runs 4 --seed 1", dir_);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;
}

TEST_F(MonteCarloCli, AnUnwritableOutputFolderIsRefusedBeforeTheRuns) {
  std::ofstream(dir_ + "/file") << "x";
  const Result r =
      RunCli("montecarlo paper/table1-exponential --runs 2 --seed 1 --out " +
                 dir_ + "/file/sub",
             dir_);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("output folder"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("[   1/2"), std::string::npos)
      << "ran anyway: " << r.err;
}

}  // namespace
}  // namespace herdbench
