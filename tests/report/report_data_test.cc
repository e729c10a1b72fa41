// What the report reads out of a results file (bench/report/report_data.h):
// repetitions folded into one summary, the Dolan-More profile over the
// Table II problems and the scaling sizes, on small hand-written Google
// Benchmark 1.7.1 files.
#include "bench/report/report_data.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "tests/compare/results_json.h"

namespace herdbench::report {
namespace {

using ::herdbench::testing::Concat;
using ::herdbench::testing::ErroredRepetition;
using ::herdbench::testing::Parse;
using ::herdbench::testing::Repetition;
using ::herdbench::testing::Repetitions;
using ::herdbench::testing::ResultsFile;

constexpr double kInf = std::numeric_limits<double>::infinity();

/// A parsed results file and its index (which points into the file).
struct Indexed {
  explicit Indexed(const std::string& text)
      : results(Parse(text)), index(results) {}
  results::BenchmarkResults results;
  ResultsIndex index;
};

// Run names as the suite writes them, with Google Benchmark's suffixes.
const char kReplayLm[] =
    "replay/table1-inverse/lm/min_time:0.200/repeats:3/manual_time";
const char kReplayKinsol[] =
    "replay/table1-inverse/kinsol/min_time:0.200/repeats:3/manual_time";
const char kReplayKinsolExp[] =
    "replay/table1-exponential/kinsol/min_time:0.200/repeats:3/manual_time";

/// An aggregate entry as 1.7.1 writes them after the repetitions.
std::string Aggregate(const std::string& run_name, const std::string& which,
                      const std::string& counters) {
  return "{\"name\": \"" + run_name + "_" + which + "\", \"run_name\": \"" +
         run_name +
         "\", \"run_type\": \"aggregate\", \"repetitions\": 3, \"threads\": 1, "
         "\"aggregate_name\": \"" +
         which +
         "\", \"aggregate_unit\": \"time\", \"iterations\": 3, "
         "\"real_time\": 999, \"cpu_time\": 999, \"time_unit\": \"ms\", " +
         counters + "}";
}

std::string FoldingFile(bool with_solvers_context) {
  return ResultsFile(
      {
          Repetition(kReplayLm, 0, 10,
                     "\"label\": \"built-in\", \"tau_median\": 3e-06, "
                     "\"success_rate\": NaN"),
          Repetition(kReplayLm, 1, 30,
                     "\"label\": \"other\", \"tau_median\": 1e-06, "
                     "\"success_rate\": 1"),
          Repetition(kReplayLm, 2, 20,
                     "\"tau_median\": 2e-06, \"success_rate\": 0.5"),
          Aggregate(kReplayLm, "mean", "\"tau_median\": 999"),
          Aggregate(kReplayLm, "median", "\"tau_median\": 999"),
          ErroredRepetition(kReplayKinsol, 0, "kinsol: first"),
          Repetition(kReplayKinsol, 1, 12, "\"tau_median\": 5e-06"),
          ErroredRepetition(kReplayKinsol, 2, "kinsol: second"),
          ErroredRepetition(kReplayKinsolExp, 0, "kinsol: not built in"),
          ErroredRepetition(kReplayKinsolExp, 1, "kinsol: again"),
          ErroredRepetition(kReplayKinsolExp, 2, "kinsol: again"),
      },
      with_solvers_context
          ? "\"suite_mode\": \"quick\", \"solvers\": \"lm,kinsol,ipopt\""
          : "\"suite_mode\": \"quick\"");
}

TEST(ResultsIndex, FoldsRepetitionsIntoMedians) {
  const Indexed f(FoldingFile(true));
  const BenchmarkSummary& s = f.index.Get("replay/table1-inverse/lm");
  EXPECT_EQ(s.name, "replay/table1-inverse/lm");
  EXPECT_TRUE(s.present);
  EXPECT_TRUE(s.ok);
  EXPECT_TRUE(s.error.empty()) << s.error;
  EXPECT_EQ(s.repetitions, 3);
  // Median of 10, 30, 20 ms; the aggregates (999 ms) are not repetitions.
  EXPECT_DOUBLE_EQ(s.real_time_s, 0.020);
  EXPECT_DOUBLE_EQ(s.real_time_min_s, 0.010);
  EXPECT_DOUBLE_EQ(s.real_time_max_s, 0.030);
  EXPECT_DOUBLE_EQ(s.Get("tau_median"), 2e-6);
  // A bare NaN in one repetition: the median of the other two.
  EXPECT_DOUBLE_EQ(s.Get("success_rate"), 0.75);
  EXPECT_EQ(s.label, "built-in");  // the first successful repetition's
  EXPECT_TRUE(std::isnan(s.Get("no_such_counter")));
}

TEST(ResultsIndex, SkipsErroredRepetitions) {
  const Indexed f(FoldingFile(true));
  const BenchmarkSummary& s = f.index.Get("replay/table1-inverse/kinsol");
  EXPECT_TRUE(s.present);
  EXPECT_TRUE(s.ok);
  EXPECT_TRUE(s.error.empty()) << s.error;
  EXPECT_EQ(s.repetitions, 1);
  EXPECT_DOUBLE_EQ(s.real_time_s, 0.012);
  EXPECT_DOUBLE_EQ(s.Get("tau_median"), 5e-6);
}

TEST(ResultsIndex, AllRepetitionsErroredIsNotOk) {
  const Indexed f(FoldingFile(true));
  const BenchmarkSummary& s = f.index.Get("replay/table1-exponential/kinsol");
  EXPECT_TRUE(s.present);
  EXPECT_FALSE(s.ok);
  EXPECT_EQ(s.error, "kinsol: not built in");  // the first message
  EXPECT_EQ(s.repetitions, 0);
  EXPECT_TRUE(std::isnan(s.real_time_s));
  EXPECT_TRUE(s.counters.empty());
}

TEST(ResultsIndex, MissingNamesAreNotPresent) {
  const Indexed f(FoldingFile(true));
  for (const char* name :
       {"replay/table1-inverse/ipopt",
        "replay/table1-inverse/lm/min_time:0.200", "", "replay/"}) {
    const BenchmarkSummary& s = f.index.Get(name);
    EXPECT_FALSE(s.present) << name;
    EXPECT_FALSE(s.ok) << name;
    EXPECT_FALSE(s.error.empty()) << name;
    EXPECT_TRUE(std::isnan(s.Get("tau_median"))) << name;
  }
}

TEST(ResultsIndex, SolversComeFromTheContext) {
  const Indexed f(FoldingFile(true));
  EXPECT_EQ(f.index.solvers(),
            (std::vector<std::string>{"lm", "kinsol", "ipopt"}));
}

TEST(ResultsIndex, SolversFallBackToReplayNames) {
  const Indexed f(FoldingFile(false));
  EXPECT_EQ(f.index.solvers(), (std::vector<std::string>{"lm", "kinsol"}));
}

TEST(ResultsIndex, WithPrefixKeepsFileOrder) {
  const Indexed f(FoldingFile(true));
  EXPECT_EQ(f.index.WithPrefix("replay/table1-inverse/"),
            (std::vector<std::string>{"replay/table1-inverse/lm",
                                      "replay/table1-inverse/kinsol"}));
  EXPECT_EQ(f.index.WithPrefix("replay/").size(), 3u);
  EXPECT_TRUE(f.index.WithPrefix("scaling/").empty());
}

// ---- Performance profile ---------------------------------------------------

std::string TableII(const std::string& stem, const std::string& solver,
                    int T_ms) {
  return TableIIName(stem, solver, "warm-start", T_ms) +
         "/iterations:1/repeats:3";
}

/// Counters of a successful run with mean solve time `tau` (JSON text).
std::string Solved(const std::string& tau) {
  return "\"tau_mean\": " + tau + ", \"success\": 1";
}

/// Two backends on the six Table II problems:
///                      alpha              beta
///   inverse T=10       1 us               2 us
///   inverse T=100      3 us               1.5 us
///   inverse T=500      0.1 us, failed     4 us
///   exponential T=10   5 us               every repetition errored
///   exponential T=100  missing            8 us
///   exponential T=500  success NaN        failed
std::string ProfileFile() {
  const std::string inv = "table1-inverse", expo = "table1-exponential";
  return ResultsFile(
      Concat({
          Repetitions(TableII(inv, "alpha", 10), 3, Solved("1e-6")),
          Repetitions(TableII(inv, "beta", 10), 3, Solved("2e-6")),
          Repetitions(TableII(inv, "alpha", 100), 3, Solved("3e-6")),
          Repetitions(TableII(inv, "beta", 100), 3, Solved("1.5e-6")),
          Repetitions(TableII(inv, "alpha", 500), 3,
                      "\"tau_mean\": 1e-7, \"success\": 0"),
          Repetitions(TableII(inv, "beta", 500), 3, Solved("4e-6")),
          Repetitions(TableII(expo, "alpha", 10), 3, Solved("5e-6")),
          {ErroredRepetition(TableII(expo, "beta", 10), 0, "beta: boom"),
           ErroredRepetition(TableII(expo, "beta", 10), 1, "beta: boom"),
           ErroredRepetition(TableII(expo, "beta", 10), 2, "beta: boom")},
          Repetitions(TableII(expo, "beta", 100), 3, Solved("8e-6")),
          Repetitions(TableII(expo, "alpha", 500), 3,
                      "\"tau_mean\": 2e-6, \"success\": NaN"),
          Repetitions(TableII(expo, "beta", 500), 3,
                      "\"tau_mean\": 2e-6, \"success\": 0"),
      }),
      "\"solvers\": \"alpha,beta\"");
}

TEST(PerformanceProfile, ProblemsAreTheTableTwoRows) {
  const Indexed f(ProfileFile());
  const PerformanceProfile p = ComputePerformanceProfile(f.index);
  EXPECT_EQ(p.problems,
            (std::vector<std::string>{
                "table1-inverse T=10 ms", "table1-inverse T=100 ms",
                "table1-inverse T=500 ms", "table1-exponential T=10 ms",
                "table1-exponential T=100 ms", "table1-exponential T=500 ms"}));
  EXPECT_EQ(p.ratio.size(), 4u);  // two backends x two profiles
  for (double r : p.ratio.at("alpha/library-defaults")) EXPECT_EQ(r, kInf);
}

TEST(PerformanceProfile, RatiosToTheBestSolvedRun) {
  const Indexed f(ProfileFile());
  const PerformanceProfile p = ComputePerformanceProfile(f.index);
  const std::vector<double> alpha = p.ratio.at("alpha/warm-start");
  const std::vector<double> beta = p.ratio.at("beta/warm-start");
  ASSERT_EQ(alpha.size(), 6u);
  ASSERT_EQ(beta.size(), 6u);
  // inverse T=10 and T=100: exact ratios.
  EXPECT_DOUBLE_EQ(alpha[0], 1.0);
  EXPECT_DOUBLE_EQ(beta[0], 2.0);
  EXPECT_DOUBLE_EQ(alpha[1], 2.0);
  EXPECT_DOUBLE_EQ(beta[1], 1.0);
  // inverse T=500: alpha is faster but failed, so beta is the best.
  EXPECT_EQ(alpha[2], kInf);
  EXPECT_DOUBLE_EQ(beta[2], 1.0);
  // exponential T=10: beta errored; T=100: alpha missing.
  EXPECT_DOUBLE_EQ(alpha[3], 1.0);
  EXPECT_EQ(beta[3], kInf);
  EXPECT_EQ(alpha[4], kInf);
  EXPECT_DOUBLE_EQ(beta[4], 1.0);
  // exponential T=500: nobody solved it.
  EXPECT_EQ(alpha[5], kInf);
  EXPECT_EQ(beta[5], kInf);
}

TEST(PerformanceProfile, FractionWithinAFactor) {
  const Indexed f(ProfileFile());
  const PerformanceProfile p = ComputePerformanceProfile(f.index);
  EXPECT_DOUBLE_EQ(p.Fraction("alpha/warm-start", 1.0), 2.0 / 6);
  EXPECT_DOUBLE_EQ(p.Fraction("alpha/warm-start", 1.99), 2.0 / 6);
  EXPECT_DOUBLE_EQ(p.Fraction("alpha/warm-start", 2.0), 3.0 / 6);
  EXPECT_DOUBLE_EQ(p.Fraction("alpha/warm-start", 1e9), 3.0 / 6);
  EXPECT_DOUBLE_EQ(p.Fraction("beta/warm-start", 1.0), 3.0 / 6);
  EXPECT_DOUBLE_EQ(p.Fraction("beta/warm-start", 2.0), 4.0 / 6);
  EXPECT_DOUBLE_EQ(p.Fraction("nobody/warm-start", 2.0), 0.0);
}

TEST(PerformanceProfile, MissingBackendIsNeverSolved) {
  const Indexed f(ResultsFile(
      Repetitions(TableII("table1-inverse", "alpha", 10), 1, Solved("1e-6")),
      "\"solvers\": \"alpha,ghost\""));
  const PerformanceProfile p = ComputePerformanceProfile(f.index);
  EXPECT_DOUBLE_EQ(p.ratio.at("alpha/warm-start")[0], 1.0);
  for (double r : p.ratio.at("ghost/warm-start")) EXPECT_EQ(r, kInf);
  EXPECT_DOUBLE_EQ(p.Fraction("ghost/warm-start", 100.0), 0.0);
}

TEST(PerformanceProfile, ProblemsNothingRanOnAreLeftOutAndNotRunIsCounted) {
  // A filtered run: the Inverse rows only; beta did not run at T = 10 ms.
  const std::string inv = "table1-inverse";
  const Indexed f(ResultsFile(
      Concat({Repetitions(TableII(inv, "alpha", 10), 1, Solved("1e-6")),
              {ErroredRepetition(TableII(inv, "beta", 10), 0,
                                 "not run in --quick mode")},
              Repetitions(TableII(inv, "alpha", 100), 1, Solved("3e-6")),
              Repetitions(TableII(inv, "beta", 100), 1, Solved("1.5e-6"))}),
      "\"solvers\": \"alpha,beta\""));
  const PerformanceProfile p = ComputePerformanceProfile(f.index);
  EXPECT_EQ(p.problems, (std::vector<std::string>{"table1-inverse T=10 ms",
                                                  "table1-inverse T=100 ms"}));
  EXPECT_EQ(p.not_run.at("alpha/warm-start"), 0);
  EXPECT_EQ(p.not_run.at("beta/warm-start"), 1);
  EXPECT_EQ(p.not_run.at("beta/library-defaults"), 2);
  EXPECT_EQ(p.ratio.at("beta/warm-start")[0], kInf);
  EXPECT_DOUBLE_EQ(p.ratio.at("beta/warm-start")[1], 1.0);
}

TEST(FormatProfileCsv, OnePointPerDistinctFiniteRatio) {
  const Indexed f(ProfileFile());
  const std::string csv =
      FormatProfileCsv(ComputePerformanceProfile(f.index),
                       {"alpha/warm-start", "beta/warm-start"});
  // The finite step points (the "inf" rows are checked below).
  std::string finite;
  for (std::size_t at = 0, end; at < csv.size(); at = end + 1) {
    end = csv.find('\n', at);
    const std::string line = csv.substr(at, end - at);
    if (line.find(",inf,") == std::string::npos) finite += line + "\n";
  }
  EXPECT_EQ(finite,
            "solver,factor,fraction\n"
            "alpha/warm-start,1,0.333333\n"
            "alpha/warm-start,2,0.5\n"
            "beta/warm-start,1,0.5\n"
            "beta/warm-start,2,0.666667\n");
}

TEST(FormatProfileCsv, InfinityPointHoldsTheFractionSolved) {
  // Every ratio is finite or +inf; the curve's last level, which the plot
  // legend shows as "% solved", must be the fraction of problems solved.
  const Indexed f(ProfileFile());
  const std::string csv =
      FormatProfileCsv(ComputePerformanceProfile(f.index),
                       {"alpha/warm-start", "beta/warm-start"});
  EXPECT_EQ(csv,
            "solver,factor,fraction\n"
            "alpha/warm-start,1,0.333333\n"
            "alpha/warm-start,2,0.5\n"
            "alpha/warm-start,inf,0.5\n"
            "beta/warm-start,1,0.5\n"
            "beta/warm-start,2,0.666667\n"
            "beta/warm-start,inf,0.666667\n");
}

TEST(FormatProfileCsv, FollowsTheGivenSolverOrderAndSkipsUnknown) {
  const Indexed f(ProfileFile());
  const std::string csv = FormatProfileCsv(
      ComputePerformanceProfile(f.index),
      {"beta/warm-start", "ghost/warm-start", "alpha/warm-start"});
  const auto beta = csv.find("\nbeta/warm-start,1,"),
             alpha = csv.find("\nalpha/warm-start,1,");
  ASSERT_NE(beta, std::string::npos) << csv;
  ASSERT_NE(alpha, std::string::npos) << csv;
  EXPECT_LT(beta, alpha);
  EXPECT_EQ(csv.find("ghost"), std::string::npos) << csv;
  EXPECT_EQ(FormatProfileCsv(ComputePerformanceProfile(f.index), {}),
            "solver,factor,fraction\n");
}

// ---- Scaling ---------------------------------------------------------------

std::string Scaling(const std::string& solver, int m, int n) {
  return "scaling/" + solver + "/m:" + std::to_string(m) +
         ",n:" + std::to_string(n) + "/min_time:0.050/repeats:3/manual_time";
}

std::string ScalingFile() {
  const std::string ok = "\"tau_median\": 2.5e-05, \"success_rate\": 1";
  return ResultsFile(
      Concat({
          Repetitions(Scaling("alpha", 10, 20), 3,
                      "\"tau_median\": 0.0012345, \"success_rate\": 0.75"),
          Repetitions(Scaling("alpha", 100, 100), 3, ok),
          Repetitions(Scaling("alpha", 5, 5), 3, ok),
          Repetitions(Scaling("alpha", 5, 10), 3, ok),
          Repetitions(Scaling("beta", 20, 20), 3,
                      "\"tau_median\": 4e-06, \"success_rate\": 0.5"),
          {ErroredRepetition(Scaling("beta", 5, 10), 0,
                             "beta: square systems only")},
          Repetitions("replay/table1-inverse/alpha", 1, ok),
      }),
      "\"solvers\": \"alpha,beta,gamma\"");
}

TEST(ScalingSizes, SquareThenWideEachAscending) {
  const Indexed f(ScalingFile());
  EXPECT_EQ(ScalingSizes(f.index),
            (std::vector<std::pair<int, int>>{
                {5, 5}, {20, 20}, {100, 100}, {5, 10}, {10, 20}}));
}

TEST(ScalingSizes, NoneWithoutScalingRuns) {
  const Indexed f(FoldingFile(true));
  EXPECT_TRUE(ScalingSizes(f.index).empty());
  EXPECT_EQ(FormatScalingCsv(f.index),
            "solver,m,n,tau_median_s,success_rate,tau_low_s,tau_high_s,"
            "repetitions\n");
}

TEST(FormatScalingCsv, OneRowPerRunThatRan) {
  const Indexed f(ScalingFile());
  EXPECT_EQ(FormatScalingCsv(f.index),
            "solver,m,n,tau_median_s,success_rate,tau_low_s,tau_high_s,"
            "repetitions\n"
            "alpha,5,5,2.5e-05,1,2.5e-05,2.5e-05,3\n"
            "alpha,100,100,2.5e-05,1,2.5e-05,2.5e-05,3\n"
            "alpha,5,10,2.5e-05,1,2.5e-05,2.5e-05,3\n"
            "alpha,10,20,0.0012345,0.75,0.0012345,0.0012345,3\n"
            "beta,20,20,4e-06,0.5,4e-06,4e-06,3\n");
}

TEST(FormatScalingCsv, SpreadIsTheRangeOverRepetitions) {
  // Three repetitions whose median solve times differ.
  const Indexed f(ResultsFile(
      {Repetition(Scaling("alpha", 5, 5), 0, 1,
                  "\"tau_median\": 3e-06, \"success_rate\": 1"),
       Repetition(Scaling("alpha", 5, 5), 1, 1,
                  "\"tau_median\": 1e-06, \"success_rate\": 1"),
       Repetition(Scaling("alpha", 5, 5), 2, 1,
                  "\"tau_median\": 2e-06, \"success_rate\": 1")},
      "\"solvers\": \"alpha\""));
  EXPECT_EQ(FormatScalingCsv(f.index),
            "solver,m,n,tau_median_s,success_rate,tau_low_s,tau_high_s,"
            "repetitions\n"
            "alpha,5,5,2e-06,1,1e-06,3e-06,3\n");
  const auto range =
      f.index.Get("scaling/alpha/m:5,n:5").Range("tau_median");
  EXPECT_DOUBLE_EQ(range.first, 1e-06);
  EXPECT_DOUBLE_EQ(range.second, 3e-06);
  EXPECT_TRUE(std::isnan(f.index.Get("scaling/alpha/m:5,n:5")
                             .Range("no_such_counter")
                             .first));
}

// ---- Paper Table II --------------------------------------------------------

TEST(PaperTableII, HasThePublishedRows) {
  const auto& rows = PaperTableII();
  ASSERT_EQ(rows.size(), 6u);
  EXPECT_STREQ(rows[0].scenario, "table1-inverse");
  EXPECT_EQ(rows[0].T_ms, 10);
  EXPECT_DOUBLE_EQ(rows[0].tau_ms, 1.8);
  EXPECT_DOUBLE_EQ(rows[0].k_mean, 2.4);
  EXPECT_STREQ(rows[5].scenario, "table1-exponential");
  EXPECT_EQ(rows[5].T_ms, 500);
  EXPECT_TRUE(rows[5].failed);
  int failed = 0;
  for (const auto& row : rows) failed += row.failed ? 1 : 0;
  EXPECT_EQ(failed, 1);
}

TEST(TableIIName, IsTheClosedLoopImplicitName) {
  EXPECT_EQ(TableIIName("table1-inverse", "lm", "warm-start", 100),
            "closed_loop/table1-inverse/implicit/lm/warm-start/T:100");
}

}  // namespace
}  // namespace herdbench::report
