// direct/kinsol: the same adapter (kinsol_adapter.h) the `kinsol` backend
// drives, configured as the backend under the warm-start profile with its
// default backend options (kinsol_detail::WarmStartSettings: KIN_LINESEARCH,
// dense LU with the analytic Jacobian, msbset = 1, max_newton_step = 1,
// scsteptol = step_tolerance; fnormtol = residual_tolerance / sqrt(n),
// mxiter = max_iterations, the residual test at every evaluated point), on
// the plain DirectResidual: without the backend's finiteness checks,
// failure records, last-good point and time limit. Square systems only.
// Iterations = KINGetNumNonlinSolvIters.

#include <stdexcept>

#include <herdbench/solvers/kinsol_adapter.h>
#include <herdbench/solvers/kinsol_root_solver.h>

namespace herdbench {
namespace {

class DirectKinsol final : public DirectSolver {
 public:
  DirectKinsol(const DirectResidual& residual, const CommonOptions& common)
      : DirectSolver(residual),
        adapter_(residual.num_unknowns, common,
                 kinsol_detail::WarmStartSettings(common)) {}

  void Solve(Eigen::Ref<Eigen::VectorXd> u, SolveReport& report) override {
    adapter_.Solve(residual_, u);
    report.iterations = adapter_.iterations();
  }

 private:
  kinsol_detail::Adapter<const DirectResidual> adapter_;
};

}  // namespace

std::unique_ptr<DirectSolver> MakeDirectKinsol(const DirectResidual& residual,
                                               const CommonOptions& common) {
  RequireMirroredOptions(common, kKinsolIdentity.name);
  if (residual.num_equations != residual.num_unknowns) {
    throw std::runtime_error("kinsol: square systems only");
  }
  return std::make_unique<DirectKinsol>(residual, common);
}

}  // namespace herdbench
