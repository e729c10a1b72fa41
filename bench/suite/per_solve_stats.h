#pragma once

// Per-solve statistics shared by the replay, scaling and direct/wrapped
// families: every solve's wall time and counts are collected over all
// benchmark iterations and turned into the same counters.

#include <benchmark/benchmark.h>

#include <map>
#include <string>
#include <vector>

#include "bench/testset/quality_stats.h"
#include "bench/testset/test_set_runner.h"
#include <herdbench/sim/closed_loop/run_metrics.h>
#include <herdbench/solvers/solution_quality.h>
#include <herdbench/solvers/solve_report.h>

namespace herdbench::bench {

/// tau_sgm is the shifted geometric mean exp(mean(log(tau + s))) - s with
/// the test set's shift and failure cost (testset::kTimeShift, 10 us;
/// a solve that did not converge counts at testset::kUnsolvedTime, 1 s):
/// one failure cost for every family.

class PerSolveStats {
 public:
  void Reserve(std::size_t n) { tau_.reserve(n); }
  void Add(const SolveReport& report, double tau);
  /// The returned point's quality for the solve just added (optional: the
  /// quality counters are written when any was added).
  void AddQuality(const SolveReport& report, const SolutionQuality& quality);
  std::size_t solves() const { return tau_.size(); }

  /// Sets solver_iterations, residual_evals, jacobian_evals (means per solve),
  /// success_rate, tau_mean, tau_median, tau_sgm (seconds), solves, and the
  /// shares of solves per stopping test (stopped_by:<label>) and per status
  /// (status:<name>); with AddQuality also residual_sgm,
  /// median_residual_unsolved, median_stationarity_unsolved,
  /// median_step_from_start (QualityStats; the step is the report's
  /// ||u_out - u_in||), quality_solves and quality_unsolved (the solves
  /// measured, one pass, and of them the unconverged).
  void SetCounters(benchmark::State& state) const;

 private:
  std::vector<double> tau_;
  std::vector<double> sgm_tau_;  ///< tau, or the failure cost when unsolved
  double iterations_ = 0, residual_evals_ = 0, jacobian_evals_ = 0;
  double converged_ = 0;
  std::map<std::string, double> stopped_by_, statuses_;
  testset::QualityStats quality_;
  bool has_quality_ = false;
};

/// Adds `<prefix><key>` = count / total for every entry of `counts`.
void SetShareCounters(benchmark::State& state, const std::string& prefix,
                      const std::map<std::string, double>& counts,
                      double total);

}  // namespace herdbench::bench
