// `herdbench report` in time linear in the number of benchmark entries: it
// used to fold each benchmark's repetitions by scanning the whole file once
// per benchmark (30 000 entries took seconds, 100 000 more than 30 s).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "bench/report/report_data.h"
#include "bench/results/benchmark_results.h"
#include "tests/compare/results_json.h"
#include "tests/support/bounded_run.h"
#include "tests/support/test_paths.h"

namespace herdbench::report {
namespace {

namespace fs = std::filesystem;

TEST(ReportScaling, TheIndexOfTwoHundredThousandBenchmarksIsBuiltInOnePass) {
  results::BenchmarkResults results;
  results.source = "generated.json";
  for (int i = 0; i < 200000; ++i) {
    results::BenchmarkEntry e;
    e.name = e.run_name = e.base_name =
        "closed_loop/generated/" + std::to_string(i);
    e.run_type = "iteration";
    e.repetition_index = 0;
    e.real_time_s = 1e-3;
    e.counters["k_mean"] = i;
    results.entries.push_back(std::move(e));
  }
  // Generous: one pass takes well under a second; the scan per benchmark
  // compares 2 * 10^10 names.
  const auto r = testing::RunBounded(
      [&] {
        const ResultsIndex index(results);
        return index.Get("closed_loop/generated/199999").Get("k_mean") == 199999
                   ? 0
                   : 1;
      },
      60, 4096);
  EXPECT_TRUE(r.finished) << "timed out: " << r.timed_out;
  EXPECT_EQ(r.exit_code, 0);
}

TEST(ReportScaling, TheCommandReportsOneHundredThousandEntries) {
  const std::string dir = testing::MakeTempDir("report-scaling");
  std::vector<std::string> entries;
  for (int i = 0; i < 100000; ++i) {
    entries.push_back(
        testing::Repetition("closed_loop/generated/" + std::to_string(i), 0, 1,
                            "\"k_mean\": 3, \"success\": 1"));
  }
  const std::string input = dir + "/results.json";
  std::ofstream(input) << testing::ResultsFile(entries);
  // Generous for a sanitizer build; the quadratic report needed minutes.
  const auto r = testing::RunCommandBounded(
      testing::CliPath(),
      {"report", input, "--no-figures", "--out", dir + "/REPORT.md"}, 240,
      4096);
  EXPECT_TRUE(r.finished) << "timed out " << r.timed_out << ", too big "
                          << r.too_big;
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir + "/REPORT.md"));
  if (!HasFailure()) fs::remove_all(dir);
}

}  // namespace
}  // namespace herdbench::report
