#pragma once

// The regression gate between two consecutive results files of one
// machine: `herdbench compare PREVIOUS CURRENT` with its default options
// (bench/compare/compare_results.h), its rows arranged per benchmark and
// counter so the history can mark each step of a series.
//
// The gate decides everything here; the history adds only what a row's
// absence means:
//  - a pair the gate warns about (context suite_mode, iteration_cap or
//    replay_stride differ, e.g. a quick run next to a full one), or cannot
//    compare at all (no benchmark in common), is not comparable: every step
//    of the pair is kNotComparable and the reasons are kept;
//  - a benchmark in one of the two files only is kAbsent;
//  - a counter with a gate row gets that row's verdict (the most severe of
//    its rows, see StepSeverity);
//  - a benchmark whose repetitions all errored on one side or both gets its
//    status row's verdict for every counter without a row of its own;
//  - a counter the gate reads (gate_rules.h) that is on both sides and has
//    no row is kUnchanged (the gate adds rows only for changes);
//  - any other counter (not gated, or new) is kNone.

#include <map>
#include <string>
#include <vector>

#include "bench/history/run_values.h"
#include "bench/results/benchmark_results.h"

namespace herdbench::history {

/// A step of a series: the gate's verdict on going from the previous file
/// to this one (compare::Verdict), or why there is none.
enum class Step {
  kNone,  ///< first file, or a counter the gate does not read
  kUnchanged,
  kRegression,
  kImprovement,
  kWarning,
  kNotAvailable,  ///< NaN on one side
  kNewData,       ///< errored in the previous file, works now
  kReported,      ///< wall time p < alpha, deadline_misses changed
  kNotComparable,
  kAbsent,
};

/// Lower is more severe: regression, improvement, warning, n/a, new data,
/// reported, unchanged, then the rest.
int StepSeverity(Step step);

/// One-letter code of a step in the site's data ("" for kNone): U R I W N
/// D P X A in the order of the enum.
const char* StepCode(Step step);

struct StepVerdict {
  Step step = Step::kNone;
  std::string note;  ///< the gate's note and values; "" when unchanged
};

struct PairVerdicts {
  bool comparable = true;
  /// Why not comparable: the gate's file-level warnings, or its error.
  std::vector<std::string> reasons;
  /// The gate's file-level rows (e.g. too many benchmarks missing).
  std::vector<std::string> notes;
  int regressions = 0, improvements = 0, warnings = 0, unchanged = 0;
  int matched = 0, added = 0, removed = 0;
  /// benchmark -> metric -> verdict of the gate's rows ("status" and
  /// "name" rows under those metrics).
  std::map<std::string, std::map<std::string, StepVerdict>> rows;
  /// Benchmarks whose status row is from the errored gate (one side or
  /// both errored): their verdict applies to the counters without rows.
  std::map<std::string, StepVerdict> errored;
};

/// Runs the gate on `previous` -> `current`. Never throws for a pair the
/// gate refuses (that pair is not comparable).
PairVerdicts ComparePair(const results::BenchmarkResults& previous,
                         const results::BenchmarkResults& current);

/// The step of `counter` of `benchmark` (rules above).
StepVerdict CounterStep(const PairVerdicts& pair, const std::string& benchmark,
                        const std::string& counter, const RunValues& previous,
                        const RunValues& current);

/// The step of the benchmark as a whole: its status / name rows (errored,
/// partly errored, several runs under one base name), else kAbsent,
/// kNotComparable, or kUnchanged when it is in both files.
StepVerdict BenchmarkStep(const PairVerdicts& pair,
                          const std::string& benchmark,
                          const RunValues& previous, const RunValues& current);

}  // namespace herdbench::history
