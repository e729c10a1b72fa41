#pragma once

// The NLopt backends' side of the adapter (nlopt_adapter.h): the residual
// with the wrapper's checks, and the workspace both backends build in
// Setup. Internal to nlopt_slsqp_root_solver.cc and nlopt_lsq_root_solver.cc.

#include <cmath>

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

/// The checked residual and the adapter, built in Setup.
struct Workspace {
  Workspace(Formulation formulation, int m, int n, const CommonOptions& common,
            const Settings& settings)
      : adapter(formulation, m, n, common, settings) {
    checked.m = m;
    checked.n = n;
    checked.last_good.resize(n);
  }
  CheckedResidual checked;
  Adapter<CheckedResidual> adapter;
};

}  // namespace herdbench::nlopt_internal
