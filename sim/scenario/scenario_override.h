#pragma once

// A `--set path=value` override of a scenario field, on its own so that the
// reader's internals (sim/scenario/scenario_overrides.h) and the Monte Carlo layer
// name it without the public reader API (sim/scenario/scenario_file.h).

#include <string>

namespace herdbench {

/// A `--set path=value` override. The value is parsed as YAML (so "0.1",
/// "[1, 2]", "{lambda: 0.5}" all work).
struct ScenarioOverride {
  std::string path;
  std::string value;
};

/// The scenario fields of the shorthand flags --controller, --solver,
/// --integrator and --jacobian (and the Python module's keywords of the same
/// names), in the order they apply, before any --set.
inline constexpr const char* kControllerDesignPath = "controller.design";
inline constexpr const char* kSolverNamePath = "solver.name";
inline constexpr const char* kIntegratorPath = "controller.integrator";
inline constexpr const char* kJacobianPath = "controller.jacobian";

/// Parses "path=value"; throws ScenarioError (file "--set") when malformed.
ScenarioOverride ParseOverride(const std::string& text);

}  // namespace herdbench
