#pragma once

// One results file as the history shows it: where it is, which commit and
// date measured it, and what kind of run it was, read from its JSON
// context (the keys `herdbench run`, the shards and `herdbench merge`
// write; docs/benchmarks.md).

#include <string>

#include "bench/results/benchmark_results.h"

namespace herdbench::history {

struct HistoryRun {
  std::string path;    ///< the file, as found under the results folder
  std::string file;    ///< its name (no folder)
  std::string commit;  ///< context "herdbench_commit", "unknown" when absent
  std::string date;    ///< context "date" as written (ISO 8601)
  /// `date` as seconds since 1970-01-01 UTC (the ordering key).
  long long date_utc_s = 0;
  /// "quick" or "full" (context "suite_mode"; "unknown mode" when absent),
  /// then ", shard K/N" (shard_index, shard_count), ", merged from N
  /// shards" (merged_from_shards) and ", filtered: REGEX" (the run's
  /// --filter: results::RunFilter, else the shard's shard_filter; when not
  /// empty), in that order.
  std::string kind;
  /// The suite settings of the context that decide what was measured, as
  /// "key value" pairs joined by ", " (absent keys left out).
  std::string setup;
  int benchmarks = 0;  ///< distinct base names (BenchmarkResults::BaseNames)
};

/// Describes `results`, read from `path`. Throws results::ResultsError
/// naming the file when the context has no "date" or one that is not an
/// ISO 8601 date and time ("2026-12-22T11:26:32+00:00"; a "Z" or no zone
/// reads as UTC, fractions of a second are ignored).
HistoryRun DescribeRun(const results::BenchmarkResults& results,
                       const std::string& path);

/// Seconds since 1970-01-01 UTC of an ISO 8601 date and time (see above);
/// false when `text` is not one.
bool ParseContextDate(const std::string& text, long long* utc_seconds);

/// The order of the history: by date, then commit, then file name.
bool RunsInOrder(const HistoryRun& a, const HistoryRun& b);

}  // namespace herdbench::history
