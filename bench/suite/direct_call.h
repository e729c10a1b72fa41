#pragma once

// The direct half of the wrapper-overhead family (benchmark_suite.h:
// direct/<backend>/<scenario> against wrapped/<backend>/<scenario>).
//
// The direct solvers live with their backends in solvers/ (each library
// backend's descriptor names its DirectSolverFactory; solvers/
// direct_solver.h states what they mirror and what they leave out). Here
// the residual is handed to them the way a direct user would: HerdingResidual
// (a final class, so the call is not virtual) behind a plain function
// pointer, plus the evaluation counts RootSolver's harness keeps.

#include <memory>

#include <Eigen/Core>

#include <herdbench/control/herding_residual.h>
#include <herdbench/solvers/backend_descriptor.h>
#include <herdbench/solvers/direct_solver.h>
#include <herdbench/solvers/solve_report.h>
#include <herdbench/solvers/solver_options.h>

namespace herdbench::bench {

/// HerdingResidual with the counts of calls with h requested and with J
/// requested.
class CountedResidual {
 public:
  explicit CountedResidual(HerdingResidual& residual) : residual_(residual) {}

  /// This residual as the direct solvers take it; valid while it lives.
  DirectResidual AsDirect() {
    return {&Evaluate, this, residual_.num_unknowns(),
            residual_.num_equations()};
  }

  void ResetCounts() { residual_evaluations = jacobian_evaluations = 0; }

  int residual_evaluations = 0;
  int jacobian_evaluations = 0;

 private:
  static bool Evaluate(void* context, const double* u, double* h, double* J) {
    auto& self = *static_cast<CountedResidual*>(context);
    if (h != nullptr) ++self.residual_evaluations;
    if (J != nullptr) ++self.jacobian_evaluations;
    return self.residual_.Evaluate(u, h, J);
  }

  HerdingResidual& residual_;
};

/// One backend's direct solver with its counted residual.
class DirectCall {
 public:
  /// Null when the backend has no direct solver in this build (its library
  /// is not built in). Throws as the backend's DirectSolverFactory does.
  static std::unique_ptr<DirectCall> Make(const BackendDescriptor& backend,
                                          HerdingResidual& residual,
                                          const CommonOptions& common) {
    if (backend.make_direct == nullptr) return nullptr;
    std::unique_ptr<DirectCall> call(new DirectCall(residual));
    call->solver_ = backend.make_direct(call->counted_.AsDirect(), common);
    if (!call->solver_) return nullptr;
    return call;
  }

  /// One solve from the warm start u (in/out): report.iterations and the
  /// evaluation counts; the caller decides the status.
  void Solve(Eigen::Ref<Eigen::VectorXd> u, SolveReport& report) {
    counted_.ResetCounts();
    solver_->Solve(u, report);
    report.residual_evaluations = counted_.residual_evaluations;
    report.jacobian_evaluations = counted_.jacobian_evaluations;
  }

 private:
  explicit DirectCall(HerdingResidual& residual) : counted_(residual) {}

  CountedResidual counted_;  // before solver_, which points at it
  std::unique_ptr<DirectSolver> solver_;
};

}  // namespace herdbench::bench
