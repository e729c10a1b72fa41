#include <herdbench/solvers/unavailable_root_solver.h>

namespace herdbench {

void UnavailableRootSolver::DoSetup(const ProblemSize&, const CommonOptions&,
                                    BackendOptions&) {
  throw CannotSolveError("solver '" + std::string(name()) +
                         "' is not built into this binary; " + how_to_enable());
}

}  // namespace herdbench
