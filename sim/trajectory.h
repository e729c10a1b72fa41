#pragma once

#include <Eigen/Core>
#include <vector>

#include "solvers/solve_report.h"

namespace herdbench {

/// Everything a closed-loop run recorded. Samples k = 0..steps-1 carry the
/// controller's report; column `steps` of the position matrices is the final
/// state after the last update (t = steps * T), which has no report.
struct Trajectory {
  int num_evaders = 0;
  int num_herders = 0;
  double sample_time = 0.0;
  int steps = 0;
  std::vector<double> t;        ///< steps + 1 entries
  Eigen::MatrixXd evaders;      ///< kDim*m x (steps + 1)
  Eigen::MatrixXd herders;      ///< kDim*n x (steps + 1)
  Eigen::MatrixXd reference;    ///< kDim*m x (steps + 1), x*(t)
  Eigen::MatrixXd command;      ///< kDim*n x steps, the controller's v_k
  std::vector<SolveReport> reports;  ///< steps entries

  /// ||x - x*||_2 at column k.
  double ErrorNorm(int k) const;
  /// Largest single-evader distance to its reference at column k.
  double ErrorMax(int k) const;
};

}  // namespace herdbench
