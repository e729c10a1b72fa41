#include <herdbench/sim/closed_loop/trajectory.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include <herdbench/models/dimension.h>

namespace herdbench {

double ErrorNorm(const Eigen::Ref<const Eigen::VectorXd>& x,
                 const Eigen::Ref<const Eigen::VectorXd>& reference) {
  return (x - reference).norm();
}

double ErrorMax(const Eigen::Ref<const Eigen::VectorXd>& x,
                const Eigen::Ref<const Eigen::VectorXd>& reference) {
  double worst = 0.0;
  const int agents = static_cast<int>(x.size()) / kDim;
  for (int j = 0; j < agents; ++j) {
    const double d =
        (x.segment<kDim>(kDim * j) - reference.segment<kDim>(kDim * j)).norm();
    // std::max would drop a NaN distance: a NaN state must not look settled.
    if (std::isnan(d)) return std::numeric_limits<double>::quiet_NaN();
    worst = std::max(worst, d);
  }
  return worst;
}

double Trajectory::ErrorNorm(int k) const {
  return herdbench::ErrorNorm(evaders.col(k), reference.col(k));
}

double Trajectory::ErrorMax(int k) const {
  return herdbench::ErrorMax(evaders.col(k), reference.col(k));
}

}  // namespace herdbench
