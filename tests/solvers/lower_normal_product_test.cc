// solvers/lower_normal_product.h: the panel products give, bit for bit, the
// lower triangle of Eigen's full J^T J and J J^T at sizes around and across
// the panel width (square, tall and wide J); above the diagonal they write
// nothing outside the panels' diagonal blocks.
#include <herdbench/solvers/lower_normal_product.h>

#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "tests/support/random_matrix.h"

namespace herdbench {
namespace {

using ::herdbench::testing::RandomMatrix;

void ExpectSameLower(const Eigen::MatrixXd& a, const Eigen::MatrixXd& full,
                     double upper_marker) {
  ASSERT_EQ(a.rows(), full.rows());
  for (Eigen::Index j = 0; j < a.cols(); ++j) {
    for (Eigen::Index i = 0; i < a.rows(); ++i) {
      if (i >= j) {
        EXPECT_EQ(std::memcmp(&a(i, j), &full(i, j), sizeof(double)), 0)
            << i << "," << j << " of " << a.rows();
      } else if (i / kLowerNormalPanel != j / kLowerNormalPanel) {
        EXPECT_EQ(a(i, j), upper_marker) << i << "," << j;
      }
    }
  }
}

TEST(LowerNormalProduct, EqualsTheLowerTriangleOfTheFullProduct) {
  std::mt19937 rng(2024);
  const int shapes[][2] = {{25, 25},  {32, 32},   {33, 40},  {64, 64},
                           {100, 70}, {200, 200}, {150, 230}};
  for (const auto& shape : shapes) {
    const Eigen::MatrixXd J = RandomMatrix(shape[0], shape[1], rng);
    Eigen::MatrixXd full = J.transpose() * J;
    Eigen::MatrixXd a = Eigen::MatrixXd::Constant(J.cols(), J.cols(), -7.0);
    LowerTransposeProduct(J, a);
    ExpectSameLower(a, full, -7.0);
    full = J * J.transpose();
    a = Eigen::MatrixXd::Constant(J.rows(), J.rows(), -7.0);
    LowerOuterProduct(J, a);
    ExpectSameLower(a, full, -7.0);
  }
}

}  // namespace
}  // namespace herdbench
