#pragma once

// The NLopt backends' side of the adapter (nlopt_adapter.h): the residual
// with the wrapper's checks, and the workspace both backends build in
// Setup. Internal to nlopt_slsqp_root_solver.cc and nlopt_lsq_root_solver.cc.

#include <cmath>
#include <vector>

#include <Eigen/Core>

#include <herdbench/solvers/checked_residual.h>
#include <herdbench/solvers/nlopt_adapter.h>
#include <herdbench/solvers/residual_function.h>

namespace herdbench::nlopt_internal {

/// The ResidualFunction of the current solve with the wrapper's checks
/// (checked_residual.h): the first failed evaluation is reported and the
/// problem is not called again in that solve (LBFGS and TNEWTON ignore
/// force_stop); a residual whose norm overflows is a failure too (SLSQP's
/// subproblem then loops on infinities without calling back).
using CheckedResidual = checked_residual::StickyResidual;

/// The checked residual, the adapter and the per-solve box of a backend,
/// built in Setup.
struct Workspace {
  /// box_half_width: the `box_half_width` option (0: no box around u_k).
  Workspace(Formulation formulation, int m, int n, const CommonOptions& common,
            const Settings& settings, double box_half_width)
      : checked(m, n, /*refuse_overflowing_norm=*/true),
        adapter(formulation, m, n, common, settings),
        half_width(box_half_width),
        lower(n, -HUGE_VAL),
        upper(n, HUGE_VAL) {}

  /// One backend solve from u (in/out) with the solver's bounds
  /// (SetSolveBox), reported by FinishSolve.
  void Solve(const RootSolver& solver, ResidualFunction& problem,
             Eigen::Ref<Eigen::VectorXd> u, SolveReport& report) {
    checked.Begin(problem, u);
    SetSolveBox(adapter.opt(), u, half_width, solver, lower, upper, bounded);
    const int code = adapter.Solve(checked, u);
    checked.End();
    FinishSolve(code, checked.failed(), adapter.tests(), adapter.x(),
                checked.last_good(), u, report);
  }

  CheckedResidual checked;
  Adapter<CheckedResidual> adapter;
  double half_width;                 // 0: no box
  std::vector<double> lower, upper;  // the solve's box (SetSolveBox)
  bool bounded = false;              // the last solve had a box
};

}  // namespace herdbench::nlopt_internal
