// Built when HERDBENCH_WITH_IPOPT=OFF.
#include "solvers/backend_factories.h"
#include "solvers/unavailable_root_solver.h"

namespace herdbench {

std::unique_ptr<RootSolver> MakeIpoptRootSolver() {
  return std::make_unique<UnavailableRootSolver>(kIpoptBackend);
}

}  // namespace herdbench
