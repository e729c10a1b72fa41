#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "solvers/root_solver.h"

namespace herdbench {

/// Every backend name, in a stable order, whether or not its library was
/// built in (stubs report available() == false).
const std::vector<std::string>& RegisteredSolverNames();

/// Creates a fresh, not yet set-up solver; nullptr for an unknown name.
std::unique_ptr<RootSolver> MakeRootSolver(std::string_view name);

/// Creates the solver or throws std::invalid_argument listing the known names.
std::unique_ptr<RootSolver> MakeRootSolverOrThrow(std::string_view name);

}  // namespace herdbench
