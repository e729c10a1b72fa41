#include "sim/trajectory.h"

#include <algorithm>

#include "models/dimension.h"

namespace herdbench {

double Trajectory::ErrorNorm(int k) const {
  return (evaders.col(k) - reference.col(k)).norm();
}

double Trajectory::ErrorMax(int k) const {
  double worst = 0.0;
  for (int j = 0; j < num_evaders; ++j) {
    const double d = (evaders.col(k).segment<kDim>(kDim * j) -
                      reference.col(k).segment<kDim>(kDim * j))
                         .norm();
    worst = std::max(worst, d);
  }
  return worst;
}

}  // namespace herdbench
