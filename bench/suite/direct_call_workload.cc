#include "bench/suite/direct_call_workload.h"

#include <cstddef>

#include <herdbench/solvers/solver_registry.h>

namespace herdbench::bench {

std::vector<DirectCallBackend> DirectCallBackends() {
  std::vector<DirectCallBackend> backends;
  for (const BackendDescriptor* d : RegisteredBackends()) {
    if (d->library.empty()) continue;  // code written here: nothing to call
    backends.push_back({std::string(d->name), d});
  }
  return backends;
}

DirectCallWorkload LoadDirectCallWorkload(int iteration_cap) {
  const ReferenceSequence& seq = GetReferenceSequence(kDirectCallScenario);
  DirectCallWorkload w;
  for (std::size_t k = 0; k < seq.samples.size();
       k += kDirectCallSampleStride) {
    w.samples.push_back(&seq.samples[k]);
  }
  w.problem = MakeScenarioProblem(seq.scenario);
  w.common = PerSolveOptions(seq.scenario, iteration_cap);
  return w;
}

}  // namespace herdbench::bench
