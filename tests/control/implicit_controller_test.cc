// The implicit controller: the command steers to the root, each solve
// starts where the chosen predictor says, and a hard solver failure holds
// the last root.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include <herdbench/control/implicit_controller.h>
#include <herdbench/models/sinusoid_reference.h>
#include <herdbench/models/static_reference.h>
#include <herdbench/solvers/solver_registry.h>

namespace herdbench {
namespace {

std::unique_ptr<ImplicitController> OneEvader(Predictor warm,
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
  auto c = OneEvader(Predictor::kHerders);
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
  auto herders = OneEvader(Predictor::kHerders);
  auto previous = OneEvader(Predictor::kPrevious);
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
  auto c = OneEvader(Predictor::kHerders);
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


/// One evader herded along the paper's time-varying reference by one
/// herder; the planted closed loop has the evader exactly on the desired
/// dynamics, x(t) = x*(t) + e^(-K_f t) e_0, so the root path u_root(t) is
/// smooth and the controller's solves (to 1e-12) sample it.
class PlantedRootPath {
 public:
  explicit PlantedRootPath(Predictor predictor) {
    SinusoidReference::Track track;
    track.start[0] = 0.0;
    track.start[1] = 0.0;
    track.speed = 0.05;
    track.frequency = 0.3;
    track.amplitude = 0.5;
    reference_ = std::make_shared<SinusoidReference>(
        std::vector<SinusoidReference::Track>{track});
    auto problem = std::make_unique<HerdingProblem>(
        Herd({EvaderParameters{}}), 1, reference_, kKf);
    auto solver = MakeRootSolverOrThrow("lm");
    CommonOptions common;
    common.residual_tolerance = 1e-12;
    common.step_tolerance = 1e-15;
    common.max_iterations = 500;
    solver->Setup({2, 2}, common,
                  BackendOptions(std::map<std::string, std::string>{
                      {"lambda", "1e-9"}, {"stop_on_residual", "true"}}));
    controller_ = std::make_unique<ImplicitController>(
        std::move(problem), std::move(solver), kT, predictor);
  }
  Eigen::Vector2d X(double t) const {
    Eigen::Vector2d p;
    reference_->Evaluate(t, p.data(), nullptr, nullptr);
    return p + std::exp(-kKf * t) * Eigen::Vector2d(0.3, -0.2);
  }
  /// Runs samples 0..k-1 (at kStart + i T) steering to each root, then
  /// returns how far the start of sample k is from its root.
  double StartError(double T, int k) {
    Eigen::VectorXd v(2);
    // The first start: behind the evader, opposite its desired velocity
    // (an Inverse evader flees straight away from the herder).
    controller_->problem().SetSample(X(kStart), kStart);
    const Eigen::Vector2d desired = controller_->problem().desired_velocity();
    Eigen::VectorXd u = X(kStart) - 2.0 * desired.normalized();
    for (int i = 0; i <= k; ++i) {
      const double t = kStart + i * T;
      const SolveReport r = controller_->Compute(X(t), u, t, v);
      EXPECT_EQ(r.status, SolveStatus::kConverged)
          << i << " residual " << r.residual_norm << " iterations "
          << r.iterations;
      u = controller_->last_root();  // the herder keeps up with the root
    }
    return (controller_->last_start() - controller_->last_root()).norm();
  }
  ImplicitController& controller() { return *controller_; }

  static constexpr double kKf = 0.25;
  static constexpr double kT = 0.01;
  /// The samples start at 1 s: at t = 0 the reference is at the end of its
  /// (zero) hold, where its velocity jumps.
  static constexpr double kStart = 1.0;

 private:
  std::shared_ptr<SinusoidReference> reference_;
  std::unique_ptr<ImplicitController> controller_;
};

/// The start error at sample 20 with sample times T and T/2 (the same time
/// 20 T, 40 T/2... kept equal: 0.2 s): its ratio shows the order.
double ErrorRatio(Predictor predictor, double T) {
  PlantedRootPath coarse(predictor), fine(predictor);
  const double t_end = 0.2;
  const double e1 = coarse.StartError(T, static_cast<int>(std::lround(t_end / T)));
  const double e2 =
      fine.StartError(T / 2, static_cast<int>(std::lround(t_end / (T / 2))));
  EXPECT_GT(e1, 0.0);
  EXPECT_GT(e2, 0.0);
  return e1 / e2;
}

TEST(ImplicitControllerPredictors, PreviousIsFirstOrderTangentAndLinearSecond) {
  // Halving T halves the error of the previous root (O(T)) and quarters
  // that of the tangent and of the linear extrapolation (O(T^2)); the
  // quadratic one is O(T^3).
  // (The controller's own T only scales the command; the predictors use
  // the sample times passed in.)
  EXPECT_NEAR(ErrorRatio(Predictor::kPrevious, 0.02), 2.0, 0.1);
  EXPECT_NEAR(ErrorRatio(Predictor::kTangent, 0.02), 4.0, 0.4);
  EXPECT_NEAR(ErrorRatio(Predictor::kLinear, 0.02), 4.0, 0.4);
  EXPECT_NEAR(ErrorRatio(Predictor::kQuadratic, 0.02), 8.0, 1.2);
  // And at one T the tangent start is far closer than the previous root.
  PlantedRootPath previous(Predictor::kPrevious), tangent(Predictor::kTangent);
  EXPECT_LT(tangent.StartError(0.01, 20), 0.05 * previous.StartError(0.01, 20));
}

TEST(ImplicitControllerPredictors, HerdersStartAtTheHerdersWhateverTheHistory) {
  PlantedRootPath herders(Predictor::kHerders);
  Eigen::VectorXd v(2);
  const Eigen::Vector2d u(2.0, 0.5);  // any herder position
  herders.controller().Compute(herders.X(1.0), u, 1.0, v);
  herders.controller().Compute(herders.X(1.01), u, 1.01, v);
  EXPECT_EQ(herders.controller().last_start(), Eigen::VectorXd(u));
}

TEST(ImplicitControllerPredictors, AWorsePredictionIsRefusedForThePreviousRoot) {
  // A static target at the origin: the root lies 2 m beyond the evader,
  // on the line from the target. The evader steps sideways and back: the
  // linear extrapolation 2 r1 - r0 overshoots further sideways than r1,
  // its residual is larger, and the solve starts at r1.
  auto c = OneEvader(Predictor::kLinear);
  Eigen::VectorXd v(2);
  const Eigen::Vector2d x0(1.0, 0.0), x1(1.0, 0.1);
  c->Compute(x0, Eigen::Vector2d(2.9, 0.0), 0.0, v);
  const Eigen::VectorXd r0 = c->last_root();
  c->Compute(x1, r0, 0.01, v);
  const Eigen::VectorXd r1 = c->last_root();
  EXPECT_GT((r1 - r0).norm(), 0.1);
  c->Compute(x0, r1, 0.02, v);
  EXPECT_TRUE(c->last_prediction_refused());
  EXPECT_EQ(c->last_start(), r1);
  EXPECT_LT((c->last_root() - r0).norm(), 1e-6);
  // Stepping on in the same direction, the extrapolation is used.
  auto d = OneEvader(Predictor::kLinear);
  Eigen::VectorXd u = Eigen::Vector2d(2.9, 0.0);
  for (int k = 0; k < 3; ++k) {
    d->Compute(Eigen::Vector2d(1.0, 0.01 * k), u, 0.01 * k, v);
    u = d->last_root();
  }
  EXPECT_FALSE(d->last_prediction_refused());
  EXPECT_NE(d->last_start(), d->last_root());
}


// ---- Step limits and the multi-start reference ------------------------------

/// One Inverse evader at (1, 0) and herders at u; the lm solver set up for
/// the step limit (m + n equations under penalty).
std::unique_ptr<ImplicitController> Limited(StepLimit limit, double factor,
                                            double weight, int herders = 1,
                                            Predictor predictor = Predictor::kHerders,
                                            const std::string& solver_name = "lm") {
  EvaderParameters p;
  auto reference = std::make_shared<StaticReference>(std::vector<double>{0.0, 0.0});
  auto problem = std::make_unique<HerdingProblem>(Herd({p}), herders, reference, 0.25);
  auto solver = MakeRootSolverOrThrow(solver_name);
  CommonOptions common;
  common.residual_tolerance = 1e-9;
  common.step_tolerance = 1e-12;
  common.max_iterations = 200;
  const int n = 2 * herders;
  solver->Setup({n, limit == StepLimit::kPenalty ? 2 + n : 2}, common);
  ImplicitControllerOptions o;
  o.sample_time = 0.01;
  o.predictor = predictor;
  o.step_limit = limit;
  o.step_limit_factor = factor;
  o.penalty_weight = weight;
  o.v_max = 0.4;
  o.multistart_starts = 16;
  return std::make_unique<ImplicitController>(std::move(problem), std::move(solver), o);
}

TEST(ImplicitControllerStepLimit, ReachableBoxKeepsTheRootWithinOneSamplesReach) {
  const Eigen::Vector2d x(1.0, 0.0), u(2.5, 0.3);  // the root is at (3, 0)
  Eigen::VectorXd v(2);
  auto tight = Limited(StepLimit::kReachableBox, 1.0, 1.0);
  const SolveReport r = tight->Compute(x, u, 0.0, v);
  const Eigen::VectorXd root = tight->last_root();
  EXPECT_NE(r.status, SolveStatus::kConverged);  // no root within 4 mm
  EXPECT_LE((root - u).cwiseAbs().maxCoeff(), 0.4 * 0.01 + 1e-15);
  // It moved towards the root: the box corner nearest (3, 0).
  EXPECT_GT(root[0], u[0]);
  EXPECT_LT(root[1], u[1]);
  // A box of 1000 reaches (4 m): the plain root.
  auto wide = Limited(StepLimit::kReachableBox, 1000.0, 1.0);
  EXPECT_EQ(wide->Compute(x, u, 0.0, v).status, SolveStatus::kConverged);
  EXPECT_NEAR(wide->last_root()[0], 3.0, 1e-6);
  EXPECT_NEAR(wide->last_root()[1], 0.0, 1e-6);
}

TEST(ImplicitControllerStepLimit, PenaltyIsJudgedOnHAlone) {
  const Eigen::Vector2d x(1.0, 0.0), u(2.5, 0.3);
  Eigen::VectorXd v(2);
  auto strong = Limited(StepLimit::kPenalty, 1.0, 1.0);
  const SolveReport r = strong->Compute(x, u, 0.0, v);
  const Eigen::VectorXd point = strong->last_root();
  Eigen::Vector2d h;
  strong->problem().Evaluate(point.data(), h.data());
  // The report's residual is ||h|| of the returned point, not the stacked
  // residual's; a compromise is no root, so not converged.
  EXPECT_NEAR(r.residual_norm, h.norm(), 1e-15);
  EXPECT_GT(h.norm(), 1e-9);
  EXPECT_EQ(r.status, SolveStatus::kStalled);
  const double start_distance = (u - Eigen::Vector2d(3.0, 0.0)).norm();
  EXPECT_LT((point - u).norm(), start_distance);  // between u and the root
  EXPECT_GT((point - u).norm(), 0.0);
  // A vanishing weight: the root itself, converged.
  auto weak = Limited(StepLimit::kPenalty, 1.0, 1e-14);
  EXPECT_EQ(weak->Compute(x, u, 0.0, v).status, SolveStatus::kConverged);
  EXPECT_NEAR(weak->last_root()[0], 3.0, 1e-6);
}

TEST(ImplicitControllerStepLimit, NearestRootIsNoFartherThanThePlainSolve) {
  // Two herders for one evader: a manifold of roots.
  const Eigen::Vector2d x(1.0, 0.0);
  const Eigen::Vector4d u(2.5, 0.3, -1.0, 2.0);
  Eigen::VectorXd v(4);
  auto plain = Limited(StepLimit::kNone, 1.0, 1.0, 2);
  auto nearest = Limited(StepLimit::kNone, 1.0, 1.0, 2, Predictor::kNearest);
  ASSERT_EQ(plain->Compute(x, u, 0.0, v).status, SolveStatus::kConverged);
  const SolveReport r = nearest->Compute(x, u, 0.0, v);
  ASSERT_EQ(r.status, SolveStatus::kConverged);
  const auto farthest = [&](const Eigen::VectorXd& root) {
    return std::max((root - u).head<2>().norm(), (root - u).tail<2>().norm());
  };
  EXPECT_LE(farthest(nearest->last_root()), farthest(plain->last_root()) + 1e-12);
  // The report sums the 16 solves' work.
  EXPECT_GT(r.residual_evaluations, 16);
}

TEST(ImplicitControllerStepLimit, RefusesASolverThatCannotDoIt) {
  EXPECT_THROW(Limited(StepLimit::kReachableBox, 1.0, 1.0, 1, Predictor::kHerders,
                       "eigen-hybrid"),
               std::invalid_argument);
  // A penalty needs the solver set up for m + n equations.
  EvaderParameters p;
  auto reference = std::make_shared<StaticReference>(std::vector<double>{0.0, 0.0});
  auto problem = std::make_unique<HerdingProblem>(Herd({p}), 1, reference, 0.25);
  auto solver = MakeRootSolverOrThrow("lm");
  solver->Setup({2, 2}, CommonOptions{});
  ImplicitControllerOptions o;
  o.step_limit = StepLimit::kPenalty;
  EXPECT_THROW(ImplicitController(std::move(problem), std::move(solver), o),
               std::invalid_argument);
}

}  // namespace
}  // namespace herdbench
