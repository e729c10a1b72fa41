#pragma once

// The values the history plots for one results file: per benchmark (its
// base name, BenchmarkEntry::base_name, so that names with and without
// Google Benchmark's option suffixes such as /min_time:0.020/repeats:5 are
// one benchmark) and per counter, the median over the benchmark's
// successful repetitions, the way the regression gate groups them
// (bench/compare/compare_values.h). Wall time is the counter "real_time",
// in seconds. Aggregate entries are not read.

#include <map>
#include <string>
#include <vector>

#include "bench/results/benchmark_results.h"

namespace herdbench::history {

/// The pseudo-counter of the wall time (seconds per repetition).
inline constexpr char kWallTimeCounter[] = "real_time";

struct BenchmarkValues {
  /// Every repetition errored: no values; `error` is the first message.
  bool errored = false;
  std::string error;
  /// Counter -> median of the successful repetitions' values (NaN when
  /// every value is NaN or null), kWallTimeCounter included.
  std::map<std::string, double> counters;
};

struct RunValues {
  std::vector<std::string> order;  ///< base names in file order
  std::map<std::string, BenchmarkValues> benchmarks;
};

/// The values of `results`. Throws results::ResultsError naming the file
/// when it has no per-repetition entries.
RunValues ExtractRunValues(const results::BenchmarkResults& results);

}  // namespace herdbench::history
