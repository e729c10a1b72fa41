#include <herdbench/solvers/qp/dense_qp.h>

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include <Eigen/Cholesky>

#include <herdbench/control/barrier_certificate.h>
#include <herdbench/solvers/qp/goldfarb_idnani_qp.h>
#include "tests/support/allocation_counter.h"

namespace herdbench {
namespace {

// KKT conditions of min 1/2 x^T H x + g^T x s.t. A x <= b at (x, lambda).
void ExpectKkt(const DenseQp& qp, const QpSolution& s, double tol) {
  ASSERT_EQ(s.status, QpStatus::kOptimal);
  const Eigen::VectorXd slack = qp.b - qp.A * s.x;
  const double scale = 1.0 + qp.g.lpNorm<Eigen::Infinity>();
  EXPECT_GE(slack.minCoeff(), -tol * (1.0 + qp.b.cwiseAbs().maxCoeff()));
  ASSERT_EQ(s.lambda.size(), qp.num_constraints());
  EXPECT_GE(s.lambda.minCoeff(), 0.0);
  const Eigen::VectorXd stationarity =
      qp.H * s.x + qp.g + qp.A.transpose() * s.lambda;
  EXPECT_LE(stationarity.lpNorm<Eigen::Infinity>(), tol * scale);
  for (int i = 0; i < qp.num_constraints(); ++i) {
    EXPECT_LE(std::abs(s.lambda(i) * slack(i)),
              tol * scale * (1.0 + std::abs(qp.b(i))));
  }
}

class QpBackendTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    solver_ = MakeQpSolver(GetParam());
    ASSERT_NE(solver_, nullptr);
    if (!solver_->available()) GTEST_SKIP() << GetParam() << " not built in";
  }
  std::unique_ptr<DenseQpSolver> solver_;
};

TEST_P(QpBackendTest, HandSolvedProblem) {
  // min (x1 - 1)^2 + (x2 - 2)^2  s.t.  x1 + x2 <= 1,  x1 >= 0 (-x1 <= 0).
  // Solution: projection of (1, 2) on x1 + x2 = 1: (0, 1) where x1 >= 0
  // becomes active too: x = (0, 1).
  DenseQp qp;
  qp.Resize(2, 2);
  qp.H = 2.0 * Eigen::Matrix2d::Identity();
  qp.g << -2.0, -4.0;
  qp.A << 1.0, 1.0, -1.0, 0.0;
  qp.b << 1.0, 0.0;
  QpSolution s;
  solver_->Solve(qp, &s);
  ASSERT_EQ(s.status, QpStatus::kOptimal);
  EXPECT_NEAR(s.x(0), 0.0, 1e-7);
  EXPECT_NEAR(s.x(1), 1.0, 1e-7);
  if (s.lambda.size() == 2) {
    // 2 (x - c) + lambda_1 [1, 1] + lambda_2 [-1, 0] = 0: lambda_1 = 2,
    // lambda_2 = 0.
    EXPECT_NEAR(s.lambda(0), 2.0, 1e-7);
    EXPECT_NEAR(s.lambda(1), 0.0, 1e-7);
  }
}

TEST_P(QpBackendTest, UnconstrainedMinimumWhenFeasible) {
  DenseQp qp;
  qp.Resize(3, 1);
  qp.H << 4, 1, 0, 1, 3, 0, 0, 0, 2;
  qp.g << 1, -2, 0.5;
  qp.A << 1, 1, 1;
  qp.b << 100;
  QpSolution s;
  solver_->Solve(qp, &s);
  ASSERT_EQ(s.status, QpStatus::kOptimal);
  const Eigen::VectorXd expected = qp.H.llt().solve(-qp.g);
  EXPECT_LE((s.x - expected).norm(), 1e-7);
}

TEST_P(QpBackendTest, RandomGeneralProblemsMatchActiveSet) {
  // Random SPD H, random constraints around a feasible point: every backend
  // must agree with the built-in method, whose KKT residuals are checked.
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  auto reference = MakeQpSolver("active-set");
  for (int k = 0; k < 50; ++k) {
    const int n = 2 + k % 9;
    const int m = 1 + (k * 7) % 20;
    DenseQp qp;
    qp.Resize(n, m);
    Eigen::MatrixXd M(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) M(i, j) = normal(rng);
    qp.H = M * M.transpose() + Eigen::MatrixXd::Identity(n, n);
    for (int i = 0; i < n; ++i) qp.g(i) = 3.0 * normal(rng);
    for (int i = 0; i < m; ++i) {
      for (int j = 0; j < n; ++j) qp.A(i, j) = normal(rng);
      qp.b(i) = std::abs(normal(rng));  // x = 0 feasible
    }
    QpSolution ref, s;
    reference->Solve(qp, &ref);
    ExpectKkt(qp, ref, 1e-10);
    solver_->Solve(qp, &s);
    ASSERT_EQ(s.status, QpStatus::kOptimal) << "problem " << k;
    EXPECT_LE((s.x - ref.x).lpNorm<Eigen::Infinity>(), 1e-6) << "problem " << k;
    if (s.lambda.size() == m) ExpectKkt(qp, s, 1e-6);
  }
}

TEST_P(QpBackendTest, RejectsBadInput) {
  DenseQp qp;
  qp.Resize(2, 1);
  qp.H << 1, 0, 0, -1;  // indefinite
  qp.g << 0, 0;
  qp.A << 1, 0;
  qp.b << 1;
  QpSolution s;
  solver_->Solve(qp, &s);
  EXPECT_EQ(s.status, QpStatus::kNumericalFailure);
  qp.H = Eigen::Matrix2d::Identity();
  qp.g(0) = std::numeric_limits<double>::quiet_NaN();
  solver_->Solve(qp, &s);
  EXPECT_EQ(s.status, QpStatus::kNumericalFailure);
}

INSTANTIATE_TEST_SUITE_P(Backends, QpBackendTest,
                         ::testing::ValuesIn(RegisteredQpSolverNames()),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

TEST(ActiveSetQpTest, DetectsInfeasibility) {
  // x <= -1 and -x <= -1 (x >= 1).
  DenseQp qp;
  qp.Resize(1, 2);
  qp.H << 2;
  qp.g << 0;
  qp.A << 1, -1;
  qp.b << -1, -1;
  QpSolution s;
  MakeQpSolver("active-set")->Solve(qp, &s);
  EXPECT_EQ(s.status, QpStatus::kInfeasible);
}

TEST(ActiveSetQpTest, DegenerateAndDuplicateConstraints) {
  // The same constraint three times plus a redundant one through the
  // optimum: the solution is still found and multipliers sum right.
  DenseQp qp;
  qp.Resize(2, 4);
  qp.H = 2.0 * Eigen::Matrix2d::Identity();
  qp.g << -2.0, -2.0;  // unconstrained minimum (1, 1)
  qp.A << 1, 0, 1, 0, 1, 0, 1, 1;
  qp.b << 0, 0, 0, 1;  // x1 <= 0 (three times), x1 + x2 <= 1
  QpSolution s;
  MakeQpSolver("active-set")->Solve(qp, &s);
  ExpectKkt(qp, s, 1e-12);
  EXPECT_NEAR(s.x(0), 0.0, 1e-12);
  EXPECT_NEAR(s.x(1), 1.0, 1e-12);
}

TEST(QpRegistryTest, NamesAndErrors) {
  EXPECT_EQ(RegisteredQpSolverNames().front(), "active-set");
  EXPECT_EQ(MakeQpSolver("quadprog"), nullptr);
  EXPECT_THROW(MakeQpSolverOrThrow("quadprog"), std::invalid_argument);
  for (const std::string& name : RegisteredQpSolverNames()) {
    auto solver = MakeQpSolver(name);
    ASSERT_NE(solver, nullptr);
    EXPECT_EQ(solver->name(), name);
    if (!solver->available()) {
      EXPECT_THROW(MakeQpSolverOrThrow(name), std::invalid_argument);
      DenseQp qp;
      qp.Resize(1, 0);
      qp.H << 1;
      qp.g << 1;
      QpSolution s;
      solver->Solve(qp, &s);
      EXPECT_EQ(s.status, QpStatus::kUnavailable);
    }
  }
}

TEST(QpStatusTest, Names) {
  EXPECT_EQ(QpStatusName(QpStatus::kOptimal), "optimal");
  EXPECT_EQ(QpStatusName(QpStatus::kInfeasible), "infeasible");
}

}  // namespace
}  // namespace herdbench

namespace herdbench {
namespace {

TEST(ActiveSetQpTest, SecondSolveOfASizeDoesNotAllocate) {
  if (!testing::AllocationCountingAvailable())
    GTEST_SKIP() << "sanitized build";
  // Four robots closing on each other: several constraints bind.
  Eigen::VectorXd x(8), v(8);
  x << -0.1, 0.0, 0.1, 0.0, 0.0, 0.12, 0.0, -0.12;
  v << 0.2, 0.0, -0.2, 0.0, 0.0, -0.2, 0.0, 0.2;
  DenseQp qp;
  BuildPairwiseBarrierQp(x, v, 0.14, 30.0, &qp);
  GoldfarbIdnaniQpSolver solver;
  QpSolution s;
  solver.Solve(qp, &s);
  ASSERT_EQ(s.status, QpStatus::kOptimal);
  ASSERT_GT(s.active_constraints, 1);
  testing::AllocationCounter counter;
  solver.Solve(qp, &s);
  counter.Stop();
  EXPECT_EQ(s.status, QpStatus::kOptimal);
  EXPECT_EQ(counter.count(), 0);
}

}  // namespace
}  // namespace herdbench
