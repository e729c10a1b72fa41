// direct/nlopt-slsqp and direct/nlopt-lsq: the same adapter
// (nlopt_adapter.h) the backends drive, configured as the backends under
// the warm-start profile with their default backend options (LD_SLSQP,
// xtol_abs = step_tolerance, no evaluation budget, no box, vector storage
// 20 for nlopt-lsq; the callback tests: the residual test ||h||_2 <= tol,
// the iteration budget and the guard against a line search that never
// completes an iteration), on the plain DirectResidual: without the
// backends' finiteness checks, exception guard and failure records.
// Iterations are gradient evaluations after the first, as in the backends;
// u is the point the tests stopped at, else NLopt's x.

#include <herdbench/solvers/nlopt_adapter.h>
#include <herdbench/solvers/nlopt_lsq_root_solver.h>
#include <herdbench/solvers/nlopt_slsqp_root_solver.h>

namespace herdbench {
namespace {

class DirectNlopt final : public DirectSolver {
 public:
  DirectNlopt(const DirectResidual& residual, const CommonOptions& common,
              nlopt_internal::Formulation formulation)
      : DirectSolver(residual),
        adapter_(formulation, residual.num_equations, residual.num_unknowns,
                 common, WarmStartSettings(common)) {}

  void Solve(Eigen::Ref<Eigen::VectorXd> u, SolveReport& report) override {
    adapter_.Solve(residual_, u);
    adapter_.TakeResult(u);
    report.iterations = adapter_.tests().iterations();
  }

 private:
  static nlopt_internal::Settings WarmStartSettings(
      const CommonOptions& common) {
    nlopt_internal::Settings settings;
    settings.xtol_abs = common.step_tolerance;
    return settings;
  }

  nlopt_internal::Adapter<const DirectResidual> adapter_;
};

}  // namespace

std::unique_ptr<DirectSolver> MakeDirectNloptSlsqp(
    const DirectResidual& residual, const CommonOptions& common) {
  RequireMirroredOptions(common, kNloptSlsqpIdentity.name);
  return std::make_unique<DirectNlopt>(
      residual, common, nlopt_internal::Formulation::kClosestRoot);
}

std::unique_ptr<DirectSolver> MakeDirectNloptLsq(const DirectResidual& residual,
                                                 const CommonOptions& common) {
  RequireMirroredOptions(common, kNloptLsqIdentity.name);
  return std::make_unique<DirectNlopt>(
      residual, common, nlopt_internal::Formulation::kLeastSquares);
}

}  // namespace herdbench
