#pragma once

// Expected cost (wall seconds) of each benchmark of the suite, the weights
// `herdbench run --shard K/N` balances (shard_plan.h).
//
// The source is a results file of an earlier run (by default the newest
// results/<machine>/<date>-<commit>[-quick].json of the same mode, else of
// the other mode; shard files are never used), so costs are deterministic
// given the repository. For each benchmark instance (a Google Benchmark name
// with its suffixes), from the source's repetitions of the same base name:
//   t_iter   = mean real time of one loop iteration (seconds),
//   rep      = mean iterations x real time of one repetition,
//   per-repetition cost = rep                 without a min_time suffix,
//                         max(X, t_iter) + t_iter with min_time:X (the
//                         final run lasts at least X; Google Benchmark
//                         first times one iteration to size it),
//   cost = per-repetition cost x repeats:N of the instance (1 if absent),
// and for the replay family t_iter and rep are scaled by the source's
// replay_stride over the current one (replay solves every stride-th sample).
// A name the source lacks (a new benchmark or family) gets the median
// per-repetition cost of its family (first path component) in the source,
// else the median over the whole source, else 1 s. Every cost is at least
// kMinimumCost so no shard is empty.

#include <string>
#include <vector>

#include "bench/results/benchmark_results.h"

namespace herdbench::bench {

constexpr double kMinimumCost = 1e-3;

/// The default cost file in `machine_dir`: the lexicographically greatest
/// (newest date) `<date>-<commit>[-quick].json` whose mode matches `quick`,
/// else the greatest of the other mode; "" when none. Only whole runs are
/// picked: names with "-filtered" or "-shard-" never match, and a file
/// whose context says it is filtered or a shard
/// (results/run_coverage.h), or that cannot be read, is passed over.
std::string FindCostFile(const std::string& machine_dir, bool quick);

/// Refuses (std::invalid_argument naming --shard-costs and the file) a cost
/// source that is not a whole run of the suite.
void CheckCostSource(const results::BenchmarkResults& source);

/// Expected costs of `instance_names` (see above). `source` may be null (no
/// results: every per-repetition cost is 1 s). `replay_stride` is the
/// current run's.
std::vector<double> EstimateCosts(
    const std::vector<std::string>& instance_names,
    const results::BenchmarkResults* source, int replay_stride);

}  // namespace herdbench::bench
