// Built when HERDBENCH_WITH_CERES=OFF: the backends of this library keep
// their descriptors without factories, so the registry makes
// UnavailableRootSolver stand-ins with the same names and capabilities.
#include <herdbench/solvers/ceres_root_solver.h>
#include <herdbench/solvers/ceres_tiny_root_solver.h>

namespace herdbench {

const BackendDescriptor& CeresTinyBackendDescriptor() {
  return kCeresTinyIdentity;
}

const BackendDescriptor& CeresBackendDescriptor() {
  return kCeresIdentity;
}

}  // namespace herdbench
