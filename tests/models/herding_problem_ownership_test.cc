// Ownership of the herd inside HerdEvaluator and HerdingProblem: a copy or a
// move must keep working after the original is gone. The originals live on
// the heap, so a copy that still pointed into them would be reported by
// AddressSanitizer as a heap-use-after-free in the evaluation.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <herdbench/models/herd.h>
#include <herdbench/models/herd_evaluator.h>
#include <herdbench/models/herding_problem.h>
#include <herdbench/models/static_reference.h>

namespace herdbench {
namespace {

constexpr int kEvaders = 3;
constexpr int kHerders = 4;

/// Two inverse evaders and one exponential evader.
Herd MixedHerd() {
  std::vector<EvaderParameters> evaders(kEvaders);
  evaders[1].kind = EvaderModelKind::kExponential;
  evaders[1].scare_radius = 1.0;
  evaders[2].gamma = 0.7;
  return Herd(evaders);
}

std::shared_ptr<const Reference> Targets() {
  return std::make_shared<StaticReference>(
      std::vector<double>{1.0, 0.5, -1.0, -0.5, 0.2, 1.1});
}

Eigen::VectorXd State() {
  Eigen::VectorXd x(kDim * kEvaders);
  x << 1.4, 0.2, -0.6, -1.0, 0.0, 1.6;
  return x;
}

Eigen::VectorXd Action() {
  // Herder 2 is 0.8 m from evader 2: the exponential evader is scared.
  Eigen::VectorXd u(kDim * kHerders);
  u << 2.5, 0.0, -1.4, -1.0, 0.0, 2.8, -2.0, 1.5;
  return u;
}

struct Outputs {
  Eigen::VectorXd h;
  Eigen::MatrixXd J_u, J_x;
};

Outputs EvaluateAtSample(HerdingProblem& problem) {
  problem.SetSample(State(), 0.0);
  Outputs o{Eigen::VectorXd(problem.state_size()),
            Eigen::MatrixXd(problem.state_size(), problem.action_size()),
            Eigen::MatrixXd(problem.state_size(), problem.state_size())};
  const Eigen::VectorXd u = Action();
  EXPECT_TRUE(problem.Evaluate(u.data(), o.h.data(), o.J_u.data(),
                               o.J_x.data()));
  return o;
}

void ExpectSame(const Outputs& a, const Outputs& b) {
  EXPECT_EQ(a.h, b.h);
  EXPECT_EQ(a.J_u, b.J_u);
  EXPECT_EQ(a.J_x, b.J_x);
}

std::vector<JacobianMethod> Methods() {
  std::vector<JacobianMethod> methods = {JacobianMethod::kAnalytic,
                                         JacobianMethod::kCentralDifference};
  if (IsJacobianMethodAvailable(JacobianMethod::kAutoDiff)) {
    methods.push_back(JacobianMethod::kAutoDiff);
  }
  return methods;
}

std::unique_ptr<HerdingProblem> MakeProblem(JacobianMethod method) {
  return std::make_unique<HerdingProblem>(MixedHerd(), kHerders, Targets(),
                                          0.25, method);
}

TEST(HerdingProblemOwnership, CopyOutlivesTheOriginal) {
  for (JacobianMethod method : Methods()) {
    SCOPED_TRACE(std::string(ToString(method)));
    auto original = MakeProblem(method);
    const Outputs expected = EvaluateAtSample(*original);
    HerdingProblem copy(*original);
    original.reset();
    EXPECT_EQ(copy.num_evaders(), kEvaders);
    ExpectSame(EvaluateAtSample(copy), expected);
  }
}

TEST(HerdingProblemOwnership, MoveOutlivesTheOriginal) {
  for (JacobianMethod method : Methods()) {
    SCOPED_TRACE(std::string(ToString(method)));
    auto original = MakeProblem(method);
    const Outputs expected = EvaluateAtSample(*original);
    HerdingProblem moved(std::move(*original));
    original.reset();
    EXPECT_EQ(moved.num_evaders(), kEvaders);
    ExpectSame(EvaluateAtSample(moved), expected);
  }
}

TEST(HerdingProblemOwnership, CopyAssignmentOutlivesTheSource) {
  for (JacobianMethod method : Methods()) {
    SCOPED_TRACE(std::string(ToString(method)));
    auto source = MakeProblem(method);
    const Outputs expected = EvaluateAtSample(*source);
    // A smaller problem, overwritten by the source.
    EvaderParameters one;
    HerdingProblem target(Herd({one}), 1,
                          std::make_shared<StaticReference>(
                              std::vector<double>{0.0, 0.0}),
                          0.5, method);
    target = *source;
    source.reset();
    EXPECT_EQ(target.num_evaders(), kEvaders);
    EXPECT_EQ(target.num_herders(), kHerders);
    ExpectSame(EvaluateAtSample(target), expected);
  }
}

TEST(HerdingProblemOwnership, CopiesEvaluateIndependently) {
  // Scratch is per copy: evaluating one at another sample leaves the other's
  // results unchanged.
  auto original = MakeProblem(JacobianMethod::kCentralDifference);
  HerdingProblem copy(*original);
  const Outputs expected = EvaluateAtSample(copy);
  original->SetSample(State() * 0.5, 1.0);
  Eigen::VectorXd h(original->state_size());
  const Eigen::VectorXd u = Action();
  EXPECT_TRUE(original->Evaluate(u.data(), h.data()));
  Outputs again{Eigen::VectorXd(copy.state_size()),
                Eigen::MatrixXd(copy.state_size(), copy.action_size()),
                Eigen::MatrixXd(copy.state_size(), copy.state_size())};
  EXPECT_TRUE(copy.Evaluate(u.data(), again.h.data(), again.J_u.data(),
                            again.J_x.data()));
  ExpectSame(again, expected);
}

TEST(HerdEvaluatorOwnership, OutlivesTheHerdItWasBuiltFrom) {
  const Eigen::VectorXd x = State(), u = Action();
  for (JacobianMethod method : Methods()) {
    SCOPED_TRACE(std::string(ToString(method)));
    auto herd = std::make_unique<Herd>(MixedHerd());
    Eigen::VectorXd f_expected(kDim * kEvaders);
    Eigen::MatrixXd dfdu_expected(kDim * kEvaders, kDim * kHerders);
    {
      HerdEvaluator reference_evaluator(*herd, kHerders, method);
      ASSERT_TRUE(reference_evaluator.Evaluate(x.data(), u.data(),
                                               f_expected.data(),
                                               dfdu_expected.data(), nullptr));
    }
    HerdEvaluator evaluator(*herd, kHerders, method);
    herd.reset();
    HerdEvaluator copy = evaluator;
    Eigen::VectorXd f(kDim * kEvaders);
    Eigen::MatrixXd dfdu(kDim * kEvaders, kDim * kHerders);
    ASSERT_TRUE(copy.Evaluate(x.data(), u.data(), f.data(), dfdu.data(),
                              nullptr));
    EXPECT_EQ(f, f_expected);
    EXPECT_EQ(dfdu, dfdu_expected);
  }
}

}  // namespace
}  // namespace herdbench
