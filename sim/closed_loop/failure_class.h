#pragma once

// How a closed-loop run ended, in one word: the Monte Carlo rows' failure
// class (docs/contracts.md, montecarlo.json).

#include <array>
#include <optional>
#include <string_view>

#include <herdbench/sim/closed_loop/run_metrics.h>

namespace herdbench {

/// The classes, in the order they are tested (the first that applies):
///   kCpuLimited  the run was stopped at the CPU limit per run;
///   kSuccess     RunMetrics::success (every evader within the radius);
///   kLostHerd    an evader ended more than kLostHerdDistance from its
///                target, or the state became non-finite;
///   kStalled     most controller samples did not converge (failures >
///                half the samples), or the herd stopped short: the final
///                error is above kNearMissFactor × the radius;
///   kNearMiss    the final error is within kNearMissFactor × the radius.
enum class FailureClass {
  kSuccess,
  kNearMiss,
  kStalled,
  kLostHerd,
  kCpuLimited
};

inline constexpr std::array<FailureClass, 5> kFailureClasses = {
    FailureClass::kSuccess, FailureClass::kNearMiss, FailureClass::kStalled,
    FailureClass::kLostHerd, FailureClass::kCpuLimited};

/// m: an evader this far from its target has escaped the herders.
inline constexpr double kLostHerdDistance = 1.0;
/// A failure whose final error is at most this many success radii.
inline constexpr double kNearMissFactor = 2.0;

/// "success", "near_miss", "stalled", "lost_herd", "cpu_limited".
std::string_view ToString(FailureClass c);
/// The class named `text`, or empty.
std::optional<FailureClass> ParseFailureClass(std::string_view text);

/// The class of a run that completed or stopped on a non-finite state,
/// from its metrics and the success radius it was judged with (m).
FailureClass ClassifyRun(const RunMetrics& metrics, double success_radius);

}  // namespace herdbench
