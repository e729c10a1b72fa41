#pragma once

// The CI regression gate behind `herdbench compare`: a pure comparison of
// two results files (baseline, current) into rows with verdicts.
//
// Benchmarks are matched by base name (BenchmarkEntry::base_name) over their
// per-repetition ("iteration") entries; aggregates in the files are not read.
// A benchmark's repetitions are "successful" when error_occurred is false.
//
// Gates (a regression in any of them fails the comparison). Which counter
// gets which rule is the gate column of the metric schema
// (sim/metrics/metric_schema.h); today:
//  - deterministic counters, from the first successful repetition of each
//    side:
//      higher is worse: solver_iterations, residual_evals, jacobian_evals,
//                       k_mean, k_max_seen, failures;
//      lower is worse:  success, success_rate, stayed_success_rate;
//      final_error_max: worse when current > baseline + final_error_tolerance,
//                       better when current < baseline - tolerance.
//    Equality is exact, except for the means (solver_iterations,
//    residual_evals, jacobian_evals, k_mean, success_rate,
//    stayed_success_rate), equal within a relative 1e-9.
//    Repetitions of one side that disagree on one of these counters give a
//    warning row. A counter in the baseline but missing in current gives a
//    warning row; one new in current is ignored. A benchmark whose counter
//    "time_limited" is > 0 on either side (results a per-solve wall-time
//    limit decided, the testset/ family) gets warning rows instead of
//    regressions or improvements for these counters.
//  - instructions: counter "instructions" (median of the successful
//    repetitions): worse when current > baseline (1 + threshold), better when
//    current < baseline (1 - threshold).
//  - errored: successful in the baseline, every repetition errored in
//    current. The reverse is "new data"; errored on both sides is unchanged.
// Reported, never failing:
//  - deadline_misses (depends on wall time): a row when it changed;
//  - wall time: real_time in seconds per successful repetition: the change
//    of the median and a two-sided Mann–Whitney U test (mann_whitney.h),
//    effect size Cliff's delta (positive = current slower). Needs 2
//    repetitions per side.
// Missing data fails the gate (Gate::kMissing), so that a file stripped of
// its numbers cannot pass:
//  - a gated counter (deterministic or instructions) that is a number in the
//    baseline but NaN / null in current, or absent from current's entries;
//  - more than kMissingShare of the baseline's benchmarks absent from
//    current (one row for the file).
// CompareOptions::allow_missing turns both into warnings (a run of a subset
// on purpose, e.g. `herdbench baseline --solvers lm`). A gated counter NaN
// in the baseline gives an "n/a" row; NaN times are left out of the test.
// Benchmarks on one side only are listed as added / removed. Differing
// context "suite_mode" or "iteration_cap" gives a file-level warning.

#include <limits>
#include <string>
#include <vector>

#include "bench/compare/mann_whitney.h"
#include "bench/results/benchmark_results.h"

namespace herdbench::compare {

/// The share of the baseline's benchmarks that may be absent from current
/// without failing the gate (5 %: a benchmark renamed or retired before the
/// baseline is refreshed); more fails unless CompareOptions::allow_missing.
inline constexpr double kMissingShare = 0.05;

struct CompareOptions {
  /// Relative tolerance of the instructions gate (0.02 = 2 %), in [0, 1].
  double threshold_instructions = 0.02;
  /// Absolute tolerance of final_error_max, metres, >= 0.
  double final_error_tolerance = 1e-6;
  /// Significance level of the wall-time U test, in (0, 1].
  double alpha = 0.05;
  /// List every wall-time row (else only those with p < alpha) and the
  /// unchanged rows (errored on both sides, NaN on both sides).
  bool all = false;
  /// Accept missing data (see above) with warnings instead of failing.
  bool allow_missing = false;
  /// Keep the unchanged rows in ComparisonResult::rows. Off, they are only
  /// counted (ComparisonResult::unchanged_not_kept), which keeps the
  /// comparison of two large files small: most rows are unchanged.
  /// `herdbench compare` keeps them with --all only.
  bool keep_unchanged_rows = true;
};

/// Which gate a row belongs to.
enum class Gate {
  kDeterministic,
  kInstructions,
  kErrored,   ///< ok -> errored (and the status rows around it)
  kMissing,   ///< baseline data absent or NaN in current
  kWallTime,  ///< reported only
  kOther,     ///< deadline_misses, name collisions, partial errors
};

enum class Verdict {
  kRegression,    ///< fails the gate
  kImprovement,   ///< better beyond the gate's tolerance
  kWarning,       ///< the comparison may be unsound; does not fail
  kNotAvailable,  ///< NaN on one side: no verdict
  kNewData,       ///< errored in the baseline, works in current
  kReported,      ///< information: deadline_misses change, wall time p < alpha
  kUnchanged,     ///< listed only with CompareOptions::all
};

struct ComparisonRow {
  std::string benchmark;  ///< base name
  std::string metric;     ///< counter name, "real_time", "status", "name"
  Gate gate = Gate::kOther;
  Verdict verdict = Verdict::kUnchanged;
  /// Display text of the baseline, current and change columns.
  std::string baseline, current, change;
  /// Detail of the verdict column (may be empty).
  std::string note;
  /// The compared values where they are numbers (NaN otherwise); wall time:
  /// the medians in seconds.
  double baseline_value = std::numeric_limits<double>::quiet_NaN();
  double current_value = std::numeric_limits<double>::quiet_NaN();
  /// Wall-time rows: the test (a = baseline, b = current).
  MannWhitneyResult test;
};

struct ComparisonResult {
  std::string baseline_source, current_source;
  /// The context entries that say what was measured, e.g. "suite_mode quick,
  /// iteration_cap 1000, herdbench_commit 5f6d0556e28e" (absent ones left
  /// out).
  std::string baseline_setup, current_setup;
  /// File-level warnings (differing suite_mode / iteration_cap).
  std::vector<std::string> warnings;
  /// Ordered by benchmark (baseline order), then by metric.
  std::vector<ComparisonRow> rows;
  std::vector<std::string> added;    ///< only in current
  std::vector<std::string> removed;  ///< only in the baseline
  int matched = 0;                   ///< benchmarks on both sides
  /// Matched benchmarks whose repetitions cannot reach p < alpha.
  int underpowered = 0;
  /// Unchanged rows not kept (CompareOptions::keep_unchanged_rows off), in
  /// all and of the wall-time gate.
  int unchanged_not_kept = 0;
  int wall_time_unchanged_not_kept = 0;

  /// Rows of that verdict, including the unchanged ones not kept.
  int Count(Verdict verdict) const;
  int Regressions(Gate gate) const;
  bool failed() const { return Count(Verdict::kRegression) > 0; }
};

/// Compares `current` against `baseline`. Throws results::ResultsError
/// (unusable input) when a file has no per-repetition entries or when no
/// benchmark is on both sides.
ComparisonResult CompareBenchmarkResults(
    const results::BenchmarkResults& baseline,
    const results::BenchmarkResults& current, const CompareOptions& options);

}  // namespace herdbench::compare
