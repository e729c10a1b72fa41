// Built when HERDBENCH_WITH_DLIB=OFF.
#include <stdexcept>

#include <herdbench/control/target_assignment.h>

namespace herdbench {

bool TargetAssignmentAvailable() {
  return false;
}

std::vector<int> AssignTargets(const Eigen::Ref<const Eigen::VectorXd>&,
                               const Eigen::Ref<const Eigen::VectorXd>&) {
  throw std::runtime_error(
      "reference.assignment 'hungarian' needs dlib: herdbench was built "
      "without dlib "
      "(HERDBENCH_WITH_DLIB=OFF)");
}

}  // namespace herdbench
