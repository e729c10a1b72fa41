#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Core>

#include <herdbench/models/dimension.h>

namespace herdbench {

/// max over agents i of ||a_i - b_i|| for two stacked position vectors of
/// the same size (kDim entries per agent); infinity when any entry makes a
/// distance non-finite, so a non-finite point is never "near".
inline double LargestAgentDistance(const Eigen::VectorXd& a,
                                   const Eigen::VectorXd& b) {
  double largest = 0;
  for (Eigen::Index i = 0; i + kDim <= a.size(); i += kDim) {
    const double d = (a.segment<kDim>(i) - b.segment<kDim>(i)).norm();
    if (!std::isfinite(d)) return std::numeric_limits<double>::infinity();
    largest = std::max(largest, d);
  }
  return largest;
}

}  // namespace herdbench
