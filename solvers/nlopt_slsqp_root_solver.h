#pragma once

#include <memory>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include <herdbench/solvers/backend_descriptor.h>
#include <herdbench/solvers/direct_solver.h>
#include <herdbench/solvers/root_solver.h>

namespace nlopt {
class opt;
}

namespace herdbench {

/// The library called directly, configured as this backend under the
/// warm-start profile (solvers/direct_solver.h; defined in
/// solvers/nlopt_direct_solver.cc, built with the library).
std::unique_ptr<DirectSolver> MakeDirectNloptSlsqp(
    const DirectResidual& residual, const CommonOptions& common);

/// The fields of the `nlopt-slsqp` descriptor that need no library: the
/// backend's file adds its factories, its library's stub
/// (no_<library>.cc) uses them as they are.
inline constexpr OptionSpec kNloptSlsqpOptions[] = {
    {"max_evaluations", "int", "[0, 1000000000]", "0", "0", "1000"},
    {"box_half_width", "double", "[0, 1e9]", "0", "0", "2"},
    {"xtol_abs", "double", "[0, 1e9]", "step_tolerance", "0", "1e-10"},
};
inline constexpr BackendDescriptor kNloptSlsqpIdentity{
    "nlopt-slsqp",
    "NLopt",
    "HERDBENCH_WITH_NLOPT",
    {Capability::kWideSystems, Capability::kNeedsJacobian,
     Capability::kThreadSafe, Capability::kBounds},
    nullptr,
    nullptr,
    OptionSchema::Of(kNloptSlsqpOptions)};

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

/// The comparison's tests inside an NLopt callback, which NLopt lacks:
/// iterations are counted as gradient evaluations after the first (one per
/// accepted iterate; line-search trials evaluate without a gradient), and
/// the solve is force-stopped at the first point with ||h||_2 <=
/// residual_tolerance or at the gradient evaluation of iterate k_max.
/// The point that ended the solve is kept (NLopt's own x after a forced
/// stop is the best point it tracked, which may be another).
///
/// A guard besides: more than kMaxTrialsPerIteration evaluations without a
/// gradient (no iteration completed) end the solve as stalled. NLopt
/// 2.7.1's SLSQP was seen here re-evaluating one point without end on a
/// problem without a root (h = u^2 + 1 from a warm start, no xtol); Kraft's
/// line search itself takes at most 10 trials per iteration.
class CallbackTests {
 public:
  void Setup(int n, double residual_tolerance, int max_iterations) {
    residual_tolerance_ = residual_tolerance;
    max_iterations_ = max_iterations;
    stop_point_.resize(n);
  }
  static constexpr int kMaxTrialsPerIteration = 100;

  void Begin() {
    gradient_evaluations_ = 0;
    trials_since_gradient_ = 0;
    residual_reached_ = budget_reached_ = looping_ = false;
  }
  /// After a successful evaluation at x with residual norm `h_norm`: true
  /// when the solve must stop now.
  bool Check(const double* x, double h_norm, bool with_gradient) {
    if (with_gradient) {
      ++gradient_evaluations_;
      trials_since_gradient_ = 0;
    } else {
      ++trials_since_gradient_;
    }
    if (h_norm <= residual_tolerance_) {
      residual_reached_ = true;
    } else if (with_gradient && iterations() >= max_iterations_) {
      budget_reached_ = true;
    } else if (trials_since_gradient_ > kMaxTrialsPerIteration) {
      looping_ = true;
    } else {
      return false;
    }
    stop_point_ = Eigen::Map<const Eigen::VectorXd>(x, stop_point_.size());
    return true;
  }
  int iterations() const {
    return gradient_evaluations_ > 0 ? gradient_evaluations_ - 1 : 0;
  }
  bool residual_reached() const { return residual_reached_; }
  bool budget_reached() const { return budget_reached_; }
  bool looping() const { return looping_; }
  const Eigen::VectorXd& stop_point() const { return stop_point_; }

 private:
  double residual_tolerance_ = 0.0;
  int max_iterations_ = 0;
  int gradient_evaluations_ = 0;
  int trials_since_gradient_ = 0;
  bool residual_reached_ = false, budget_reached_ = false, looping_ = false;
  Eigen::VectorXd stop_point_;
};

/// The box of one solve, set on `opt`: the solver's per-solve bounds
/// (RootSolver::SetBounds) intersected with u +- half_width (the
/// `box_half_width` option; 0 = none). Without either, a box left by an
/// earlier solve is cleared (`bounded` remembers it). lower and upper are
/// the caller's n-sized buffers.
void SetSolveBox(nlopt::opt& opt, const Eigen::Ref<const Eigen::VectorXd>& u,
                 double half_width, const RootSolver& solver,
                 std::vector<double>& lower, std::vector<double>& upper,
                 bool& bounded);

/// The adapter (nlopt_adapter.h) and the checked residual of a backend;
/// see nlopt_backend_workspace.h.
struct Workspace;

/// Fills report and u after an NLopt solve that used CallbackTests.
void FinishSolve(int code, bool evaluation_failed, const CallbackTests& tests,
                 const std::vector<double>& x, const Eigen::VectorXd& last_good,
                 Eigen::Ref<Eigen::VectorXd> u, SolveReport& report);

}  // namespace nlopt_internal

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

  std::string_view name() const override { return kNloptSlsqpIdentity.name; }
  CapabilitySet capabilities() const override {
    return kNloptSlsqpIdentity.capabilities;
  }
  std::string library_version() const override;

 private:
  void DoSetup(const ProblemSize& size, const CommonOptions& common,
               BackendOptions& options) override;
  void DoSolve(ResidualFunction& problem, Eigen::Ref<Eigen::VectorXd> u,
               SolveReport& report) override;

  std::unique_ptr<nlopt_internal::Workspace> ws_;
};

}  // namespace herdbench
