#pragma once

// herdbench.Problem: one sample of a herding problem, h(u) = f(x, u) -
// f*(x, t) at fixed evader positions x and time t, for Python.

#include <memory>
#include <string>

#include <Eigen/Core>

#include <herdbench/models/herding_problem.h>

namespace herdbench::python {

class PythonProblem {
 public:
  /// `problem` with its sample (x, t) set; `u0` the herders' start (2n).
  PythonProblem(std::unique_ptr<HerdingProblem> problem, Eigen::VectorXd u0,
                std::string origin);

  int num_equations() const { return problem_->state_size(); }
  int num_unknowns() const { return problem_->action_size(); }
  const Eigen::VectorXd& x() const { return problem_->x(); }
  double t() const { return problem_->t(); }
  const Eigen::VectorXd& u0() const { return u0_; }
  /// Where it came from: "scenario <name>" or a test-set id.
  const std::string& origin() const { return origin_; }

  /// h(u) (2m; u is read in place when it is a contiguous float64 array);
  /// throws std::invalid_argument for a u of the wrong size and
  /// std::domain_error when the evaluation fails (a non-finite value).
  Eigen::VectorXd Residual(const Eigen::Ref<const Eigen::VectorXd>& u);
  /// J_u = dh/du (2m x 2n), same errors.
  Eigen::MatrixXd Jacobian(const Eigen::Ref<const Eigen::VectorXd>& u);

  HerdingProblem& problem() { return *problem_; }
  /// Throws std::invalid_argument unless u has num_unknowns() entries.
  void CheckAction(const Eigen::Ref<const Eigen::VectorXd>& u,
                   const char* what) const;

 private:
  std::unique_ptr<HerdingProblem> problem_;
  Eigen::VectorXd u0_;
  std::string origin_;
};

}  // namespace herdbench::python
