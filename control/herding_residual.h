#pragma once

#include <herdbench/models/herding_problem.h>
#include <herdbench/solvers/residual_function.h>

namespace herdbench {

/// Adapts a HerdingProblem at its current sample (x_k, t_k) to the generic
/// ResidualFunction the root solvers take: u -> h(x_k, u, t_k), J = J_u.
/// Evaluate returns false when h or J_u is not finite.
class HerdingResidual final : public ResidualFunction {
 public:
  explicit HerdingResidual(HerdingProblem& problem)
      : problem_(problem), scratch_(problem.state_size()) {}
  int num_unknowns() const override { return problem_.action_size(); }
  int num_equations() const override { return problem_.state_size(); }
  bool Evaluate(const double* u, double* h, double* J) override;
  /// The analytic Jacobian shares the herd evaluation's distances and
  /// gains; finite differences cost extra evaluations.
  bool JacobianComesWithResidual() const override {
    return problem_.jacobian_method() == JacobianMethod::kAnalytic;
  }

 private:
  HerdingProblem& problem_;
  Eigen::VectorXd scratch_;  // h when only J is requested
};

}  // namespace herdbench
