#pragma once

// The direct half of the wrapper-overhead benchmark (docs/benchmarks.md):
// one library driven the way a competent user would without RootSolver,
// configured as the backend's Setup configures it under the warm-start
// profile with its default backend options. It leaves out the wrapper's
// own work: size checks, the copy of the warm start, the finiteness checks
// and failure bookkeeping, the exception guard, the residual re-check and
// the time limit. A backend's descriptor names its direct factory
// (BackendDescriptor::make_direct, null when the library is not built in).

#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

#include <Eigen/Core>

#include <herdbench/solvers/solve_report.h>
#include <herdbench/solvers/solver_options.h>

namespace herdbench {

/// The residual as a direct user passes it: a plain function pointer and
/// its context (no virtual call, no counting, no checks), with
/// ResidualFunction::Evaluate's contract (column-major J, h or J null when
/// not wanted).
struct DirectResidual {
  using EvaluateFn = bool (*)(void* context, const double* u, double* h,
                              double* J);
  EvaluateFn evaluate = nullptr;
  void* context = nullptr;
  int num_unknowns = 0;   ///< n
  int num_equations = 0;  ///< m

  bool operator()(const double* u, double* h, double* J) const {
    return evaluate(context, u, h, J);
  }
};

/// One library set up for one problem size. The caller changes the
/// residual's data between solves and times each Solve call.
class DirectSolver {
 public:
  explicit DirectSolver(const DirectResidual& residual) : residual_(residual) {}
  virtual ~DirectSolver() = default;
  DirectSolver(const DirectSolver&) = delete;
  DirectSolver& operator=(const DirectSolver&) = delete;

  /// Solves h(u) = 0 from the warm start u (in/out) and sets
  /// report.iterations, counted as the backend counts them; the caller
  /// counts evaluations and decides the status.
  virtual void Solve(Eigen::Ref<Eigen::VectorXd> u, SolveReport& report) = 0;

 protected:
  const DirectResidual residual_;
};

/// The direct solver of one backend for the residual's size, set up with
/// `common` and the backend's default options. Throws std::invalid_argument
/// for options it does not mirror (RequireMirroredOptions) and
/// std::runtime_error when the library rejects the setup. The residual's
/// context must outlive the solver.
using DirectSolverFactory = std::unique_ptr<DirectSolver> (*)(
    const DirectResidual& residual, const CommonOptions& common);

/// Throws std::invalid_argument unless `common` is what the direct solvers
/// mirror: the warm-start profile and no time limit (the time limit is
/// enforced from callbacks in some backends and is not part of the family).
inline void RequireMirroredOptions(const CommonOptions& common,
                                   std::string_view backend) {
  if (common.profile != SettingsProfile::kWarmStart) {
    throw std::invalid_argument("direct/" + std::string(backend) +
                                ": mirrors the warm-start profile only");
  }
  if (common.time_limit_s != 0.0) {
    throw std::invalid_argument("direct/" + std::string(backend) +
                                ": time_limit_s is not mirrored (must be 0)");
  }
}

}  // namespace herdbench
