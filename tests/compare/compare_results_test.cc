// The regression gate on crafted results: every gate's regressions and
// improvements, the tolerances, errored benchmarks, new and removed ones,
// NaN, context mismatches, unusable input, and the Markdown report.
#include "bench/compare/compare_results.h"

#include <gtest/gtest.h>

#include <cmath>

#include "bench/compare/compare_markdown.h"
#include "tests/compare/results_json.h"
#include "tests/support/test_paths.h"

namespace herdbench::compare {
namespace {

using ::herdbench::testing::Concat;
using ::herdbench::testing::ErroredRepetition;
using ::herdbench::testing::Parse;
using ::herdbench::testing::Repetition;
using ::herdbench::testing::Repetitions;
using ::herdbench::testing::ResultsFile;

const char kClosed[] = "closed_loop/s/implicit/lm/T:10";
const char kReplay[] = "replay/s/lm";

// A closed-loop benchmark's counters as the suite writes them.
std::string ClosedLoopCounters(const std::string& k_mean = "3.25",
                               const std::string& k_max_seen = "7",
                               const std::string& final_error_max = "0.01") {
  return "\"k_mean\": " + k_mean +
         ", \"k_std\": 1.5, \"k_max_seen\": " + k_max_seen +
         ", \"success\": 1, \"failures\": 0, \"deadline_misses\": 0, "
         "\"final_error_max\": " +
         final_error_max +
         ", \"residual_evals\": 6500, \"jacobian_evals\": 6500";
}

struct Files {
  std::string baseline, current;
};

ComparisonResult Compare(const Files& f, const CompareOptions& options = {}) {
  return CompareBenchmarkResults(Parse(f.baseline, "base.json"),
                                 Parse(f.current, "cur.json"), options);
}

/// The same benchmark with different counters on each side (3 reps each).
Files OneBenchmark(const std::string& base_counters,
                   const std::string& cur_counters,
                   const std::string& name = kClosed) {
  return {ResultsFile(Repetitions(name, 3, base_counters)),
          ResultsFile(Repetitions(name, 3, cur_counters))};
}

/// Rows of a result for one metric.
std::vector<ComparisonRow> RowsFor(const ComparisonResult& r,
                                   const std::string& metric) {
  std::vector<ComparisonRow> out;
  for (const ComparisonRow& row : r.rows) {
    if (row.metric == metric) out.push_back(row);
  }
  return out;
}

/// The single row of `metric`; fails the test when there is not one.
ComparisonRow OnlyRow(const ComparisonResult& r, const std::string& metric) {
  const auto rows = RowsFor(r, metric);
  EXPECT_EQ(rows.size(), 1u) << metric;
  return rows.empty() ? ComparisonRow{} : rows.front();
}

TEST(Compare, IdenticalInputsPass) {
  const std::string text = ResultsFile(
      Concat({Repetitions(kClosed, 3, ClosedLoopCounters()),
              Repetitions(kReplay, 3,
                          "\"solver_iterations\": 4.5, \"success_rate\": "
                          "1, \"residual_evals\": 5.5")}));
  const ComparisonResult r = Compare({text, text});
  EXPECT_FALSE(r.failed());
  EXPECT_EQ(r.matched, 2);
  EXPECT_TRUE(r.added.empty());
  EXPECT_TRUE(r.removed.empty());
  EXPECT_TRUE(r.warnings.empty());
  for (const ComparisonRow& row : r.rows) {
    EXPECT_EQ(row.verdict, Verdict::kUnchanged) << row.metric;
    EXPECT_EQ(row.gate, Gate::kWallTime) << row.metric;
  }
  EXPECT_EQ(VerdictLine(r),
            "compare: PASS — 0 regressions, 0 improvements, 0 new, 0 removed, "
            "2 matched");
}

TEST(Compare, TheSuiteFixtureAgainstItselfPasses) {
  const results::BenchmarkResults f = results::LoadBenchmarkResults(
      testing::SourcePath("tests/compare/data/suite_results.json"));
  const ComparisonResult r = CompareBenchmarkResults(f, f, {});
  EXPECT_FALSE(r.failed());
  EXPECT_EQ(r.matched, 4);
  EXPECT_EQ(r.Count(Verdict::kWarning), 0);
  EXPECT_EQ(r.Count(Verdict::kNotAvailable), 0);
}

// Each higher-is-worse counter: more is a regression, less an improvement.
class HigherIsWorse : public ::testing::TestWithParam<const char*> {};

TEST_P(HigherIsWorse, MoreRegressesLessImproves) {
  const std::string metric = GetParam();
  const auto counters = [&](const char* v) {
    return "\"" + metric + "\": " + v + ", \"success\": 1";
  };
  const ComparisonResult worse =
      Compare(OneBenchmark(counters("10"), counters("11")));
  EXPECT_TRUE(worse.failed());
  const ComparisonRow row = OnlyRow(worse, metric);
  EXPECT_EQ(row.verdict, Verdict::kRegression);
  EXPECT_EQ(row.gate, Gate::kDeterministic);
  EXPECT_EQ(row.baseline, "10");
  EXPECT_EQ(row.current, "11");
  EXPECT_EQ(row.change, "+10 %");
  EXPECT_EQ(worse.Regressions(Gate::kDeterministic), 1);

  const ComparisonResult better =
      Compare(OneBenchmark(counters("10"), counters("9")));
  EXPECT_FALSE(better.failed());
  EXPECT_EQ(OnlyRow(better, metric).verdict, Verdict::kImprovement);
}

INSTANTIATE_TEST_SUITE_P(Counters, HigherIsWorse,
                         ::testing::Values("solver_iterations",
                                           "residual_evals", "jacobian_evals",
                                           "k_mean", "k_max_seen", "failures"));

class LowerIsWorse : public ::testing::TestWithParam<const char*> {};

TEST_P(LowerIsWorse, LessRegressesMoreImproves) {
  const std::string metric = GetParam();
  const auto counters = [&](const char* v) {
    return "\"" + metric + "\": " + v;
  };
  const ComparisonResult worse =
      Compare(OneBenchmark(counters("1"), counters("0.5")));
  EXPECT_TRUE(worse.failed());
  EXPECT_EQ(OnlyRow(worse, metric).verdict, Verdict::kRegression);
  const ComparisonResult better =
      Compare(OneBenchmark(counters("0.5"), counters("1")));
  EXPECT_FALSE(better.failed());
  EXPECT_EQ(OnlyRow(better, metric).verdict, Verdict::kImprovement);
}

INSTANTIATE_TEST_SUITE_P(Counters, LowerIsWorse,
                         ::testing::Values("success", "success_rate"));

TEST(Compare, ResultsATimeLimitDecidedWarnInsteadOfFailing) {
  // testset/: the success rate moved because a 1 s limit stopped a solve.
  const std::string name = "testset/ipopt/warm-start";
  const ComparisonResult r = Compare(
      OneBenchmark("\"success_rate\": 0.6, \"time_limited\": 0",
                   "\"success_rate\": 0.55, \"time_limited\": 3", name));
  EXPECT_FALSE(r.failed());
  const ComparisonRow row = OnlyRow(r, "success_rate");
  EXPECT_EQ(row.verdict, Verdict::kWarning);
  EXPECT_NE(row.note.find("time limit"), std::string::npos) << row.note;
  // Without a time-limited solve on either side it is a regression.
  EXPECT_TRUE(
      Compare(OneBenchmark("\"success_rate\": 0.6, \"time_limited\": 0",
                           "\"success_rate\": 0.55, \"time_limited\": 0", name))
          .failed());
}

TEST(Compare, SuccessLostIsARegression) {
  const ComparisonResult r =
      Compare(OneBenchmark(ClosedLoopCounters(),
                           "\"k_mean\": 3.25, \"k_std\": 1.5, \"k_max_seen\": "
                           "7, \"success\": 0, \"failures\": 0, "
                           "\"deadline_misses\": 0, \"final_error_max\": "
                           "0.01, \"residual_evals\": 6500, "
                           "\"jacobian_evals\": 6500"));
  EXPECT_TRUE(r.failed());
  EXPECT_EQ(OnlyRow(r, "success").verdict, Verdict::kRegression);
  EXPECT_EQ(r.Count(Verdict::kRegression), 1);
}

TEST(Compare, FinalErrorUsesTheAbsoluteTolerance) {
  const auto with = [](const char* e) {
    return ClosedLoopCounters("3.25", "7", e);
  };
  // Within 1e-6 m either way: unchanged.
  EXPECT_TRUE(RowsFor(Compare(OneBenchmark(with("0.01"), with("0.0100009"))),
                      "final_error_max")
                  .empty());
  EXPECT_TRUE(RowsFor(Compare(OneBenchmark(with("0.01"), with("0.0099991"))),
                      "final_error_max")
                  .empty());
  const ComparisonResult worse =
      Compare(OneBenchmark(with("0.01"), with("0.0100011")));
  EXPECT_EQ(OnlyRow(worse, "final_error_max").verdict, Verdict::kRegression);
  EXPECT_TRUE(worse.failed());
  const ComparisonResult better =
      Compare(OneBenchmark(with("0.01"), with("0.0099989")));
  EXPECT_EQ(OnlyRow(better, "final_error_max").verdict, Verdict::kImprovement);
  // A wider tolerance absorbs it.
  CompareOptions wide;
  wide.final_error_tolerance = 1e-3;
  EXPECT_FALSE(
      Compare(OneBenchmark(with("0.01"), with("0.0105")), wide).failed());
}

TEST(Compare, MeansAllowARelativeSlackCountsDoNot) {
  // k_mean is a mean: 1e-12 relative is equal.
  EXPECT_FALSE(Compare(OneBenchmark(ClosedLoopCounters("3.25"),
                                    ClosedLoopCounters("3.2500000000001")))
                   .failed());
  // 1e-8 relative is not.
  EXPECT_TRUE(Compare(OneBenchmark(ClosedLoopCounters("3.25"),
                                   ClosedLoopCounters("3.2500000325")))
                  .failed());
  // k_max_seen is a count: exact.
  EXPECT_TRUE(Compare(OneBenchmark(ClosedLoopCounters("3.25", "7"),
                                   ClosedLoopCounters("3.25", "7.0000000001")))
                  .failed());
}

TEST(Compare, UsesTheFirstSuccessfulRepetitionAndWarnsOnDisagreement) {
  const Files f = {
      ResultsFile({ErroredRepetition(kClosed, 0, "flaky"),
                   Repetition(kClosed, 1, 10, "\"k_max_seen\": 7"),
                   Repetition(kClosed, 2, 10, "\"k_max_seen\": 8")}),
      ResultsFile(Repetitions(kClosed, 3, "\"k_max_seen\": 7"))};
  const ComparisonResult r = Compare(f);
  EXPECT_FALSE(r.failed());  // 7 (first successful) vs 7
  const ComparisonRow warning = OnlyRow(r, "k_max_seen");
  EXPECT_EQ(warning.verdict, Verdict::kWarning);
  EXPECT_NE(warning.note.find("baseline repetitions disagree (7, 8)"),
            std::string::npos)
      << warning.note;
  // The errored repetition is a warning of its own.
  const ComparisonRow status = OnlyRow(r, "status");
  EXPECT_EQ(status.verdict, Verdict::kWarning);
  EXPECT_NE(status.note.find("1 of 3 baseline repetitions errored"),
            std::string::npos);
  EXPECT_EQ(status.baseline, "error: flaky");
}

TEST(Compare, ARegressedCurrentRepetitionIsARegression) {
  // Current repetitions (or pooled entries of one name without a
  // repetition_index) that disagree: the worst one is gated, so a
  // regressed copy cannot pass behind a good first one.
  const Files f = {
      ResultsFile(Repetitions(kClosed, 3, "\"k_max_seen\": 7")),
      ResultsFile({Repetition(kClosed, 0, 10, "\"k_max_seen\": 7"),
                   Repetition(kClosed, 1, 10, "\"k_max_seen\": 9"),
                   Repetition(kClosed, 2, 10, "\"k_max_seen\": 7")})};
  const ComparisonResult r = Compare(f);
  EXPECT_TRUE(r.failed());
  bool regression = false;
  for (const ComparisonRow& row : RowsFor(r, "k_max_seen")) {
    regression |=
        row.verdict == Verdict::kRegression && row.current_value == 9.0;
  }
  EXPECT_TRUE(regression);
}

TEST(Compare, CounterMissingInCurrentFailsUnlessAllowedNewCounterIsIgnored) {
  const Files f =
      OneBenchmark("\"k_mean\": 3, \"success\": 1", "\"k_mean\": 3");
  const ComparisonResult missing = Compare(f);
  EXPECT_TRUE(missing.failed());
  EXPECT_EQ(OnlyRow(missing, "success").verdict, Verdict::kRegression);
  EXPECT_EQ(OnlyRow(missing, "success").gate, Gate::kMissing);
  CompareOptions allow;
  allow.allow_missing = true;
  const ComparisonResult allowed = Compare(f, allow);
  EXPECT_FALSE(allowed.failed());
  const ComparisonRow row = OnlyRow(allowed, "success");
  EXPECT_EQ(row.verdict, Verdict::kWarning);
  EXPECT_EQ(row.note, "counter missing in current (accepted: --allow-missing)");
  const ComparisonResult added =
      Compare(OneBenchmark("\"k_mean\": 3", "\"k_mean\": 3, \"success\": 1"));
  EXPECT_TRUE(RowsFor(added, "success").empty());
}

TEST(Compare, UngatedCountersAreIgnored) {
  const ComparisonResult r = Compare(
      OneBenchmark("\"tau_mean\": 1e-5, \"k_std\": 1, \"eta_mean\": 1e-9",
                   "\"tau_mean\": 9e-5, \"k_std\": 3, \"eta_mean\": 1e-3"));
  EXPECT_FALSE(r.failed());
  EXPECT_EQ(r.Count(Verdict::kImprovement), 0);
}

TEST(Compare, InstructionsThreshold) {
  const auto instr = [](const char* v) {
    return std::string("\"instructions\": ") + v;
  };
  const auto verdict = [&](const char* cur, CompareOptions o = {}) {
    const ComparisonResult r = Compare(
        OneBenchmark(instr("1000000"), instr(cur), "instructions/lm"), o);
    const auto rows = RowsFor(r, "instructions");
    return rows.empty() ? Verdict::kUnchanged : rows.front().verdict;
  };
  EXPECT_EQ(verdict("1019000"), Verdict::kUnchanged);   // +1.9 %
  EXPECT_EQ(verdict("981000"), Verdict::kUnchanged);    // -1.9 %
  EXPECT_EQ(verdict("1021000"), Verdict::kRegression);  // +2.1 %
  EXPECT_EQ(verdict("979000"), Verdict::kImprovement);  // -2.1 %
  CompareOptions loose;
  loose.threshold_instructions = 0.05;
  EXPECT_EQ(verdict("1040000", loose), Verdict::kUnchanged);
  EXPECT_EQ(verdict("1060000", loose), Verdict::kRegression);

  const ComparisonResult r = Compare(
      OneBenchmark(instr("1000000"), instr("1030000"), "instructions/lm"));
  EXPECT_TRUE(r.failed());
  EXPECT_EQ(r.Regressions(Gate::kInstructions), 1);
  const ComparisonRow row = OnlyRow(r, "instructions");
  EXPECT_EQ(row.change, "+3 %");
  EXPECT_EQ(row.baseline, "1000000");
  // Instruction entries get no wall-time row (their times are callgrind's).
  EXPECT_TRUE(RowsFor(r, "real_time").empty());
  EXPECT_EQ(VerdictLine(r),
            "compare: FAIL — 1 regression (instructions 1), 0 improvements, "
            "0 new, 0 removed, 1 matched");
}

TEST(Compare, OkToErroredIsARegression) {
  const Files f = {
      ResultsFile(Repetitions(kClosed, 3, ClosedLoopCounters())),
      ResultsFile({ErroredRepetition(kClosed, 0, "ipopt: failed"),
                   ErroredRepetition(kClosed, 1, "ipopt: failed")})};
  const ComparisonResult r = Compare(f);
  EXPECT_TRUE(r.failed());
  const ComparisonRow row = OnlyRow(r, "status");
  EXPECT_EQ(row.verdict, Verdict::kRegression);
  EXPECT_EQ(row.gate, Gate::kErrored);
  EXPECT_EQ(row.baseline, "ok");
  EXPECT_EQ(row.current, "error: ipopt: failed");
  EXPECT_EQ(r.rows.size(), 1u);  // nothing else to compare
  EXPECT_EQ(VerdictLine(r),
            "compare: FAIL — 1 regression (errored 1), 0 improvements, 0 new, "
            "0 removed, 1 matched");
}

TEST(Compare, ErroredToOkIsNewDataAndErroredTwiceIsUnchanged) {
  const std::string errored =
      ResultsFile({ErroredRepetition(kClosed, 0, "not built in")});
  const std::string ok =
      ResultsFile(Repetitions(kClosed, 3, ClosedLoopCounters()));
  const ComparisonResult recovered = Compare({errored, ok});
  EXPECT_FALSE(recovered.failed());
  EXPECT_EQ(OnlyRow(recovered, "status").verdict, Verdict::kNewData);
  EXPECT_EQ(VerdictLine(recovered),
            "compare: PASS — 0 regressions, 0 improvements, 0 new, 0 removed, "
            "1 matched; 1 newly working");
  const ComparisonResult both = Compare({errored, errored});
  EXPECT_FALSE(both.failed());
  EXPECT_EQ(OnlyRow(both, "status").verdict, Verdict::kUnchanged);
}

TEST(Compare, NewAndRemovedBenchmarksAreListed) {
  const Files f = {
      ResultsFile(Concat(
          {Repetitions(kClosed, 3, ClosedLoopCounters()),
           Repetitions("replay/s/gone", 3, "\"solver_iterations\": 3")})),
      ResultsFile(
          Concat({Repetitions("replay/s/fresh", 3, "\"solver_iterations\": 9"),
                  Repetitions(kClosed, 3, ClosedLoopCounters())}))};
  // One of two baseline benchmarks removed is more than the 5 % share:
  // accepted only with allow_missing.
  EXPECT_TRUE(Compare(f).failed());
  CompareOptions allow;
  allow.allow_missing = true;
  const ComparisonResult r = Compare(f, allow);
  EXPECT_FALSE(r.failed());
  EXPECT_EQ(r.added, std::vector<std::string>{"replay/s/fresh"});
  EXPECT_EQ(r.removed, std::vector<std::string>{"replay/s/gone"});
  EXPECT_EQ(r.matched, 1);
  const std::string md = RenderComparisonMarkdown(r, {});
  EXPECT_NE(md.find("New benchmarks (current only, not gated):\n\n- "
                    "`replay/s/fresh`"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("Removed benchmarks (baseline only):\n\n- "
                    "`replay/s/gone`"),
            std::string::npos);
  EXPECT_NE(md.find("1 new, 1 removed, 1 matched"), std::string::npos);
}

TEST(Compare, BareNaNIsMissingDataNoVerdictWhenAllowed) {
  // As 1.7.1 writes a NaN counter: a bare token.
  const Files f = OneBenchmark(
      "\"k_mean\": 3, \"success\": 1, \"final_error_max\": 0.01",
      "\"k_mean\": NaN, \"success\": NaN, \"final_error_max\": Infinity");
  const ComparisonResult strict = Compare(f);
  EXPECT_EQ(strict.Regressions(Gate::kMissing), 2);  // k_mean, success
  CompareOptions allow;
  allow.allow_missing = true;
  const ComparisonResult r = Compare(f, allow);
  EXPECT_TRUE(r.failed());  // Infinity is a number: final error got worse
  EXPECT_EQ(OnlyRow(r, "k_mean").verdict, Verdict::kNotAvailable);
  EXPECT_EQ(OnlyRow(r, "success").verdict, Verdict::kNotAvailable);
  EXPECT_EQ(OnlyRow(r, "k_mean").current, "NaN");
  EXPECT_EQ(OnlyRow(r, "k_mean").change, "n/a");
  EXPECT_EQ(OnlyRow(r, "final_error_max").verdict, Verdict::kRegression);
  EXPECT_EQ(r.Count(Verdict::kRegression), 1);
  EXPECT_NE(VerdictLine(r).find("; 2 n/a"), std::string::npos)
      << VerdictLine(r);

  const ComparisonResult nan_base =
      Compare(OneBenchmark("\"solver_iterations\": NaN, \"instructions\": NaN",
                           "\"solver_iterations\": 4, "
                           "\"instructions\": 5"));
  EXPECT_FALSE(nan_base.failed());
  EXPECT_EQ(OnlyRow(nan_base, "solver_iterations").verdict,
            Verdict::kNotAvailable);
  EXPECT_EQ(OnlyRow(nan_base, "instructions").verdict, Verdict::kNotAvailable);

  const ComparisonResult both =
      Compare(OneBenchmark("\"success_rate\": NaN", "\"success_rate\": null"));
  EXPECT_FALSE(both.failed());
  EXPECT_EQ(OnlyRow(both, "success_rate").verdict, Verdict::kUnchanged);
}

TEST(Compare, NaNTimesAreLeftOutOfTheTest) {
  const std::string nan_entry =
      "{\"name\": \"b\", \"run_type\": \"iteration\", \"real_time\": NaN, "
      "\"time_unit\": \"ms\"}";
  const Files f = {ResultsFile({nan_entry, nan_entry, nan_entry}),
                   ResultsFile(Repetitions("b", 3, ""))};
  const ComparisonResult r = Compare(f);
  EXPECT_FALSE(r.failed());
  const ComparisonRow row = OnlyRow(r, "real_time");
  EXPECT_FALSE(row.test.possible);
  EXPECT_EQ(row.test.n_a, 0);
  EXPECT_EQ(row.change, "n/a");
  EXPECT_NE(row.note.find("not possible with 0 vs 3"), std::string::npos)
      << row.note;
}

TEST(Compare, DeadlineMissesAreReportedNeverGated) {
  const ComparisonResult r =
      Compare(OneBenchmark("\"deadline_misses\": 0, \"success\": 1",
                           "\"deadline_misses\": 12, \"success\": 1"));
  EXPECT_FALSE(r.failed());
  const ComparisonRow row = OnlyRow(r, "deadline_misses");
  EXPECT_EQ(row.verdict, Verdict::kReported);
  EXPECT_EQ(row.change, "+12");
}

TEST(Compare, WallTimeIsReportedWithTheUTestNeverAsARegression) {
  // 5 vs 5, every current repetition twice as slow.
  const Files f = {ResultsFile(Repetitions(kReplay, 5, "", 10, 0.1)),
                   ResultsFile(Repetitions(kReplay, 5, "", 20, 0.1))};
  const ComparisonResult r = Compare(f);
  EXPECT_FALSE(r.failed());
  const ComparisonRow row = OnlyRow(r, "real_time");
  EXPECT_EQ(row.gate, Gate::kWallTime);
  EXPECT_EQ(row.verdict, Verdict::kReported);
  EXPECT_NEAR(row.test.p_value, 0.0079365, 1e-6);
  EXPECT_EQ(row.test.cliffs_delta, 1.0);
  EXPECT_NEAR(row.baseline_value, 0.0102, 1e-12);  // median, seconds
  EXPECT_NEAR(row.current_value, 0.0202, 1e-12);
  EXPECT_EQ(row.baseline, "10.2 ms (median)");
  EXPECT_NE(row.note.find("slower, p = 0.0079 (exact), Cliff's delta +1.00"),
            std::string::npos)
      << row.note;
  EXPECT_EQ(r.underpowered, 0);
  // A stricter alpha: not significant, so not in the table.
  CompareOptions strict;
  strict.alpha = 0.005;
  const ComparisonResult s = Compare(f, strict);
  EXPECT_EQ(OnlyRow(s, "real_time").verdict, Verdict::kUnchanged);
  EXPECT_EQ(s.underpowered, 1);  // 5 vs 5 cannot reach p < 0.005
}

TEST(Compare, WallTimeNeedsTwoRepetitionsPerSide) {
  const Files f = {ResultsFile(Repetitions(kReplay, 1, "")),
                   ResultsFile(Repetitions(kReplay, 3, "", 50))};
  const ComparisonResult r = Compare(f);
  const ComparisonRow row = OnlyRow(r, "real_time");
  EXPECT_EQ(row.verdict, Verdict::kUnchanged);
  EXPECT_NE(row.note.find("U test not possible with 1 vs 3 repetitions"),
            std::string::npos);
  EXPECT_EQ(r.underpowered, 1);
  const std::string md = RenderComparisonMarkdown(r, {});
  EXPECT_NE(md.find("1 benchmark has too few repetitions for p < 0.05 to be "
                    "reachable (at least 4 per side are needed)"),
            std::string::npos)
      << md;
}

TEST(Compare, ContextMismatchWarnsButStillCompares) {
  const std::string quick =
      "\"suite_mode\": \"quick\", \"iteration_cap\": \"1000\"";
  const std::string full =
      "\"suite_mode\": \"full\", \"iteration_cap\": \"500\"";
  const Files f = {
      ResultsFile(Repetitions(kClosed, 3, ClosedLoopCounters("3")), quick),
      ResultsFile(Repetitions(kClosed, 3, ClosedLoopCounters("4")), full)};
  const ComparisonResult r = Compare(f);
  ASSERT_EQ(r.warnings.size(), 2u);
  EXPECT_EQ(r.warnings[0],
            "context \"suite_mode\" differs (baseline \"quick\", current "
            "\"full\"): the numbers are not comparable");
  EXPECT_NE(r.warnings[1].find("\"iteration_cap\""), std::string::npos);
  EXPECT_TRUE(r.failed());  // still compared
  const std::string md = RenderComparisonMarkdown(r, {});
  EXPECT_NE(md.find("**Warning:** context \"suite_mode\" differs"),
            std::string::npos);
  // Absent on one side counts as different.
  const ComparisonResult absent = Compare(
      {ResultsFile(Repetitions(kClosed, 3, ""), "\"suite_mode\": \"quick\""),
       ResultsFile(Repetitions(kClosed, 3, ""), "")});
  ASSERT_EQ(absent.warnings.size(), 1u);
  EXPECT_NE(absent.warnings[0].find("current (absent)"), std::string::npos);
}

TEST(Compare, SharedBaseNameWarns) {
  const std::string text = ResultsFile(
      {Repetition("f/x/threads:1", 0, 1), Repetition("f/x/threads:2", 0, 1)});
  const ComparisonResult r = Compare({text, text});
  const auto rows = RowsFor(r, "name");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].verdict, Verdict::kWarning);
  EXPECT_NE(rows[0].note.find("f/x/threads:1, f/x/threads:2"),
            std::string::npos);
}

/// Expects CompareBenchmarkResults to throw a ResultsError about `file`.
void ExpectUnusable(const Files& f, const std::string& file,
                    const std::string& needle) {
  try {
    Compare(f);
    ADD_FAILURE() << "no error";
  } catch (const results::ResultsError& e) {
    EXPECT_EQ(e.file(), file);
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos)
        << e.what();
  }
}

TEST(Compare, NothingMatchedIsUnusable) {
  ExpectUnusable({ResultsFile(Repetitions("a", 2, "")),
                  ResultsFile(Repetitions("b", 2, ""))},
                 "cur.json", "no benchmark in common with base.json");
}

TEST(Compare, EmptyOrAggregateOnlyFilesAreUnusable) {
  ExpectUnusable({ResultsFile({}), ResultsFile(Repetitions("a", 2, ""))},
                 "base.json", "empty");
  const std::string aggregates =
      "{\"benchmarks\": [{\"name\": \"a_mean\", \"run_name\": \"a\", "
      "\"run_type\": \"aggregate\", \"aggregate_name\": \"mean\"}]}";
  ExpectUnusable({ResultsFile(Repetitions("a", 2, "")), aggregates}, "cur.json",
                 "only aggregates");
}

TEST(Compare, AggregatesInTheFilesAreNotRead) {
  // A doctored mean must not matter: the gate reads the repetitions.
  const std::string mean =
      "{\"name\": \"" + std::string(kClosed) + "_mean\", \"run_name\": \"" +
      kClosed +
      "\", \"run_type\": \"aggregate\", \"aggregate_name\": "
      "\"mean\", \"k_mean\": 99}";
  const Files f = {
      ResultsFile(Repetitions(kClosed, 3, "\"k_mean\": 3")),
      ResultsFile(Concat({Repetitions(kClosed, 3, "\"k_mean\": 3"), {mean}}))};
  EXPECT_FALSE(Compare(f).failed());
}

TEST(CompareMarkdown, TableAndVerdictLine) {
  const Files f = {
      ResultsFile(
          Concat({Repetitions(kClosed, 5, ClosedLoopCounters("3")),
                  Repetitions("instructions/lm", 1, "\"instructions\": 1000"),
                  Repetitions(kReplay, 5, "\"solver_iterations\": 4", 10)})),
      ResultsFile(
          Concat({Repetitions(kClosed, 5, ClosedLoopCounters("2")),
                  Repetitions("instructions/lm", 1, "\"instructions\": 1100"),
                  Repetitions(kReplay, 5, "\"solver_iterations\": 5", 10)}))};
  const ComparisonResult r = Compare(f);
  const std::string md = RenderComparisonMarkdown(r, {});
  EXPECT_EQ(md.rfind("## herdbench compare\n", 0), 0u);
  EXPECT_NE(md.find("- baseline: `base.json` (suite_mode quick, iteration_cap "
                    "1000)"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| benchmark | metric | baseline | current | change | "
                    "verdict |\n|---|---|---|---|---|---|\n"),
            std::string::npos);
  // Regressions first, then improvements.
  const auto instructions = md.find(
      "| instructions/lm | instructions | 1000 | "
      "1100 | +10 % | **regression**: threshold "
      "2 % |");
  const auto iterations = md.find(
      "| replay/s/lm | solver_iterations | 4 | 5 | +25 % "
      "| **regression**: higher is worse |");
  const auto k_mean = md.find("| " + std::string(kClosed) +
                              " | k_mean | 3 | 2 | -33.3 % | improvement: "
                              "higher is worse |");
  EXPECT_NE(instructions, std::string::npos) << md;
  EXPECT_NE(iterations, std::string::npos) << md;
  EXPECT_NE(k_mean, std::string::npos) << md;
  EXPECT_LT(iterations, k_mean);
  // No wall-time row without a significant change (identical times)...
  EXPECT_EQ(md.find("| real_time |"), std::string::npos);
  // ...and every one with --all.
  CompareOptions all;
  all.all = true;
  const std::string md_all = RenderComparisonMarkdown(Compare(f, all), all);
  EXPECT_NE(md_all.find("| replay/s/lm | real_time | 10.2 ms (median) | "
                        "10.2 ms (median) | 0 | unchanged: no significant "
                        "change, p = 1 (normal approx.)"),
            std::string::npos)
      << md_all;
  const std::string line =
      "compare: FAIL — 2 regressions (deterministic 1, instructions 1), "
      "1 improvement, 0 new, 0 removed, 3 matched";
  EXPECT_EQ(VerdictLine(r), line);
  EXPECT_EQ(md.substr(md.size() - line.size() - 1), line + "\n");
}

TEST(CompareMarkdown, NoRowsSaysSo) {
  const std::string text = ResultsFile(Repetitions(kClosed, 3, ""));
  const std::string md = RenderComparisonMarkdown(Compare({text, text}), {});
  EXPECT_EQ(md.find("| benchmark |"), std::string::npos);
  EXPECT_NE(md.find("No regression, improvement or warning"),
            std::string::npos);
}

TEST(CompareMarkdown, EscapesPipesInCells) {
  const Files f = {ResultsFile(Repetitions("a|b", 3, "\"k_mean\": 1")),
                   ResultsFile(Repetitions("a|b", 3, "\"k_mean\": 2"))};
  const std::string md = RenderComparisonMarkdown(Compare(f), {});
  EXPECT_NE(md.find("| a\\|b | k_mean |"), std::string::npos) << md;
}

}  // namespace
}  // namespace herdbench::compare
