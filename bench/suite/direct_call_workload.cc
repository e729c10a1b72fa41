#include "bench/suite/direct_call_workload.h"

#include <cstddef>

namespace herdbench::bench {

const std::vector<DirectCallBackend>& DirectCallBackends() {
  static const std::vector<DirectCallBackend> backends = {
      {"ceres-tiny", &MakeDirectCeresTiny},
      {"ceres", &MakeDirectCeres},
      {"nlopt-slsqp", &MakeDirectNloptSlsqp},
      {"nlopt-lsq", &MakeDirectNloptLsq},
      {"ipopt", &MakeDirectIpopt},
      {"kinsol", &MakeDirectKinsol},
      {"eigen-hybrid", &MakeDirectEigenHybrid},
  };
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
