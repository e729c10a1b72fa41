#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include <herdbench/solvers/backend_descriptor.h>
#include <herdbench/solvers/direct_solver.h>
#include <herdbench/solvers/nlopt_slsqp_root_solver.h>  // nlopt_internal helpers
#include <herdbench/solvers/root_solver.h>

namespace nlopt {
class opt;
}

namespace herdbench {

/// The library called directly, configured as this backend under the
/// warm-start profile (solvers/direct_solver.h; defined in
/// solvers/nlopt_direct_solver.cc, built with the library).
std::unique_ptr<DirectSolver> MakeDirectNloptLsq(const DirectResidual& residual,
                                                 const CommonOptions& common);

/// The fields of the `nlopt-lsq` descriptor that need no library: the
/// backend's file adds its factories, its library's stub
/// (no_<library>.cc) uses them as they are.
inline constexpr OptionSpec kNloptLsqOptions[] = {
    {"algorithm", "choice", "slsqp | lbfgs | tnewton-precond-restart", "slsqp",
     "slsqp", "lbfgs"},
    {"max_evaluations", "int", "[0, 1000000000]", "0", "0", "1000"},
    {"vector_storage", "int", "[1, 10000]", "20", "20", "10"},
    {"box_half_width", "double", "[0, 1e9]", "0", "0", "2"},
    {"xtol_abs", "double", "[0, 1e9]", "step_tolerance", "0", "1e-10"},
};
inline constexpr BackendDescriptor kNloptLsqIdentity{
    "nlopt-lsq",
    "NLopt",
    "HERDBENCH_WITH_NLOPT",
    {Capability::kWideSystems, Capability::kNeedsJacobian,
     Capability::kThreadSafe, Capability::kBounds, Capability::kTallSystems},
    nullptr,
    nullptr,
    OptionSchema::Of(kNloptLsqOptions)};

/// `nlopt-lsq`: unconstrained least squares on h with a gradient-based
/// NLopt 2.7.1 algorithm:
///
///   min_u  f(u) = 1/2 ||h(u)||^2,   grad f = J^T h
///
/// Square and wide systems (a wide system has a manifold of minimisers; the
/// algorithm stops at whichever it reaches first).
///
/// Option `algorithm` (default `slsqp`). Measured here (warm-started
/// sequences of a planted h = A u + 0.3 tanh(B u) - b, Release build):
///  - `slsqp`: LD_SLSQP without constraints (dense BFGS). The default: the
///    only one that reaches tight targets. 0 failures in 1000 warm 10x10
///    solves at residual_tolerance 1e-8 and 1e-10 (2 % at 1e-12), about 32
///    evaluations and 55 us per solve; but a cold 100x100 solve needs more
///    than 100 evaluations (raise `max_evaluations`).
///  - `lbfgs`: LD_LBFGS. About 18 evaluations and 15-30 us per 10x10 solve,
///    but it stops (NLOPT_SUCCESS) near ||h|| ~ 1e-8: 1.2 % failures at a
///    1e-8 target, 99 % at 1e-10.
///  - `tnewton-precond-restart`: LD_TNEWTON_PRECOND_RESTART. About 24
///    evaluations and 13-22 us per 10x10 solve, 0 failures at 1e-8, but it
///    stops near ||h|| ~ 1e-9: 43 % failures at a 1e-10 target.
/// Option `vector_storage` (int, default 20, 1..10000): NLopt's
///    set_vector_storage (L-BFGS / preconditioner memory) for `lbfgs` and
///    `tnewton-precond-restart`. Always set, because NLopt's default grows
///    with maxeval (about 10 MB for large maxeval, tens of ms per solve).
/// Option `max_evaluations` (int, default 0 = max_iterations, 0..1e9).
///
/// Common options:
///  - residual_tolerance -> stopval = 1/2 residual_tolerance^2: the real
///    convergence test, f <= stopval <=> ||h||_2 <= residual_tolerance; a
///    warm start that already solves h = 0 costs one evaluation.
///  - step_tolerance -> xtol_abs (per component, between iterates).
///  - max_iterations -> maxeval (NLopt counts evaluations, not iterations);
///    `max_evaluations` overrides it.
///  - time_limit_s -> maxtime (0 = none).
///
/// Native codes: nlopt_result, mapped exactly as for `nlopt-slsqp` (see
/// nlopt_slsqp_root_solver.h): 1-4 -> converged verdict (re-checked by the
/// base), 5 -> max_iterations, 6 -> time_limit, -4 -> stalled (x kept),
/// other negatives -> numerical_failure; after a failed evaluation ->
/// evaluation_failed whatever the code (LBFGS and TNEWTON ignore
/// force_stop and end with FAILURE -1 a few evaluations later; the
/// callback no longer calls the problem once one evaluation failed).
/// `iterations` = NLopt's evaluation count.
///
/// Limits: a local minimum of ||h||^2 with h != 0 (e.g. h = u^2 + 1) ends as
/// stalled or max_iterations; the sum of squares squares the conditioning of
/// J, so accuracy is limited to about sqrt(eps) relative for ill-conditioned
/// systems. Not allocation-free (NLopt allocates per optimize).
class NloptLsqRootSolver final : public RootSolver {
 public:
  NloptLsqRootSolver();
  ~NloptLsqRootSolver() override;

  std::string_view name() const override { return kNloptLsqIdentity.name; }
  CapabilitySet capabilities() const override {
    return kNloptLsqIdentity.capabilities;
  }
  std::string library_version() const override;

  const std::string& algorithm() const { return algorithm_; }

 private:
  void DoSetup(const ProblemSize& size, const CommonOptions& common,
               BackendOptions& options) override;
  void DoSolve(ResidualFunction& problem, Eigen::Ref<Eigen::VectorXd> u,
               SolveReport& report) override;

  std::string algorithm_ = "slsqp";
  std::unique_ptr<nlopt_internal::Workspace> ws_;
};

}  // namespace herdbench
