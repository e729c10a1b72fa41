// End-to-end tests of `herdbench report` and `herdbench run` (the real
// command): the files they write, exit code 2 with a message naming the file
// on bad input, and previous outputs left untouched by a failing call.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "bench/report/report_data.h"
#include "bench/report/report_markdown.h"
#include "bench/results/benchmark_results.h"
#include "bench/suite/benchmark_suite.h"
#include "tests/compare/results_json.h"
#include "tests/support/run_command.h"
#include "tests/support/test_paths.h"

namespace herdbench::report {
namespace {

namespace fs = std::filesystem;
using ::herdbench::testing::CommandResult;

CommandResult RunCli(const std::vector<std::string>& args) {
  return testing::RunCommand(testing::CliPath(), args);
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void WriteFile(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

bool Contains(const std::string& text, const std::string& needle) {
  return text.find(needle) != std::string::npos;
}

/// File names in `dir`, sorted.
std::vector<std::string> Listing(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

/// A small results file: one Table II run, one replay run, with a NaN.
std::string CraftedResults() {
  return testing::ResultsFile(
      {testing::Repetition(
           "closed_loop/table1-inverse/implicit/lm/warm-start/T:10/"
           "iterations:1/repeats:1",
           0, 40,
           "\"tau_mean\": 2e-06, \"k_mean\": 3, \"success\": 1, "
           "\"tau_std\": NaN"),
       testing::Repetition("replay/table1-inverse/lm/warm-start/min_time:0.200/"
                           "repeats:1/manual_time",
                           0, 5, "\"tau_median\": 3e-06, \"tau_sgm\": 3e-06")},
      "\"suite_mode\": \"quick\", \"iteration_cap\": \"1000\", "
      "\"solvers\": \"lm,kinsol\"");
}

bool PythonHasMatplotlib() {
  return testing::RunCommand("/usr/bin/python3", {"-c", "import matplotlib"})
             .exit_code == 0;
}

class ReportCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::MakeTempDir(
        std::string("report-") +
        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    results_ = dir_ + "/crafted.json";
    report_ = dir_ + "/REPORT.md";
    WriteFile(results_, CraftedResults());
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  std::string dir_, results_, report_;
};

TEST_F(ReportCli, WritesTheReport) {
  const CommandResult r =
      RunCli({"report", results_, "--no-figures", "--out", report_});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(Contains(r.out, report_)) << r.out;
  ASSERT_TRUE(fs::is_regular_file(report_));
  // Exactly FormatReport of the file, linked relative to the report.
  const results::BenchmarkResults results =
      results::ParseBenchmarkResults(CraftedResults(), "crafted.json");
  const ResultsIndex index(results);
  ReportLinks links;
  links.results_file = "crafted.json";
  links.figures_dir = "figures";
  links.figures = false;
  EXPECT_EQ(ReadFile(report_), FormatReport(index, links));
  // Nothing else beside it: no figures, no temporary files.
  EXPECT_EQ(Listing(dir_),
            (std::vector<std::string>{"REPORT.md", "crafted.json"}));
}

TEST_F(ReportCli, ReplacesAnExistingReport) {
  WriteFile(report_, "old report\n");
  const CommandResult r =
      RunCli({"report", results_, "--no-figures", "--out", report_});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(ReadFile(report_).rfind("# herdbench benchmark report\n", 0), 0u);
}

TEST_F(ReportCli, MissingResultsFile) {
  const std::string missing = dir_ + "/no-such-results.json";
  const CommandResult r =
      RunCli({"report", missing, "--no-figures", "--out", report_});
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_TRUE(Contains(r.err, missing)) << r.err;
  EXPECT_FALSE(fs::exists(report_));
}

TEST_F(ReportCli, ResultsFileThatIsNotJson) {
  const std::string bad = dir_ + "/not-json.json";
  WriteFile(bad, "this is not { JSON\n");
  const CommandResult r =
      RunCli({"report", bad, "--no-figures", "--out", report_});
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_TRUE(Contains(r.err, bad)) << r.err;
  EXPECT_FALSE(fs::exists(report_));
}

TEST_F(ReportCli, JsonWithoutBenchmarks) {
  const std::string bad = dir_ + "/no-benchmarks.json";
  WriteFile(bad, "{\"context\": {}}\n");
  const CommandResult r =
      RunCli({"report", bad, "--no-figures", "--out", report_});
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_TRUE(Contains(r.err, bad)) << r.err;
  EXPECT_TRUE(Contains(r.err, "benchmarks")) << r.err;
  EXPECT_FALSE(fs::exists(report_));
}

TEST_F(ReportCli, UnwritableReportFolder) {
  // A file where the report's folder should be.
  const std::string blocker = dir_ + "/blocker";
  WriteFile(blocker, "keep me");
  const CommandResult r = RunCli(
      {"report", results_, "--no-figures", "--out", blocker + "/REPORT.md"});
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_TRUE(Contains(r.err, blocker)) << r.err;
  EXPECT_EQ(ReadFile(blocker), "keep me");
}

TEST_F(ReportCli, FailingCallLeavesTheOldReportUntouched) {
  const std::string old = "# old report\nkeep me byte for byte\n";
  WriteFile(report_, old);
  const std::string bad = dir_ + "/not-json.json";
  WriteFile(bad, "[1, 2");
  for (const std::string& input : {bad, dir_ + "/missing.json"}) {
    const CommandResult r =
        RunCli({"report", input, "--no-figures", "--out", report_});
    EXPECT_EQ(r.exit_code, 2) << input << r.out << r.err;
    EXPECT_EQ(ReadFile(report_), old) << input;
  }
  EXPECT_EQ(Listing(dir_), (std::vector<std::string>{
                               "REPORT.md", "crafted.json", "not-json.json"}));
}

TEST_F(ReportCli, FiguresWithoutTrajectoriesFailAndKeepTheOldReport) {
  if (!PythonHasMatplotlib()) {
    GTEST_SKIP() << "/usr/bin/python3 cannot import matplotlib";
  }
  const std::string old = "# old report\n";
  WriteFile(report_, old);
  const CommandResult r = RunCli({"report", results_, "--out", report_});
  EXPECT_NE(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(Contains(r.err, dir_ + "/crafted-trajectories")) << r.err;
  EXPECT_EQ(ReadFile(report_), old);
  // No figures folder, no staging folders left behind.
  EXPECT_EQ(Listing(dir_),
            (std::vector<std::string>{"REPORT.md", "crafted.json"}));
}

TEST_F(ReportCli, UnknownFigureFormatIsRefused) {
  const CommandResult r =
      RunCli({"report", results_, "--formats", "png,jpg", "--out", report_});
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_TRUE(Contains(r.err, "--formats")) << r.err;
  EXPECT_TRUE(Contains(r.err, "'jpg'")) << r.err;
  EXPECT_TRUE(Contains(r.err, "png, pdf, svg")) << r.err;
  EXPECT_EQ(Listing(dir_), (std::vector<std::string>{"crafted.json"}));
}

TEST_F(ReportCli, FiguresInEveryRequestedFormat) {
  if (!PythonHasMatplotlib()) {
    GTEST_SKIP() << "/usr/bin/python3 cannot import matplotlib";
  }
  // The committed run's figure trajectories (Figs. 2-6) with the crafted
  // results; png is always written, the report links it.
  const std::string trajectories = testing::SourcePath(
      "results/amd-epyc-2c/2026-12-22-6c8f15ae12b9-trajectories");
  const CommandResult r =
      RunCli({"report", results_, "--formats", "svg,pdf", "--trajectories",
              trajectories, "--out", report_});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  for (const std::string figure :
       {"fig2-trajectories", "fig4-time-varying", "fig5-robotarium"}) {
    const std::string base = dir_ + "/figures/" + figure;
    EXPECT_EQ(ReadFile(base + ".png").substr(0, 4), "\x89PNG") << figure;
    EXPECT_EQ(ReadFile(base + ".pdf").substr(0, 5), "%PDF-") << figure;
    EXPECT_TRUE(Contains(ReadFile(base + ".svg"), "<svg")) << figure;
  }
  // The report links the PNGs only.
  EXPECT_TRUE(Contains(ReadFile(report_), "figures/fig5-robotarium.png"));
  EXPECT_FALSE(Contains(ReadFile(report_), ".svg"));
}

// A filtered run is named as one and writes its report beside its results:
// the committed report (here dir_/REPORT.md) is never replaced by a mostly
// empty one.
TEST_F(ReportCli, RunWritesResultsTrajectoriesAndReport) {
  const std::string committed = "# the whole run's report\n";
  WriteFile(report_, committed);
  const CommandResult r =
      RunCli({"run", "--filter", "^jacobian/inverse/analytic/m:5,n:5",
              "--quick", "--no-figures", "--results-dir", dir_});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const std::string machine = bench::MachineSlug();
  const std::string machine_dir = dir_ + "/" + machine;
  ASSERT_TRUE(fs::is_directory(machine_dir)) << machine_dir;
  // <date>-<commit>-quick-filtered.json, its -trajectories and -report
  // folders, nothing else.
  const std::vector<std::string> files = Listing(machine_dir);
  ASSERT_EQ(files.size(), 3u) << ::testing::PrintToString(files);
  std::string json;
  for (const std::string& f : files) {
    if (fs::path(f).extension() == ".json") json = f;
  }
  ASSERT_GT(json.size(), 11u) << ::testing::PrintToString(files);
  // YYYY-MM-DD- (no std::regex: GCC 12 under ASan warns inside <regex>).
  const std::string date = json.substr(0, 11);
  bool date_shaped = true;
  for (std::size_t i = 0; i < date.size(); ++i) {
    const bool dash = i == 4 || i == 7 || i == 10;
    date_shaped =
        date_shaped &&
        (dash ? date[i] == '-'
              : std::isdigit(static_cast<unsigned char>(date[i])) != 0);
  }
  EXPECT_TRUE(date_shaped) << json;
  EXPECT_EQ(json.substr(11), bench::GitCommit() + "-quick-filtered.json");
  const std::string stem = json.substr(0, json.size() - 5);
  EXPECT_EQ(files, (std::vector<std::string>{stem + "-report",
                                             stem + "-trajectories", json}));
  EXPECT_TRUE(Contains(r.out, machine_dir + "/" + json)) << r.out;

  const results::BenchmarkResults results =
      results::LoadBenchmarkResults(machine_dir + "/" + json);
  EXPECT_EQ(results.BaseNames(),
            std::vector<std::string>{"jacobian/inverse/analytic/m:5,n:5"});
  EXPECT_EQ(results.Context("suite_mode"), "quick");
  EXPECT_EQ(results.Context("machine"), machine);
  EXPECT_EQ(results.Context("benchmark_filter"),
            "^jacobian/inverse/analytic/m:5,n:5");

  const std::vector<std::string> trajectories =
      Listing(machine_dir + "/" + stem + "-trajectories");
  // The paper's 3 scenarios x 2 designs, the 5 Robotarium experiments and
  // their evader models.
  ASSERT_EQ(trajectories.size(), 12u) << ::testing::PrintToString(trajectories);
  for (const std::string& name : trajectories) {
    if (name == "robotarium-models.csv") continue;
    EXPECT_EQ(name.rfind("trajectory-", 0), 0u) << name;
    EXPECT_EQ(name.substr(name.size() - 4), ".csv") << name;
  }

  const std::string beside = machine_dir + "/" + stem + "-report/REPORT.md";
  EXPECT_TRUE(Contains(r.out, "report: " + beside)) << r.out;
  const std::string report = ReadFile(beside);
  EXPECT_EQ(report.rfind("# herdbench benchmark report\n", 0), 0u);
  EXPECT_TRUE(Contains(report, "from `../" + json + "`")) << report;
  EXPECT_TRUE(
      Contains(report,
               "**Not a whole run:** this file is a filtered run "
               "(benchmark_filter '^jacobian/inverse/analytic/m:5,n:5')"))
      << report;
  EXPECT_FALSE(Contains(report, "!["));
  EXPECT_EQ(ReadFile(report_), committed);
  std::vector<std::string> expected = {"REPORT.md", "crafted.json", machine};
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(Listing(dir_), expected);

  // `herdbench report` on it without --out writes beside it as well.
  WriteFile(beside, "stale\n");
  const CommandResult again =
      RunCli({"report", machine_dir + "/" + json, "--no-figures"});
  ASSERT_EQ(again.exit_code, 0) << again.out << again.err;
  EXPECT_TRUE(Contains(again.out, "is a filtered run")) << again.out;
  EXPECT_EQ(ReadFile(beside), report);
  EXPECT_EQ(ReadFile(report_), committed);
}

TEST_F(ReportCli, RunWithoutAMatchingBenchmarkWritesNothing) {
  const CommandResult r = RunCli({"run", "--filter", "no-such-benchmark",
                                  "--no-figures", "--results-dir", dir_});
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_TRUE(Contains(r.err, "no benchmark matched")) << r.err;
  EXPECT_FALSE(fs::exists(dir_ + "/REPORT.md"));
  // No results file, partial or complete.
  const std::string machine_dir = dir_ + "/" + bench::MachineSlug();
  if (fs::exists(machine_dir)) {
    EXPECT_EQ(Listing(machine_dir), std::vector<std::string>{});
  }
  EXPECT_EQ(Listing(dir_).size(), fs::exists(machine_dir) ? 2u : 1u);
}

}  // namespace
}  // namespace herdbench::report
