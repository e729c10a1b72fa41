// A tiny run of the testset/ benchmark family through herdbench-bench: its
// counters and the per-problem results in the label.
#include <gtest/gtest.h>

#include <string>

#include "bench/results/benchmark_results.h"
#include "bench/testset/test_set.h"
#include "bench/testset/test_set_results.h"
#include "tests/support/run_command.h"
#include "tests/support/test_paths.h"

namespace herdbench::testset {
namespace {

using ::herdbench::testing::CommandResult;
using ::herdbench::testing::RunCommand;

TEST(TestSetFamily, EveryEntryAtEveryAccuracyLevel) {
  const CommandResult r = RunCommand(::herdbench::testing::BenchBinaryPath(),
                                     {"--benchmark_list_tests"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // --quick: the mid level only.
  const CommandResult q = RunCommand(::herdbench::testing::BenchBinaryPath(),
                                     {"--benchmark_list_tests", "--quick"});
  ASSERT_EQ(q.exit_code, 0) << q.err;
  EXPECT_NE(q.out.find("testset/lm/warm-start/mid/"), std::string::npos);
  EXPECT_EQ(q.out.find("testset/lm/warm-start/low/"), std::string::npos);
  for (const char* level : {"low", "mid", "high"}) {
    for (const char* profile : {"warm-start", "library-defaults"}) {
      const std::string name =
          std::string("testset/lm-adaptive/") + profile + "/" + level + "/";
      EXPECT_NE(r.out.find(name), std::string::npos) << name;
    }
  }
  EXPECT_EQ(r.out.find("testset/lm-adaptive/warm-start/iterations"),
            std::string::npos);  // no name without a level
}

TEST(TestSetFamily, TinyRunReportsTheCountersAndPerProblemResults) {
  const std::string name = "testset/lm/warm-start/mid";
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
