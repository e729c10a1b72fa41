#include "bench/suite/comparison_overrides.h"

#include <cstdio>

namespace herdbench::bench {
namespace {

/// Text that parses back to the same double ("0.01", "0.001").
std::string Exact(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

/// Shortest text that parses back to the same double for sample times.
std::string Seconds(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%.15g", seconds);
  return text;
}

}  // namespace

std::vector<ScenarioOverride> ComparisonOverrides(const SuiteConfig& config,
                                                  const std::string& solver,
                                                  const std::string& profile,
                                                  double T) {
  std::vector<ScenarioOverride> overrides = {
      {"controller.design", "implicit"},
      {"solver.name", solver},
      {"solver.profile", profile},
      {"solver.k_max", std::to_string(config.iteration_cap)},
      {"solver.residual_tolerance", Exact(config.residual_tolerance)},
      {"solver.step_tolerance", Exact(config.step_tolerance)},
      {"T", Seconds(T)}};
  if (solver == "lm") {
    overrides.push_back({"solver.options.lm.stop_on_residual", "true"});
  }
  return overrides;
}

}  // namespace herdbench::bench
