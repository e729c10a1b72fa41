#include <herdbench/sim/closed_loop/run_metric_values.h>

#include <herdbench/sim/closed_loop/run_metrics.h>

namespace herdbench::metrics {
namespace {

std::optional<double> Optional(const std::optional<double>& v) {
  return v;
}
std::optional<double> Optional(const std::optional<int>& v) {
  return v ? std::optional<double>(*v) : std::nullopt;
}

}  // namespace

std::optional<double> RunMetricValue(Metric id, const RunMetrics& m) {
  switch (id) {
    case Metric::kFinalErrorNorm:
      return m.final_error_norm;
    case Metric::kFinalErrorMax:
      return m.final_error_max;
    case Metric::kSettlingTime:
      return m.settling_time_s;
    case Metric::kSuccess:
      return m.success ? 1.0 : 0.0;
    case Metric::kKMean:
      return m.k_mean;
    case Metric::kKStd:
      return m.k_std;
    case Metric::kKMaxSeen:
      return m.k_max_seen;
    case Metric::kEtaMean:
      return m.eta_mean;
    case Metric::kEtaStd:
      return m.eta_std;
    case Metric::kTauMean:
      return m.tau_mean_s;
    case Metric::kTauStd:
      return m.tau_std_s;
    case Metric::kFailures:
      return m.failures;
    case Metric::kDeadlineMisses:
      return m.deadline_misses;
    case Metric::kRootJumpP95:
      return Optional(m.root_jump_p95_m);
    case Metric::kSaturatedShare:
      return Optional(m.saturated_share);
    case Metric::kBranchSwitches:
      return Optional(m.branch_switches);
    case Metric::kSettledAndStayed:
      return m.settled_and_stayed ? 1.0 : 0.0;
    case Metric::kStoppedAtSuccess:
      return m.stopped_at_success_s;
    default:
      return std::nullopt;
  }
}

}  // namespace herdbench::metrics
