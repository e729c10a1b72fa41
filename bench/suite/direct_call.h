#pragma once

// The direct half of the wrapper-overhead family (benchmark_suite.h:
// direct/<backend>/<scenario> against wrapped/<backend>/<scenario>).
//
// A DirectSolver drives one library the way a competent user would without
// RootSolver: everything is set up once, outside the timed region, exactly
// as the backend's Setup configures it with its default backend options (the
// same algorithm, formulation, stopping rules and iteration budget, read off
// solvers/<backend>_root_solver.cc), and a solve does only what the library
// needs per call. What it leaves out is the wrapper's: size checks, the copy
// of the warm start, the counting ResidualFunction, the finiteness checks
// and failure bookkeeping, the exception guard and the harness's residual
// re-check. One file per library (direct_call_<library>.cc); each library's
// code is compiled only when HERDBENCH_HAVE_<LIBRARY> is 1.

#include <memory>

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
/// `common` and the backend's default options; null when the library is not
/// built in. Throws std::runtime_error when the library rejects the setup.
/// The residual must outlive the solver.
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
