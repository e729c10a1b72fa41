#pragma once

// The statistics of a Monte Carlo experiment over its rows: success rate with
// a Wilson score interval, and medians (docs/contracts.md, montecarlo.json).

#include <array>
#include <optional>
#include <vector>

#include <herdbench/sim/montecarlo/monte_carlo_row.h>

namespace herdbench {

/// A confidence interval for a proportion, 0 <= low <= high <= 1.
struct ProportionInterval {
  double low = 0.0;
  double high = 1.0;
};

/// The Wilson score interval for `successes` out of `n` trials with normal
/// quantile `z`: centre (p + z²/2n) / (1 + z²/n), half-width
/// z / (1 + z²/n) · sqrt(p(1 − p)/n + z²/4n²), p = successes / n. Unlike
/// p ± z·sqrt(p(1 − p)/n) it stays inside [0, 1] and is not empty at
/// p = 0 or 1. n = 0 gives [0, 1]. Requires 0 <= successes <= n.
ProportionInterval WilsonInterval(int successes, int n, double z);

/// The 95 % interval: z = 1.959963984540054, the 97.5 % normal quantile.
ProportionInterval Wilson95(int successes, int n);

/// The median of quantities where smaller is better and a non-finite value
/// (a run that never settles, a NaN from a diverged run) counts as worse
/// than every finite one (+∞). Middle value of the sorted values, or the mean
/// of the two middle values for an even count. Empty when that median is not
/// finite — i.e. when at least half the values are not finite — or when
/// there are no values.
std::optional<double> MedianWorstLast(std::vector<double> values);

struct MonteCarloAggregate {
  int runs = 0;                     ///< rows
  int successes = 0;                ///< rows with success
  double success_rate = 0.0;        ///< successes / runs (0 when no rows)
  ProportionInterval success_ci95;  ///< Wilson95(successes, runs)
  /// Rows with settled_and_stayed, their share and its Wilson95 interval:
  /// the stricter success (stayed within the radius, not only at the end).
  int stayed_successes = 0;
  double stayed_success_rate = 0.0;
  ProportionInterval stayed_success_ci95;
  /// Rows whose run met the authors' stopping rule (stopped_at_success_s:
  /// every evader within the radius at some sample), their share and its
  /// Wilson95 interval: the success of a run that stops there.
  int stop_rule_successes = 0;
  double stop_rule_success_rate = 0.0;
  ProportionInterval stop_rule_success_ci95;
  /// Rows per FailureClass, indexed as kFailureClasses.
  std::array<int, kFailureClasses.size()> failure_classes{};
  int settled_runs = 0;      ///< rows with a settling time
  int cpu_limited_runs = 0;  ///< rows stopped by the CPU limit
  // MedianWorstLast over the rows; empty = null in the file.
  std::optional<double> median_final_error_max;
  std::optional<double> median_settling_time_s;  ///< never settled = +∞
  std::optional<double> median_k_mean;
  std::optional<double> median_eta_mean;
  std::optional<double> median_tau_mean_s;  ///< a timing
  /// The implicit design's root tracking (a row without it, CPU-limited,
  /// counts as the worst; empty for the explicit design).
  std::optional<double> median_root_jump_p95_m;
  std::optional<double> median_saturated_share;
  std::optional<double> median_branch_switches;
};

MonteCarloAggregate AggregateMonteCarlo(const std::vector<MonteCarloRow>& rows);

}  // namespace herdbench
