#pragma once

// The direct half of the wrapper-overhead family (benchmark_suite.h:
// direct/<backend>/<scenario> against wrapped/<backend>/<scenario>).
//
// A DirectSolver drives one library the way a competent user would without
// RootSolver, configured exactly as the backend's Setup configures it under
// the warm-start profile with its default backend options (what the wrapped
// half runs: PerSolveOptions, no backend options), read off
// solvers/<backend>_root_solver.cc: the same library calls, formulation,
// options (trust-region radius, box around u_k, xtol, KINSOL's
// max_newton_step and msbset, Ipopt's tolerances and mumps_mem_percent,
// hybrj's factor, ...), the same stopping rules and the same iteration
// count. Where a backend enforces the comparison's residual test
// ||h||_2 <= residual_tolerance or the iteration budget k_max from a
// library callback (Ceres' iteration callback, NLopt's objective and
// constraints, Ipopt's intermediate_callback, KINSOL's residual function,
// hybrj's functor), the direct solver has the same callback: a direct user
// who wants that test needs it too. NLopt's callback tests are the very
// class the backends use (nlopt_internal::CallbackTests).
//
// What it leaves out is the wrapper's own: the size checks, the copy of the
// warm start, the counting ResidualFunction (virtual) indirection, the
// finiteness checks and the failure bookkeeping (last good point, failed
// evaluation flags, verdict mapping), the exception guard, the harness's
// residual re-check and the time limit (RequireMirroredOptions). On the
// problems of this family (no failed evaluation, no non-finite value) the
// two halves therefore take the same iterations and evaluations and end at
// the same u; tests/bench/direct_call_test.cc checks it per solve. One file
// per library (direct_call_<library>.cc); each library's code is compiled
// only when HERDBENCH_HAVE_<LIBRARY> is 1.

#include <memory>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

#include "control/herding_residual.h"
#include "solvers/solve_report.h"
#include "solvers/solver_options.h"

namespace herdbench::bench {

/// The residual as a direct user calls it: HerdingResidual (a final class,
/// so the call is not virtual) plus the evaluation counts RootSolver's
/// harness keeps (calls with h requested, calls with J requested).
class CountedResidual {
 public:
  explicit CountedResidual(HerdingResidual& residual) : residual_(residual) {}

  int num_unknowns() const { return residual_.num_unknowns(); }
  int num_equations() const { return residual_.num_equations(); }

  /// As ResidualFunction::Evaluate (column-major J, h or J may be null).
  bool operator()(const double* u, double* h, double* J) {
    if (h != nullptr) ++residual_evaluations;
    if (J != nullptr) ++jacobian_evaluations;
    return residual_.Evaluate(u, h, J);
  }

  void ResetCounts() { residual_evaluations = jacobian_evaluations = 0; }

  int residual_evaluations = 0;
  int jacobian_evaluations = 0;

 private:
  HerdingResidual& residual_;
};

/// Throws std::invalid_argument unless `common` is what the direct solvers
/// mirror: the warm-start profile and no time limit (the time limit is
/// enforced from callbacks in some backends and is not part of the family).
inline void RequireMirroredOptions(const CommonOptions& common,
                                   const char* backend) {
  if (common.profile != SettingsProfile::kWarmStart) {
    throw std::invalid_argument(std::string("direct/") + backend +
                                ": mirrors the warm-start profile only");
  }
  if (common.time_limit_s != 0.0) {
    throw std::invalid_argument(std::string("direct/") + backend +
                                ": time_limit_s is not mirrored (must be 0)");
  }
}

/// One library set up for one problem size. The caller changes the
/// residual's sample between solves and times each Solve call.
class DirectSolver {
 public:
  explicit DirectSolver(HerdingResidual& residual) : residual_(residual) {}
  virtual ~DirectSolver() = default;
  DirectSolver(const DirectSolver&) = delete;
  DirectSolver& operator=(const DirectSolver&) = delete;

  /// Solves h(u) = 0 from the warm start u (in/out) and sets
  /// report.iterations (counted as the backend counts them) and the
  /// evaluation counts; the caller decides the status.
  virtual void Solve(Eigen::Ref<Eigen::VectorXd> u, SolveReport& report) = 0;

 protected:
  /// Copies the evaluation counts of the solve into the report.
  void ReportCounts(SolveReport& report) const {
    report.residual_evaluations = residual_.residual_evaluations;
    report.jacobian_evaluations = residual_.jacobian_evaluations;
  }

  CountedResidual residual_;
};

/// The direct solver of one backend for the residual's size, set up with
/// `common` (warm-start profile, see RequireMirroredOptions) and the
/// backend's default options; null when the library is not built in.
/// Throws std::invalid_argument for options it does not mirror and
/// std::runtime_error when the library rejects the setup. The residual must
/// outlive the solver.
using DirectSolverFactory = std::unique_ptr<DirectSolver> (*)(
    HerdingResidual& residual, const CommonOptions& common);

std::unique_ptr<DirectSolver> MakeDirectCeresTiny(HerdingResidual& residual,
                                                  const CommonOptions& common);
std::unique_ptr<DirectSolver> MakeDirectCeres(HerdingResidual& residual,
                                              const CommonOptions& common);
std::unique_ptr<DirectSolver> MakeDirectNloptSlsqp(HerdingResidual& residual,
                                                   const CommonOptions& common);
std::unique_ptr<DirectSolver> MakeDirectNloptLsq(HerdingResidual& residual,
                                                 const CommonOptions& common);
std::unique_ptr<DirectSolver> MakeDirectIpopt(HerdingResidual& residual,
                                              const CommonOptions& common);
std::unique_ptr<DirectSolver> MakeDirectKinsol(HerdingResidual& residual,
                                               const CommonOptions& common);
std::unique_ptr<DirectSolver> MakeDirectEigenHybrid(
    HerdingResidual& residual, const CommonOptions& common);

}  // namespace herdbench::bench
