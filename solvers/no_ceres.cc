// Built when HERDBENCH_WITH_CERES=OFF: the backends of this library keep
// their descriptors without factories, so the registry makes
// UnavailableRootSolver stand-ins with the same names and capabilities.
#include "solvers/ceres_root_solver.h"
#include "solvers/ceres_tiny_root_solver.h"

namespace herdbench {

const BackendDescriptor& CeresTinyBackendDescriptor() {
  return kCeresTinyIdentity;
}

const BackendDescriptor& CeresBackendDescriptor() {
  return kCeresIdentity;
}

}  // namespace herdbench
