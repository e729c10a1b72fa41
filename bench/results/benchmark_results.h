#pragma once

// Reading Google Benchmark 1.7.1 JSON files (the suite's results, the CI
// baseline, instruction-count files) into one typed form, shared by
// `herdbench report` and `herdbench compare`.
//
// 1.7.1 writes user counters as flat keys of each benchmark entry and writes
// non-finite doubles as bare NaN / Infinity / -Infinity (not JSON). The
// parser accepts those tokens outside strings and reads them as the
// corresponding doubles; JSON null in a numeric field reads as NaN.
//
// A repeated key in an object is an error (1.7.1 writes one when a user
// counter is named like a fixed field; the suite's counters never are).

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <boost/container/flat_map.hpp>

namespace herdbench::results {

/// A results file that cannot be used: names the file, the field (JSON
/// path, e.g. "benchmarks[3].real_time") and what was expected.
/// what() is "FILE: field 'FIELD': MESSAGE" (field part omitted when empty).
class ResultsError : public std::runtime_error {
 public:
  ResultsError(std::string file, std::string field, std::string message);
  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }

 private:
  std::string file_, field_;
};

/// One entry of "benchmarks".
struct BenchmarkEntry {
  std::string name;      ///< as written, with Google Benchmark's suffixes
  std::string run_name;  ///< "run_name" (name without the aggregate suffix)
  /// run_name with Google Benchmark's option suffixes removed
  /// (/iterations:N, /repeats:N, /min_time:X, /manual_time, /real_time,
  /// /threads:N, and also /min_warmup_time:X, /process_time), e.g.
  /// "closed_loop/table1-inverse/implicit/lm/T:10".
  std::string base_name;
  std::string run_type;        ///< "iteration" or "aggregate"
  std::string aggregate_name;  ///< "mean", "median", "stddev", "cv", ... or ""
  int repetition_index = -1;   ///< -1 when absent
  int repetitions = 1;
  bool error_occurred = false;
  std::string error_message;
  /// From the file's "skipped" array (the benchmark did not run; see
  /// LoadBenchmarkResults), not from "benchmarks".
  bool skipped = false;
  double iterations = 0;  ///< the fixed field (benchmark loop iterations)
  /// In time_unit; NaN when absent from the entry.
  double real_time = 0, cpu_time = 0;
  std::string time_unit = "ns";            ///< "ns", "us", "ms" or "s"
  double real_time_s = 0, cpu_time_s = 0;  ///< the same, in seconds
  std::string label;
  /// Every key that is not a known Google Benchmark field, as a number
  /// (NaN for NaN / null), sorted by key: a flat map (one allocation per
  /// entry, not one per counter) keeps a large file's entries small.
  boost::container::flat_map<std::string, double> counters;

  bool is_aggregate() const { return run_type == "aggregate"; }
  /// counters[key], or `fallback` when absent.
  double Counter(const std::string& key, double fallback) const;
};

/// A whole results file.
struct BenchmarkResults {
  std::string source;  ///< file name used in messages
  /// Every context entry, numbers and booleans as their JSON text.
  std::map<std::string, std::string> context;
  std::vector<BenchmarkEntry> entries;

  /// Context value or `fallback`.
  std::string Context(const std::string& key,
                      const std::string& fallback = "") const;
  /// Distinct base names in order of first appearance.
  std::vector<std::string> BaseNames() const;
  /// The per-repetition ("iteration") entries of a benchmark, in order;
  /// errored repetitions included. A scan of every entry: code that asks
  /// for every benchmark groups the entries in one pass instead.
  std::vector<const BenchmarkEntry*> Repetitions(
      const std::string& base_name) const;
  /// The aggregate entry of that name ("mean", "median", ...) or nullptr.
  const BenchmarkEntry* Aggregate(const std::string& base_name,
                                  const std::string& aggregate_name) const;
};

/// Reads and validates a file. Throws ResultsError when the file cannot be
/// read, is not a regular file, is larger than 512 MiB or nested deeper
/// than 64 levels (sim/text/json_input.h), is not JSON (NaN/Infinity tokens
/// allowed), has no "benchmarks"
/// array, or an entry lacks a string "name", has a wrongly typed known
/// field, an unknown time_unit or run_type, a counter that is not a number
/// (or null), or a repeated key (see above). "context" is optional.
///
/// An optional top-level "skipped" array (the suite's reporter,
/// bench/suite/suite_reporters.h) lists benchmarks that did not run, as
/// {"name", "error_message", "position"}; each becomes one errored entry
/// (error_occurred, skipped, no times) placed where the benchmark ran: the
/// position-th distinct benchmark of the file. Without "position" it goes
/// after the others. Refused: a malformed element, a repeated name, a name
/// that also has entries, positions not increasing or beyond the file's
/// benchmarks. "benchmarks" may then be empty, but not the whole file.
BenchmarkResults LoadBenchmarkResults(const std::string& path);
/// Same, from text; `source` names it in messages. Memory: the typed
/// entries and one entry's document at a time (no document of the file).
BenchmarkResults ParseBenchmarkResults(const std::string& text,
                                       const std::string& source);

/// The base name of a Google Benchmark run name (see BenchmarkEntry): the
/// option components are removed from the end, in any order and number.
std::string StripBenchmarkSuffixes(const std::string& run_name);

}  // namespace herdbench::results
