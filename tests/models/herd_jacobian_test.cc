// Property tests of the herd's Jacobians: analytic, central differences and
// autodiff agree (relative 1e-6) at random, near-root and close-range
// configurations and on both sides of the exponential model's scared switch;
// the analytic Jacobians pass a first-order Taylor check.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <random>

#include "models/herd.h"
#include "models/herd_evaluator.h"

namespace herdbench {
namespace {

struct Config {
  Eigen::VectorXd x, u;
};

Herd MixedHerd(int m, std::mt19937& rng) {
  std::uniform_real_distribution<double> gain(0.5, 1.5);
  std::vector<EvaderParameters> evaders;
  for (int j = 0; j < m; ++j) {
    EvaderParameters p;
    p.kind = j % 2 == 0 ? EvaderModelKind::kInverse
                        : EvaderModelKind::kExponential;
    p.gamma = gain(rng);
    p.alpha = 0.6 * gain(rng);
    p.beta = 0.5;
    p.sigma = 1.5 + gain(rng);
    p.scare_radius = 1.0;
    evaders.push_back(p);
  }
  return Herd(evaders);
}

/// Random positions in a 6 m box with every herder at least `min_gap` from
/// every evader.
Config RandomConfig(int m, int n, double min_gap, std::mt19937& rng) {
  std::uniform_real_distribution<double> pos(-3.0, 3.0);
  Config c{Eigen::VectorXd(kDim * m), Eigen::VectorXd(kDim * n)};
  for (int k = 0; k < c.x.size(); ++k) c.x[k] = pos(rng);
  for (int i = 0; i < n; ++i) {
    for (;;) {
      for (int d = 0; d < kDim; ++d) c.u[kDim * i + d] = pos(rng);
      double closest = 1e9;
      for (int j = 0; j < m; ++j) {
        closest = std::min(closest, (c.x.segment<kDim>(kDim * j) -
                                     c.u.segment<kDim>(kDim * i))
                                        .norm());
      }
      if (closest > min_gap) break;
    }
  }
  return c;
}

struct Jacobians {
  Eigen::VectorXd f;
  Eigen::MatrixXd dfdu, dfdx;
};

Jacobians Evaluate(const Herd& herd, const Config& c, JacobianMethod method) {
  const int m = herd.num_evaders();
  const int n = static_cast<int>(c.u.size()) / kDim;
  HerdEvaluator evaluator(herd, n, method);
  Jacobians j{Eigen::VectorXd(kDim * m), Eigen::MatrixXd(kDim * m, kDim * n),
              Eigen::MatrixXd(kDim * m, kDim * m)};
  EXPECT_TRUE(evaluator.Evaluate(c.x.data(), c.u.data(), j.f.data(),
                                 j.dfdu.data(), j.dfdx.data()));
  return j;
}

/// ||A - B||_max <= tol * max(1, ||A||_max).
::testing::AssertionResult Close(const Eigen::MatrixXd& a,
                                 const Eigen::MatrixXd& b, double tol) {
  const double scale = std::max(1.0, a.cwiseAbs().maxCoeff());
  const double err = (a - b).cwiseAbs().maxCoeff();
  if (err <= tol * scale) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "max abs difference " << err << " > " << tol << " * " << scale;
}

std::vector<JacobianMethod> OtherMethods() {
  std::vector<JacobianMethod> methods = {JacobianMethod::kCentralDifference};
  if (IsJacobianMethodAvailable(JacobianMethod::kAutoDiff)) {
    methods.push_back(JacobianMethod::kAutoDiff);
  }
  return methods;
}

void ExpectAllMethodsAgree(const Herd& herd, const Config& c) {
  const Jacobians exact = Evaluate(herd, c, JacobianMethod::kAnalytic);
  for (JacobianMethod method : OtherMethods()) {
    SCOPED_TRACE(std::string(ToString(method)));
    const Jacobians other = Evaluate(herd, c, method);
    EXPECT_TRUE(Close(exact.f, other.f, 1e-12));
    EXPECT_TRUE(Close(exact.dfdu, other.dfdu, 1e-6));
    EXPECT_TRUE(Close(exact.dfdx, other.dfdx, 1e-6));
  }
}

TEST(HerdJacobian, MethodsAgreeAtRandomConfigurations) {
  std::mt19937 rng(20221);
  for (int trial = 0; trial < 40; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    const int m = 1 + trial % 6;
    const int n = m + trial % 3;
    const Herd herd = MixedHerd(m, rng);
    ExpectAllMethodsAgree(herd, RandomConfig(m, n, 0.3, rng));
  }
}

TEST(HerdJacobian, MethodsAgreeAtCloseRange) {
  // Herders 5-15 cm from evaders: the inverse model's 1/r^3 is steep there.
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const Herd herd = MixedHerd(3, rng);
    Config c = RandomConfig(3, 3, 0.3, rng);
    std::uniform_real_distribution<double> gap(0.05, 0.15), angle(0, 6.283);
    const double a = angle(rng), g = gap(rng);
    c.u[0] = c.x[0] + g * std::cos(a);
    c.u[1] = c.x[1] + g * std::sin(a);
    ExpectAllMethodsAgree(herd, c);
  }
}

TEST(HerdJacobian, MethodsAgreeNearTheTableOneRoot) {
  // The Table I initial configuration and a point where f is small
  // (herders spread around the targets), Inverse and Exponential herds.
  const double x0[] = {2.1, 0.7, -0.8, -1.4, -1.3, 1.8, 2.1, -1.3, 1.3, 1.5};
  const double u0[] = {-3, 0, -1.5, 3, 3, 0, 0, -3, 1.5, 3};
  for (EvaderModelKind kind :
       {EvaderModelKind::kInverse, EvaderModelKind::kExponential}) {
    EvaderParameters p;
    p.kind = kind;
    const Herd herd(std::vector<EvaderParameters>(5, p));
    Config c{Eigen::Map<const Eigen::VectorXd>(x0, 10),
             Eigen::Map<const Eigen::VectorXd>(u0, 10)};
    ExpectAllMethodsAgree(herd, c);
  }
}

TEST(HerdJacobian, MethodsAgreeOnBothSidesOfTheScaredSwitch) {
  EvaderParameters p;
  p.kind = EvaderModelKind::kExponential;
  p.scare_radius = 1.0;
  const Herd herd({p});
  for (double gap : {1.0 - 1e-4, 1.0 + 1e-4, 0.5, 1.5}) {
    SCOPED_TRACE("gap " + std::to_string(gap));
    Config c{Eigen::Vector2d(0.3, -0.2), Eigen::VectorXd(4)};
    c.u << 0.3 + gap, -0.2, -2.0, 1.5;
    bool scared = false;
    herd.ScaredFlags(c.x.data(), c.u.data(), 2, &scared);
    EXPECT_EQ(scared, gap <= 1.0);
    ExpectAllMethodsAgree(herd, c);
  }
}

TEST(HerdJacobian, ScaredSwitchScalesTheVelocityByBeta) {
  EvaderParameters p;
  p.kind = EvaderModelKind::kExponential;
  const Herd herd({p});
  const Eigen::Vector2d x(0.0, 0.0);
  Eigen::Vector2d inside(0.999, 0.0), outside(1.001, 0.0);
  Eigen::Vector2d f_in, f_out;
  herd.Velocities(x.data(), inside.data(), 1, f_in.data());
  herd.Velocities(x.data(), outside.data(), 1, f_out.data());
  // Scared (alpha) vs calm (beta * alpha) at almost the same distance.
  EXPECT_NEAR(f_out.norm() / f_in.norm(), p.beta, 1e-3);
}

TEST(HerdJacobian, AnalyticJacobiansPassATaylorCheck) {
  // |f(z + t d) - f(z) - t J d| must shrink like t^2.
  std::mt19937 rng(99);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 20; ++trial) {
    const int m = 2 + trial % 4, n = m + 1;
    const Herd herd = MixedHerd(m, rng);
    const Config c = RandomConfig(m, n, 0.5, rng);
    const Jacobians j = Evaluate(herd, c, JacobianMethod::kAnalytic);
    Eigen::VectorXd du(kDim * n), dx(kDim * m);
    for (int k = 0; k < du.size(); ++k) du[k] = normal(rng);
    for (int k = 0; k < dx.size(); ++k) dx[k] = normal(rng);
    auto remainder = [&](double t) {
      // Keep the switch fixed: the Taylor check is about the smooth part.
      Eigen::VectorXd f(kDim * m);
      const Eigen::VectorXd x = c.x + t * dx, u = c.u + t * du;
      herd.Velocities(x.data(), u.data(), n, f.data());
      return (f - j.f - t * (j.dfdu * du + j.dfdx * dx)).norm();
    };
    const double r1 = remainder(1e-3), r2 = remainder(5e-4);
    if (r1 < 1e-12) continue;  // locally linear: nothing to check
    EXPECT_NEAR(r1 / r2, 4.0, 0.4) << "trial " << trial;
  }
}

TEST(HerdJacobian, HerderOnTopOfAnInverseEvaderIsNotFinite) {
  EvaderParameters p;
  const Herd herd({p});
  const Eigen::Vector2d x(1.0, 1.0), u(1.0, 1.0);
  Eigen::Vector2d f;
  Eigen::Matrix2d ju, jx;
  HerdEvaluator e(herd, 1, JacobianMethod::kAnalytic);
  EXPECT_FALSE(e.Evaluate(x.data(), u.data(), f.data(), ju.data(), jx.data()));
}

}  // namespace
}  // namespace herdbench
