// Built when HERDBENCH_WITH_NLOPT=OFF.
#include <herdbench/solvers/qp/qp_backend_factories.h>
#include <herdbench/solvers/qp/unavailable_qp_solver.h>

namespace herdbench {

std::unique_ptr<DenseQpSolver> MakeNloptSlsqpQpSolver() {
  return std::make_unique<UnavailableQpSolver>("nlopt-slsqp");
}

}  // namespace herdbench
