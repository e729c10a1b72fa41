#pragma once

#include <memory>

#include "control/controller.h"
#include "control/controller_choices.h"
#include "control/herding_residual.h"
#include "models/herding_problem.h"
#include "solvers/root_solver.h"

namespace herdbench {

/// The implicit design: at every sample solve h(x_k, u, t_k) = 0 for u with
/// any RootSolver and command v_k = (u_root - u_k) / T.
///
/// Failure behaviour: when the solve fails hard (IsHardFailure: numerical
/// failure, evaluation failure, not run, or an iterate the library flagged as
/// diverging or infeasible) the controller holds its last
/// command — it keeps steering towards the last root it accepted — and the
/// report's status says so. A solve that merely stopped early
/// (max_iterations, stalled, time_limit) returns its best finite iterate,
/// which is applied, exactly as the paper's LM with k_max does.
class ImplicitController final : public Controller {
 public:
  /// `solver` must be set up for this problem's sizes; `sample_time` is T
  /// (> 0), which this controller owns for the run (Controller). Throws
  /// std::invalid_argument otherwise.
  ImplicitController(std::unique_ptr<HerdingProblem> problem,
                     std::unique_ptr<RootSolver> solver, double sample_time,
                     WarmStart warm_start = WarmStart::kHerderPositions);

  ControllerDesign design() const override {
    return ControllerDesign::kImplicit;
  }
  double sample_time() const override { return sample_time_; }
  WarmStart warm_start() const { return warm_start_; }
  SolveReport Compute(const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                      double t, Eigen::Ref<Eigen::VectorXd> velocity) override;

  const RootSolver& solver() const { return *solver_; }
  HerdingProblem& problem() { return *problem_; }
  /// The root accepted at the last sample (u_root).
  const Eigen::VectorXd& last_root() const { return last_root_; }

 private:
  std::unique_ptr<HerdingProblem> problem_;
  std::unique_ptr<RootSolver> solver_;
  HerdingResidual residual_;
  double sample_time_;
  WarmStart warm_start_;
  bool has_root_ = false;
  Eigen::VectorXd guess_, last_root_;
};

}  // namespace herdbench
