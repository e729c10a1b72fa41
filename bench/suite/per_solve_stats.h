#pragma once

// Per-solve statistics shared by the replay, scaling and direct/wrapped
// families: every solve's wall time and counts are collected over all
// benchmark iterations and turned into the same counters.

#include <benchmark/benchmark.h>

#include <vector>

#include "solvers/solve_report.h"

namespace herdbench::bench {

/// Shift of the shifted geometric mean of tau (seconds). The shifted
/// geometric mean exp(mean(log(tau + s))) - s damps the weight of the very
/// fastest solves; s = 1 us is below every backend's typical solve here.
inline constexpr double kTauShift = 1e-6;

class PerSolveStats {
 public:
  void Reserve(std::size_t n) { tau_.reserve(n); }
  void Add(const SolveReport& report, double tau);
  std::size_t solves() const { return tau_.size(); }

  /// Sets solver_iterations, residual_evals, jacobian_evals (means per solve),
  /// success_rate, tau_mean, tau_median, tau_sgm (seconds), solves.
  void SetCounters(benchmark::State& state) const;

 private:
  std::vector<double> tau_;
  double iterations_ = 0, residual_evals_ = 0, jacobian_evals_ = 0;
  double converged_ = 0;
};

}  // namespace herdbench::bench
