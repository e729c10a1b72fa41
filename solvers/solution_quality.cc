#include <herdbench/solvers/solution_quality.h>

#include <limits>

namespace herdbench {

SolutionQuality MeasureSolutionQuality(ResidualFunction& residual,
                                       const Eigen::VectorXd& u) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  const int m = residual.num_equations(), n = residual.num_unknowns();
  if (u.size() != n || !u.allFinite()) return {kNaN, kNaN};
  Eigen::VectorXd h(m);
  Eigen::MatrixXd J(m, n);
  if (!residual.Evaluate(u.data(), h.data(), J.data()) || !h.allFinite() ||
      !J.allFinite()) {
    return {kNaN, kNaN};
  }
  return {h.norm(), (J.transpose() * h).norm()};
}

}  // namespace herdbench
