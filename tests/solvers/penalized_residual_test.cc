// PenalizedResidual: the stacked residual [h; sqrt(mu) (u - a)] and its
// Jacobian [J; sqrt(mu) I], checked against finite differences.
#include <gtest/gtest.h>

#include <stdexcept>

#include <herdbench/solvers/penalized_residual.h>
#include <herdbench/tests/support/planted_problems.h>

namespace herdbench {
namespace {

TEST(PenalizedResidual, StacksTheResidualAndThePenalty) {
  testing::PlantedProblem h(3, 5, 12u);
  PenalizedResidual r(h, 0.04);
  EXPECT_EQ(r.num_unknowns(), 5);
  EXPECT_EQ(r.num_equations(), 8);
  Eigen::VectorXd a(5), u(5);
  a << 0.1, -0.2, 0.3, 0.0, 1.0;
  u << 0.5, 0.5, -0.5, 0.25, 2.0;
  r.SetAnchor(a);
  Eigen::VectorXd out(8), inner(3);
  Eigen::MatrixXd J(8, 5), Jinner(3, 5);
  ASSERT_TRUE(r.Evaluate(u.data(), out.data(), J.data()));
  ASSERT_TRUE(h.Evaluate(u.data(), inner.data(), Jinner.data()));
  EXPECT_LT((out.head(3) - inner).norm(), 1e-15);
  EXPECT_LT((out.tail(5) - 0.2 * (u - a)).norm(), 1e-15);
  EXPECT_LT((J.topRows(3) - Jinner).norm(), 1e-15);
  EXPECT_LT((J.bottomRows(5) - 0.2 * Eigen::MatrixXd::Identity(5, 5)).norm(), 1e-15);
  // Central differences of the stacked residual.
  for (int j = 0; j < 5; ++j) {
    const double step = 1e-6;
    Eigen::VectorXd up = u, down = u, ru(8), rd(8);
    up[j] += step;
    down[j] -= step;
    ASSERT_TRUE(r.Evaluate(up.data(), ru.data(), nullptr));
    ASSERT_TRUE(r.Evaluate(down.data(), rd.data(), nullptr));
    EXPECT_LT(((ru - rd) / (2 * step) - J.col(j)).norm(), 1e-7) << "column " << j;
  }
  // Jacobian only.
  Eigen::MatrixXd J2(8, 5);
  ASSERT_TRUE(r.Evaluate(u.data(), nullptr, J2.data()));
  EXPECT_EQ(J2, J);
}

TEST(PenalizedResidual, RefusesANegativeWeightAndForwardsFailures) {
  testing::PlantedProblem h(2, 2, 3u);
  EXPECT_THROW(PenalizedResidual(h, -1.0), std::invalid_argument);
  testing::FailingProblem failing(2, 2, 3u, testing::FailingProblem::Mode::kReturnFalse);
  PenalizedResidual r(failing, 1.0);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(2), out(4);
  EXPECT_FALSE(r.Evaluate(u.data(), out.data(), nullptr));
}

}  // namespace
}  // namespace herdbench
