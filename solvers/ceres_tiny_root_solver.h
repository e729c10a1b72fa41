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
std::unique_ptr<DirectSolver> MakeDirectCeresTiny(
    const DirectResidual& residual, const CommonOptions& common);

/// The fields of the `ceres-tiny` descriptor that need no library: the
/// backend's file adds its factories, its library's stub
/// (no_<library>.cc) uses them as they are.
inline constexpr OptionSpec kCeresTinyOptions[] = {
    {"gradient_tolerance", "double", "[0, 1]", "1e-14", "1e-10", "1e-12"},
    {"function_tolerance", "double", "[0, 1]", "0", "1e-6", "1e-12"},
    {"initial_trust_region_radius", "double", "[1e-12, 1e32]", "1", "1e4",
     "10"},
    {"parameter_tolerance", "double", "[0, 1]", "", "", "1e-10"},
};
inline constexpr BackendDescriptor kCeresTinyIdentity{
    "ceres-tiny",
    "Ceres Solver",
    "HERDBENCH_WITH_CERES",
    {Capability::kWideSystems, Capability::kNeedsJacobian,
     Capability::kThreadSafe, Capability::kAllocationFree,
     Capability::kTallSystems},
    nullptr,
    nullptr,
    OptionSchema::Of(kCeresTinyOptions)};

namespace ceres_tiny_detail {
struct Workspace;  // the adapter (ceres_tiny_adapter.h) and checked residual
}

/// `ceres-tiny`: ceres::TinySolver (Debian's Ceres 2.1.0), a dense
/// Levenberg-Marquardt on the least-squares cost 1/2 ||h(u)||^2 with Jacobi
/// column scaling, normal equations + LDLT, Nielsen's damping update and
/// rho > 0 step acceptance. The LM diagonal keeps J^T J + D positive
/// definite, so wide systems (m < n) work.
///
/// Common-option mapping:
///  - cost_threshold = 1/2 residual_tolerance^2 (COST_TOO_SMALL <=> ||h|| <
///    residual_tolerance);
///  - function_tolerance = 0: 2.1.0 tests |cost change| < function_tolerance
///    as an absolute number, which stops warm-started solves early;
///  - parameter_tolerance = step_tolerance / (||u_in||_2 + 1), set per solve,
///    so TinySolver's relative test ||dx|| <= ptol (||x|| + ptol) is about
///    ||dx|| <= step_tolerance near the warm start;
///  - max_num_iterations = max_iterations + 1 (TinySolver's loop performs
///    max_num_iterations - 1 linear solves);
///  - time_limit_s: NOT enforced. TinySolver has no time or abort hook, so
///    kTimeLimit is never reported; a solve is bounded by max_iterations.
///
/// Options:
///  - `gradient_tolerance` (double, default 1e-14, range [1e-300, 1]):
///    max-norm of the Jacobi-scaled gradient J_s^T h below which it stops.
///  - `initial_trust_region_radius` (double, default 1e4, range [1e-12,
///    1e32]): TinySolver's initial 1/mu.
///
/// `iterations` = LM linear solves (trial steps, accepted or not).
///
/// Native code = TinySolver::Status -> uniform status:
///  0 GRADIENT_TOO_SMALL           -> kStalled
///  1 RELATIVE_STEP_SIZE_TOO_SMALL -> kStalled
///  2 COST_TOO_SMALL               -> kConverged
///  3 HIT_MAX_ITERATIONS           -> kMaxIterations
///  4 COST_CHANGE_TOO_SMALL        -> kStalled (cannot occur with
///                                    function_tolerance = 0)
/// (the harness upgrades kStalled to kConverged when ||h|| is small).
///
/// Evaluation failures (false return or non-finite h/J), which TinySolver
/// itself ignores, are handled by the adapter functor:
///  - at a trial point (residual only): the residual is reported as +inf, so
///    TinySolver rejects the step and increases the damping (as ceres::Solve
///    does with a failed step);
///  - at an accepted iterate (residual + Jacobian), including the start: the
///    adapter reports h = 0, J = 0, which ends TinySolver at once; the
///    backend reports kEvaluationFailed (native code 5, message "evaluation
///    failed at an accepted iterate") and returns the last iterate whose full
///    evaluation succeeded (the warm start if none).
///
/// Allocation: TinySolver 2.1.0 with dynamic sizes heap-allocates Eigen
/// product temporaries on every iteration (jtj_ = J^T J, g_ = J^T r,
/// jtj_ * lm_step_ are not noalias). This backend therefore instantiates
/// TinySolver with compile-time sizes for the square systems of the paper's
/// scenarios and their neighbours: m = n in {4, 6, 8, 10} (2, 3, 4, 5
/// herders for as many evaders); for those Solve does not touch the heap.
/// (A wider table, every even m <= n <= 12 and squares to 20, took 8.5 min
/// to compile at -O2, so it was cut.) Other sizes use the
/// dynamic-size TinySolver and do allocate;
/// capabilities().Has(Capability::kAllocationFree) reports false once such a
/// size has been set up.
class CeresTinyRootSolver final : public RootSolver {
 public:
  CeresTinyRootSolver();
  ~CeresTinyRootSolver() override;

  std::string_view name() const override { return kCeresTinyIdentity.name; }
  CapabilitySet capabilities() const override;
  std::string library_version() const override;

  /// True when the set-up size uses a compile-time-size TinySolver.
  bool fixed_size() const;

 private:
  void DoSetup(const ProblemSize& size, const CommonOptions& common,
               BackendOptions& options) override;
  void DoSolve(ResidualFunction& problem, Eigen::Ref<Eigen::VectorXd> u,
               SolveReport& report) override;

  std::unique_ptr<ceres_tiny_detail::Workspace> ws_;
};

}  // namespace herdbench
