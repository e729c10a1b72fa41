#pragma once

// A Google Benchmark display reporter for long suite runs: one line per
// finished benchmark with its position, elapsed time, the expected remaining
// time, the median time of its repetitions and its key counters; errors are
// shown, never hidden. The JSON file is written by the suite's file reporter
// (bench/suite/suite_reporters.h).

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace herdbench::report {

class ProgressReporter final : public benchmark::BenchmarkReporter {
 public:
  /// `total`: the number of benchmarks that will be reported. `costs`: the
  /// expected cost (s) of each of them by name without run settings
  /// (bench/shard/shard_costs.h); the ETA weighs finished benchmarks by
  /// these, or counts them when a name has none.
  ProgressReporter(int total, std::FILE* out,
                   std::map<std::string, double> costs = {});

  bool ReportContext(const Context& context) override;
  void ReportRuns(const std::vector<Run>& runs) override;
  void Finalize() override;

  int errors() const { return errors_; }

 private:
  int total_;
  int done_ = 0;
  std::map<std::string, double> costs_;
  double total_cost_ = 0, done_cost_ = 0;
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
