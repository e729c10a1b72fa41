// direct/ipopt: the same adapter (ipopt_adapter.h) the `ipopt` backend
// drives, configured as the backend under the warm-start profile with its
// default backend options (ipopt_detail::Settings as constructed: the same
// formulation, square: min 0 s.t. h = 0, wide: min 1/2 ||u - u_k||^2 s.t.
// h = 0, no bounds; the same options, the exact Hessian by forward
// differences, the residual test in intermediate_callback, OptimizeTNLP
// once and ReOptimizeTNLP after a solve that left Ipopt consistent), on the
// plain DirectResidual: without the backend's finiteness checks, exception
// guard, failure records and time limit. A failed evaluation aborts Ipopt
// as in the backend. Iterations = Ipopt's iteration count.

#include <herdbench/solvers/ipopt_adapter.h>
#include <herdbench/solvers/ipopt_root_solver.h>

namespace herdbench {
namespace {

class DirectIpopt final : public DirectSolver {
 public:
  DirectIpopt(const DirectResidual& residual, const CommonOptions& common)
      : DirectSolver(residual),
        adapter_(residual.num_equations, residual.num_unknowns, common,
                 ipopt_detail::Settings{}) {}

  void Solve(Eigen::Ref<Eigen::VectorXd> u, SolveReport& report) override {
    const Ipopt::ApplicationReturnStatus status =
        adapter_.Solve(residual_, u, 0.0);
    // Ipopt flagged its point (no bounds: it can lie anywhere): the start
    // is kept, as the backend's harness does.
    const bool flagged = status == Ipopt::Infeasible_Problem_Detected ||
                         status == Ipopt::Restoration_Failed ||
                         status == Ipopt::Diverging_Iterates;
    if (!flagged) u = adapter_.tnlp().solution();
    report.iterations = adapter_.iterations();
  }

 private:
  ipopt_detail::Adapter<const DirectResidual> adapter_;
};

}  // namespace

std::unique_ptr<DirectSolver> MakeDirectIpopt(const DirectResidual& residual,
                                              const CommonOptions& common) {
  RequireMirroredOptions(common, kIpoptIdentity.name);
  return std::make_unique<DirectIpopt>(residual, common);
}

// The descriptor is defined here, next to the direct factory it names: both
// are built with Ipopt.
const BackendDescriptor& IpoptBackendDescriptor() {
  static const BackendDescriptor d = WithLibrary<IpoptRootSolver>(
      kIpoptIdentity, [] { return IpoptRootSolver().library_version(); },
      &MakeDirectIpopt);
  return d;
}

}  // namespace herdbench
