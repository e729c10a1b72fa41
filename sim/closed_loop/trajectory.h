#pragma once

#include <Eigen/Core>
#include <vector>

#include <herdbench/sim/closed_loop/root_tracking.h>
#include <herdbench/solvers/solve_report.h>

namespace herdbench {

/// Everything a closed-loop run recorded. Samples k = 0..steps-1 carry the
/// controller's report; column `steps` of the position matrices is the final
/// state after the last update (t = steps * T), which has no report.
///
/// A run whose state stops being finite ends early: `non_finite_state` is
/// set, `steps` counts the samples run, and the final column holds the
/// first non-finite state.
struct Trajectory {
  int num_evaders = 0;
  int num_herders = 0;
  double sample_time = 0.0;
  int steps = 0;
  bool non_finite_state = false;
  std::vector<double> t;        ///< steps + 1 entries
  Eigen::MatrixXd evaders;      ///< kDim*m x (steps + 1)
  Eigen::MatrixXd herders;      ///< kDim*n x (steps + 1)
  Eigen::MatrixXd reference;    ///< kDim*m x (steps + 1), x*(t)
  Eigen::MatrixXd command;      ///< kDim*n x steps, the controller's v_k
  std::vector<SolveReport> reports;  ///< steps entries
  /// Implicit design: steps entries (sim/closed_loop/root_tracking.h); else empty.
  std::vector<RootTrackingSample> tracking;

  /// ||x - x*||_2 at column k.
  double ErrorNorm(int k) const;
  /// Largest single-evader distance to its reference at column k; NaN when
  /// any distance is NaN.
  double ErrorMax(int k) const;
};

/// ||x - x*||_2 of stacked positions.
double ErrorNorm(const Eigen::Ref<const Eigen::VectorXd>& x,
                 const Eigen::Ref<const Eigen::VectorXd>& reference);
/// Largest single-agent distance of stacked positions (kDim per agent); NaN
/// when any is NaN.
double ErrorMax(const Eigen::Ref<const Eigen::VectorXd>& x,
                const Eigen::Ref<const Eigen::VectorXd>& reference);

}  // namespace herdbench
