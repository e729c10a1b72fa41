// `herdbench testset list|export` end to end, its bad input, and a tiny run
// of the testset/ benchmark family through herdbench-bench (its counters and
// the per-problem results in the label).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "bench/results/benchmark_results.h"
#include "bench/testset/test_set.h"
#include "bench/testset/test_set_results.h"
#include "tests/support/run_command.h"
#include "tests/support/test_paths.h"

namespace herdbench::testset {
namespace {

namespace fs = std::filesystem;
using ::herdbench::testing::CommandResult;
using ::herdbench::testing::RunCommand;

CommandResult Cli(const std::vector<std::string>& args) {
  return RunCommand(::herdbench::testing::CliPath(), args);
}

int CountLines(const std::string& text, const std::string& prefix) {
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) n += line.rfind(prefix, 0) == 0;
  return n;
}

TEST(TestSetCli, ListShowsEveryProblemAndASummary) {
  const CommandResult r = Cli({"testset", "list"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(CountLines(r.out, "herd-v1/"), 324);
  EXPECT_NE(r.out.find("summary: 324 problems"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("origin planted 162, snapshot 162"), std::string::npos);
  EXPECT_NE(r.out.find("generator=herd-v1-generator-1"), std::string::npos);
}

TEST(TestSetCli, ExportWritesTheSetAtomically) {
  const std::string dir = ::herdbench::testing::MakeTempDir("testset-export");
  const std::string file = dir + "/herd-v1.json";
  const CommandResult r = Cli({"testset", "export", file, "--seed", "3"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(file);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["seed"], 3);
  EXPECT_EQ(j["problems"].size(), 324u);
  EXPECT_FALSE(fs::exists(file + ".partial"));
  // The same command again gives the same bytes.
  std::stringstream first;
  first << std::ifstream(file).rdbuf();
  ASSERT_EQ(Cli({"testset", "export", file, "--seed", "3"}).exit_code, 0);
  std::stringstream second;
  second << std::ifstream(file).rdbuf();
  EXPECT_EQ(first.str(), second.str());
  fs::remove_all(dir);
}

TEST(TestSetCli, BadInputIsAnErrorWithExitCode2) {
  const std::string dir = ::herdbench::testing::MakeTempDir("testset-bad");
  // A folder that does not exist.
  CommandResult r = Cli({"testset", "export", dir + "/missing/x.json"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing/x.json"), std::string::npos) << r.err;
  // A path that is a folder: nothing written, the folder kept.
  r = Cli({"testset", "export", dir});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(fs::is_directory(dir));
  EXPECT_TRUE(fs::is_empty(dir));
  // No file, an unknown subcommand, a seed that is not a number.
  EXPECT_EQ(Cli({"testset", "export"}).exit_code, 2);
  EXPECT_EQ(Cli({"testset", "show"}).exit_code, 2);
  EXPECT_EQ(Cli({"testset"}).exit_code, 2);
  EXPECT_EQ(Cli({"testset", "list", "--seed", "abc"}).exit_code, 2);
  fs::remove_all(dir);
}

TEST(TestSetFamily, TinyRunReportsTheCountersAndPerProblemResults) {
  const std::string name = "testset/lm/warm-start";
  const CommandResult r =
      RunCommand(::herdbench::testing::BenchBinaryPath(),
                 {"--quick", "--benchmark_filter=^" + name + "/",
                  "--benchmark_format=json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const results::BenchmarkResults res =
      results::ParseBenchmarkResults(r.out, "herdbench-bench stdout");
  EXPECT_EQ(res.Context("testset"),
            std::string("herd-v1 seed=1 generator=") + kGeneratorVersion);
  const auto reps = res.Repetitions(name);
  ASSERT_EQ(reps.size(), 1u);
  const auto& e = *reps[0];
  ASSERT_FALSE(e.error_occurred) << e.error_message;
  // --quick: instance 0 of every label combination.
  EXPECT_EQ(e.Counter("problems", -1), 162);
  EXPECT_EQ(e.Counter("not_applicable", -1), 0);  // lm takes wide herds
  const double solved = e.Counter("solved", -1);
  EXPECT_NEAR(e.Counter("success_rate", -1), solved / 162, 1e-12);
  EXPECT_GT(e.Counter("sgm_time_s", -1), 0);
  EXPECT_GE(e.Counter("sgm_iterations", -1), 1);
  // Per-class counters add up.
  double by_size = 0, by_distance = 0;
  for (const auto& [m, n] : HerdV1Sizes()) {
    by_size += e.Counter(
        "size:" + std::to_string(m) + "x" + std::to_string(n) + ":solved", -1);
  }
  for (const char* d : {"near", "mid", "far"}) {
    EXPECT_EQ(e.Counter(std::string("distance:") + d + ":applicable", -1), 54);
    by_distance += e.Counter(std::string("distance:") + d + ":solved", -1);
  }
  EXPECT_EQ(by_size, solved);
  EXPECT_EQ(by_distance, solved);
  // The label carries every problem's result, consistent with the counters.
  LabelledResults lr;
  std::string error;
  ASSERT_TRUE(ParseResultsLabel(e.label, &lr, &error)) << error;
  ASSERT_EQ(lr.results.size(), 162u);
  int solved_in_label = 0;
  for (const ProblemResult& p : lr.results) {
    solved_in_label += p.solved;
    EXPECT_EQ(DefaultTestSet().problems.at(p.index).instance, 0);
  }
  EXPECT_EQ(solved_in_label, solved);
}

}  // namespace
}  // namespace herdbench::testset
