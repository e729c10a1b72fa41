// Where the Robotarium experiments' equilibria lie (docs/reproduction.md,
// "Robotarium emulation"): at the targets a static reference needs
// f(x*, u) = 0, so the herders must sit at a root of f(x*, .). For every
// Fig. 5 experiment with the paper's parameters, a seeded multi-start search
// finds no root within 3 m of the origin that has every herder inside the
// arena's clipping box (+-1.5 m x +-0.9 m): the herd cannot be held at its
// targets by herders kept inside the arena.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include <herdbench/sim/experiment/experiment.h>
#include <herdbench/sim/scenario/scenario_file.h>
#include "tests/support/test_paths.h"

namespace herdbench {
namespace {

struct RootSearch {
  int roots_near = 0;          // distinct roots with every herder within 3 m
  int roots_in_box = 0;        // ... and inside the clipping box
  double best_in_box = 0;      // smallest |f(x*, u)| with u in the box (m/s)
  Eigen::VectorXd first_root;  // the root reached from the scenario's start
};

// Levenberg-Marquardt with step acceptance on |f(x*, u)|, optionally with u
// projected onto the box after each step.
double Minimise(const Herd& herd, const Eigen::VectorXd& x, Eigen::VectorXd& u,
                bool box) {
  const int m = herd.num_evaders(), n = static_cast<int>(u.size()) / 2;
  Eigen::VectorXd f(2 * m), trial_f(2 * m);
  Eigen::MatrixXd J(2 * m, 2 * n);
  double lambda = 1e-3;
  for (int it = 0; it < 400; ++it) {
    if (!herd.EvaluateAnalytic(x.data(), u.data(), n, f.data(), J.data(),
                               nullptr))
      break;
    if (f.norm() < 1e-14) break;
    Eigen::MatrixXd A = J.transpose() * J;
    A.diagonal().array() += lambda;
    Eigen::VectorXd trial = u - A.ldlt().solve(J.transpose() * f);
    if (box) {
      for (int i = 0; i < n; ++i) {
        trial[2 * i] = std::clamp(trial[2 * i], -1.5, 1.5);
        trial[2 * i + 1] = std::clamp(trial[2 * i + 1], -0.9, 0.9);
      }
    }
    herd.Velocities(x.data(), trial.data(), n, trial_f.data());
    if (trial_f.allFinite() && trial_f.norm() < f.norm()) {
      u = trial;
      lambda = std::max(lambda / 3.0, 1e-12);
    } else if ((lambda *= 4.0) > 1e8) {
      break;
    }
  }
  herd.Velocities(x.data(), u.data(), n, f.data());
  return f.allFinite() ? f.norm() : INFINITY;
}

RootSearch Search(const std::string& name) {
  const Scenario s = LoadScenario(
      testing::SourcePath("scenarios/robotarium/" + name + ".yaml"));
  const Experiment e = Experiment::Build(s);
  Eigen::VectorXd x(e.x0.size());
  for (std::size_t k = 0; k < s.reference.targets.size(); ++k)
    x[k] = s.reference.targets[k];
  const Herd herd = MakeModelHerd(s);
  RootSearch out;
  out.first_root = e.u0;
  Minimise(herd, x, out.first_root, false);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> wide(-2.5, 2.5), bx(-1.5, 1.5),
      by(-0.9, 0.9);
  std::vector<Eigen::VectorXd> roots;
  for (int trial = 0; trial < 600; ++trial) {
    Eigen::VectorXd u(e.u0.size());
    for (Eigen::Index i = 0; i < u.size(); ++i) u[i] = wide(rng);
    // A root: |f| tiny against the size of the forces (the Exponential ones
    // vanish far away, which is no root).
    if (Minimise(herd, x, u, false) > 1e-12 || u.cwiseAbs().maxCoeff() > 3.0)
      continue;
    std::vector<std::pair<double, double>> h;
    for (Eigen::Index i = 0; i < u.size() / 2; ++i)
      h.push_back({u[2 * i], u[2 * i + 1]});
    std::sort(h.begin(), h.end());  // herders are interchangeable
    Eigen::VectorXd key(u.size());
    for (std::size_t i = 0; i < h.size(); ++i)
      key.segment<2>(2 * i) << h[i].first, h[i].second;
    if (std::none_of(roots.begin(), roots.end(), [&](const Eigen::VectorXd& r) {
          return (r - key).norm() < 1e-6;
        })) {
      roots.push_back(key);
    }
  }
  out.roots_near = static_cast<int>(roots.size());
  for (const auto& r : roots) {
    bool inside = true;
    for (Eigen::Index i = 0; i < r.size() / 2; ++i) {
      inside =
          inside && std::abs(r[2 * i]) <= 1.5 && std::abs(r[2 * i + 1]) <= 0.9;
    }
    out.roots_in_box += inside;
  }
  out.best_in_box = INFINITY;
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::VectorXd u(e.u0.size());
    for (Eigen::Index i = 0; i < u.size() / 2; ++i)
      u[2 * i] = bx(rng), u[2 * i + 1] = by(rng);
    out.best_in_box = std::min(out.best_in_box, Minimise(herd, x, u, true));
  }
  return out;
}

TEST(RobotariumEquilibria, Fig5aTheOnlyRootPutsAHerderBelowTheArena) {
  const RootSearch r = Search("fig5a");
  EXPECT_EQ(r.roots_near, 1);
  EXPECT_EQ(r.roots_in_box, 0);
  // The root the start leads to: (-1.139, 0.503), (0.352, -1.416), (1.388,
  // 0.843).
  EXPECT_NEAR(r.first_root[3], -1.416, 1e-3);
  EXPECT_GT(r.best_in_box, 1e-2);  // evaders at their targets move >= 1 cm/s
  RecordProperty("best_in_box_m_per_s", std::to_string(r.best_in_box));
}

TEST(RobotariumEquilibria, NoFig5ExperimentHasARootInsideTheBox) {
  for (const char* name : {"fig5b", "fig5c", "fig5d"}) {
    const RootSearch r = Search(name);
    EXPECT_GT(r.roots_near, 0) << name;
    EXPECT_EQ(r.roots_in_box, 0) << name;
    EXPECT_GT(r.best_in_box, 1e-4) << name;
    std::printf(
        "%s: %d roots within 3 m, %d in the box, best |f(x*, u)| in the box "
        "%.3g m/s\n",
        name, r.roots_near, r.roots_in_box, r.best_in_box);
  }
}

}  // namespace
}  // namespace herdbench
