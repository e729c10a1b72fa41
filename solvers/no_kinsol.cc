// Built when HERDBENCH_WITH_KINSOL=OFF.
#include "solvers/backend_factories.h"
#include "solvers/unavailable_root_solver.h"

namespace herdbench {

std::unique_ptr<RootSolver> MakeKinsolRootSolver() {
  return std::make_unique<UnavailableRootSolver>(kKinsolBackend);
}

}  // namespace herdbench
