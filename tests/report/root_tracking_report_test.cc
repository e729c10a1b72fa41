// The report's "Root tracking" section (bench/report/root_tracking.h) on a
// hand-written results file with tracking/ benchmarks: the table, the goal's
// verdict computed from the rows and the multi-start reference's evidence.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "bench/benchmark_names.h"
#include "bench/report/report_markdown.h"
#include "bench/report/root_tracking.h"
#include "tests/compare/results_json.h"

namespace herdbench::report {
namespace {

using ::herdbench::testing::ErroredRepetition;
using ::herdbench::testing::Parse;
using ::herdbench::testing::Repetition;
using ::herdbench::testing::ResultsFile;

std::string Row(const std::string& name, int successes, double low,
                double high, double tau, double saturated, double jump) {
  char text[640];
  std::snprintf(text, sizeof text,
                "\"runs\": 100, \"successes\": %d, \"success_rate\": %.17g, "
                "\"success_ci_low\": %.17g, \"success_ci_high\": %.17g, "
                "\"median_final_error_max\": 0.02, \"median_tau_mean\": %.17g, "
                "\"median_root_jump_p95_m\": %.17g, "
                "\"median_saturated_share\": %.17g, "
                "\"median_branch_switches\": 3, \"T\": 0.01, \"v_max\": 0.4",
                successes, successes / 100.0, low, high, tau, jump, saturated);
  return Repetition(name + "/iterations:1/repeats:1", 0, 900, text);
}

std::string File(int lm_penalty_exponential_successes,
                 std::vector<std::string> entries = {}) {
  namespace n = bench_names;
  for (const char* stem : {"table1-inverse", "table1-exponential"}) {
    const bool exponential = std::string(stem) == "table1-exponential";
    entries.push_back(Row(n::TrackingImplicit(stem, "lm", "herders", "none"),
                          54, 0.443, 0.634, 5.8e-6, 0.56, 1.31));
    entries.push_back(
        Row(n::TrackingImplicit(stem, "lm", "herders", "penalty"),
            exponential ? lm_penalty_exponential_successes : 97,
            exponential && lm_penalty_exponential_successes < 95 ? 0.5 : 0.915,
            exponential && lm_penalty_exponential_successes < 95 ? 0.7 : 0.99,
            9.5e-6, 0.4, 0.8));
    entries.push_back(
        Row(n::TrackingImplicit(stem, "lm-adaptive", "nearest", "none"), 7,
            0.034, 0.137, 6e-4, 1.0, 3.99));
    entries.push_back(
        Row(n::TrackingExplicit(stem, "euler"), 70, 0.604, 0.781, 5.6e-7, -1, -1));
    entries.push_back(ErroredRepetition(
        n::TrackingRecommended(stem) + "/iterations:1/repeats:1", 0,
        "scenario missing"));
  }
  return ResultsFile(entries,
                     "\"suite_mode\": \"full\", \"solvers\": \"lm,lm-adaptive\", "
                     "\"tracking_runs\": \"100\", \"montecarlo_perturb\": "
                     "\"0.3\", \"montecarlo_seed\": \"1\"");
}

std::string Section(const std::string& file) {
  const results::BenchmarkResults results = Parse(file);
  const ResultsIndex index(results);
  ReportLinks links;
  links.results_file = "m/r.json";
  links.figures = false;
  const std::string text = FormatReport(index, links);
  const auto a = text.find("\n## Root tracking\n");
  EXPECT_NE(a, std::string::npos);
  if (a == std::string::npos) return "";
  return text.substr(a, text.find("\n## Replay", a) - a);
}

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(RootTrackingReport, TableVerdictAndEvidenceFromTheRows) {
  const std::string s = Section(File(60));
  EXPECT_TRUE(Contains(s, "N = 100 runs")) << s;
  EXPECT_TRUE(Contains(s, "| `lm / herders / none` | 100 | 54 | 0.54 [0.443, "
                          "0.634] |"))
      << s;
  EXPECT_TRUE(Contains(s, "| `recommended` | not run: scenario missing"));
  // Inverse meets the goal with the penalty row, Exponential does not: no
  // configuration reaches it on both herds; the best per herd is named.
  EXPECT_TRUE(Contains(s, "No configuration in the grid reaches it."));
  EXPECT_TRUE(Contains(s, "Inverse: best implicit `lm / herders / penalty` "
                          "0.97 [0.915, 0.99]"))
      << s;
  EXPECT_TRUE(Contains(s, "Exponential: best implicit `lm / herders / penalty` "
                          "0.6 [0.5, 0.7]"))
      << s;
  // The reference row is evidence, never the best implicit row.
  EXPECT_TRUE(Contains(s, "reference `lm-adaptive / nearest / none` succeeds "
                          "in 7 of 100 runs"));
  EXPECT_TRUE(Contains(s, "v_max T = 4.00 mm"));
  EXPECT_TRUE(Contains(s, "no reachable root exists"));
  EXPECT_TRUE(Contains(s, "less often than the explicit design (0.7)"));
}

TEST(RootTrackingReport, ReachedWhenOneConfigurationMeetsItOnBothHerds) {
  const std::string s = Section(File(97));
  EXPECT_TRUE(Contains(s, "Reached by: `lm / herders / penalty`.")) << s;
}

TEST(RootTrackingReport, CsvListsTheRowsThatRan) {
  const results::BenchmarkResults results = Parse(File(60));
  const ResultsIndex index(results);
  const std::string csv = FormatRootTrackingCsv(TrackingRows(index));
  EXPECT_TRUE(Contains(csv, "scenario,method,runs,successes,rate,ci_low,ci_high\n"));
  EXPECT_TRUE(Contains(csv, "table1-inverse,lm / herders / penalty,100,97,0.97,"));
  EXPECT_FALSE(Contains(csv, "recommended"));  // it did not run
}

TEST(RootTrackingReport, ReplayUnderStepLimitsNextToThePlainReplay) {
  namespace n = bench_names;
  const std::string s = Section(File(
      60,
      {Repetition(n::Replay("table1-inverse", "lm", "warm-start", "mid") +
                      "/iterations:1/repeats:1",
                  0, 20,
                  "\"success_rate\": 1, \"tau_mean\": 2e-06, "
                  "\"tau_median\": 1.5e-06, \"solver_iterations\": 3"),
       Repetition(n::TrackingReplay("table1-inverse", "lm", "penalty") +
                      "/iterations:1/repeats:1",
                  0, 40,
                  "\"success_rate\": 0.25, \"tau_mean\": 9e-06, "
                  "\"tau_median\": 8e-06, \"solver_iterations\": 20")}));
  const auto plain = s.find("| Inverse | `lm` | none | 1.00 | 2.00 | 1.50 | 3.00 |");
  const auto penalty =
      s.find("| Inverse | `lm` | penalty | 0.25 | 9.00 | 8.00 | 20.0 |");
  EXPECT_NE(plain, std::string::npos) << s;
  EXPECT_NE(penalty, std::string::npos) << s;
  EXPECT_LT(plain, penalty);
}

TEST(RootTrackingReport, ClosedLoopOfEachBackendsBestConfiguration) {
  namespace n = bench_names;
  const std::string s = Section(File(
      60, {Repetition(n::TrackingClosedLoop("table1-inverse", "lm", "herders",
                                             "penalty") +
                          "/iterations:1/repeats:1",
                      0, 20,
                      "\"success\": 1, \"final_error_max\": 0.03, "
                      "\"k_mean\": 7, \"tau_mean\": 8e-06, "
                      "\"root_jump_p95_m\": 0.8, \"saturated_share\": 0.3, "
                      "\"status:converged\": 0.25, \"status:stalled\": 0.75"),
           // Not the backend's best configuration: not shown.
           Repetition(n::TrackingClosedLoop("table1-inverse", "lm", "herders",
                                             "none") +
                          "/iterations:1/repeats:1",
                      0, 20, "\"success\": 0")}));
  EXPECT_TRUE(Contains(s, "| Inverse | `lm / herders / penalty` | 0.97 | yes | "
                          "0.03 | 7.00 | 8.00 | 0.8 | 0.3 | 0.75 |"))
      << s;
  EXPECT_FALSE(Contains(s, "| Inverse | `lm / herders / none` | 0.54 |")) << s;
  EXPECT_TRUE(Contains(s, "ended on the penalty's compromise"));
}

TEST(RootTrackingReport, NoSectionWithoutTrackingRows) {
  const results::BenchmarkResults results = Parse(ResultsFile(
      {Repetition(bench_names::MonteCarloExplicit("table1-inverse", "euler") +
                      "/iterations:1/repeats:1",
                  0, 900, "\"runs\": 10")},
      "\"solvers\": \"lm\""));
  const ResultsIndex index(results);
  EXPECT_EQ(RootTracking(index, ReportLinks{}), "");
}

}  // namespace
}  // namespace herdbench::report
