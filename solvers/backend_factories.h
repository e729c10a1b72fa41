#pragma once

#include <memory>

#include "solvers/root_solver.h"

// One factory per backend. Each is defined either by the backend's own file
// or, when its library is not built in (HERDBENCH_WITH_<NAME>=OFF), by the
// backend's no_<library>.cc stub, so every build has the same functions.

namespace herdbench {

std::unique_ptr<RootSolver> MakeLmRootSolver();
std::unique_ptr<RootSolver> MakeLmAdaptiveRootSolver();
std::unique_ptr<RootSolver> MakeCeresTinyRootSolver();
std::unique_ptr<RootSolver> MakeCeresRootSolver();
std::unique_ptr<RootSolver> MakeNloptSlsqpRootSolver();
std::unique_ptr<RootSolver> MakeNloptLsqRootSolver();
std::unique_ptr<RootSolver> MakeIpoptRootSolver();
std::unique_ptr<RootSolver> MakeKinsolRootSolver();
std::unique_ptr<RootSolver> MakeEigenHybridRootSolver();

}  // namespace herdbench
