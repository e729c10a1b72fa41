#pragma once

#include <string>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <herdbench/solvers/root_solver.h>

namespace herdbench {

/// `lm-adaptive`: Levenberg-Marquardt with step acceptance and adaptive
/// damping (what MATLAB's fsolve/lsqnonlin 'levenberg-marquardt' does), to
/// contrast with the paper's fixed-lambda `lm`.
///
/// Formulation: least squares on h, cost c(u) = 1/2 ||h(u)||^2. Each trial
///   Delta = (J^T J + lambda I)^{-1} J^T h(u),   u_trial = u - Delta
/// (wide systems, m < n: Delta = J^T (J J^T + lambda I)^{-1} h, the same
/// vector from an m x m system). The trial is accepted iff the cost decreases
/// (rule `marquardt`) or the gain ratio rho > 0 (rule `nielsen`); only then is
/// the Jacobian re-evaluated. A trial whose residual evaluation fails (false
/// or non-finite h) is a rejected step.
///
/// Damping rules (option `rule`), lambda starts at option `lambda` on every
/// solve (no damping is carried between solves):
///  - `marquardt`: rejected -> lambda *= 10; accepted -> lambda /= 10.
///  - `nielsen`:   rho = (c(u) - c(u_trial)) / (1/2 Delta^T (lambda Delta +
///    J^T h)); accepted (rho > 0) -> lambda *= max(1/3, 1 - (2 rho - 1)^3),
///    nu = 2; rejected -> lambda *= nu, nu *= 2.
/// lambda is kept in [1e-20, 1e20].
///
/// Stops (checked in this order): ||h||_2 <= residual_tolerance; an accepted
/// step with ||Delta||_2 <= step_tolerance; a rejected step with
/// ||Delta||_2 <= step_tolerance (no decrease is possible at that scale);
/// lambda would exceed its maximum; max_iterations trials; time_limit_s.
///
/// `iterations` = trial steps, i.e. damped linear solves, accepted or not
/// (this equals the Jacobian evaluations + rejected trials). The number of
/// accepted steps of the last solve is last_accepted_steps().
///
/// Options:
///  - `lambda` (double, default 0.1 = the paper's lambda, range [1e-20, 1e20]):
///    initial damping of every solve.
///  - `rule` (`marquardt` | `nielsen`, default `marquardt`).
///
/// Native codes -> uniform status (before the harness's own ||h|| check):
///  0 residual below tolerance          -> kConverged
///  1 accepted step below step_tol      -> kConverged (harness: kStalled if
///                                         ||h|| is above tolerance)
///  2 rejected step below step_tol      -> kStalled
///  3 max_iterations trials             -> kMaxIterations
///  4 time limit                        -> kTimeLimit
///  5 evaluation failed at the start or
///    Jacobian at an accepted iterate   -> kEvaluationFailed
///  6 damping reached its maximum       -> kStalled
///  7 Cholesky of the damped matrix
///    failed at maximal damping          -> kNumericalFailure
///
/// Normal matrices of 4, 6, 8, 10 or 12 rows (2-6 agents; the paper's 10 x 10)
/// use lm's compile-time-sized kernels (solvers/small_dense_kernels.h:
/// register-tiled symmetric product, Cholesky and triangular solves); other
/// sizes Eigen's dynamic ones. Both compute the same step up to rounding.
///
/// Allocation-free after Setup; wide systems supported.
class LmAdaptiveRootSolver final : public RootSolver {
 public:
  enum class Rule { kMarquardt, kNielsen };

  std::string_view name() const override;
  CapabilitySet capabilities() const override;
  std::string library_version() const override;

  double initial_lambda() const { return lambda0_; }
  Rule rule() const { return rule_; }
  /// Accepted steps of the last Solve (iterations counts all trials).
  int last_accepted_steps() const { return accepted_; }

 private:
  void DoSetup(const ProblemSize& size, const CommonOptions& common,
               BackendOptions& options) override;
  void DoSolve(ResidualFunction& problem, Eigen::Ref<Eigen::VectorXd> u,
               SolveReport& report) override;

  /// Fills normal_ and g_ from J_ and h_ (the Jacobian at the current u).
  void FormNormalEquations();
  /// delta_ = damped step for the current lambda_; false if Cholesky failed.
  bool ComputeStep();
  /// Updates lambda_/nu_ after a trial; false when lambda hit its maximum.
  bool UpdateDamping(bool accepted, double rho);

  double lambda0_ = 0.1;
  Rule rule_ = Rule::kMarquardt;
  bool use_dual_form_ = false;

  // Per-solve state.
  double lambda_ = 0.1;
  double projected_decrease_ = 0;  // model decrease of a projected move
  double nu_ = 2.0;
  int accepted_ = 0;

  Eigen::VectorXd h_;        // h at the current u
  Eigen::VectorXd h_trial_;  // h at the trial point
  Eigen::MatrixXd J_;        // J at the current u (column-major, m x n)
  Eigen::MatrixXd J_trial_;  // J at the trial point (swapped in on accept)
  Eigen::MatrixXd normal_;   // J^T J (n x n) or J J^T (m x m), undamped
  Eigen::MatrixXd damped_;   // normal_ + lambda I
  Eigen::VectorXd g_;        // J^T h
  Eigen::VectorXd rhs_;      // h (dual form), J d (projected moves)
  Eigen::VectorXd delta_;
  Eigen::VectorXd u_trial_;
  Eigen::MatrixXd transposed_;  // J^T (fixed-size square path)
  bool fixed_size_ = false;     // small_dense kernels instead of Eigen's
  Eigen::LLT<Eigen::MatrixXd> llt_;
};

}  // namespace herdbench
