#pragma once

// The scenario overrides of the comparison's protocol (docs/benchmarks.md):
// the implicit design with one backend under one settings profile, k_max
// removed (replaced by SuiteConfig::iteration_cap), the comparison's
// residual and step tolerances, every backend stopping on the residual test
// (lm included), and sample time T. Table II's closed loops and the Monte
// Carlo family both apply exactly these.

#include <string>
#include <vector>

#include "bench/suite/benchmark_suite.h"
#include <herdbench/sim/scenario/scenario_file.h>

namespace herdbench::bench {

std::vector<ScenarioOverride> ComparisonOverrides(const SuiteConfig& config,
                                                  const std::string& solver,
                                                  const std::string& profile,
                                                  double T);

}  // namespace herdbench::bench
