// The direct half of the hybrj backend: the same adapter
// (eigen_hybrid_adapter.h) the backend drives, configured as the backend
// under the warm-start profile with its default options (factor 0.1, xtol =
// step_tolerance / (||u_in|| + 1) per solve, at most max_iterations trial
// steps), on the plain DirectResidual: without the backend's finiteness
// checks, failure records and time limit. Iterations = trial evaluations.
#include <herdbench/solvers/eigen_hybrid_adapter.h>
#include <herdbench/solvers/eigen_hybrid_root_solver.h>
#include <herdbench/solvers/warm_start_settings.h>

namespace herdbench {
namespace {

class DirectEigenHybrid final : public DirectSolver {
 public:
  DirectEigenHybrid(const DirectResidual& residual, const CommonOptions& common)
      : DirectSolver(residual),
        adapter_(residual.num_unknowns, EigenHybridWarmStart::kFactor,
                 common.max_iterations),
        residual_tolerance_(common.residual_tolerance),
        step_tolerance_(common.step_tolerance) {}

  void Solve(Eigen::Ref<Eigen::VectorXd> u, SolveReport& report) override {
    adapter_.Solve(residual_, u, step_tolerance_ / (u.norm() + 1.0),
                   residual_tolerance_, [] { return true; });
    report.iterations = static_cast<int>(adapter_.functor().trials());
  }

 private:
  eigen_hybrid_detail::Adapter<const DirectResidual> adapter_;
  double residual_tolerance_;
  double step_tolerance_;
};

}  // namespace

std::unique_ptr<DirectSolver> MakeDirectEigenHybrid(
    const DirectResidual& residual, const CommonOptions& common) {
  RequireMirroredOptions(common, EigenHybridBackendDescriptor().name);
  return std::make_unique<DirectEigenHybrid>(residual, common);
}

}  // namespace herdbench
