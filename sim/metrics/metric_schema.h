#pragma once

// The metric schema: one table, one row per metric that herdbench writes
// anywhere (summary.json, the rows and aggregate of montecarlo.json, the
// benchmark counters) or that the regression gate reads. A row says what the
// metric is called in each of those places, its unit, whether it depends on
// wall time, how the gate (`herdbench compare`) treats it and how the report
// prints it. The writers, the gate, `herdbench list --metrics` (and through
// it tools/shard_equal.sh) and the report read their names and rules here,
// so a name typed twice cannot drift and a counter nobody declared fails
// tests/sim/metric_schema_test.cc. docs/contracts.md ("The metric schema")
// explains the columns and how to add a metric.
//
// Names are a contract: no key or counter is renamed here. A unit is a
// column of the row, not a suffix of its name; the names that already carry
// one (tau_mean_s, root_jump_p95_m, sgm_time_s, ...) keep it.

#include <cstddef>
#include <string>
#include <vector>

namespace herdbench::metrics {

/// One per row of kMetricSchema, in the table's order.
enum class Metric {
  // Per-solve counts (replay, scaling, direct/wrapped; closed loops give
  // run totals of the evaluations).
  kSolverIterations,
  kResidualEvals,
  kJacobianEvals,
  // RunMetrics, in summary.json's order.
  kFinalErrorNorm,
  kFinalErrorMax,
  kErrorAt,
  kSettlingTime,
  kSuccess,
  kKMean,
  kKStd,
  kKMaxSeen,
  kEtaMean,
  kEtaStd,
  kTauMean,
  kTauStd,
  kFailures,
  kDeadlineMisses,
  kStatusCounts,
  kRunStatus,
  kStoppedBy,
  kRootJumpP95,
  kSaturatedShare,
  kBranchSwitches,
  kSettledAndStayed,
  kStoppedAtSuccess,
  // The closed-loop families' other counters.
  kSamples,
  kSampleTime,
  kStatusShare,
  kStoppedByShare,
  // The Robotarium emulation.
  kOutsideArena,
  kTooClose,
  kWheelLimit,
  kBarrierActiveFraction,
  kBarrierFailures,
  kInitialisationTime,
  kMinPairDistance,
  // Monte Carlo aggregates.
  kRuns,
  kSuccesses,
  kSuccessRate,
  kSuccessCiLow,
  kSuccessCiHigh,
  kStayedSuccesses,
  kStayedSuccessRate,
  kStayedCiLow,
  kStayedCiHigh,
  kStopRuleSuccesses,
  kStopRuleSuccessRate,
  kStopRuleCiLow,
  kStopRuleCiHigh,
  kRunsOfClass,
  kSettledRuns,
  kCpuLimitedRuns,
  kRunCpuLimit,
  kMedianFinalErrorMax,
  kMedianSettlingTime,
  kMedianKMean,
  kMedianEtaMean,
  kMedianTauMean,
  kMedianRootJumpP95,
  kMedianSaturatedShare,
  kMedianBranchSwitches,
  kPerturb,
  kCpuTimePerRun,
  kVMax,
  // Per-solve statistics and the quality of returned points.
  kTauMedian,
  kTauSgm,
  kSolves,
  kResidualSgm,
  kMedianResidualUnsolved,
  kMedianStationarityUnsolved,
  kMedianStepFromStart,
  kQualitySolves,
  kQualityUnsolved,
  // The test set.
  kProblems,
  kNotApplicable,
  kApplicable,
  kSolved,
  kSgmTime,
  kSgmTimeSolved,
  kSgmIterations,
  kTimeLimited,
  kPasses,
  kGenerationTime,
  kClassApplicable,
  kClassSolved,
  kClassSuccessRate,
  kClassSgmTime,
  kClassSgmIterations,
  // Sizes and results of the per-operation families.
  kEvaders,
  kHerders,
  kFloorK,
  kStepNorm,
  kChanged,
  kActive,
  kQpIterations,
  kRobots,
  kConstraints,
  kMaxError,
  // The gate's instruction entries.
  kInstructions,
};

/// Whether a metric's value depends on wall time (and so on the machine's
/// load): a timed metric is never gated.
enum class MetricKind { kDeterministic, kTimed };

/// How a value is written: a real number, a whole number, a flag (a JSON
/// boolean; the counter is 1 or 0), or a record (an object or string in
/// summary.json that its writer builds; never a counter).
enum class ValueType { kReal, kCount, kFlag, kRecord };

/// Where a metric is in montecarlo.json: nowhere, a key of every row, or a
/// key of the aggregate.
enum class MonteCarloPlace { kNone, kRow, kAggregate };

/// Which closed-loop families the shared counter writer
/// (bench/suite/run_metric_counters.h) writes the metric for: none (the
/// family writes it itself, or no closed loop has it), every closed loop
/// (closed_loop/ and closed_loop/robotarium/), or closed_loop/ only
/// (closed_loop/robotarium/ never wrote it).
enum class RunCounter { kNone, kEveryClosedLoop, kClosedLoopOnly };

/// The counter value of a RunMetrics metric that is absent (the explicit
/// design's root tracking, a run that never settles): no counter, or -1 (a
/// NaN would not be JSON).
enum class WhenAbsent { kNoCounter, kMinusOne };

/// What `herdbench compare` does with the counter.
enum class GateRule {
  kNotGated,           ///< never read; `not_gated` says why
  kHigherIsWorse,      ///< any difference is a verdict, higher a regression
  kLowerIsWorse,       ///< any difference is a verdict, lower a regression
  kFinalError,         ///< higher beyond --final-error-tolerance regresses
  kInstructions,       ///< median beyond --threshold-instructions regresses
  kReportedIfChanged,  ///< a "reported" row when it changed, never failing
  kSuppressesVerdicts  ///< > 0 turns the benchmark's verdicts into warnings
};

/// When two values of a gated counter are equal.
enum class GateTolerance {
  kNone,                   ///< not compared for equality
  kExact,                  ///< counts and flags
  kRelative1e9,            ///< means: within a relative 1e-9
  kFinalErrorTolerance,    ///< within --final-error-tolerance (m)
  kInstructionsThreshold,  ///< within --threshold-instructions (relative)
};

struct MetricSpec {
  Metric id;
  /// The metric's name (unique; the counter's name where it has one).
  const char* name;
  /// SI unit or what is counted ("m", "s", "m/s", "share" for a fraction
  /// in [0, 1], "flag" for 1/0, "iterations", "samples", ...).
  const char* unit;
  MetricKind kind;
  ValueType type;
  /// The RunMetrics member it is read from ("" when none); RunMetricValue
  /// (sim/closed_loop/run_metric_values.h) reads it.
  const char* run_member;
  /// The key in summary.json ("" when none); summary.json lists these keys
  /// in the table's order.
  const char* summary_key;
  MonteCarloPlace montecarlo_place;
  /// The key in montecarlo.json's rows or aggregate ("" when none).
  const char* montecarlo_key;
  /// The benchmark counter ("" when none). A part in angle brackets stands
  /// for one or more characters other than ':' (status:<status>).
  const char* counter;
  RunCounter run_counter;
  WhenAbsent when_absent;
  GateRule gate;
  GateTolerance tolerance;
  /// The report's printf format for one value of it.
  const char* format;
  /// Why the gate does not read a deterministic counter ("" when it does,
  /// or when the metric has no counter or is timed).
  const char* not_gated;
};

namespace detail {
using K = MetricKind;
using V = ValueType;
using P = MonteCarloPlace;
using C = RunCounter;
using A = WhenAbsent;
using G = GateRule;
using T = GateTolerance;
/// A setting or a size of the benchmark, not a result of it.
inline constexpr char kSetting[] = "a setting or size of the benchmark";
/// A detail of a result whose headline value is gated.
inline constexpr char kDetail[] = "a detail of a gated result, not gated";
inline constexpr char kSpread[] = "a spread, not gated (its mean is)";
inline constexpr char kNotYet[] =
    "not gated: the committed baseline has not been shown to repeat it";
inline constexpr char kTracking[] =
    "root-tracking diagnostic, reported, not gated";
inline constexpr char kRobot[] = "Robotarium check, reported, not gated";
}  // namespace detail

// clang-format off
inline constexpr MetricSpec kMetricSchema[] = {
  // id, name, unit, kind, type, run member, summary key, Monte Carlo place,
  // Monte Carlo key, counter, run counter, when absent, gate, tolerance,
  // format, not gated because
  {Metric::kSolverIterations, "solver_iterations", "iterations", detail::K::kDeterministic, detail::V::kReal, "", "", detail::P::kNone, "", "solver_iterations", detail::C::kNone, detail::A::kNoCounter, detail::G::kHigherIsWorse, detail::T::kRelative1e9, "%.3g", ""},
  {Metric::kResidualEvals, "residual_evals", "evaluations", detail::K::kDeterministic, detail::V::kReal, "", "", detail::P::kNone, "", "residual_evals", detail::C::kNone, detail::A::kNoCounter, detail::G::kHigherIsWorse, detail::T::kRelative1e9, "%.3g", ""},
  {Metric::kJacobianEvals, "jacobian_evals", "evaluations", detail::K::kDeterministic, detail::V::kReal, "", "", detail::P::kNone, "", "jacobian_evals", detail::C::kNone, detail::A::kNoCounter, detail::G::kHigherIsWorse, detail::T::kRelative1e9, "%.3g", ""},
  {Metric::kFinalErrorNorm, "final_error_norm", "m", detail::K::kDeterministic, detail::V::kReal, "final_error_norm", "final_error_norm", detail::P::kNone, "", "final_error_norm", detail::C::kEveryClosedLoop, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.3g", "a norm over the evaders; final_error_max is gated"},
  {Metric::kFinalErrorMax, "final_error_max", "m", detail::K::kDeterministic, detail::V::kReal, "final_error_max", "final_error_max", detail::P::kRow, "final_error_max", "final_error_max", detail::C::kEveryClosedLoop, detail::A::kNoCounter, detail::G::kFinalError, detail::T::kFinalErrorTolerance, "%.3g", ""},
  {Metric::kErrorAt, "error_at", "m", detail::K::kDeterministic, detail::V::kRecord, "error_at", "error_at", detail::P::kNone, "", "", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.3g", ""},
  {Metric::kSettlingTime, "settling_time", "s", detail::K::kDeterministic, detail::V::kReal, "settling_time_s", "settling_time_s", detail::P::kRow, "settling_time_s", "settling_time", detail::C::kEveryClosedLoop, detail::A::kMinusOne, detail::G::kNotGated, detail::T::kNone, "%.3g", detail::kNotYet},
  {Metric::kSuccess, "success", "flag", detail::K::kDeterministic, detail::V::kFlag, "success", "success", detail::P::kRow, "success", "success", detail::C::kEveryClosedLoop, detail::A::kNoCounter, detail::G::kLowerIsWorse, detail::T::kExact, "%.0f", ""},
  {Metric::kKMean, "k_mean", "iterations", detail::K::kDeterministic, detail::V::kReal, "k_mean", "k_mean", detail::P::kRow, "k_mean", "k_mean", detail::C::kEveryClosedLoop, detail::A::kNoCounter, detail::G::kHigherIsWorse, detail::T::kRelative1e9, "%.3g", ""},
  {Metric::kKStd, "k_std", "iterations", detail::K::kDeterministic, detail::V::kReal, "k_std", "k_std", detail::P::kNone, "", "k_std", detail::C::kEveryClosedLoop, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.3g", detail::kSpread},
  {Metric::kKMaxSeen, "k_max_seen", "iterations", detail::K::kDeterministic, detail::V::kCount, "k_max_seen", "k_max_seen", detail::P::kNone, "", "k_max_seen", detail::C::kEveryClosedLoop, detail::A::kNoCounter, detail::G::kHigherIsWorse, detail::T::kExact, "%.0f", ""},
  {Metric::kEtaMean, "eta_mean", "m/s", detail::K::kDeterministic, detail::V::kReal, "eta_mean", "eta_mean", detail::P::kRow, "eta_mean", "eta_mean", detail::C::kEveryClosedLoop, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.3g", detail::kNotYet},
  {Metric::kEtaStd, "eta_std", "m/s", detail::K::kDeterministic, detail::V::kReal, "eta_std", "eta_std", detail::P::kNone, "", "eta_std", detail::C::kClosedLoopOnly, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.3g", detail::kSpread},
  {Metric::kTauMean, "tau_mean", "s", detail::K::kTimed, detail::V::kReal, "tau_mean_s", "tau_mean_s", detail::P::kRow, "tau_mean_s", "tau_mean", detail::C::kEveryClosedLoop, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.3g", ""},
  {Metric::kTauStd, "tau_std", "s", detail::K::kTimed, detail::V::kReal, "tau_std_s", "tau_std_s", detail::P::kNone, "", "tau_std", detail::C::kEveryClosedLoop, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.3g", ""},
  {Metric::kFailures, "failures", "samples", detail::K::kDeterministic, detail::V::kCount, "failures", "failures", detail::P::kRow, "failures", "failures", detail::C::kEveryClosedLoop, detail::A::kNoCounter, detail::G::kHigherIsWorse, detail::T::kExact, "%.0f", ""},
  {Metric::kDeadlineMisses, "deadline_misses", "samples", detail::K::kTimed, detail::V::kCount, "deadline_misses", "deadline_misses", detail::P::kNone, "", "deadline_misses", detail::C::kEveryClosedLoop, detail::A::kNoCounter, detail::G::kReportedIfChanged, detail::T::kNone, "%.0f", ""},
  {Metric::kStatusCounts, "status_counts", "samples", detail::K::kDeterministic, detail::V::kRecord, "status_counts", "status_counts", detail::P::kNone, "", "", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.0f", ""},
  {Metric::kRunStatus, "run_status", "status", detail::K::kDeterministic, detail::V::kRecord, "non_finite_state", "run_status", detail::P::kNone, "", "", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%s", ""},
  {Metric::kStoppedBy, "stopped_by", "samples", detail::K::kDeterministic, detail::V::kRecord, "stopped_by", "stopped_by", detail::P::kNone, "", "", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.0f", ""},
  {Metric::kRootJumpP95, "root_jump_p95_m", "m", detail::K::kDeterministic, detail::V::kReal, "root_jump_p95_m", "root_jump_p95_m", detail::P::kRow, "root_jump_p95_m", "root_jump_p95_m", detail::C::kEveryClosedLoop, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.3g", detail::kTracking},
  {Metric::kSaturatedShare, "saturated_share", "share", detail::K::kDeterministic, detail::V::kReal, "saturated_share", "saturated_share", detail::P::kRow, "saturated_share", "saturated_share", detail::C::kEveryClosedLoop, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.3g", detail::kTracking},
  {Metric::kBranchSwitches, "branch_switches", "samples", detail::K::kDeterministic, detail::V::kCount, "branch_switches", "branch_switches", detail::P::kRow, "branch_switches", "branch_switches", detail::C::kEveryClosedLoop, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.0f", detail::kTracking},
  {Metric::kSettledAndStayed, "settled_and_stayed", "flag", detail::K::kDeterministic, detail::V::kFlag, "settled_and_stayed", "", detail::P::kRow, "settled_and_stayed", "", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.0f", ""},
  {Metric::kStoppedAtSuccess, "stopped_at_success", "s", detail::K::kDeterministic, detail::V::kReal, "stopped_at_success_s", "stopped_at_success_s", detail::P::kRow, "stopped_at_success_s", "stopped_at_success", detail::C::kEveryClosedLoop, detail::A::kMinusOne, detail::G::kNotGated, detail::T::kNone, "%.3g", detail::kNotYet},
  {Metric::kSamples, "samples", "samples", detail::K::kDeterministic, detail::V::kCount, "", "", detail::P::kNone, "", "samples", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.0f", detail::kSetting},
  {Metric::kSampleTime, "T", "s", detail::K::kDeterministic, detail::V::kReal, "", "", detail::P::kNone, "", "T", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%g", detail::kSetting},
  {Metric::kStatusShare, "status", "share", detail::K::kDeterministic, detail::V::kReal, "", "", detail::P::kNone, "", "status:<status>", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.3g", detail::kDetail},
  {Metric::kStoppedByShare, "stopped_by_share", "share", detail::K::kDeterministic, detail::V::kReal, "", "", detail::P::kNone, "", "stopped_by:<label>", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.3g", detail::kDetail},
  {Metric::kOutsideArena, "outside_arena", "samples", detail::K::kDeterministic, detail::V::kCount, "", "", detail::P::kNone, "", "outside_arena", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.0f", detail::kRobot},
  {Metric::kTooClose, "too_close", "samples", detail::K::kDeterministic, detail::V::kCount, "", "", detail::P::kNone, "", "too_close", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.0f", detail::kRobot},
  {Metric::kWheelLimit, "wheel_limit", "samples", detail::K::kDeterministic, detail::V::kCount, "", "", detail::P::kNone, "", "wheel_limit", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.0f", detail::kRobot},
  {Metric::kBarrierActiveFraction, "barrier_active_fraction", "share", detail::K::kDeterministic, detail::V::kReal, "", "", detail::P::kNone, "", "barrier_active_fraction", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.3g", detail::kRobot},
  {Metric::kBarrierFailures, "barrier_failures", "samples", detail::K::kDeterministic, detail::V::kCount, "", "", detail::P::kNone, "", "barrier_failures", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.0f", detail::kRobot},
  {Metric::kInitialisationTime, "initialisation_time", "s", detail::K::kDeterministic, detail::V::kReal, "", "", detail::P::kNone, "", "initialisation_time", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.3g", "simulated time of the initialisation phase, reported, not gated"},
  {Metric::kMinPairDistance, "min_pair_distance", "m", detail::K::kDeterministic, detail::V::kReal, "", "", detail::P::kNone, "", "min_pair_distance", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.3g", detail::kRobot},
  {Metric::kRuns, "runs", "runs", detail::K::kDeterministic, detail::V::kCount, "", "", detail::P::kAggregate, "runs", "runs", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.0f", detail::kSetting},
  {Metric::kSuccesses, "successes", "runs", detail::K::kDeterministic, detail::V::kCount, "", "", detail::P::kAggregate, "successes", "successes", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.0f", "success_rate (successes / runs) is gated"},
  {Metric::kSuccessRate, "success_rate", "share", detail::K::kDeterministic, detail::V::kReal, "", "", detail::P::kAggregate, "success_rate", "success_rate", detail::C::kNone, detail::A::kNoCounter, detail::G::kLowerIsWorse, detail::T::kRelative1e9, "%.3g", ""},
  {Metric::kSuccessCiLow, "success_ci_low", "share", detail::K::kDeterministic, detail::V::kReal, "", "", detail::P::kNone, "", "success_ci_low", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.3g", "a function of successes and runs; success_rate is gated"},
  {Metric::kSuccessCiHigh, "success_ci_high", "share", detail::K::kDeterministic, detail::V::kReal, "", "", detail::P::kNone, "", "success_ci_high", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.3g", "a function of successes and runs; success_rate is gated"},
  {Metric::kStayedSuccesses, "stayed_successes", "runs", detail::K::kDeterministic, detail::V::kCount, "", "", detail::P::kAggregate, "stayed_successes", "stayed_successes", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.0f", "stayed_success_rate is gated"},
  {Metric::kStayedSuccessRate, "stayed_success_rate", "share", detail::K::kDeterministic, detail::V::kReal, "", "", detail::P::kAggregate, "stayed_success_rate", "stayed_success_rate", detail::C::kNone, detail::A::kNoCounter, detail::G::kLowerIsWorse, detail::T::kRelative1e9, "%.3g", ""},
  {Metric::kStayedCiLow, "stayed_ci_low", "share", detail::K::kDeterministic, detail::V::kReal, "", "", detail::P::kNone, "", "stayed_ci_low", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.3g", "a function of stayed_successes and runs; stayed_success_rate is gated"},
  {Metric::kStayedCiHigh, "stayed_ci_high", "share", detail::K::kDeterministic, detail::V::kReal, "", "", detail::P::kNone, "", "stayed_ci_high", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.3g", "a function of stayed_successes and runs; stayed_success_rate is gated"},
  {Metric::kStopRuleSuccesses, "stop_rule_successes", "runs", detail::K::kDeterministic, detail::V::kCount, "", "", detail::P::kAggregate, "stop_rule_successes", "stop_rule_successes", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.0f", "a count behind stop_rule_success_rate, not gated"},
  {Metric::kStopRuleSuccessRate, "stop_rule_success_rate", "share", detail::K::kDeterministic, detail::V::kReal, "", "", detail::P::kAggregate, "stop_rule_success_rate", "stop_rule_success_rate", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.3g", detail::kNotYet},
  {Metric::kStopRuleCiLow, "stop_rule_ci_low", "share", detail::K::kDeterministic, detail::V::kReal, "", "", detail::P::kNone, "", "stop_rule_ci_low", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.3g", "a function of stop_rule_successes and runs, not gated"},
  {Metric::kStopRuleCiHigh, "stop_rule_ci_high", "share", detail::K::kDeterministic, detail::V::kReal, "", "", detail::P::kNone, "", "stop_rule_ci_high", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.3g", "a function of stop_rule_successes and runs, not gated"},
  {Metric::kRunsOfClass, "runs_of_class", "runs", detail::K::kDeterministic, detail::V::kCount, "", "", detail::P::kNone, "", "runs_<class>", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.0f", detail::kDetail},
  {Metric::kSettledRuns, "settled_runs", "runs", detail::K::kDeterministic, detail::V::kCount, "", "", detail::P::kAggregate, "settled_runs", "settled_runs", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.0f", detail::kNotYet},
  {Metric::kCpuLimitedRuns, "cpu_limited_runs", "runs", detail::K::kDeterministic, detail::V::kCount, "", "", detail::P::kAggregate, "cpu_limited_runs", "cpu_limited_runs", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.0f", "0 unless a CPU-time limit per run stopped a run (machine-dependent), not gated"},
  {Metric::kRunCpuLimit, "run_cpu_limit_s", "s", detail::K::kDeterministic, detail::V::kCount, "", "", detail::P::kNone, "", "run_cpu_limit_s", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.0f", detail::kSetting},
  {Metric::kMedianFinalErrorMax, "median_final_error_max", "m", detail::K::kDeterministic, detail::V::kReal, "", "", detail::P::kAggregate, "median_final_error_max", "median_final_error_max", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.3g", detail::kNotYet},
  {Metric::kMedianSettlingTime, "median_settling_time", "s", detail::K::kDeterministic, detail::V::kReal, "", "", detail::P::kAggregate, "median_settling_time_s", "median_settling_time", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.3g", detail::kNotYet},
  {Metric::kMedianKMean, "median_k_mean", "iterations", detail::K::kDeterministic, detail::V::kReal, "", "", detail::P::kAggregate, "median_k_mean", "median_k_mean", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.3g", detail::kNotYet},
  {Metric::kMedianEtaMean, "median_eta_mean", "m/s", detail::K::kDeterministic, detail::V::kReal, "", "", detail::P::kAggregate, "median_eta_mean", "median_eta_mean", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.3g", detail::kNotYet},
  {Metric::kMedianTauMean, "median_tau_mean", "s", detail::K::kTimed, detail::V::kReal, "", "", detail::P::kAggregate, "median_tau_mean_s", "median_tau_mean", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.3g", ""},
  {Metric::kMedianRootJumpP95, "median_root_jump_p95_m", "m", detail::K::kDeterministic, detail::V::kReal, "", "", detail::P::kAggregate, "median_root_jump_p95_m", "median_root_jump_p95_m", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.3g", detail::kTracking},
  {Metric::kMedianSaturatedShare, "median_saturated_share", "share", detail::K::kDeterministic, detail::V::kReal, "", "", detail::P::kAggregate, "median_saturated_share", "median_saturated_share", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.3g", detail::kTracking},
  {Metric::kMedianBranchSwitches, "median_branch_switches", "samples", detail::K::kDeterministic, detail::V::kReal, "", "", detail::P::kAggregate, "median_branch_switches", "median_branch_switches", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.3g", detail::kTracking},
  {Metric::kPerturb, "perturb", "m", detail::K::kDeterministic, detail::V::kReal, "", "", detail::P::kNone, "", "perturb", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%g", detail::kSetting},
  {Metric::kCpuTimePerRun, "cpu_time_per_run", "s", detail::K::kTimed, detail::V::kReal, "", "", detail::P::kNone, "", "cpu_time_per_run", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.3g", ""},
  {Metric::kVMax, "v_max", "m/s", detail::K::kDeterministic, detail::V::kReal, "", "", detail::P::kNone, "", "v_max", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%g", detail::kSetting},
  {Metric::kTauMedian, "tau_median", "s", detail::K::kTimed, detail::V::kReal, "", "", detail::P::kNone, "", "tau_median", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.3g", ""},
  {Metric::kTauSgm, "tau_sgm", "s", detail::K::kTimed, detail::V::kReal, "", "", detail::P::kNone, "", "tau_sgm", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.3g", ""},
  {Metric::kSolves, "solves", "solves", detail::K::kTimed, detail::V::kCount, "", "", detail::P::kNone, "", "solves", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.0f", ""},
  {Metric::kResidualSgm, "residual_sgm", "m/s", detail::K::kDeterministic, detail::V::kReal, "", "", detail::P::kNone, "", "residual_sgm", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.3g", detail::kNotYet},
  {Metric::kMedianResidualUnsolved, "median_residual_unsolved", "m/s", detail::K::kDeterministic, detail::V::kReal, "", "", detail::P::kNone, "", "median_residual_unsolved", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.3g", detail::kDetail},
  {Metric::kMedianStationarityUnsolved, "median_stationarity_unsolved", "m^2/s", detail::K::kDeterministic, detail::V::kReal, "", "", detail::P::kNone, "", "median_stationarity_unsolved", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.3g", detail::kDetail},
  {Metric::kMedianStepFromStart, "median_step_from_start", "m", detail::K::kDeterministic, detail::V::kReal, "", "", detail::P::kNone, "", "median_step_from_start", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.3g", detail::kDetail},
  {Metric::kQualitySolves, "quality_solves", "solves", detail::K::kDeterministic, detail::V::kCount, "", "", detail::P::kNone, "", "quality_solves", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.0f", detail::kSetting},
  {Metric::kQualityUnsolved, "quality_unsolved", "solves", detail::K::kDeterministic, detail::V::kCount, "", "", detail::P::kNone, "", "quality_unsolved", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.0f", "success_rate over the same solves is gated"},
  {Metric::kProblems, "problems", "problems", detail::K::kDeterministic, detail::V::kCount, "", "", detail::P::kNone, "", "problems", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.0f", detail::kSetting},
  {Metric::kNotApplicable, "not_applicable", "problems", detail::K::kDeterministic, detail::V::kCount, "", "", detail::P::kNone, "", "not_applicable", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.0f", detail::kSetting},
  {Metric::kApplicable, "applicable", "problems", detail::K::kDeterministic, detail::V::kCount, "", "", detail::P::kNone, "", "applicable", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.0f", detail::kSetting},
  {Metric::kSolved, "solved", "problems", detail::K::kDeterministic, detail::V::kCount, "", "", detail::P::kNone, "", "solved", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.0f", "success_rate (solved / applicable) is gated"},
  {Metric::kSgmTime, "sgm_time_s", "s", detail::K::kTimed, detail::V::kReal, "", "", detail::P::kNone, "", "sgm_time_s", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.3g", ""},
  {Metric::kSgmTimeSolved, "sgm_time_solved_s", "s", detail::K::kTimed, detail::V::kReal, "", "", detail::P::kNone, "", "sgm_time_solved_s", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.3g", ""},
  {Metric::kSgmIterations, "sgm_iterations", "iterations", detail::K::kDeterministic, detail::V::kReal, "", "", detail::P::kNone, "", "sgm_iterations", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.3g", detail::kNotYet},
  {Metric::kTimeLimited, "time_limited", "problems", detail::K::kTimed, detail::V::kCount, "", "", detail::P::kNone, "", "time_limited", detail::C::kNone, detail::A::kNoCounter, detail::G::kSuppressesVerdicts, detail::T::kNone, "%.0f", ""},
  {Metric::kPasses, "passes", "passes", detail::K::kDeterministic, detail::V::kCount, "", "", detail::P::kNone, "", "passes", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.0f", detail::kSetting},
  {Metric::kGenerationTime, "generation_time_s", "s", detail::K::kTimed, detail::V::kReal, "", "", detail::P::kNone, "", "generation_time_s", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.3g", ""},
  {Metric::kClassApplicable, "class_applicable", "problems", detail::K::kDeterministic, detail::V::kCount, "", "", detail::P::kNone, "", "<kind>:<class>:applicable", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.0f", detail::kDetail},
  {Metric::kClassSolved, "class_solved", "problems", detail::K::kDeterministic, detail::V::kCount, "", "", detail::P::kNone, "", "<kind>:<class>:solved", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.0f", detail::kDetail},
  {Metric::kClassSuccessRate, "class_success_rate", "share", detail::K::kDeterministic, detail::V::kReal, "", "", detail::P::kNone, "", "<kind>:<class>:success_rate", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.3g", detail::kDetail},
  {Metric::kClassSgmTime, "class_sgm_time_s", "s", detail::K::kTimed, detail::V::kReal, "", "", detail::P::kNone, "", "<kind>:<class>:sgm_time_s", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.3g", ""},
  {Metric::kClassSgmIterations, "class_sgm_iterations", "iterations", detail::K::kDeterministic, detail::V::kReal, "", "", detail::P::kNone, "", "<kind>:<class>:sgm_iterations", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.3g", detail::kDetail},
  {Metric::kEvaders, "m", "evaders", detail::K::kDeterministic, detail::V::kCount, "", "", detail::P::kNone, "", "m", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.0f", detail::kSetting},
  {Metric::kHerders, "n", "herders", detail::K::kDeterministic, detail::V::kCount, "", "", detail::P::kNone, "", "n", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.0f", detail::kSetting},
  {Metric::kFloorK, "k", "agents", detail::K::kDeterministic, detail::V::kCount, "", "", detail::P::kNone, "", "k", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.0f", detail::kSetting},
  {Metric::kStepNorm, "step_norm", "m", detail::K::kDeterministic, detail::V::kReal, "", "", detail::P::kNone, "", "step_norm", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.3g", "a check that the solve ran, not a result"},
  {Metric::kChanged, "changed", "share", detail::K::kDeterministic, detail::V::kReal, "", "", detail::P::kNone, "", "changed", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.3g", detail::kNotYet},
  {Metric::kActive, "active", "share", detail::K::kDeterministic, detail::V::kReal, "", "", detail::P::kNone, "", "active", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.3g", detail::kNotYet},
  {Metric::kQpIterations, "qp_iterations", "iterations", detail::K::kDeterministic, detail::V::kReal, "", "", detail::P::kNone, "", "qp_iterations", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.3g", detail::kNotYet},
  {Metric::kRobots, "N", "robots", detail::K::kDeterministic, detail::V::kCount, "", "", detail::P::kNone, "", "N", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.0f", detail::kSetting},
  {Metric::kConstraints, "constraints", "constraints", detail::K::kDeterministic, detail::V::kCount, "", "", detail::P::kNone, "", "constraints", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.0f", detail::kSetting},
  {Metric::kMaxError, "max_error", "m/s", detail::K::kDeterministic, detail::V::kReal, "", "", detail::P::kNone, "", "max_error", detail::C::kNone, detail::A::kNoCounter, detail::G::kNotGated, detail::T::kNone, "%.3g", detail::kNotYet},
  {Metric::kInstructions, "instructions", "instructions", detail::K::kDeterministic, detail::V::kCount, "", "", detail::P::kNone, "", "instructions", detail::C::kNone, detail::A::kNoCounter, detail::G::kInstructions, detail::T::kInstructionsThreshold, "%.0f", ""},
};
// clang-format on

inline constexpr std::size_t kMetricCount =
    sizeof kMetricSchema / sizeof kMetricSchema[0];

/// The row of a metric.
constexpr const MetricSpec& Spec(Metric id) {
  return kMetricSchema[static_cast<std::size_t>(id)];
}
/// The counter of a metric ("" when it has none).
constexpr const char* CounterName(Metric id) {
  return Spec(id).counter;
}

/// The last ':'-separated part of a metric's counter ("applicable" of
/// "<kind>:<class>:applicable"; the whole counter when it has no ':'), for
/// writers and readers that put the parts before it together themselves.
constexpr const char* CounterSuffix(Metric id) {
  const char* suffix = CounterName(id);
  for (const char* p = suffix; *p != '\0'; ++p) {
    if (*p == ':') suffix = p + 1;
  }
  return suffix;
}

namespace detail {
constexpr bool RowsInEnumOrder() {
  for (std::size_t i = 0; i < kMetricCount; ++i) {
    if (static_cast<std::size_t>(kMetricSchema[i].id) != i) return false;
  }
  return true;
}
}  // namespace detail
static_assert(detail::RowsInEnumOrder(),
              "kMetricSchema lists one row per Metric, in the enum's order");
static_assert(kMetricCount ==
                  static_cast<std::size_t>(Metric::kInstructions) + 1,
              "every Metric has a row");

/// Whether `name` is the counter of `spec`: equal to it, or, for a counter
/// with placeholders (<...>), the same text with each placeholder replaced
/// by one or more characters other than ':'.
bool CounterMatches(const MetricSpec& spec, const char* name);

/// The row whose counter `name` is, or nullptr: exact counters first, then
/// the patterns.
const MetricSpec* FindMetricByCounter(const char* name);

/// The rows whose gate is `rule`, in the table's order.
std::vector<const MetricSpec*> RowsWithGate(GateRule rule);

/// The montecarlo.json paths of the timed metrics ("rows.<key>" of the
/// rows' first, then "aggregate.<key>"), in the table's order.
std::vector<std::string> TimedMonteCarloKeys();

/// The schema as a tab-separated table, one header line and one line per
/// row (`herdbench list --metrics`).
std::string MetricSchemaTable();

/// Short names of the enums, as the table and the docs print them.
const char* ToString(MetricKind kind);
const char* ToString(GateRule rule);
const char* ToString(GateTolerance tolerance);

}  // namespace herdbench::metrics
