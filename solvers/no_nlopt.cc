// Built when HERDBENCH_WITH_NLOPT=OFF.
#include "solvers/backend_factories.h"
#include "solvers/unavailable_root_solver.h"

namespace herdbench {

std::unique_ptr<RootSolver> MakeNloptSlsqpRootSolver() {
  return std::make_unique<UnavailableRootSolver>(kNloptSlsqpBackend);
}

std::unique_ptr<RootSolver> MakeNloptLsqRootSolver() {
  return std::make_unique<UnavailableRootSolver>(kNloptLsqBackend);
}

}  // namespace herdbench
