#pragma once

#include <Eigen/Core>
#include <memory>
#include <string_view>
#include <vector>

#include "solvers/root_solver.h"

namespace nlopt {
class opt;
}

namespace herdbench {

/// `nlopt-slsqp`: the minimum-change action with NLopt 2.7.1's LD_SLSQP
/// (Kraft's SQP with a dense BFGS Hessian):
///
///   min_u  1/2 ||u - u_k||^2   subject to   h(u) = 0
///
/// where u_k is the warm start. Square and wide systems. The constraint
/// Jacobian is the analytic one, transposed from ResidualFunction's
/// column-major m x n into NLopt's row-major m x n gradient layout.
///
/// Common options (NLopt stopping criteria, all others left disabled):
///  - residual_tolerance -> equality tolerance residual_tolerance / sqrt(m)
///    per component (so |h_i| <= tol_i for all i implies ||h||_2 <= target).
///  - step_tolerance -> xtol_abs (every component of the step between two
///    SLSQP iterates below it), and stopval = 1/2 step_tolerance^2: a feasible
///    point within step_tolerance of u_k ends the solve at once (an already
///    solved warm start costs one evaluation). 0 disables both.
///  - max_iterations -> maxeval. NLopt counts *evaluations* (each one is an
///    objective plus a constraint evaluation, line-search trials included),
///    not SQP iterations; option `max_evaluations` overrides it.
///  - time_limit_s -> maxtime (0 = none, as in NLopt).
///
/// Options: `max_evaluations` (int, default 0 = max_iterations, 0..1e9).
///
/// Native codes (nlopt_result) and their uniform verdict (the base re-checks
/// ||h||_2 and turns any verdict except the hard failures into kConverged when
/// the residual target is met):
///   SUCCESS 1, STOPVAL_REACHED 2, FTOL_REACHED 3, XTOL_REACHED 4 -> converged
///   MAXEVAL_REACHED 5 -> max_iterations;  MAXTIME_REACHED 6 -> time_limit
///   ROUNDOFF_LIMITED -4 -> stalled (x kept: "typically a useful result";
///     also what SLSQP returns for a rank-deficient Jacobian)
///   FAILURE -1, INVALID_ARGS -2, OUT_OF_MEMORY -3, FORCED_STOP -5 ->
///     numerical_failure
///   any code after a failed evaluation (Evaluate returned false, a
///     non-finite h or J, or threw; the callback calls force_stop and
///     NLopt normally returns FORCED_STOP -5) -> evaluation_failed
/// `iterations` = NLopt's evaluation count (nlopt_get_numevals).
///
/// u out: NLopt's final x; after an evaluation failure (or a non-finite x),
/// the last point whose residual evaluated finitely (the input if none).
///
/// Limits: SLSQP allocates its workspace inside every nlopt_optimize and
/// restarts its BFGS matrix from the identity each solve (no multiplier or
/// Hessian warm start); O(n^2) memory, O(n^3) time per iteration. SLSQP may
/// claim success with the constraints violated beyond tolerance (NLopt issue
/// 552), which the base's residual re-check catches. Not allocation-free.
class NloptSlsqpRootSolver final : public RootSolver {
 public:
  NloptSlsqpRootSolver();
  ~NloptSlsqpRootSolver() override;

  std::string_view name() const override { return "nlopt-slsqp"; }
  SolverCapabilities capabilities() const override {
    return {/*wide_systems=*/true, /*needs_jacobian=*/true,
            /*thread_safe=*/true, /*allocation_free=*/false};
  }
  std::string library_version() const override;

 private:
  void DoSetup(const ProblemSize& size, const CommonOptions& common,
               BackendOptions& options) override;
  void DoSolve(ResidualFunction& problem, Eigen::Ref<Eigen::VectorXd> u,
               SolveReport& report) override;

  static double Objective(unsigned n, const double* x, double* grad,
                          void* data);
  static void Constraints(unsigned m, double* result, unsigned n,
                          const double* x, double* grad, void* data);

  std::unique_ptr<nlopt::opt> opt_;
  ResidualFunction* problem_ = nullptr;  // valid during DoSolve only
  bool evaluation_failed_ = false;
  std::vector<double> x_;                // NLopt's in/out iterate
  Eigen::VectorXd anchor_;               // u_k
  Eigen::VectorXd last_good_;            // last finitely evaluated point
  Eigen::MatrixXd J_;                    // column-major m x n scratch
};

namespace nlopt_internal {

/// Uniform verdict and static message for an nlopt_result code;
/// `callback_failed` tells FORCED_STOP from our callback apart.
struct Verdict {
  SolveStatus status;
  std::string_view message;
};
Verdict MapResult(int nlopt_result, bool callback_failed);

/// Runs opt.optimize(x, f) and returns the nlopt_result code, catching every
/// exception the C++ wrapper throws (it throws on all negative codes; x is
/// already updated when it does).
int RunOptimize(nlopt::opt& opt, std::vector<double>& x) noexcept;

/// "NLopt <major>.<minor>.<bugfix>" from the linked library.
std::string LibraryVersion();

/// True when all `count` values are finite.
bool AllFinite(const double* values, long count);

}  // namespace nlopt_internal
}  // namespace herdbench
