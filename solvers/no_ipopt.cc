// Built when HERDBENCH_WITH_IPOPT=OFF: the backends of this library keep
// their descriptors without factories, so the registry makes
// UnavailableRootSolver stand-ins with the same names and capabilities.
#include <herdbench/solvers/ipopt_root_solver.h>

namespace herdbench {

const BackendDescriptor& IpoptBackendDescriptor() {
  return kIpoptIdentity;
}

}  // namespace herdbench
