#include "solvers/unavailable_root_solver.h"

#include <stdexcept>

namespace herdbench {

void UnavailableRootSolver::DoSetup(const ProblemSize&, const CommonOptions&,
                                    BackendOptions&) {
  throw std::invalid_argument("solver '" + name_ +
                              "' is not built into this binary; reconfigure "
                              "with -D" +
                              cmake_option_ + "=ON");
}

}  // namespace herdbench
