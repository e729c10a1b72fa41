#pragma once

// The NLopt backends' side of the adapter (nlopt_adapter.h): the residual
// with the wrapper's checks, and the workspace both backends build in
// Setup. Internal to nlopt_slsqp_root_solver.cc and nlopt_lsq_root_solver.cc.

#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "solvers/nlopt_adapter.h"
#include "solvers/residual_function.h"

namespace herdbench::nlopt_internal {

/// The ResidualFunction of the current solve with the wrapper's checks. An
/// evaluation that returns false, is non-finite (a residual whose norm
/// overflows too: SLSQP's subproblem then loops on infinities without
/// calling back) or throws is recorded and reported as failed; once one
/// failed, the problem is not called again (LBFGS and TNEWTON ignore
/// force_stop). Keeps the last finitely evaluated point.
struct CheckedResidual {
  ResidualFunction* problem = nullptr;
  int m = 0;
  int n = 0;
  bool failed = false;
  Eigen::VectorXd last_good;

  bool operator()(const double* x, double* h, double* J) {
    bool ok = false;
    try {
      ok = !failed && problem->Evaluate(x, h, J) && AllFinite(h, m) &&
           std::isfinite(
               Eigen::Map<const Eigen::VectorXd>(h, m).squaredNorm()) &&
           (J == nullptr ||
            Eigen::Map<const Eigen::MatrixXd>(J, m, n).allFinite());
    } catch (...) {
      ok = false;
    }
    if (!ok) {
      failed = true;
      return false;
    }
    last_good = Eigen::Map<const Eigen::VectorXd>(x, n);
    return true;
  }
};

/// The checked residual, the adapter and the per-solve box of a backend,
/// built in Setup.
struct Workspace {
  /// box_half_width: the `box_half_width` option (0: no box around u_k).
  Workspace(Formulation formulation, int m, int n, const CommonOptions& common,
            const Settings& settings, double box_half_width)
      : adapter(formulation, m, n, common, settings),
        half_width(box_half_width),
        lower(n, -HUGE_VAL),
        upper(n, HUGE_VAL) {
    checked.m = m;
    checked.n = n;
    checked.last_good.resize(n);
  }

  /// One backend solve from u (in/out) with the solver's bounds
  /// (SetSolveBox), reported by FinishSolve.
  void Solve(const RootSolver& solver, ResidualFunction& problem,
             Eigen::Ref<Eigen::VectorXd> u, SolveReport& report) {
    checked.problem = &problem;
    checked.failed = false;
    checked.last_good = u;
    SetSolveBox(adapter.opt(), u, half_width, solver, lower, upper, bounded);
    const int code = adapter.Solve(checked, u);
    checked.problem = nullptr;
    FinishSolve(code, checked.failed, adapter.tests(), adapter.x(),
                checked.last_good, u, report);
  }

  CheckedResidual checked;
  Adapter<CheckedResidual> adapter;
  double half_width;                 // 0: no box
  std::vector<double> lower, upper;  // the solve's box (SetSolveBox)
  bool bounded = false;              // the last solve had a box
};

}  // namespace herdbench::nlopt_internal
