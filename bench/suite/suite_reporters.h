#pragma once

// The reporters the suite's programs (`herdbench run`, herdbench-bench)
// write Google Benchmark's output through, so that a benchmark's name is
// what it measures and nothing else.
//
// Google Benchmark 1.7.1 appends the run settings to every name
// (/min_time:X, /iterations:N, /repeats:N, /manual_time, /real_time,
// /threads:N), so two runs with different settings, or tools such as
// compare.py, see different benchmarks. These reporters clear those parts
// of each run's name before writing it; the settings are in the context
// instead (suite_* keys and run_settings, benchmark_suite.h).
//
// SuiteJsonReporter also keeps benchmarks that did not run (SkipWithError:
// a backend not built in, a size it cannot take) out of "benchmarks": they
// go to a top-level array written after it,
//   "skipped": [{"name": ..., "error_message": ..., "position": P}, ...]
// one element per benchmark, in run order; P is the benchmark's place in the
// run (0-based, counting every benchmark that ran or was skipped before it).
// results::LoadBenchmarkResults reads them back as errored entries at their
// places.

#include <benchmark/benchmark.h>

#include <string>
#include <utility>
#include <vector>

namespace herdbench::bench {

/// The context value "run_settings": for each family (first name
/// component) of `registered_names` (Google Benchmark's full names, with
/// their settings parts, as the registry lists them), each distinct
/// settings part with its number of benchmarks, e.g.
/// "closed_loop: iterations:1/repeats:5 (40); scaling: min_time:0.200/
/// repeats:5/manual_time (24)". Families in order of first appearance.
std::string RunSettingsSummary(
    const std::vector<std::string>& registered_names);

/// `run` with the settings parts of its name removed (function name and
/// arguments kept).
benchmark::BenchmarkReporter::Run WithoutRunSettings(
    const benchmark::BenchmarkReporter::Run& run);

/// The JSON file reporter (pass as RunSpecifiedBenchmarks' file reporter,
/// with --benchmark_out set).
class SuiteJsonReporter final : public benchmark::JSONReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override;
  void Finalize() override;

 private:
  struct Skipped {
    std::string name, error_message;
    int position = 0;
  };
  std::vector<Skipped> skipped_;
  std::string last_name_;  ///< the benchmark the last run belonged to
  int benchmarks_ = 0;     ///< distinct benchmarks seen so far
};

/// The console reporter of herdbench-bench, with the same names.
class SuiteConsoleReporter final : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override;
};

}  // namespace herdbench::bench
