#pragma once

#include <cstdint>
#include <optional>

#include <herdbench/sim/closed_loop/failure_class.h>

namespace herdbench {

/// One closed-loop run of a Monte Carlo experiment (a row of
/// montecarlo.json, docs/contracts.md). Every field but tau_mean_s is a
/// deterministic function of the scenario, the settings and (seed, run).
struct MonteCarloRow {
  int run = 0;                   ///< 0-based index within the experiment
  std::uint64_t seed = 0;        ///< MonteCarloRunSeed(seed, run), < 2^53
  bool success = false;          ///< RunMetrics::success
  double final_error_max = 0.0;  ///< m; NaN when the state became non-finite
  std::optional<double> settling_time_s;  ///< empty: never settles
  double k_mean = 0.0;
  double eta_mean = 0.0;
  double tau_mean_s = 0.0;  ///< a wall-clock time: varies from run to run
  int failures = 0;         ///< samples whose status is not converged
  /// The run reached the CPU-time limit per run (MonteCarloSettings::
  /// run_cpu_limit_s) and was stopped: not a success, final_error_max,
  /// k_mean, eta_mean and tau_mean_s NaN, no settling time, failures 0.
  bool cpu_limited = false;
  /// How the run ended (sim/closed_loop/failure_class.h); kCpuLimited with cpu_limited.
  FailureClass failure_class = FailureClass::kLostHerd;
  /// RunMetrics::settled_and_stayed: a success that stayed within the
  /// radius for at least the last quarter of the run.
  bool settled_and_stayed = false;
  /// RunMetrics::stopped_at_success_s: when the authors' stopping rule ends
  /// (or would end) the run; empty when every evader is never within the
  /// radius at once.
  std::optional<double> stopped_at_success_s;
  /// The implicit design's root tracking (RunMetrics, sim/closed_loop/root_tracking.h);
  /// empty for the explicit design and CPU-limited runs.
  std::optional<double> root_jump_p95_m;
  std::optional<double> saturated_share;
  std::optional<int> branch_switches;
};

}  // namespace herdbench
