#pragma once

#include <memory>
#include <string_view>

#include <Eigen/Core>

#include <herdbench/solvers/backend_descriptor.h>
#include <herdbench/solvers/direct_solver.h>
#include <herdbench/solvers/root_solver.h>

namespace herdbench {

/// The library called directly, configured as this backend under the
/// warm-start profile (solvers/direct_solver.h; defined in
/// solvers/kinsol_direct_solver.cc, built with the library).
std::unique_ptr<DirectSolver> MakeDirectKinsol(const DirectResidual& residual,
                                               const CommonOptions& common);

/// The fields of the `kinsol` descriptor that need no library: the
/// backend's file adds its factories, its library's stub
/// (no_<library>.cc) uses them as they are.
inline constexpr OptionSpec kKinsolOptions[] = {
    {"strategy", "choice", "linesearch | none", "linesearch", "linesearch",
     "none"},
    {"max_setup_calls", "int", "[1, 1000]", "1", "10", "5"},
    {"max_newton_step", "double", "[0, 1e300]", "1", "0", "2"},
    {"max_newton_5x", "choice", "failure | improved_iterate",
     "improved_iterate", "improved_iterate", "failure"},
};
inline constexpr BackendDescriptor kKinsolIdentity{
    "kinsol",
    "SUNDIALS KINSOL",
    "HERDBENCH_WITH_KINSOL",
    {Capability::kNeedsJacobian, Capability::kThreadSafe},
    nullptr,
    nullptr,
    OptionSchema::Of(kKinsolOptions)};

namespace kinsol_detail {
struct Workspace;  // the adapter (kinsol_adapter.h) and checked residual
}

/// `kinsol`: SUNDIALS 6.4.1 KINSOL Newton iteration on h(u) = 0, square
/// systems only (m == n), with the dense direct linear solver
/// (SUNLinSol_Dense, LU with partial pivoting) and the problem's exact
/// Jacobian (KINSetJacFn forwards to ResidualFunction with J requested;
/// SUNDIALS dense matrices are column-major like ResidualFunction's J).
///
/// Options:
///  - `strategy`: `linesearch` (default; KIN_LINESEARCH, Newton with a
///    backtracking line search) | `none` (KIN_NONE, full Newton steps).
///  - `max_setup_calls` (int, default 1, 1..1000): KINSOL's msbset, the
///    number of nonlinear iterations between Jacobian re-evaluations and
///    factorizations. 1 = exact Newton; 10 = KINSOL's own default
///    (modified Newton: fewer Jacobians, usually more iterations).
///
/// Common options (u_scale = f_scale = 1, i.e. no scaling):
///  - residual_tolerance -> fnormtol = residual_tolerance / sqrt(m). KINSOL
///    stops when the scaled max-norm ||f_scale .* h||_inf <= fnormtol; with
///    unit scaling ||h||_inf <= tol / sqrt(m) implies ||h||_2 <= tol.
///  - step_tolerance -> scsteptol: KINSOL stops (code 2) when
///    max_i |du_i| / (|u_i| + 1) < scsteptol, i.e. an absolute step test for
///    |u_i| << 1 and a relative one for |u_i| >> 1. 0 -> the smallest
///    positive double (KINSOL would read 0 as "use its default").
///  - max_iterations -> mxiter (nonlinear iterations).
///  - time_limit_s: KINSOL has none; the residual callback checks the wall
///    clock and ends the solve (native KIN_SYSFUNC_FAIL, uniform time_limit).
///
/// Native codes (KINSol's return flag) -> uniform verdict:
///   KIN_SUCCESS 0, KIN_INITIAL_GUESS_OK 1 -> converged (re-checked by base)
///   KIN_STEP_LT_STPTOL 2 -> stalled (becomes converged if ||h|| is small)
///   KIN_MAXITER_REACHED -6 -> max_iterations
///   KIN_LINESEARCH_NONCONV -5, KIN_LINESEARCH_BCFAIL -8 -> stalled
///   KIN_SYSFUNC_FAIL -13, KIN_FIRST_SYSFUNC_ERR -14, KIN_REPTD_SYSFUNC_ERR
///     -15 -> evaluation_failed (time_limit when our clock check stopped it)
///   KIN_LSETUP_FAIL -11 -> evaluation_failed when the Jacobian evaluation
///     failed, else numerical_failure (singular Jacobian)
///   others (KIN_MXNEWT_5X_EXCEEDED -7, KIN_LINSOLV_NO_RECOVERY -9,
///     KIN_LSOLVE_FAIL -12, ...) -> numerical_failure
/// Messages come from a static table (KINGetReturnFlagName allocates).
/// `iterations` = KINGetNumNonlinSolvIters. A residual or Jacobian that
/// evaluates to false, to a non-finite value, or throws, counts as a failed
/// evaluation (the callbacks return -1: unrecoverable, KINSOL stops at once).
///
/// u out: KINSOL's current iterate, or the last finitely evaluated point
/// after a failed evaluation. KINSOL's error messages are disabled
/// (KINSetErrFile(NULL)); nothing is printed.
///
/// Limits: square only (capabilities().Has(Capability::kWideSystems) = false);
/// KINSOL's step test is relative to |u|; its default max Newton step is 1000
/// ||u_0|| (at least 1000), so far-away roots may end as
/// KIN_MXNEWT_5X_EXCEEDED. Solve() does not allocate in KINSOL itself, but is
/// not declared allocation-free.
class KinsolRootSolver final : public RootSolver {
 public:
  KinsolRootSolver();
  ~KinsolRootSolver() override;

  std::string_view name() const override { return kKinsolIdentity.name; }
  CapabilitySet capabilities() const override {
    return kKinsolIdentity.capabilities;
  }
  std::string library_version() const override;

 private:
  void DoSetup(const ProblemSize& size, const CommonOptions& common,
               BackendOptions& options) override;
  void DoSolve(ResidualFunction& problem, Eigen::Ref<Eigen::VectorXd> u,
               SolveReport& report) override;

  std::unique_ptr<kinsol_detail::Workspace> ws_;
  bool mxnewt_5x_usable_ = true;
};

}  // namespace herdbench
