// The text of REPORT.md (bench/report/report_markdown.h) on a small
// hand-written Google Benchmark 1.7.1 file: every backend in every
// per-backend table (missing and errored runs marked), the paper's Table II
// values, deterministic text, and figure links only when figures exist.
#include "bench/report/report_markdown.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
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

const std::vector<std::string> kSolvers = {"lm", "lm-adaptive", "kinsol"};

std::string ClosedLoop(const std::string& stem, const std::string& solver,
                       int T_ms) {
  return TableIIName(stem, solver, "warm-start", T_ms) +
         "/iterations:1/repeats:3";
}

std::string Replay(const std::string& stem, const std::string& solver) {
  return "replay/" + stem + "/" + solver +
         "/warm-start/min_time:0.200/repeats:3/manual_time";
}

std::string Scaling(const std::string& solver, int m, int n) {
  return "scaling/" + solver + "/m:" + std::to_string(m) +
         ",n:" + std::to_string(n) + "/min_time:0.050/repeats:3/manual_time";
}

/// `lm` ran everything, `lm-adaptive` errored on a few runs and is missing
/// elsewhere, `kinsol` is in the context only.
std::string CraftedFile() {
  std::vector<std::vector<std::string>> parts;
  for (const PaperTableIIRow& row : PaperTableII()) {
    parts.push_back(Repetitions(
        ClosedLoop(row.scenario, "lm", row.T_ms), 3,
        "\"tau_mean\": 2e-06, \"tau_std\": NaN, \"k_mean\": 3, "
        "\"k_std\": 1.5, \"eta_mean\": 0.0005, \"eta_std\": 0.0002, "
        "\"success\": 1, \"failures\": 0"));
  }
  const std::string adaptive = ClosedLoop("table1-inverse", "lm-adaptive", 10);
  parts.push_back({ErroredRepetition(adaptive, 0, "lm-adaptive: boom"),
                   ErroredRepetition(adaptive, 1, "lm-adaptive: boom"),
                   ErroredRepetition(adaptive, 2, "lm-adaptive: boom")});
  for (const char* stem : {"table1-inverse", "table1-exponential"}) {
    parts.push_back(Repetitions(
        Replay(stem, "lm"), 3,
        "\"tau_median\": 3e-06, \"tau_sgm\": 2.5e-06, \"tau_mean\": 4e-06, "
        "\"success_rate\": 1, \"solver_iterations\": 4.5, "
        "\"residual_evals\": 6, \"jacobian_evals\": 5"));
  }
  parts.push_back({ErroredRepetition(Replay("table1-inverse", "lm-adaptive"), 0,
                                     "replay failed")});
  const std::string ok = "\"tau_median\": 2.5e-05, \"success_rate\": 1";
  parts.push_back(Repetitions(Scaling("lm", 5, 5), 3, ok));
  parts.push_back(Repetitions(Scaling("lm", 5, 10), 3, ok));
  parts.push_back({ErroredRepetition(Scaling("lm-adaptive", 5, 10), 0,
                                     "lm-adaptive: square systems only")});
  // The floor of 5 x 5: the kernel path (0.5 us) beats lu (0.8 us); the
  // evaluation alone (0.1 us) is never the floor.
  parts.push_back({Repetition(
      "floor/evaluation/m:5,n:5/min_time:0.050/repeats:3", 0, 1e-4)});
  parts.push_back(
      {Repetition("floor/lu/m:5,n:5/min_time:0.050/repeats:3", 0, 8e-4)});
  parts.push_back(
      {Repetition("floor/kernel/m:5,n:5/min_time:0.050/repeats:3", 0, 5e-4)});
  parts.push_back({Repetition(
      "closed_loop/table1-inverse/explicit/euler/T:10/iterations:1/repeats:3",
      0, 50,
      "\"success\": 1, \"final_error_max\": 0.01, \"settling_time\": -1, "
      "\"tau_mean\": 1e-06, \"k_mean\": 1, \"failures\": 0, "
      "\"deadline_misses\": 0")});
  return ResultsFile(
      Concat(parts),
      "\"suite_mode\": \"quick\", \"iteration_cap\": \"1000\", "
      "\"herdbench_commit\": \"abc123\", \"date\": "
      "\"2024-01-02T03:04:05+00:00\", \"solvers\": \"lm,lm-adaptive,kinsol\", "
      "\"library:lm\": \"built-in\"");
}

ReportLinks Links(bool figures) {
  ReportLinks links;
  links.results_file = "some-machine/2024-01-02-abc123-quick.json";
  links.figures_dir = "figures";
  links.figures = figures;
  return links;
}

std::string Report(bool figures) {
  const results::BenchmarkResults results = Parse(CraftedFile());
  const ResultsIndex index(results);
  return FormatReport(index, Links(figures));
}

/// The text under the heading line `heading` up to the next heading of the
/// same or a higher level.
std::string Section(const std::string& text, const std::string& heading) {
  const auto at = text.find("\n" + heading + "\n");
  if (at == std::string::npos) {
    ADD_FAILURE() << "no heading '" << heading << "'";
    return "";
  }
  const std::string level = heading.substr(0, heading.find(' '));
  std::size_t end = text.size();
  for (std::string h = "#"; h.size() <= level.size(); h += "#") {
    end = std::min(end, text.find("\n" + h + " ", at + 1));
  }
  return text.substr(at + 1, end - at);
}

/// The table rows of `section` for a backend.
std::vector<std::string> BackendRows(const std::string& section,
                                     const std::string& solver) {
  std::vector<std::string> rows;
  const std::string start = "| `" + solver + "` |";
  for (std::size_t at = 0; at < section.size();) {
    const auto end = section.find('\n', at);
    const std::string line = section.substr(at, end - at);
    if (line.rfind(start, 0) == 0) rows.push_back(line);
    if (end == std::string::npos) break;
    at = end + 1;
  }
  return rows;
}

bool Contains(const std::string& text, const std::string& needle) {
  return text.find(needle) != std::string::npos;
}

std::vector<std::string> TableIIHeadings() {
  std::vector<std::string> out;
  for (const PaperTableIIRow& row : PaperTableII()) {
    out.push_back(std::string("### ") +
                  (std::string(row.scenario) == "table1-inverse"
                       ? "Inverse"
                       : "Exponential") +
                  ", T = " + std::to_string(row.T_ms) + " ms");
  }
  return out;
}

TEST(FormatReport, EveryBackendAppearsInEveryPerBackendTable) {
  const std::string text = Report(true);
  std::vector<std::string> tables;
  for (const std::string& h : TableIIHeadings())
    tables.push_back(Section(text, h));
  const std::string replay = Section(
      text, "## Replay: solve speed and reliability on identical inputs");
  tables.push_back(Section(replay, "### Inverse"));
  tables.push_back(Section(replay, "### Exponential"));
  tables.push_back(Section(text, "## Scaling with herd size"));
  tables.push_back(Section(text, "## Performance profile"));
  ASSERT_EQ(tables.size(), 10u);
  for (std::size_t t = 0; t < tables.size(); ++t) {
    // One row per settings profile, except in the scaling section (t = 8):
    // one in its time table, one in its per-iteration table.
    const std::size_t rows = t == 8 ? 2u : Profiles().size();
    for (const std::string& solver : kSolvers) {
      EXPECT_EQ(BackendRows(tables[t], solver).size(), rows)
          << "table " << t << ", backend " << solver << ":\n"
          << tables[t];
    }
  }
}

TEST(FormatReport, TableTwoMarksMissingAndErroredRuns) {
  const std::string text = Report(false);
  for (const std::string& h : TableIIHeadings()) {
    const std::string table = Section(text, h);
    const auto kinsol = BackendRows(table, "kinsol");
    ASSERT_EQ(kinsol.size(), 2u) << h;
    EXPECT_EQ(kinsol[0].rfind("| `kinsol` | warm-start | missing |", 0), 0u)
        << kinsol[0];
    EXPECT_EQ(kinsol[1].rfind("| `kinsol` | library-defaults | missing |", 0),
              0u)
        << kinsol[1];
    const auto adaptive = BackendRows(table, "lm-adaptive");
    ASSERT_EQ(adaptive.size(), 2u) << h;
    const std::string expected =
        h == "### Inverse, T = 10 ms"
            ? "| `lm-adaptive` | warm-start | not run: lm-adaptive: boom |"
            : "| `lm-adaptive` | warm-start | missing |";
    EXPECT_EQ(adaptive[0].rfind(expected, 0), 0u) << h << ": " << adaptive[0];
  }
}

TEST(FormatReport, TableTwoRowOfARun) {
  const std::string table = Section(Report(false), "### Inverse, T = 10 ms");
  const auto lm = BackendRows(table, "lm");
  ASSERT_EQ(lm.size(), 2u);
  // tau 2 us (the paper's 1.8 ms is 900 times that), tau / k = 0.667 us;
  // no stopped_by counters in the file.
  EXPECT_EQ(lm[0],
            "| `lm` | warm-start | yes | 2.00 | 900× | 3.00 | 1.50 | 0.5 | 0.2 "
            "| 0 | 0.667 | 1.33× | n/a |");
  EXPECT_EQ(lm[1].rfind("| `lm` | library-defaults | missing |", 0), 0u);
}

TEST(FormatReport, ShowsThePaperTableTwoValues) {
  const std::string text = Report(false);
  EXPECT_TRUE(
      Contains(Section(text, "### Inverse, T = 10 ms"),
               "| paper (MATLAB) | — | yes | 1800 | 1× | 2.40 | 5.40 | 0.7 "
               "| 0.6 |"));
  EXPECT_TRUE(
      Contains(Section(text, "### Inverse, T = 100 ms"),
               "| paper (MATLAB) | — | yes | 3900 | 1× | 8.20 | 28.9 |"));
  EXPECT_TRUE(
      Contains(Section(text, "### Exponential, T = 500 ms"),
               "| paper (MATLAB) | — | no (marked failing) | 279400 | 1× "
               "| 930 | 276 | 1141 | 634 |"));
}

TEST(FormatReport, ReplayMarksMissingAndErroredRuns) {
  const std::string replay =
      Section(Report(false),
              "## Replay: solve speed and reliability on identical inputs");
  const std::string inverse = Section(replay, "### Inverse");
  const auto lm = BackendRows(inverse, "lm");
  ASSERT_EQ(lm.size(), 2u);
  EXPECT_EQ(lm[0],
            "| `lm` | warm-start | 3.00 | 2.50 | 4.00 | 1.00× | 1.00 | 4.50 "
            "| 6.00 | 5.00 | 0.889 | 1.78× | n/a |");
  const auto adaptive = BackendRows(inverse, "lm-adaptive");
  ASSERT_EQ(adaptive.size(), 2u);
  EXPECT_EQ(adaptive[0].rfind(
                "| `lm-adaptive` | warm-start | not run: replay failed |", 0),
            0u)
      << adaptive[0];
  for (const char* heading : {"### Inverse", "### Exponential"}) {
    const auto kinsol = BackendRows(Section(replay, heading), "kinsol");
    ASSERT_EQ(kinsol.size(), 2u) << heading;
    EXPECT_EQ(kinsol[0].rfind("| `kinsol` | warm-start | missing |", 0), 0u)
        << kinsol[0];
  }
}

TEST(FormatReport, ScalingMarksMissingRuns) {
  const std::string scaling =
      Section(Report(false), "## Scaling with herd size");
  EXPECT_TRUE(Contains(scaling, "| backend | m=5 n=5 | m=5 n=10 |")) << scaling;
  // The time table, then the per-iteration table (no floor in the file,
  // no tau_mean in the scaling counters: n/a).
  EXPECT_EQ(BackendRows(scaling, "lm"),
            (std::vector<std::string>{"| `lm` | 25.0 | 25.0 |",
                                      "| `lm` | n/a (n/a) | n/a (n/a) |"}));
  EXPECT_EQ(BackendRows(scaling, "kinsol"),
            (std::vector<std::string>{"| `kinsol` | missing | missing |",
                                      "| `kinsol` | — | — |"}));
  const auto adaptive = BackendRows(scaling, "lm-adaptive");
  ASSERT_EQ(adaptive.size(), 2u);
  EXPECT_EQ(adaptive[0].rfind("| `lm-adaptive` | missing | ", 0), 0u)
      << adaptive[0];
  EXPECT_TRUE(Contains(adaptive[0], "lm-adaptive: square systems only"))
      << adaptive[0];
}

TEST(FormatReport, ScalingMarksErroredRunsAsNotRun) {
  // Like every other per-backend table: "not run: <message>".
  const std::string scaling =
      Section(Report(false), "## Scaling with herd size");
  EXPECT_EQ(BackendRows(scaling, "lm-adaptive"),
            (std::vector<std::string>{
                "| `lm-adaptive` | missing | not run: lm-adaptive: square "
                "systems only |",
                "| `lm-adaptive` | — | — |"}));
}

TEST(FormatReport, FloorTakesTheFastestSolvePath) {
  const std::string floor = Section(Report(false), "## The floor");
  EXPECT_TRUE(Contains(floor,
                       "| m, n | `evaluation` (µs) | `lu` (µs) | `kernel` (µs) "
                       "| fastest path | floor (µs) |"))
      << floor;
  EXPECT_TRUE(Contains(floor, "| 5, 5 | 0.1 | 0.8 | 0.5 | `kernel` | 0.5 |"))
      << floor;
}

TEST(FormatReport, GoalsSetThePerIterationCostAgainstTheFloor) {
  const std::string goals = Section(Report(false), "## Performance goals");
  // lm: 2 us / 3 iterations = 0.667 us, 1.33x the 0.5 us floor.
  EXPECT_TRUE(Contains(goals,
                       "| `lm` τ̄ / k̄ ≤ 0.45 µs per iteration (same run) | "
                       "0.667 µs (1.33× floor) | missed by 1.48× |"))
      << goals;
  EXPECT_TRUE(Contains(goals,
                       "| explicit `euler` τ̄ ≤ 0.8 µs per sample "
                       "(table1-inverse, T = 10 ms) | 1.00 µs | "
                       "missed by 1.25× |"))
      << goals;
  EXPECT_TRUE(Contains(goals, "not measured in this file")) << goals;
}

TEST(FormatReport, ProfileCountsSolvedProblems) {
  const std::string profile = Section(Report(false), "## Performance profile");
  EXPECT_EQ(BackendRows(profile, "lm"),
            (std::vector<std::string>{
                "| `lm` | warm-start | 6 / 6 | 1.00 | 1.00 | 1.00 | 1.00 | "
                "1.00 |",
                "| `lm` | library-defaults | 0 / 6 (6 not run) | 0 | 0 | 0 | 0 "
                "| 0 |"}));
  // Entries missing from the file are not solved, and say they did not run.
  for (const char* solver : {"lm-adaptive", "kinsol"}) {
    for (const std::string& row : BackendRows(profile, solver)) {
      EXPECT_TRUE(Contains(row, "| 0 / 6 (6 not run) | 0 | 0 | 0 | 0 | 0 |"))
          << row;
    }
  }
}

TEST(FormatReport, ListsTheRunsThatDidNotRun) {
  const std::string errors =
      Section(Report(false), "## Benchmarks that did not run");
  EXPECT_TRUE(Contains(
      errors,
      "- `closed_loop/table1-inverse/implicit/lm-adaptive/warm-start/T:10`: "
      "lm-adaptive: "
      "boom\n"));
  EXPECT_TRUE(Contains(
      errors,
      "- `replay/table1-inverse/lm-adaptive/warm-start`: replay failed\n"));
  EXPECT_TRUE(Contains(errors,
                       "- `scaling/lm-adaptive/m:5,n:10`: lm-adaptive: square "
                       "systems only\n"));
  EXPECT_FALSE(Contains(errors, "kinsol")) << errors;  // missing, not errored
}

TEST(FormatReport, NamesTheSourceAndEnvironment) {
  const std::string text = Report(false);
  EXPECT_EQ(text.rfind("# herdbench benchmark report\n", 0), 0u);
  EXPECT_TRUE(Contains(
      text,
      "from `some-machine/2024-01-02-abc123-quick.json` (quick suite, commit "
      "`abc123`, 2024-01-02T03:04:05+00:00)"));
  const std::string env = Section(text, "## Environment");
  EXPECT_TRUE(Contains(env, "| herdbench commit | `abc123` |"));
  EXPECT_TRUE(Contains(env, "| backend `lm` | `built-in` |"));
  EXPECT_TRUE(Contains(env, "| iteration cap (k_max removed) | `1000` |"));
  EXPECT_TRUE(Contains(
      Section(text, "## Table II for every backend and settings profile"),
      "safety cap: 1000 iterations"));
}

TEST(FormatReport, SameInputGivesTheSameText) {
  const std::string text = CraftedFile();
  const results::BenchmarkResults a = Parse(text), b = Parse(text);
  const ResultsIndex index_a(a), index_b(b);
  const std::string first = FormatReport(index_a, Links(true));
  EXPECT_EQ(first, FormatReport(index_b, Links(true)));
  EXPECT_EQ(first, FormatReport(index_a, Links(true)));
  EXPECT_EQ(Report(false), Report(false));
}

TEST(FormatReport, FigureLinksOnlyWithFigures) {
  const std::string with = Report(true);
  EXPECT_TRUE(Contains(with, "](figures/performance-profile.png)"));
  EXPECT_TRUE(Contains(with, "](figures/scaling.png)"));
  EXPECT_TRUE(Contains(with, "](figures/fig2-trajectories.png)"));
  EXPECT_TRUE(Contains(with, "](figures/fig3-action-difference.png)"));
  EXPECT_TRUE(Contains(with, "](figures/fig4-time-varying.png)"));
  EXPECT_TRUE(Contains(with, "\n## Figures\n"));

  const std::string without = Report(false);
  EXPECT_FALSE(Contains(without, "!["));
  EXPECT_FALSE(Contains(without, ".png"));
  EXPECT_FALSE(Contains(without, "\n## Figures\n"));
  // Everything else is the same.
  EXPECT_EQ(
      Section(without, "## Table II for every backend and settings profile"),
      Section(with, "## Table II for every backend and settings profile"));
}

TEST(FormatReport, FileWithoutBenchmarksStillFormats) {
  // The reader refuses an empty "benchmarks" array; the formatter still
  // copes with results that hold none.
  results::BenchmarkResults results;
  results.source = "t.json";
  results.context["solvers"] = "lm";
  const ResultsIndex index(results);
  const std::string text = FormatReport(index, Links(false));
  EXPECT_TRUE(Contains(text, "| paper (MATLAB) | — | yes | 1800 |"));
  EXPECT_EQ(BackendRows(Section(text, "### Inverse, T = 10 ms"), "lm"),
            (std::vector<std::string>{
                "| `lm` | warm-start | missing |  |  |  |  |  |  |  |  |  |  |",
                "| `lm` | library-defaults | missing |  |  |  |  |  |  |  |  "
                "|  |  |"}));
  EXPECT_FALSE(Contains(text, "## Benchmarks that did not run"));
}

}  // namespace
}  // namespace herdbench::report

namespace herdbench::report {
namespace {

TEST(FormatReport, BarrierCertificateQpTableAndGoal) {
  const std::string counters =
      "\"changed\": 0.75, \"success\": 1, \"active\": 8.6, "
      "\"qp_iterations\": 9.5, \"N\": 8, \"constraints\": 28";
  // active-set at N = 8: 0.015 ms per certificate (the goal is 20 µs).
  const results::BenchmarkResults results = results::ParseBenchmarkResults(
      testing::ResultsFile(
          testing::Concat({testing::Repetitions("qp/barrier/active-set/N:8", 3,
                                                counters, 0.015, 0.0),
                           testing::Repetitions("qp/barrier/nlopt-slsqp/N:8", 3,
                                                counters, 0.060, 0.0)})),
      "qp.json");
  const ResultsIndex index(results);
  ReportLinks links;
  links.results_file = "qp.json";
  const std::string text = FormatReport(index, links);
  EXPECT_NE(text.find("### Barrier-certificate QP"), std::string::npos);
  EXPECT_NE(text.find("| `active-set` | 8 | 28 | 15.0 | 8.60 | 9.50 | 0.75 | "
                      "1.00 |"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("| `nlopt-slsqp` | 8 | 28 | 60.0 |"), std::string::npos);
  EXPECT_NE(text.find("barrier certificate ≤ 20 µs at N = 8 (`active-set`, "
                      "wall time per certificate) | 15.0 µs | met |"),
            std::string::npos)
      << text;
}

TEST(FormatReport, FilteredRunLinksOnlyTheFiguresItHasDataFor) {
  // Only QP benchmarks: no scaling points and no Table II closed loops, so
  // plot_figures.py draws neither figure and the report links neither.
  const results::BenchmarkResults results = results::ParseBenchmarkResults(
      testing::ResultsFile(testing::Repetitions("qp/barrier/active-set/N:8", 1,
                                                "\"success\": 1", 0.015, 0.0)),
      "qp.json");
  const ResultsIndex index(results);
  const std::string text = FormatReport(index, Links(true));
  EXPECT_FALSE(Contains(text, "scaling.png")) << text;
  EXPECT_FALSE(Contains(text, "performance-profile.png")) << text;
  EXPECT_TRUE(
      Contains(text, "No Table II closed-loop benchmarks in this file."));
  // The trajectory figures come from the run's own figure runs: still linked.
  EXPECT_TRUE(Contains(text, "](figures/fig2-trajectories.png)"));
}

}  // namespace
}  // namespace herdbench::report
