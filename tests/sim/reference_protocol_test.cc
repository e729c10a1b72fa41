// An independent, deliberately plain implementation of the reference
// protocol (docs/mathematics.md §7) for the Table I scenarios: its own evader
// models, its own Jacobian, its own fixed-lambda LM and explicit Euler
// update, sharing no code with models/, solvers/, control/ or sim/.
// herdbench's trajectories must match it to about 1e-9.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include <herdbench/sim/experiment/experiment.h>
#include <herdbench/sim/scenario/scenario_file.h>
#include "tests/support/test_paths.h"

namespace herdbench {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

struct Protocol {
  bool exponential = false;
  double gamma = 1.0, alpha = 0.6, beta = 0.5, sigma = 2.0, r = 1.0;
  double lambda = 0.1, eps = 1e-3;
  int k_max = 20;
  double T = 0.01, v_max = 0.4, K_f = 0.25, K_h = 50.0, mu = 1e-3;
  int steps = 2000;
  VectorXd xstar;
};

// f(x, u) and df/du, df/dx for five evaders and five herders, by the paper's
// formulas written out directly.
void Model(const Protocol& p, const VectorXd& x, const VectorXd& u,
           VectorXd& f, MatrixXd* Ju, MatrixXd* Jx) {
  const int m = x.size() / 2, n = u.size() / 2;
  f.setZero(2 * m);
  if (Ju) Ju->setZero(2 * m, 2 * n);
  if (Jx) Jx->setZero(2 * m, 2 * m);
  for (int j = 0; j < m; ++j) {
    double g = p.gamma;
    if (p.exponential) {
      bool scared = false;
      for (int i = 0; i < n; ++i) {
        const double dx = x[2 * j] - u[2 * i], dy = x[2 * j + 1] - u[2 * i + 1];
        if (std::sqrt(dx * dx + dy * dy) <= p.r) scared = true;
      }
      g = scared ? p.alpha : p.beta * p.alpha;
    }
    for (int i = 0; i < n; ++i) {
      Eigen::Vector2d d(x[2 * j] - u[2 * i], x[2 * j + 1] - u[2 * i + 1]);
      const double dist = d.norm();
      Eigen::Matrix2d B;
      if (p.exponential) {
        const double e = std::exp(-dist * dist / (p.sigma * p.sigma));
        f.segment<2>(2 * j) += g * d * e;
        B = g * e * (Eigen::Matrix2d::Identity() -
                     2.0 / (p.sigma * p.sigma) * d * d.transpose());
      } else {
        f.segment<2>(2 * j) += g * d / std::pow(dist, 3);
        B = g * (Eigen::Matrix2d::Identity() / std::pow(dist, 3) -
                 3.0 * d * d.transpose() / std::pow(dist, 5));
      }
      if (Ju) Ju->block<2, 2>(2 * j, 2 * i) = -B;
      if (Jx) Jx->block<2, 2>(2 * j, 2 * j) += B;
    }
  }
}

void Saturate(VectorXd& v, double v_max) {
  for (int a = 0; a < v.size() / 2; ++a) {
    const double s = v.segment<2>(2 * a).norm();
    if (s > v_max) v.segment<2>(2 * a) *= v_max / s;
  }
}

/// Returns the evader and herder trajectories, one column per sample plus
/// the final state.
std::pair<MatrixXd, MatrixXd> RunProtocol(const Protocol& p, VectorXd x,
                                          VectorXd u, bool implicit) {
  MatrixXd X(x.size(), p.steps + 1), U(u.size(), p.steps + 1);
  VectorXd f, h, fx;
  MatrixXd Ju, Jx;
  for (int k = 0; k <= p.steps; ++k) {
    X.col(k) = x;
    U.col(k) = u;
    if (k == p.steps) break;
    const VectorXd fstar = -p.K_f * (x - p.xstar);
    VectorXd v;
    if (implicit) {
      VectorXd w = u;
      for (int it = 0; it < p.k_max; ++it) {
        Model(p, x, w, f, &Ju, nullptr);
        h = f - fstar;
        MatrixXd A = Ju.transpose() * Ju;
        A.diagonal().array() += p.lambda;
        const VectorXd delta = A.llt().solve(Ju.transpose() * h);
        w -= delta;
        if (delta.norm() <= p.eps) break;
      }
      v = (w - u) / p.T;
    } else {
      Model(p, x, u, f, &Ju, &Jx);
      h = f - fstar;
      Jx.diagonal().array() += p.K_f;
      MatrixXd G = Ju * Ju.transpose();
      G.diagonal().array() += p.mu;
      v = Ju.transpose() * G.llt().solve(-p.K_h * h - Jx * f);
    }
    Model(p, x, u, fx, nullptr, nullptr);
    Saturate(fx, p.v_max);
    Saturate(v, p.v_max);
    x += p.T * fx;
    u += p.T * v;
  }
  return {X, U};
}

void ExpectMatchesProtocol(const std::string& model, const std::string& design) {
  const Scenario s = LoadScenario(
      testing::SourcePath("scenarios/paper/table1-" + model + ".yaml"),
      {{"controller.design", design}, {"controller.integrator", "euler"}});
  Protocol p;
  p.exponential = model == "exponential";
  p.xstar = Eigen::Map<const VectorXd>(s.reference.targets.data(), 10);
  VectorXd x(10), u(10);
  for (int j = 0; j < 5; ++j) {
    x.segment<2>(2 * j) << s.evaders[j].position[0], s.evaders[j].position[1];
    u.segment<2>(2 * j) << s.herders[j][0], s.herders[j][1];
  }
  const auto [X, U] = RunProtocol(p, x, u, design == "implicit");
  const ExperimentResult r = RunExperiment(s);
  ASSERT_EQ(r.trajectory.steps, p.steps);
  const double dx = (r.trajectory.evaders - X).cwiseAbs().maxCoeff();
  const double du = (r.trajectory.herders - U).cwiseAbs().maxCoeff();
  EXPECT_LT(dx, 1e-9) << model << " " << design;
  EXPECT_LT(du, 1e-9) << model << " " << design;
}

TEST(ReferenceProtocol, ImplicitLmInverse) {
  ExpectMatchesProtocol("inverse", "implicit");
}
TEST(ReferenceProtocol, ImplicitLmExponential) {
  ExpectMatchesProtocol("exponential", "implicit");
}
TEST(ReferenceProtocol, ExplicitEulerInverse) {
  ExpectMatchesProtocol("inverse", "explicit");
}
TEST(ReferenceProtocol, ExplicitEulerExponential) {
  ExpectMatchesProtocol("exponential", "explicit");
}

}  // namespace
}  // namespace herdbench
