#pragma once

// The pieces the comparison (compare_results.cc) is built from: how it
// prints values and changes, and one side of a matched benchmark (its
// repetitions, the successful ones, their counters). Internal to
// bench/compare/.

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "bench/results/benchmark_results.h"

namespace herdbench::compare {

// ---- Formatting ------------------------------------------------------------

/// `value` through the printf `format` (one double).
std::string Printf(const char* format, double value);
/// Integers without decimals, others to 10 significant digits; NaN,
/// Infinity, -Infinity as Google Benchmark writes them.
std::string FormatValue(double v);
/// Seconds in ns / us / ms / s, 4 significant digits.
std::string FormatSeconds(double s);
/// Relative change in percent; the absolute difference when the baseline
/// is 0; "n/a" when either value is not finite.
std::string FormatChange(double b, double c);
/// A p value, 2 significant digits.
std::string FormatP(double p);
/// A signed difference, 2 decimals.
std::string FormatDelta(double d);
/// "error: <message>" of the first errored repetition.
std::string ErrorText(const std::vector<const results::BenchmarkEntry*>& reps);

// ---- Values ----------------------------------------------------------------

/// Relative slack of the deterministic means (per-solve averages repeat run
/// to run up to the order of floating-point summation).
inline constexpr double kMeanSlack = 1e-9;

/// Equal (NaN equals NaN); `mean`: within kMeanSlack.
bool SameValue(double a, double b, bool mean);

/// Median of the non-NaN values; NaN when there are none.
double Median(std::vector<double> values);

/// One side of a matched benchmark.
struct Side {
  std::vector<const results::BenchmarkEntry*> all;  // every repetition
  std::vector<const results::BenchmarkEntry*> ok;   // the successful ones

  /// The first successful repetition has `counter`.
  bool Has(const std::string& counter) const;
  /// `counter` of the first successful repetition (NaN when absent).
  double First(const std::string& counter) const;
  /// `counter` of every successful repetition (NaN where absent).
  std::vector<double> Values(const std::string& counter) const;
  /// Wall time of every successful repetition, seconds.
  std::vector<double> RealTimes() const;
};

/// The per-repetition entries of a file by base name, in file order: one
/// pass, so matching stays O(n log n) in the number of entries. The keys
/// view the entries' base names (no copies): the results must outlive it.
using RepetitionIndex =
    std::map<std::string_view, std::vector<const results::BenchmarkEntry*>>;

RepetitionIndex IndexRepetitions(const results::BenchmarkResults& r);

/// The side of benchmark `name` (empty when the file does not have it).
Side MakeSide(const RepetitionIndex& index, std::string_view name);

/// Base names that have at least one per-repetition entry, in file order
/// (views of the entries' names). Throws ResultsError when the file has no
/// entries or only aggregates.
std::vector<std::string_view> RepeatedBenchmarks(
    const results::BenchmarkResults& r);

}  // namespace herdbench::compare
