// Built when HERDBENCH_WITH_DLIB=OFF.
#include <herdbench/solvers/qp/qp_backend_factories.h>
#include <herdbench/solvers/qp/unavailable_qp_solver.h>

namespace herdbench {

std::unique_ptr<DenseQpSolver> MakeDlibQpSolver() {
  return std::make_unique<UnavailableQpSolver>("dlib");
}

}  // namespace herdbench
