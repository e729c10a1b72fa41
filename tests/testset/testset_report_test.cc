// The report's "Test set" section and its performance profile on a small
// hand-written results file: counters in the tables, per-problem results
// read back from the labels, n/a kept apart from failures.
#include "bench/report/testset_report.h"

#include <gtest/gtest.h>

#include <cmath>

#include "bench/report/report_sections.h"
#include "bench/testset/test_set.h"
#include "bench/testset/test_set_results.h"
#include "tests/compare/results_json.h"

namespace herdbench::report {
namespace {

std::string Entry(const std::string& solver, const std::string& label,
                  const std::string& counters) {
  std::string e = ::herdbench::testing::Repetition(
      "testset/" + solver +
          "/warm-start/mid/iterations:1/repeats:1/manual_time",
      0, 10, counters);
  e.pop_back();  // the closing brace
  return e + ", \"label\": \"" + label + "\"}";
}

TEST(TestSetReport, SectionAndProfileFromCountersAndLabels) {
  const testset::TestSet& set = testset::DefaultTestSet();
  using testset::ProblemResult;
  // Problem 0: both solve, lm twice as fast; 1: only kinsol solves;
  // 2: kinsol n/a, lm fails.
  const std::string lm =
      testset::FormatResultsLabel(set, "lm 1",
                                  {{0, true, true, 1e-5, 3},
                                   {1, true, false, 1, 1000},
                                   {2, true, false, 1, 1000}});
  const std::string kinsol =
      testset::FormatResultsLabel(set, "KINSOL 6",
                                  {{0, true, true, 2e-5, 3},
                                   {1, true, true, 5e-5, 4},
                                   {2, false, false, 0, 0}});
  const std::string file = ::herdbench::testing::ResultsFile(
      {Entry("lm", lm,
             "\"solved\": 1, \"applicable\": 3, \"not_applicable\": 0, "
             "\"success_rate\": 0.3333, \"sgm_time_s\": 0.01, "
             "\"sgm_time_solved_s\": 1e-05, \"sgm_iterations\": 200, "
             "\"distance:near:applicable\": 3, "
             "\"distance:near:success_rate\": 0.3333, "
             "\"distance:near:sgm_time_s\": 0.01"),
       Entry("kinsol", kinsol,
             "\"solved\": 2, \"applicable\": 2, \"not_applicable\": 1, "
             "\"success_rate\": 1, \"sgm_time_s\": 3e-05, "
             "\"sgm_time_solved_s\": 3e-05, \"sgm_iterations\": 3.5, "
             "\"size:2x4:applicable\": 0")},
      "\"suite_mode\": \"full\", \"solvers\": \"lm,kinsol\", \"testset\": "
      "\"herd-v1 seed=1 generator=herd-v1-generator-1\"");
  const results::BenchmarkResults results = ::herdbench::testing::Parse(file);
  const ResultsIndex index(results);

  // Problem 2 is n/a for kinsol: left out of the profile, not a failure.
  const PerformanceProfile p = ComputeTestSetProfile(index);
  ASSERT_EQ(p.problems.size(), 2u);
  EXPECT_DOUBLE_EQ(p.ratio.at("lm/warm-start")[0], 1.0);
  EXPECT_DOUBLE_EQ(p.ratio.at("kinsol/warm-start")[0], 2.0);
  EXPECT_TRUE(std::isinf(p.ratio.at("lm/warm-start")[1]));
  EXPECT_DOUBLE_EQ(p.ratio.at("kinsol/warm-start")[1], 1.0);
  EXPECT_NEAR(p.Fraction("kinsol/warm-start", 2.0), 1.0, 1e-12);
  EXPECT_NEAR(p.Fraction("lm/warm-start", 2.0), 0.5, 1e-12);

  ReportLinks links;
  links.figures = true;
  links.figures_dir = "figures";
  const std::string text = TestSetSection(index, links);
  EXPECT_NE(text.find("## Test set"), std::string::npos);
  EXPECT_NE(text.find("herd-v1 seed=1 generator=herd-v1-generator-1"),
            std::string::npos);
  EXPECT_NE(text.find("| `kinsol` | warm-start | 2 / 2 | 1 | 100 % |"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("| `lm` | warm-start | 1 / 3 | 0 | 33 % | 1e+04 |"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("33 % · 1e+04"), std::string::npos);  // near class
  EXPECT_NE(text.find("](figures/testset-profile.png)"), std::string::npos);
  // Rankings on common denominators: kinsol cannot take problem 2 and is
  // left out of the square ranking, not scored lower.
  EXPECT_NE(text.find("#### Square problems (3)"), std::string::npos) << text;
  EXPECT_NE(text.find("Not ranked here (cannot take these problems): "
                      "`kinsol/warm-start`"),
            std::string::npos)
      << text;
  // Problems 0 and 1 (square, Inverse, near): kinsol solves both, lm one;
  // one discordant pair is no evidence, so the answer is a tie.
  const std::string answer = WhichBackend(index);
  EXPECT_NE(answer.find("| square · Inverse · near | no significant "
                        "difference between `kinsol/warm-start` and "
                        "`lm/warm-start` | 2/2 = 1.00 [0.342, 1.00] |"),
            std::string::npos)
      << answer;
  EXPECT_NE(answer.find("success p = 1 (1 vs 0 discordant)"), std::string::npos)
      << answer;
  // A file without testset/ benchmarks: no section.
  const results::BenchmarkResults none = ::herdbench::testing::Parse(
      ::herdbench::testing::ResultsFile({::herdbench::testing::Repetition(
          "scaling/lm/m:5,n:5/min_time:0.050/repeats:3/manual_time", 0, 1)}));
  EXPECT_EQ(TestSetSection(ResultsIndex(none), links), "");
}

}  // namespace
}  // namespace herdbench::report
