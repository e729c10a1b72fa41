#pragma once

#include <memory>
#include <string>

#include <Eigen/Core>

#include <herdbench/solvers/backend_descriptor.h>
#include <herdbench/solvers/direct_solver.h>
#include <herdbench/solvers/root_solver.h>

namespace herdbench {

/// The library called directly, configured as this backend under the
/// warm-start profile (solvers/direct_solver.h; defined in
/// solvers/ceres_direct_solver.cc, built with the library).
std::unique_ptr<DirectSolver> MakeDirectCeres(const DirectResidual& residual,
                                              const CommonOptions& common);

/// The fields of the `ceres` descriptor that need no library: the
/// backend's file adds its factories, its library's stub
/// (no_<library>.cc) uses them as they are.
inline constexpr OptionSpec kCeresOptions[] = {
    {"linear_solver", "choice",
     "dense_qr | dense_normal_cholesky | sparse_normal_cholesky", "dense_qr",
     "sparse_normal_cholesky", "dense_normal_cholesky"},
    {"trust_region", "choice", "levenberg_marquardt | dogleg",
     "levenberg_marquardt", "levenberg_marquardt", "dogleg"},
    {"initial_trust_region_radius", "double", "[1e-12, 1e32]", "1", "1e4",
     "10"},
    {"function_tolerance", "double", "[0, 1]", "1e-15", "1e-6", "1e-12"},
    {"gradient_tolerance", "double", "[0, 1]", "1e-16", "1e-10", "1e-12"},
    {"parameter_tolerance", "double", "[0, 1]", "", "", "1e-10"},
};
inline constexpr BackendDescriptor kCeresIdentity{
    "ceres",
    "Ceres Solver",
    "HERDBENCH_WITH_CERES",
    {Capability::kWideSystems, Capability::kNeedsJacobian,
     Capability::kThreadSafe, Capability::kBounds, Capability::kTallSystems},
    nullptr,
    nullptr,
    OptionSchema::Of(kCeresOptions)};

namespace ceres_detail {
struct Workspace;  // the adapter (ceres_adapter.h) and checked residual
}

/// `ceres`: ceres::Solve (Debian's Ceres 2.1.0) on the least-squares cost
/// 1/2 ||h(u)||^2, one residual block of size m on one parameter block of
/// size n. The Problem is built once in Setup and reused: the parameter
/// block is the backend's own buffer (u is copied in and out), and the cost
/// function forwards to the ResidualFunction of the current solve (Ceres
/// wants a row-major Jacobian; the cost function transposes the column-major
/// one). Trust region, dense linear solver, num_threads = 1, logging SILENT.
///
/// Options:
///  - `linear_solver` (`dense_qr` | `dense_normal_cholesky`, default
///    `dense_qr`). Set explicitly: Debian's Ceres defaults to
///    SPARSE_NORMAL_CHOLESKY.
///  - `trust_region` (`levenberg_marquardt` | `dogleg`, default
///    `levenberg_marquardt`; dogleg is TRADITIONAL_DOGLEG).
///
/// Common-option mapping:
///  - residual_tolerance: an IterationCallback returns
///    SOLVER_TERMINATE_SUCCESSFULLY once the iteration's cost <= 1/2 tol^2
///    (Ceres has no absolute residual stop); function_tolerance = 1e-15 and
///    gradient_tolerance = 1e-16 so Ceres' relative tests rarely stop first;
///  - step_tolerance: parameter_tolerance = step_tolerance / (||u_in|| + 1)
///    per solve (Ceres tests ||dx|| <= (||x|| + ptol) ptol);
///  - max_iterations: max_num_iterations;
///  - time_limit_s: max_solver_time_in_seconds (0 -> 1e9, i.e. none).
///
/// `iterations` = trial steps = Summary::iterations.size() - 1 (Ceres lists
/// iteration 0, the initial evaluation, and counts it as successful).
///
/// Native code = ceres::TerminationType -> uniform status:
///  CONVERGENCE (0)  -> kConverged (harness: kStalled if ||h|| is large)
///  NO_CONVERGENCE (1) -> kTimeLimit if the message is Ceres' "Maximum
///                       solver time reached", else kMaxIterations
///  FAILURE (2)      -> kEvaluationFailed if the residual function failed
///                      during the solve, else kNumericalFailure
///  USER_SUCCESS (3) -> kConverged (the residual callback)
///  USER_FAILURE (4) -> kNumericalFailure (not used)
/// native_message = Summary::message (owned by this solver).
///
/// Evaluation failures (false or non-finite h/J) are returned to Ceres as
/// `false`: at a trial point Ceres treats the step as invalid and shrinks
/// the trust region (FAILURE after 5 consecutive invalid steps); at the
/// start it fails at once. Ceres only writes parameters back when the
/// solution is usable, so u stays the warm start on FAILURE. Known limit:
/// when the evaluation at the start (or the Jacobian at an accepted
/// iterate) fails, Ceres 2.1 prints "Terminating: Residual and Jacobian
/// evaluation failed." through glog to stderr even with logging SILENT.
///
/// Not allocation-free: every ceres::Solve re-runs the preprocessor and
/// fills a Summary (strings, vectors). Wide systems (m < n) work with both
/// trust regions.
class CeresRootSolver final : public RootSolver {
 public:
  CeresRootSolver();
  ~CeresRootSolver() override;

  std::string_view name() const override { return kCeresIdentity.name; }
  CapabilitySet capabilities() const override {
    return kCeresIdentity.capabilities;
  }
  std::string library_version() const override;

 private:
  void DoSetup(const ProblemSize& size, const CommonOptions& common,
               BackendOptions& options) override;
  void DoSolve(ResidualFunction& problem, Eigen::Ref<Eigen::VectorXd> u,
               SolveReport& report) override;

  std::unique_ptr<ceres_detail::Workspace> ws_;
  bool bounded_ = false;  // the last solve set bounds on the block
};

}  // namespace herdbench
