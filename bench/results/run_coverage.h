#pragma once

// What part of the suite a results file holds, from its context: the whole
// suite, a filtered run (`herdbench run --filter`) or one shard of a run
// (`--shard K/N`). Readers that need a whole run (the default report, shard
// balancing) ask here rather than trusting the file's name.
//
// Context keys read: "benchmark_filter" (the --filter regex; absent in files
// written before it was recorded, which count as whole runs) and
// "shard_index" (present in shard files; a merge removes it and keeps
// benchmark_filter).

#include <string>

#include "bench/results/benchmark_results.h"

namespace herdbench::results {

/// The --filter the run had, "" for the whole suite.
std::string RunFilter(const BenchmarkResults& results);

/// "" when `results` is one whole run of the suite (not filtered, not a
/// shard); otherwise why not, for messages, e.g. "a filtered run
/// (benchmark_filter '^scaling/')".
std::string WhyNotAWholeRun(const BenchmarkResults& results);

}  // namespace herdbench::results
