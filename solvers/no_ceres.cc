// Built when HERDBENCH_WITH_CERES=OFF: the Ceres backends exist with their
// real names and capabilities but report available() == false.
#include "solvers/backend_factories.h"
#include "solvers/unavailable_root_solver.h"

namespace herdbench {

std::unique_ptr<RootSolver> MakeCeresTinyRootSolver() {
  return std::make_unique<UnavailableRootSolver>(kCeresTinyBackend);
}

std::unique_ptr<RootSolver> MakeCeresRootSolver() {
  return std::make_unique<UnavailableRootSolver>(kCeresBackend);
}

}  // namespace herdbench
