// The implicit controller: the command steers to the root, the warm start
// follows the chosen policy, and a hard solver failure holds the last root.
#include <gtest/gtest.h>

#include "control/implicit_controller.h"
#include "models/static_reference.h"
#include "solvers/solver_registry.h"

namespace herdbench {
namespace {

std::unique_ptr<ImplicitController> OneEvader(WarmStart warm,
                                              double residual_tolerance = 1e-9) {
  EvaderParameters p;
  auto reference = std::make_shared<StaticReference>(std::vector<double>{0.0, 0.0});
  auto problem = std::make_unique<HerdingProblem>(Herd({p}), 1, reference, 0.25);
  auto solver = MakeRootSolverOrThrow("lm");
  CommonOptions common;
  common.residual_tolerance = residual_tolerance;
  common.step_tolerance = 1e-12;
  common.max_iterations = 200;
  solver->Setup({2, 2}, common, BackendOptions(std::map<std::string, std::string>{{"lambda", "1e-6"}}));
  return std::make_unique<ImplicitController>(std::move(problem), std::move(solver),
                                              0.01, warm);
}

TEST(ImplicitController, CommandPointsAtTheRoot) {
  auto c = OneEvader(WarmStart::kHerderPositions);
  const Eigen::Vector2d x(1.0, 0.0), u(2.5, 0.3);
  Eigen::VectorXd v(2);
  const SolveReport r = c->Compute(x, u, 0.0, v);
  ASSERT_EQ(r.status, SolveStatus::kConverged);
  // At the root the evader moves as desired: f = -K_f x = (-0.25, 0).
  const Eigen::VectorXd root = u + 0.01 * v;
  EXPECT_LT((root - c->last_root()).norm(), 1e-12);
  Eigen::Vector2d h;
  c->problem().Evaluate(root.data(), h.data());
  EXPECT_LT(h.norm(), 1e-9);
  EXPECT_NEAR(root[0], 3.0, 1e-6);  // 2 m beyond the evader: 1/r^2 = 0.25
  EXPECT_NEAR(root[1], 0.0, 1e-6);
}

TEST(ImplicitController, PreviousSolutionWarmStartReusesTheLastRoot) {
  auto herders = OneEvader(WarmStart::kHerderPositions);
  auto previous = OneEvader(WarmStart::kPreviousSolution);
  const Eigen::Vector2d x(1.0, 0.0), u(2.5, 0.3);
  Eigen::VectorXd v(2);
  herders->Compute(x, u, 0.0, v);
  previous->Compute(x, u, 0.0, v);
  // Same sample again: from the previous root the solve needs (almost) no
  // iterations; from the herder positions it needs as many as before.
  const int again_herders = herders->Compute(x, u, 0.01, v).iterations;
  const int again_previous = previous->Compute(x, u, 0.01, v).iterations;
  EXPECT_LT(again_previous, again_herders);
  EXPECT_LE(again_previous, 1);
}

TEST(ImplicitController, HardFailureHoldsTheLastRoot) {
  auto c = OneEvader(WarmStart::kHerderPositions);
  Eigen::VectorXd v(2);
  const Eigen::Vector2d x(1.0, 0.0);
  ASSERT_EQ(c->Compute(x, Eigen::Vector2d(2.5, 0.3), 0.0, v).status,
            SolveStatus::kConverged);
  const Eigen::VectorXd root = c->last_root();
  // Herder on top of the evader: h is not finite there.
  const Eigen::Vector2d on_top(1.0, 0.0);
  const SolveReport r = c->Compute(x, on_top, 0.01, v);
  EXPECT_EQ(r.status, SolveStatus::kEvaluationFailed);
  EXPECT_EQ(c->last_root(), root);
  EXPECT_LT((on_top + 0.01 * v - root).norm(), 1e-12);
}

}  // namespace
}  // namespace herdbench
