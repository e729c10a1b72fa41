// Built when HERDBENCH_WITH_KINSOL=OFF: the backends of this library keep
// their descriptors without factories, so the registry makes
// UnavailableRootSolver stand-ins with the same names and capabilities.
#include <herdbench/solvers/kinsol_root_solver.h>

namespace herdbench {

const BackendDescriptor& KinsolBackendDescriptor() {
  return kKinsolIdentity;
}

}  // namespace herdbench
