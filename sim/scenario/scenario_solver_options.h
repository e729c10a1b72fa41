#pragma once

// The scenario's solver section in the backends' vocabulary
// (solvers/solver_options.h): one table pairs each common option with the
// solver-section field that sets it, and serves both directions: the
// options every solve gets, and the scenario field an option error names.

#include <string>

#include <herdbench/sim/scenario/scenario.h>
#include <herdbench/solvers/solver_options.h>

namespace herdbench {

/// The common options of every solve of the scenario: each one is the
/// solver-section field the table pairs it with (k_max -> max_iterations,
/// residual_tolerance, step_tolerance, time_limit -> time_limit_s), and
/// the settings profile.
CommonOptions CommonOptionsOf(const ScenarioSolver& solver);

/// The solver-section field that sets the common option `option` (as an
/// OptionError of ValidateCommonOptions names it), from the same table:
/// "solver.k_max" for "max_iterations"; "solver" for a name it lacks.
std::string ScenarioFieldOfCommonOption(const std::string& option);

/// The scenario field of the selected backend's option `option`:
/// "solver.options.<solver.name>.<option>".
std::string ScenarioFieldOfBackendOption(const ScenarioSolver& solver,
                                         const std::string& option);

}  // namespace herdbench
