// direct/ceres-tiny and direct/ceres: the same adapters the backends drive
// (ceres_tiny_adapter.h, ceres_adapter.h), configured as the backends under
// the warm-start profile with their default backend options (the adapters'
// Settings as constructed), on the plain DirectResidual: without the
// backends' finiteness checks, failure records and bounds. Iterations are
// counted by the adapters, as the backends count them.

#include <herdbench/solvers/ceres_adapter.h>
#include <herdbench/solvers/ceres_root_solver.h>
#include <herdbench/solvers/ceres_tiny_adapter.h>
#include <herdbench/solvers/ceres_tiny_root_solver.h>

namespace herdbench {
namespace {

class DirectCeresTiny final : public DirectSolver {
 public:
  DirectCeresTiny(const DirectResidual& residual, const CommonOptions& common)
      : DirectSolver(residual),
        engine_(ceres_tiny_detail::MakeEngine<const DirectResidual>(
            residual.num_equations, residual.num_unknowns, common,
            ceres_tiny_detail::Settings{})) {}

  void Solve(Eigen::Ref<Eigen::VectorXd> u, SolveReport& report) override {
    report.iterations = engine_->Run(residual_, u).linear_solves;
  }

 private:
  std::unique_ptr<ceres_tiny_detail::Engine<const DirectResidual>> engine_;
};

class DirectCeres final : public DirectSolver {
 public:
  DirectCeres(const DirectResidual& residual, const CommonOptions& common)
      : DirectSolver(residual),
        adapter_(residual.num_equations, residual.num_unknowns, common,
                 ceres_detail::Settings{}) {}

  void Solve(Eigen::Ref<Eigen::VectorXd> u, SolveReport& report) override {
    adapter_.Solve(residual_, u);
    report.iterations = adapter_.iterations();
  }

 private:
  ceres_detail::Adapter<const DirectResidual> adapter_;
};

}  // namespace

std::unique_ptr<DirectSolver> MakeDirectCeresTiny(
    const DirectResidual& residual, const CommonOptions& common) {
  RequireMirroredOptions(common, kCeresTinyIdentity.name);
  return std::make_unique<DirectCeresTiny>(residual, common);
}

std::unique_ptr<DirectSolver> MakeDirectCeres(const DirectResidual& residual,
                                              const CommonOptions& common) {
  RequireMirroredOptions(common, kCeresIdentity.name);
  return std::make_unique<DirectCeres>(residual, common);
}

}  // namespace herdbench
