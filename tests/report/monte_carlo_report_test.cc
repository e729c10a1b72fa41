// The report's "Closed-loop success rate" section and the performance goal
// that reads it (bench/report/report_markdown.h), on a hand-written results
// file with montecarlo/ benchmarks.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "bench/benchmark_names.h"
#include "bench/report/report_markdown.h"
#include "tests/compare/results_json.h"

namespace herdbench::report {
namespace {

using ::herdbench::testing::Concat;
using ::herdbench::testing::ErroredRepetition;
using ::herdbench::testing::Parse;
using ::herdbench::testing::Repetition;
using ::herdbench::testing::ResultsFile;

std::string TableII(const std::string& solver, const std::string& profile,
                    const std::string& counters) {
  return Repetition(TableIIName("table1-inverse", solver, profile, 10) +
                        "/iterations:1/repeats:1",
                    0, 100, counters);
}

std::string MonteCarlo(const std::string& name, const std::string& counters) {
  return Repetition(name + "/iterations:1/repeats:1", 0, 5000, counters);
}

std::string Counters(int runs, int successes, double low, double high,
                     double settle) {
  char text[512];
  std::snprintf(text, sizeof text,
                "\"runs\": %d, \"successes\": %d, \"success_rate\": %.17g, "
                "\"success_ci_low\": %.17g, \"success_ci_high\": %.17g, "
                "\"median_final_error_max\": 0.0125, \"median_settling_time\": "
                "%.17g, \"median_k_mean\": 4.5, \"median_eta_mean\": 0.0007, "
                "\"median_tau_mean\": 3.5e-06, \"cpu_time_per_run\": 0.25",
                runs, successes, static_cast<double>(successes) / runs, low,
                high, settle);
  return text;
}

/// lm: one successful Table II run but a Monte Carlo rate of 0.5;
/// lm-adaptive: slower, a rate of 0.95; kinsol: its Monte Carlo run errored.
std::string File() {
  std::vector<std::string> entries = {
      TableII("lm", "warm-start", "\"tau_mean\": 2e-06, \"success\": 1"),
      TableII("lm-adaptive", "warm-start",
              "\"tau_mean\": 4e-06, \"success\": 1"),
      MonteCarlo(
          bench_names::MonteCarloImplicit("table1-inverse", "lm", "warm-start"),
          Counters(100, 50, 0.4038, 0.5962, -1)),
      MonteCarlo(bench_names::MonteCarloImplicit("table1-inverse",
                                                 "lm-adaptive", "warm-start"),
                 Counters(20, 19, 0.7639, 0.9911, 14.25) +
                     ", \"stayed_successes\": 15, \"stayed_success_rate\": "
                     "0.75, \"stayed_ci_low\": 0.5313, \"stayed_ci_high\": "
                     "0.8881, \"runs_near_miss\": 1, \"runs_stalled\": 0, "
                     "\"runs_lost_herd\": 0, \"runs_cpu_limited\": 0"),
      ErroredRepetition(bench_names::MonteCarloImplicit(
                            "table1-inverse", "kinsol", "warm-start") +
                            "/iterations:1/repeats:1",
                        0, "not run in --quick mode"),
      MonteCarlo(bench_names::MonteCarloExplicit("table1-exponential", "rk4"),
                 Counters(10, 10, 0.7225, 1, 12.5)),
      MonteCarlo(bench_names::MonteCarloExplicit("table1-inverse", "euler"),
                 Counters(10, 7, 0.3968, 0.8922, 12.5)),
      MonteCarlo(bench_names::AtPerturbation(
                     bench_names::MonteCarloExplicit("table1-inverse", "euler"),
                     "0.1"),
                 Counters(10, 10, 0.7225, 1, 12.5)),
  };
  return ResultsFile(
      entries,
      "\"suite_mode\": \"quick\", \"solvers\": \"lm,lm-adaptive,kinsol\", "
      "\"montecarlo_runs\": \"10\", \"montecarlo_perturb\": \"0.3\", "
      "\"montecarlo_seed\": \"1\", \"montecarlo_reduced_runs\": "
      "\"table1-inverse/ipopt/warm-start:2\"");
}

std::string Report(const std::string& text) {
  const results::BenchmarkResults results = Parse(text);
  const ResultsIndex index(results);
  ReportLinks links;
  links.results_file = "m/r.json";
  return FormatReport(index, links);
}

std::string Between(const std::string& text, const std::string& from,
                    const std::string& to) {
  const auto a = text.find(from);
  if (a == std::string::npos) {
    ADD_FAILURE() << "no '" << from << "'";
    return "";
  }
  return text.substr(a, text.find(to, a + from.size()) - a);
}

bool Contains(const std::string& text, const std::string& needle) {
  return text.find(needle) != std::string::npos;
}

TEST(MonteCarloReport, SectionListsRatesIntervalsAndMedians) {
  const std::string text = Report(File());
  const std::string section =
      Between(text, "\n## Closed-loop success rate\n", "\n## Replay");
  EXPECT_TRUE(Contains(section, "0.3 m")) << section;
  EXPECT_TRUE(Contains(section, "table1-inverse/ipopt/warm-start:2"));
  const std::string inverse =
      Between(section, "### Inverse", "### Exponential");
  EXPECT_TRUE(Contains(inverse,
                       "| implicit | `lm` | warm-start | 100 | 50 | 0.5 "
                       "[0.404, 0.596] | n/a | n/a | 0.0125 | — | 4.50 | "
                       "3.50 | 0.25 |"))
      << inverse;
  EXPECT_TRUE(Contains(inverse,
                       "| implicit | `lm-adaptive` | warm-start | 20 | 19 | "
                       "0.95 [0.764, 0.991] | 0.75 [0.531, 0.888] | "
                       "near_miss 1 | 0.0125 | 14.2 |"))
      << inverse;
  EXPECT_TRUE(Contains(inverse,
                       "| implicit | `kinsol` | warm-start | not run: not run "
                       "in --quick mode |"));
  // Every backend and profile has a row, present or not.
  EXPECT_TRUE(Contains(inverse,
                       "| implicit | `kinsol` | library-defaults | missing |"));
  EXPECT_TRUE(Contains(inverse, "| explicit | `adaptive` | — | missing |"));
  const std::string exponential = Between(section, "### Exponential", "\n\n\n");
  EXPECT_TRUE(Contains(
      exponential, "| explicit | `rk4` | — | 10 | 10 | 1.00 [0.723, 1.00] |"))
      << exponential;
  EXPECT_TRUE(Contains(text, "closed-loop success rate · root tracking · replay speed"));
}

TEST(MonteCarloReport, SuccessAgainstThePerturbationRadius) {
  const std::string sweep = Between(
      Report(File()), "### Success rate against the perturbation", "\n\n\n");
  EXPECT_TRUE(Contains(sweep, "| scenario | method | 0.1 m | 0.3 m |"))
      << sweep;
  EXPECT_TRUE(Contains(sweep,
                       "| Inverse | `euler (explicit)` | 1.00 [0.723, 1.00] / "
                       "n/a | 0.7 [0.397, 0.892] / n/a |"))
      << sweep;
}

TEST(MonteCarloReport, TheSpeedGoalCountsOnlyReliableBackends) {
  const std::string goals =
      Between(Report(File()), "## Performance goals", "\n\n\n");
  // lm is faster and passed its one Table II run, but herds in half of the
  // perturbed runs only; lm-adaptive (95 %) is the reliable one.
  EXPECT_TRUE(Contains(goals, "Monte Carlo success rate ≥ 90 %")) << goals;
  EXPECT_TRUE(Contains(goals, "| 4.00 µs (`lm-adaptive`, warm-start) | met |"))
      << goals;
}

TEST(MonteCarloReport, NoReliableBackendIsAMiss) {
  std::string file = File();
  const std::string fast = Counters(20, 19, 0.7639, 0.9911, 14.25);
  file.replace(file.find(fast), fast.size(),
               Counters(20, 10, 0.2993, 0.7007, -1));
  const std::string goals =
      Between(Report(file), "## Performance goals", "\n\n\n");
  EXPECT_TRUE(Contains(goals,
                       "no backend herds reliably (best rate `lm`, "
                       "warm-start: 0.5 [0.404, 0.596], N = 100)"))
      << goals;
  EXPECT_TRUE(Contains(goals, "missed: no reliable backend")) << goals;
}

TEST(MonteCarloReport, OlderFilesKeepTheOneRunCriterion) {
  const std::string file = ResultsFile(
      {TableII("lm", "warm-start", "\"tau_mean\": 2e-06, \"success\": 1")},
      "\"solvers\": \"lm\"");
  const std::string text = Report(file);
  EXPECT_TRUE(Contains(text, "No Monte Carlo benchmarks in this file."));
  const std::string goals = Between(text, "## Performance goals", "\n\n\n");
  EXPECT_TRUE(Contains(goals, "no Monte Carlo results in this file")) << goals;
  EXPECT_TRUE(Contains(goals, "| 2.00 µs (`lm`, warm-start) | met |")) << goals;
}

}  // namespace
}  // namespace herdbench::report
