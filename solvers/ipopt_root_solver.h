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
/// solvers/ipopt_direct_solver.cc, built with the library).
std::unique_ptr<DirectSolver> MakeDirectIpopt(const DirectResidual& residual,
                                              const CommonOptions& common);

/// The fields of the `ipopt` descriptor that need no library: the
/// backend's file adds its factories, its library's stub
/// (no_<library>.cc) uses them as they are.
inline constexpr OptionSpec kIpoptOptions[] = {
    {"hessian", "choice", "exact | limited-memory", "exact", "exact",
     "limited-memory"},
    {"fd_step", "double", "[1e-12, 1e-2]", "1e-7", "1e-7", "1e-6"},
    {"mumps_mem_percent", "int", "[1, 100000]", "100", "1000", "200"},
    {"box_half_width", "double", "[0, 1e9]", "0", "0", "2"},
    {"infeasible_point", "choice", "discard | use_if_bounded", "use_if_bounded",
     "use_if_bounded", "discard"},
    {"nlp_scaling_method", "choice", "none | gradient-based", "none",
     "gradient-based", "gradient-based"},
};
inline constexpr BackendDescriptor kIpoptIdentity{
    "ipopt",
    "Ipopt",
    "HERDBENCH_WITH_IPOPT",
    {Capability::kWideSystems, Capability::kNeedsJacobian, Capability::kBounds},
    nullptr,
    nullptr,
    OptionSchema::Of(kIpoptOptions)};

namespace ipopt_detail {
struct Workspace;  // the adapter (ipopt_adapter.h) and checked residual
}

/// `ipopt`: Ipopt 3.11.9 (interior point / filter line search; no bounds, so
/// no barrier term: it is a Newton-type SQP on the KKT system) through a
/// TNLP adapter, with MUMPS as the linear solver (the only one Debian links).
///
///  - square (m == n): min 0 subject to h(u) = 0. Ipopt special-cases square
///    problems (its convergence test is the constraint violation only) and
///    may end with Feasible_Point_Found.
///  - wide (m < n): min 1/2 ||u - u_k||^2 subject to h(u) = 0, u_k = the warm
///    start (the minimum-change action, as `nlopt-slsqp`).
/// The constraint Jacobian is dense and exact (the problem's J); the
/// starting point is the warm start; multipliers start at Ipopt's defaults.
///
/// Options:
///  - `hessian`: `exact` (default) | `limited-memory`.
///    ResidualFunction has no second derivatives, so `exact` is the exact
///    Lagrangian Hessian obj_factor * I_wide + sum_i lambda_i nabla^2 h_i
///    with the second term computed by forward differences of the analytic
///    J^T lambda (n extra Jacobian evaluations per Hessian, skipped when
///    lambda = 0; counted in jacobian_evaluations). For square systems the
///    Hessian does not change the primal Newton step. `limited-memory` is
///    Ipopt's L-BFGS approximation (no extra evaluations).
///  - `fd_step` (double, default 1e-7, in [1e-12, 1e-2]): relative forward
///    difference step for `exact`: delta_j = fd_step * max(1, |u_j|).
///  - `mumps_mem_percent` (int, default 100, in [1, 100000]): Ipopt's
///    option of the same name, the workspace MUMPS reserves beyond its own
///    estimate, in percent. With Ipopt's default, 1000, every factorization
///    of a 10-40 unknown system allocated two 2 MB arrays that glibc gave
///    back to the kernel on free: brk calls, page faults and heap trimming
///    took about half of the solve. A value that turns out too small costs
///    time only (MUMPS reports it and Ipopt refactorizes with twice the
///    value), so the option never changes the iterates.
/// No `linear_solver` option: only MUMPS works in this build.
///
/// Common options (Ipopt's internal NLP scaling is switched off,
/// nlp_scaling_method = none, so tolerances mean unscaled values):
///  - residual_tolerance -> constr_viol_tol = acceptable_constr_viol_tol =
///    residual_tolerance / sqrt(m) (max-norm, so ||h||_2 <= target) and
///    tol = residual_tolerance (overall NLP error; for square problems only
///    the constraint violation).
///  - step_tolerance: not mapped (Ipopt has no absolute step test; its
///    tiny_step_tol is relative to |u| and stays at its default).
///  - max_iterations -> max_iter.
///  - time_limit_s -> max_cpu_time (CPU time, Ipopt 3.11 has no wall-clock
///    limit) and a wall-clock check in intermediate_callback that stops
///    Ipopt (User_Requested_Stop) -> time_limit. 0 = Ipopt's default.
/// Also set: print_level 0, sb yes (no banner), Initialize("") so no
/// ipopt.opt file is ever read.
///
/// Native codes (ApplicationReturnStatus) -> uniform verdict:
///   Solve_Succeeded 0, Solved_To_Acceptable_Level 1, Feasible_Point_Found 6
///     -> converged (re-checked by the base)
///   Maximum_Iterations_Exceeded -1 -> max_iterations
///   Maximum_CpuTime_Exceeded -4 -> time_limit
///   Search_Direction_Becomes_Too_Small 3 -> stalled
///   Infeasible_Problem_Detected 2, Restoration_Failed -2 -> stalled (no
///     progress towards h = 0 is possible from here: a local minimiser of
///     the violation, e.g. h = u^2 + 1)
///   User_Requested_Stop 5 -> time_limit (our wall-clock check)
///   any code after a failed evaluation -> evaluation_failed (Evaluate
///     returned false, a non-finite h or J, or threw; the adapter then
///     aborts Ipopt, which reports NonIpopt_Exception_Thrown -101)
///   Invalid_Number_Detected -13 otherwise -> numerical_failure
///   all others (Diverging_Iterates 4, Error_In_Step_Computation -3, -10,
///     -11, -12, -100, -101, -102, -199) -> numerical_failure
/// `iterations` = Ipopt's iteration count (SolveStatistics).
///
/// u out: the final iterate from finalize_solution; after a failed
/// evaluation, the last point whose residual evaluated finitely.
///
/// Limits: about 0.5 ms per iteration for up to 40 unknowns, whatever the
/// size: 100x and more slower than the Newton codes at 10x10. The floor is
/// not switchable in Ipopt 3.11 + MUMPS 5.5: Ipopt's timing statistics call
/// getrusage around every timed task (a quarter of a 20-unknown solve),
/// MUMPS recomputes the size of its saved instance on every call (a sixth),
/// the algorithm re-reads its options on every solve, and a square solve
/// ends with one more factorization for the final multipliers.
/// thread_safe = false (Ipopt + MUMPS are not safe to run concurrently).
/// Not allocation-free.
class IpoptRootSolver final : public RootSolver {
 public:
  IpoptRootSolver();
  ~IpoptRootSolver() override;

  std::string_view name() const override { return kIpoptIdentity.name; }
  CapabilitySet capabilities() const override {
    return kIpoptIdentity.capabilities;
  }
  std::string library_version() const override;

 private:
  void DoSetup(const ProblemSize& size, const CommonOptions& common,
               BackendOptions& options) override;
  void DoSolve(ResidualFunction& problem, Eigen::Ref<Eigen::VectorXd> u,
               SolveReport& report) override;

  std::unique_ptr<ipopt_detail::Workspace> ws_;
  /// With a box (box_half_width or SetBounds): Infeasible_Problem_Detected's
  /// point is used as a bounded best effort.
  bool infeasible_use_if_bounded_ = true;  // option infeasible_point
};

}  // namespace herdbench
