#include <herdbench/control/herding_residual.h>

namespace herdbench {

bool HerdingResidual::Evaluate(const double* u, double* h, double* J) {
  if (h != nullptr) return problem_.Evaluate(u, h, J);
  // Jacobian only: the problem computes h alongside into its own scratch.
  return problem_.Evaluate(u, scratch_.data(), J);
}

}  // namespace herdbench
