// Built when HERDBENCH_WITH_NLOPT=OFF: the backends of this library keep
// their descriptors without factories, so the registry makes
// UnavailableRootSolver stand-ins with the same names and capabilities.
#include <herdbench/solvers/nlopt_lsq_root_solver.h>
#include <herdbench/solvers/nlopt_slsqp_root_solver.h>

namespace herdbench {

const BackendDescriptor& NloptSlsqpBackendDescriptor() {
  return kNloptSlsqpIdentity;
}

const BackendDescriptor& NloptLsqBackendDescriptor() {
  return kNloptLsqIdentity;
}

}  // namespace herdbench
