#pragma once

// What both halves of the wrapper-overhead family solve and which backends
// it covers (direct/<backend>/<scenario> against wrapped/<backend>/
// <scenario>; the benchmarks are in direct_call_benchmarks.cc, the direct
// solvers in direct_call.h). Shared by the benchmarks and
// tests/bench/direct_call_test.cc, which checks that the two halves do the
// same work.

#include <memory>
#include <string>
#include <vector>

#include "bench/suite/direct_call.h"
#include "bench/suite/problem_sets.h"
#include <herdbench/models/herding_problem.h>
#include <herdbench/solvers/solver_options.h>

namespace herdbench::bench {

/// The scenario whose reference run the family replays.
inline constexpr const char* kDirectCallScenario = "table1-inverse";
/// Every kDirectCallSampleStride-th sample of that run is one solve.
inline constexpr int kDirectCallSampleStride = 10;

/// One library backend of the family.
struct DirectCallBackend {
  std::string name;  ///< the registry name
  const BackendDescriptor* descriptor;
};

/// Every registered backend that calls a library (BackendDescriptor::library
/// not empty), in the registry's order, whether or not the library is built
/// in (DirectCall::Make is null then).
std::vector<DirectCallBackend> DirectCallBackends();

/// The problems both halves of a pair solve, in order: each sample's state
/// and time are set on `problem` and the solve starts from the recorded u.
struct DirectCallWorkload {
  std::vector<const RecordedSample*> samples;  // every stride-th sample
  std::unique_ptr<HerdingProblem> problem;
  /// PerSolveOptions of the scenario (warm-start profile, no time limit).
  CommonOptions common;
};

/// Throws ScenarioError when the scenario does not load.
DirectCallWorkload LoadDirectCallWorkload(int iteration_cap);

}  // namespace herdbench::bench
