#pragma once

#include <memory>
#include <string>

#include <Eigen/Core>

#include <herdbench/solvers/backend_descriptor.h>
#include <herdbench/solvers/direct_solver.h>
#include <herdbench/solvers/root_solver.h>

namespace herdbench {

/// This backend's descriptor (the registry lists it).
const BackendDescriptor& EigenHybridBackendDescriptor();

/// The library called directly, configured as this backend under the
/// warm-start profile (solvers/direct_solver.h; defined in
/// solvers/eigen_hybrid_direct_solver.cc, built with the library).
std::unique_ptr<DirectSolver> MakeDirectEigenHybrid(
    const DirectResidual& residual, const CommonOptions& common);

namespace eigen_hybrid_detail {
struct Workspace;  // Eigen::HybridNonLinearSolver and its functor; see .cc
}

/// The hybrj backend (registry name: its descriptor,
/// EigenHybridBackendDescriptor): Powell's hybrid (dogleg) method for a square
/// system, Eigen::HybridNonLinearSolver from Eigen 3.4's unsupported
/// NonLinearOptimization module (a port of MINPACK's hybrj), with the
/// problem's analytic Jacobian. QR of J, dogleg step inside a trust region,
/// Broyden rank-one updates of the factorization between Jacobian
/// evaluations, which it recomputes after two failed steps. Square systems
/// only (m == n); Setup refuses wide ones.
///
/// Driven step by step (solveInit, then solveOneStep, which returns after
/// each Jacobian evaluation's inner loop) so that between steps the backend
/// can stop on ||h||_2 <= residual_tolerance (hybrj only stops on a
/// relative trust-region size) and on the time limit.
///
/// Common-option mapping:
///  - residual_tolerance: checked after solveInit and after every
///    solveOneStep (fnorm = ||h(x)||_2 of the current iterate);
///  - step_tolerance: Parameters::xtol = step_tolerance, which hybrj uses as
///    a RELATIVE bound: it stops when delta <= xtol ||D x|| (D = column norms
///    of the initial Jacobian, increased over the run);
///  - max_iterations: Parameters::maxfev = max_iterations + 1 (the initial
///    evaluation counts as one), i.e. at most max_iterations trial steps;
///  - time_limit_s: checked between solveOneStep calls (one outer step may
///    overrun).
///
/// Options:
///  - `factor` (double, default 100, range [1e-6, 1e6]): hybrj's initial
///    step bound factor, delta_0 = factor ||D u_in|| (or factor if that is 0).
///
/// `iterations` = trial steps = function evaluations - 1 (each trial
/// evaluates h at x + p once).
///
/// Native code = HybridNonLinearSolverSpace::Status -> uniform status:
///  -1 Running (stopped by herdbench: ||h|| <= residual_tolerance)
///                                  -> kConverged
///  -1 Running (time limit)         -> kTimeLimit
///   0 ImproperInputParameters      -> kNumericalFailure
///   1 RelativeErrorTooSmall        -> kConverged (harness: kStalled if
///                                     ||h|| is large)
///   2 TooManyFunctionEvaluation    -> kMaxIterations
///   3 TolTooSmall                  -> kStalled
///   4 NotMakingProgressJacobian    -> kStalled
///   5 NotMakingProgressIterations  -> kStalled
///   6 UserAsked: the functor aborted because the ResidualFunction failed
///     (false or non-finite h/J)    -> kEvaluationFailed, or because the
///     trial point itself was non-finite -> kNumericalFailure.
/// hybrj only moves x on a successful step, so after an abort u is the last
/// accepted iterate.
///
/// Not allocation-free: hybrj builds a HouseholderQR and two std::vectors
/// of Givens rotations on every Jacobian evaluation.
class EigenHybridRootSolver final : public RootSolver {
 public:
  EigenHybridRootSolver();
  ~EigenHybridRootSolver() override;

  std::string_view name() const override;
  CapabilitySet capabilities() const override;
  /// "Eigen 3.4.0 unsupported/NonLinearOptimization (MINPACK hybrj port)".
  std::string library_version() const override;

 private:
  void DoSetup(const ProblemSize& size, const CommonOptions& common,
               BackendOptions& options) override;
  void DoSolve(ResidualFunction& problem, Eigen::Ref<Eigen::VectorXd> u,
               SolveReport& report) override;

  std::unique_ptr<eigen_hybrid_detail::Workspace> ws_;
  /// hybrj's xtol when fixed; < 0: step_tolerance / (||u_in|| + 1) per solve.
  double relative_xtol_ = -1.0;
};

}  // namespace herdbench
