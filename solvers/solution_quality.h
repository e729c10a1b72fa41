#pragma once

// How good a returned point is where no root was reached: the residual
// norm ||h(u)||_2 and the stationarity ||J_u(u)^T h(u)||_2 of the least
// squares problem min 1/2 ||h(u)||^2 (zero at a root and at any stationary
// point of the squared residual, so a small stationarity with a large
// residual says "a local least-squares point, no root here").
//
// Measured by the harness outside any timed region, with one evaluation of
// h and J at u.

#include <Eigen/Core>

#include <herdbench/solvers/residual_function.h>

namespace herdbench {

struct SolutionQuality {
  double residual_norm = 0;  ///< ||h(u)||_2
  double stationarity = 0;   ///< ||J_u(u)^T h(u)||_2
};

/// Both norms at u (size residual.num_unknowns()); both NaN when the
/// residual cannot be evaluated at u or u is not finite.
SolutionQuality MeasureSolutionQuality(ResidualFunction& residual,
                                       const Eigen::VectorXd& u);

}  // namespace herdbench
