#pragma once

// A dense matrix of independent uniform(-1, 1) entries, filled column by
// column from `rng`, for the dense-kernel tests (same values for the same
// seed and shape).

#include <random>

#include <Eigen/Core>

namespace herdbench::testing {

inline Eigen::MatrixXd RandomMatrix(int rows, int cols, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd m(rows, cols);
  for (int c = 0; c < cols; ++c) {
    for (int r = 0; r < rows; ++r) m(r, c) = u(rng);
  }
  return m;
}

}  // namespace herdbench::testing
