#pragma once

#include <cstdint>
#include <optional>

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
};

}  // namespace herdbench
