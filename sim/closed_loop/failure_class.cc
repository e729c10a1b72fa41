#include <herdbench/sim/closed_loop/failure_class.h>

#include <cmath>

namespace herdbench {

std::string_view ToString(FailureClass c) {
  switch (c) {
    case FailureClass::kSuccess:
      return "success";
    case FailureClass::kNearMiss:
      return "near_miss";
    case FailureClass::kStalled:
      return "stalled";
    case FailureClass::kLostHerd:
      return "lost_herd";
    case FailureClass::kCpuLimited:
      return "cpu_limited";
  }
  return "unknown";
}

std::optional<FailureClass> ParseFailureClass(std::string_view text) {
  for (FailureClass c : kFailureClasses) {
    if (ToString(c) == text) return c;
  }
  return std::nullopt;
}

FailureClass ClassifyRun(const RunMetrics& m, double success_radius) {
  if (m.success) return FailureClass::kSuccess;
  if (m.non_finite_state || !(m.final_error_max <= kLostHerdDistance)) {
    return FailureClass::kLostHerd;
  }
  // Controller samples: the recorded columns but the final one.
  const int samples = m.steps;
  const bool mostly_unconverged = samples > 0 && 2 * m.failures > samples;
  if (mostly_unconverged ||
      m.final_error_max > kNearMissFactor * success_radius) {
    return FailureClass::kStalled;
  }
  return FailureClass::kNearMiss;
}

}  // namespace herdbench
