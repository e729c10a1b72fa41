// The report's "Test set" section and its performance profile on a small
// hand-written results file: counters in the tables, per-problem results
// read back from the labels, n/a kept apart from failures.
#include "bench/report/testset_report.h"

#include <gtest/gtest.h>

#include <cmath>

#include "bench/report/report_format.h"
#include "bench/report/report_sections.h"
#include "bench/testset/quality_stats.h"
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

TEST(TestSetReport, QualityTablesFromTheLabelsAndTheReplayCounters) {
  const testset::TestSet& set = testset::DefaultTestSet();
  using testset::ProblemResult;
  auto with = [](ProblemResult r, double h, double g, double d) {
    r.residual_norm = h;
    r.stationarity = g;
    r.step_from_start = d;
    return r;
  };
  // Problem 0 has a root (both converge); problem 1 none: lm's 0.2 is the
  // best least-squares point, kinsol's 0.5 is not within 1.1x of it.
  const std::string lm = testset::FormatResultsLabel(
      set, "lm 1",
      {with({0, true, true, 1e-5, 3}, 1e-7, 1e-8, 0.5),
       with({1, true, false, 1, 1000}, 0.2, 1e-9, 3.0)});
  const std::string kinsol = testset::FormatResultsLabel(
      set, "KINSOL 6",
      {with({0, true, true, 2e-5, 3}, 4e-4, 1e-4, 0.5),
       with({1, true, false, 1, 40}, 0.5, 0.25, 1.0)});
  auto replay = [](const std::string& solver, const std::string& label,
                   double sgm) {
    std::string e = ::herdbench::testing::Repetition(
        "replay/table1-inverse/" + solver +
            "/warm-start/mid/min_time:0.200/repeats:1/manual_time",
        0, 10,
        "\"success_rate\": 0.5, \"solves\": 6, \"tau_sgm\": 1e-05, "
        "\"quality_solves\": 2, \"quality_unsolved\": 1, "
        "\"residual_sgm\": " +
            std::to_string(sgm) +
            ", \"median_residual_unsolved\": 0.3, "
            "\"median_stationarity_unsolved\": 0.01, "
            "\"median_step_from_start\": 0.02");
    e.pop_back();
    return e + ", \"label\": \"" + label + "\"}";
  };
  const std::string file = ::herdbench::testing::ResultsFile(
      {Entry("lm", lm, "\"solved\": 1, \"applicable\": 2"),
       Entry("kinsol", kinsol, "\"solved\": 1, \"applicable\": 2"),
       replay("lm", "lm 1 | unconverged 1:0.3", 0.004),
       replay("kinsol", "KINSOL 6 | unconverged 1:0.31", 0.005)},
      "\"suite_mode\": \"full\", \"solvers\": \"lm,kinsol\", "
      "\"testset\": \"herd-v1 seed=1 generator=herd-v1-generator-1\"");
  const results::BenchmarkResults results = ::herdbench::testing::Parse(file);
  const ResultsIndex index(results);
  const std::string text = TestSetQuality(index);
  EXPECT_NE(text.find("### Quality where no root is reached"),
            std::string::npos)
      << text;
  // lm: 1 unsolved; SGM of (1e-7, 0.2) with shift 1e-6; within best on both.
  const double s = testset::kResidualShift;
  const std::string lm_sgm = Num(std::sqrt((1e-7 + s) * (0.2 + s)) - s);
  EXPECT_NE(text.find("| `lm` | warm-start | 1 | " + lm_sgm + " | " +
                      Num(0.2) + " | " + Num(1e-9) + " | " + Num(1.75) +
                      " | 2/2 = " + Num(1) + " |"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("| `kinsol` | warm-start | 1 |"), std::string::npos);
  EXPECT_NE(text.find("| 1/2 = " + Num(0.5) + " |"), std::string::npos)
      << text;
  // The replay: counters as written; both within 1.1x on each sample
  // (0.31 <= 1.1 x 0.3).
  const std::string replay_text =
      ReplayQuality(index, bench_names::kAccuracyLevels[1], "table1-inverse");
  EXPECT_NE(replay_text.find("| `lm` | warm-start | 1 | " + Num(0.004) +
                             " | " + Num(0.3) + " | " + Num(0.01) + " | " +
                             Num(0.02) + " | 2/2 = " + Num(1) + " |"),
            std::string::npos)
      << replay_text;
  EXPECT_NE(replay_text.find("| `kinsol` | warm-start | 1 | " + Num(0.005)),
            std::string::npos);
  // The replay section names the level.
  EXPECT_NE(Replay(index).find("### Accuracy level `mid`"), std::string::npos);
}

}  // namespace
}  // namespace herdbench::report
