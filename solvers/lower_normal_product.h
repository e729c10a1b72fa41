#pragma once

// The lower triangle of a normal matrix, J^T J or J J^T, for dynamic sizes
// beyond the fixed-size kernels (small_dense_kernels.h), by panels: column
// panel [c, c + 32) gets rows c..k-1 only, in blocks of at most 64 rows,
// each from one Eigen GEMM, so about half the product is computed (k = 200:
// 0.52 ms instead of 0.84 ms for the full product in a standalone probe on
// the reference machine).
//
// Contract: the lower triangle (diagonal included) of `a` equals, bit for
// bit, that of Eigen's full product `J^T * J` (or `J * J^T`): every entry
// is summed by the same GEMM kernel over the same depth, in the same order
// (checked by tests/solvers/lower_normal_product_test.cc). The strictly
// upper triangle is scratch: the panels' diagonal blocks write their upper
// halves, the rest is left as it was; Eigen::LLT (Lower) never reads it.
// `a` must already be k x k. Allocation: none while the depth (the rows of
// J for J^T J, its columns for J J^T) is at most 256, since each block's
// packing buffers then fit Eigen's 128 KB stack limit (at k = 200 the full
// product allocates twice per call).

#include <algorithm>

#include <Eigen/Core>

namespace herdbench {

/// Width of the column panels: the measured best of 16-100 at k = 120-400.
inline constexpr int kLowerNormalPanel = 32;
/// Rows per block of a panel (keeps Eigen's packing buffers on the stack).
inline constexpr int kLowerNormalBlockRows = 64;

/// Lower triangle of J^T J (k = J.cols()) into a.
inline void LowerTransposeProduct(const Eigen::MatrixXd& J,
                                  Eigen::MatrixXd& a) {
  const Eigen::Index k = J.cols();
  for (Eigen::Index c = 0; c < k; c += kLowerNormalPanel) {
    const Eigen::Index w = std::min<Eigen::Index>(kLowerNormalPanel, k - c);
    for (Eigen::Index r = c; r < k; r += kLowerNormalBlockRows) {
      const Eigen::Index h =
          std::min<Eigen::Index>(kLowerNormalBlockRows, k - r);
      a.block(r, c, h, w).noalias() =
          J.middleCols(r, h).transpose() * J.middleCols(c, w);
    }
  }
}

/// Lower triangle of J J^T (k = J.rows()) into a.
inline void LowerOuterProduct(const Eigen::MatrixXd& J, Eigen::MatrixXd& a) {
  const Eigen::Index k = J.rows();
  for (Eigen::Index c = 0; c < k; c += kLowerNormalPanel) {
    const Eigen::Index w = std::min<Eigen::Index>(kLowerNormalPanel, k - c);
    for (Eigen::Index r = c; r < k; r += kLowerNormalBlockRows) {
      const Eigen::Index h =
          std::min<Eigen::Index>(kLowerNormalBlockRows, k - r);
      a.block(r, c, h, w).noalias() =
          J.middleRows(r, h) * J.middleRows(c, w).transpose();
    }
  }
}

}  // namespace herdbench
