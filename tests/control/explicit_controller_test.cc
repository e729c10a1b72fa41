// The explicit design's action law: with mu = 0 and a square, regular J_u it
// imposes dh/dt = -K_h h exactly (the proof of the paper's Theorem 2); with
// mu > 0 it is the damped right pseudo-inverse; for a moving reference the
// feed-forward term keeps dh/dt = -K_h h.
#include <gtest/gtest.h>

#include <Eigen/LU>

#include <herdbench/control/explicit_controller.h>
#include <herdbench/models/sinusoid_reference.h>
#include <herdbench/models/static_reference.h>

namespace herdbench {
namespace {

std::unique_ptr<HerdingProblem> TableOneProblem(
    std::shared_ptr<const Reference> reference) {
  EvaderParameters p;
  return std::make_unique<HerdingProblem>(Herd(std::vector<EvaderParameters>(5, p)),
                                          5, reference, 0.25);
}

Eigen::VectorXd Vec(std::initializer_list<double> v) {
  Eigen::VectorXd out(v.size());
  int k = 0;
  for (double x : v) out[k++] = x;
  return out;
}

const Eigen::VectorXd kX0 = Vec({2.1, 0.7, -0.8, -1.4, -1.3, 1.8, 2.1, -1.3, 1.3, 1.5});
const Eigen::VectorXd kU0 = Vec({-3, 0, -1.5, 3, 3, 0, 0, -3, 1.5, 3});

/// dh/dt along (dx/dt = f, du/dt) by central differences in time.
Eigen::VectorXd ResidualRate(HerdingProblem& problem, const Eigen::VectorXd& x,
                             const Eigen::VectorXd& u, const Eigen::VectorXd& xdot,
                             const Eigen::VectorXd& udot, double t) {
  const double dt = 1e-6;
  Eigen::VectorXd hp(x.size()), hm(x.size());
  problem.SetSample(x + dt * xdot, t + dt);
  problem.Evaluate((u + dt * udot).eval().data(), hp.data());
  problem.SetSample(x - dt * xdot, t - dt);
  problem.Evaluate((u - dt * udot).eval().data(), hm.data());
  return (hp - hm) / (2 * dt);
}

TEST(ExplicitController, ExactPseudoInverseImposesTheDesiredResidualDynamics) {
  auto reference = std::make_shared<StaticReference>(
      std::vector<double>{1.3, 0.5, -1.5, -0.9, -0.8, 1.1, 1.8, -0.7, 0.4, 0.9});
  ExplicitControllerOptions o;
  o.mu = 0.0;
  ExplicitController c(TableOneProblem(reference), o);
  Eigen::VectorXd udot(10), xdot(10), h(10);
  double eta = 0;
  ASSERT_TRUE(c.ActionRate(kX0, kU0, 0.0, udot, xdot, &eta));
  c.problem().SetSample(kX0, 0.0);
  c.problem().Evaluate(kU0.data(), h.data());
  EXPECT_NEAR(eta, h.norm(), 1e-15);
  const Eigen::VectorXd rate = ResidualRate(c.problem(), kX0, kU0, xdot, udot, 0.0);
  EXPECT_LT((rate + o.k_h * h).norm(), 1e-5 * h.norm() * o.k_h);
}

TEST(ExplicitController, FeedForwardKeepsTheResidualDynamicsForMovingReferences) {
  std::vector<SinusoidReference::Track> tracks(5);
  for (int j = 0; j < 5; ++j) {
    tracks[j].start[0] = kX0[2 * j] - 0.2;
    tracks[j].start[1] = kX0[2 * j + 1];
    tracks[j].speed = 0.05;
    tracks[j].frequency = 0.1 * (j + 1);
    tracks[j].phase = 6.283185307179586 / (j + 1);
  }
  ExplicitControllerOptions o;
  o.mu = 0.0;
  ExplicitController c(TableOneProblem(std::make_shared<SinusoidReference>(tracks)), o);
  const double t = 3.0;
  Eigen::VectorXd udot(10), xdot(10), h(10);
  ASSERT_TRUE(c.ActionRate(kX0, kU0, t, udot, xdot));
  c.problem().SetSample(kX0, t);
  c.problem().Evaluate(kU0.data(), h.data());
  const Eigen::VectorXd rate = ResidualRate(c.problem(), kX0, kU0, xdot, udot, t);
  EXPECT_LT((rate + o.k_h * h).norm(), 1e-5 * h.norm() * o.k_h);
}

TEST(ExplicitController, DampingIsTheDampedRightPseudoInverse) {
  auto reference = std::make_shared<StaticReference>(std::vector<double>(10, 0.0));
  ExplicitControllerOptions o;
  o.mu = 0.3;
  ExplicitController c(TableOneProblem(reference), o);
  Eigen::VectorXd udot(10), xdot(10), h(10);
  Eigen::MatrixXd Ju(10, 10), Jx(10, 10);
  ASSERT_TRUE(c.ActionRate(kX0, kU0, 0.0, udot, xdot));
  c.problem().SetSample(kX0, 0.0);
  c.problem().Evaluate(kU0.data(), h.data(), Ju.data(), Jx.data());
  const Eigen::MatrixXd G =
      Ju * Ju.transpose() + o.mu * Eigen::MatrixXd::Identity(10, 10);
  const Eigen::VectorXd expected =
      Ju.transpose() * G.inverse() * (-o.k_h * h - Jx * xdot);
  EXPECT_LT((udot - expected).norm(), 1e-9 * expected.norm());
}

TEST(ExplicitController, RejectsInvalidGains) {
  auto reference = std::make_shared<StaticReference>(std::vector<double>(10, 0.0));
  ExplicitControllerOptions o;
  o.k_h = 0.0;
  EXPECT_THROW(ExplicitController(TableOneProblem(reference), o),
               std::invalid_argument);
  o.k_h = 50;
  o.mu = -1;
  EXPECT_THROW(ExplicitController(TableOneProblem(reference), o),
               std::invalid_argument);
}

TEST(ExplicitController, HoldsTheLastCommandWhenTheLawFails) {
  auto reference = std::make_shared<StaticReference>(std::vector<double>(2, 0.0));
  EvaderParameters p;
  auto problem = std::make_unique<HerdingProblem>(Herd({p}), 1, reference, 0.25);
  ExplicitController c(std::move(problem), ExplicitControllerOptions{});
  Eigen::VectorXd v(2);
  const Eigen::Vector2d x(1.0, 0.0);
  const SolveReport good = c.Compute(x, Eigen::Vector2d(-1.0, 0.0), 0.0, v);
  ASSERT_EQ(good.status, SolveStatus::kConverged);
  const Eigen::VectorXd last = v;
  // A herder exactly on the evader: the inverse model is singular.
  const SolveReport bad = c.Compute(x, Eigen::Vector2d(1.0, 0.0), 0.01, v);
  EXPECT_EQ(bad.status, SolveStatus::kNumericalFailure);
  EXPECT_EQ(v, last);
}

}  // namespace
}  // namespace herdbench
