#pragma once

// The regression gate's rules, read from the metric schema
// (sim/metrics/metric_schema.h): which counters `herdbench compare` checks and how.
// The schema's gate column is the only place a counter becomes gated.

#include <vector>

namespace herdbench::compare {

enum class Direction { kHigherIsWorse, kLowerIsWorse, kFinalError };

/// A counter of the deterministic gate.
struct DeterministicMetric {
  const char* name;
  Direction direction;
  bool mean;  ///< compared within a relative 1e-9 (else exactly)
};

/// The schema's higher-is-worse rows, then its lower-is-worse rows, then
/// its final-error rows, each group in the schema's order (the order of a
/// benchmark's rows in the comparison).
const std::vector<DeterministicMetric>& DeterministicMetrics();

/// The counters of the instructions gate (median, --threshold-instructions).
const std::vector<const char*>& InstructionCounters();

/// The timed counters reported when they changed, never failing.
const std::vector<const char*>& ReportedCounters();

/// The counters whose value above 0 turns a benchmark's deterministic
/// verdicts into warnings (results a wall-time limit decided).
const std::vector<const char*>& TimeLimitedCounters();

}  // namespace herdbench::compare
