#pragma once

// A Google Benchmark display reporter for long suite runs: one line per
// finished benchmark with its position, elapsed time, the median time of its
// repetitions and its key counters; errors are shown, never hidden. The JSON
// file is written by Google Benchmark's own file reporter.

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

namespace herdbench::report {

class ProgressReporter final : public benchmark::BenchmarkReporter {
 public:
  /// `total`: the number of benchmarks that will be reported.
  ProgressReporter(int total, std::FILE* out);

  bool ReportContext(const Context& context) override;
  void ReportRuns(const std::vector<Run>& runs) override;
  void Finalize() override;

  int errors() const { return errors_; }

 private:
  int total_;
  int done_ = 0;
  int errors_ = 0;
  std::FILE* out_;
  std::chrono::steady_clock::time_point start_;
  // The benchmark in progress (its repetitions arrive one call each).
  std::vector<double> times_;
  std::string error_;
  Run last_;
  bool has_last_ = false;
};

}  // namespace herdbench::report
