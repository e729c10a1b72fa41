#include <herdbench/solvers/builtin_backends.h>

namespace herdbench {

// Each defined next to its backend (solvers/<backend>_root_solver.cc) or by
// its library's stub (solvers/no_<library>.cc).
const BackendDescriptor& LmBackendDescriptor();
const BackendDescriptor& LmAdaptiveBackendDescriptor();
const BackendDescriptor& CeresTinyBackendDescriptor();
const BackendDescriptor& CeresBackendDescriptor();
const BackendDescriptor& NloptSlsqpBackendDescriptor();
const BackendDescriptor& NloptLsqBackendDescriptor();
const BackendDescriptor& IpoptBackendDescriptor();
const BackendDescriptor& KinsolBackendDescriptor();
const BackendDescriptor& EigenHybridBackendDescriptor();

const std::vector<const BackendDescriptor*>& BuiltInBackends() {
  static const std::vector<const BackendDescriptor*> backends = {
      &LmBackendDescriptor(),          &LmAdaptiveBackendDescriptor(),
      &CeresTinyBackendDescriptor(),   &CeresBackendDescriptor(),
      &NloptSlsqpBackendDescriptor(),  &NloptLsqBackendDescriptor(),
      &IpoptBackendDescriptor(),       &KinsolBackendDescriptor(),
      &EigenHybridBackendDescriptor(),
  };
  return backends;
}

}  // namespace herdbench
