#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <herdbench/solvers/root_solver.h>

namespace herdbench {

/// `lm`: the paper's Levenberg-Marquardt iteration (eq. 12), exactly as the
/// reference protocol states it:
///
///   repeat up to max_iterations (k_max) times:
///     [stop_on_residual only] stop if ||h(u)||_2 <= residual_tolerance
///     Delta = (J^T J + lambda I)^{-1} J^T h(u);  u <- u - Delta
///     stop after this update if ||Delta||_2 <= step_tolerance (epsilon)
///
/// with a fixed lambda, no step rejection and the analytic Jacobian the
/// problem provides. `iterations` = updates applied. Native codes: 0 = step
/// below epsilon, 1 = k_max updates applied, 2 = time limit, 3 = evaluation
/// failed, 4 = linear solve failed, 5 = residual below tolerance.
///
/// The paper's LM stops on epsilon alone; the comparison gives every backend
/// the same residual test, so `stop_on_residual` (default true) adds it,
/// tested on the h the iteration evaluates anyway (no extra evaluation). The
/// paper's scenarios set it to false to follow the paper exactly. Both
/// settings profiles are the same for this built-in backend.
///
/// For wide systems (m < n) the same step is computed from the smaller
/// m x m system through the identity (J^T J + lambda I)^{-1} J^T
/// = J^T (J J^T + lambda I)^{-1}.
///
/// Normal matrices of 4, 6, 8, 10 or 12 rows (2-6 herders, or evaders for
/// wide systems; the paper's sizes) use a compile-time-sized step on the
/// stack (solvers/small_dense_kernels.h: register-tiled symmetric product,
/// Cholesky and triangular solves); other sizes the dynamic Eigen one. Both
/// compute the same step up to rounding; the square fixed-size step gives
/// the same bits as the scalar loops it replaced.
///
/// Options: `lambda` (damping, default 0.1 as in the paper's Table I, > 0),
/// `stop_on_residual` (bool, default true).
/// Allocation-free after Setup.
class LmRootSolver final : public RootSolver {
 public:
  std::string_view name() const override;
  CapabilitySet capabilities() const override;
  std::string library_version() const override;

  double lambda() const { return lambda_; }

 private:
  void DoSetup(const ProblemSize& size, const CommonOptions& common,
               BackendOptions& options) override;
  void DoSolve(ResidualFunction& problem, Eigen::Ref<Eigen::VectorXd> u,
               SolveReport& report) override;
  /// The LM loop; `step(J, h, delta)` computes delta and returns false when
  /// the damped normal matrix cannot be factorised; `finite(h, J)` is true
  /// when every entry of h and J is finite.
  template <typename StepFunction, typename FiniteCheck>
  void Iterate(ResidualFunction& problem, Eigen::Ref<Eigen::VectorXd> u,
               SolveReport& report, const StepFunction& step,
               const FiniteCheck& finite);
  /// The dynamic-size step (any size, square or wide).
  bool DynamicStep();

  double lambda_ = 0.1;
  bool stop_on_residual_ = true;
  bool use_dual_form_ = false;
  Eigen::VectorXd h_;
  Eigen::MatrixXd J_;
  Eigen::MatrixXd normal_;  // J^T J + lambda I  (or J J^T + lambda I)
  Eigen::VectorXd rhs_;     // J^T h             (or h)
  Eigen::VectorXd delta_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
};

}  // namespace herdbench
