// Built when HERDBENCH_WITH_CERES=OFF: autodiff Jacobians need Ceres Jets.
#include <herdbench/models/herd_evaluator.h>

namespace herdbench {

bool IsJacobianMethodAvailable(JacobianMethod method) {
  return method != JacobianMethod::kAutoDiff;
}

bool HerdEvaluator::EvaluateAutoDiff(const double*, const double*, double*,
                                     double*, double*) {
  return false;  // unreachable: the constructor rejects kAutoDiff
}

}  // namespace herdbench
