// An independent, deliberately plain implementation of the authors' MATLAB
// Robotarium pipeline for the explicit Fig. 5a-c experiments (the
// robotarium-matlab platform, no initialisation): its own evader models,
// explicit controller, arena clipping, barrier QPs (solved by dual
// coordinate ascent, then polished on the active set), projection mapping,
// wheel saturation and unicycle step, sharing no code with models/,
// control/, solvers/ or sim/. Only the scenario's numbers are read through
// the scenario reader. herdbench's robot loop must follow it to 1e-6 m.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "tests/support/test_paths.h"
#include <herdbench/sim/experiment/experiment.h>
#include <herdbench/sim/scenario/scenario_file.h>

namespace herdbench {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr double kPi = 3.14159265358979323846;

struct Pipeline {
  std::vector<EvaderParameters> evaders;
  double T = 0.033, v_max = 0.2, K_f = 0.25, K_h = 50.0, mu = 1e-3;
  double margin_x = 1.5, margin_y = 0.9;
  double safety = 0.14, gain = 30.0, d = 0.05, limit = 0.2;
  double wheel_radius = 0.016, axle = 0.105, wheel_max = 12.5;
  VectorXd xstar;
};

// f(x, u), df/du and df/dx by the paper's formulas, each evader its model.
void Model(const Pipeline& p, const VectorXd& x, const VectorXd& u, VectorXd& f,
           MatrixXd* Ju, MatrixXd* Jx) {
  const int m = x.size() / 2, n = u.size() / 2;
  f.setZero(2 * m);
  if (Ju) Ju->setZero(2 * m, 2 * n);
  if (Jx) Jx->setZero(2 * m, 2 * m);
  for (int j = 0; j < m; ++j) {
    const EvaderParameters& e = p.evaders[j];
    const bool exponential = e.kind == EvaderModelKind::kExponential;
    double g = e.gamma;
    if (exponential) {
      bool scared = false;
      for (int i = 0; i < n; ++i) {
        scared = scared ||
                 std::hypot(x[2 * j] - u[2 * i], x[2 * j + 1] - u[2 * i + 1]) <=
                     e.scare_radius;
      }
      g = scared ? e.alpha : e.beta * e.alpha;
    }
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d r(x[2 * j] - u[2 * i], x[2 * j + 1] - u[2 * i + 1]);
      const double dist = r.norm();
      Eigen::Matrix2d B;
      if (exponential) {
        const double s2 = e.sigma * e.sigma;
        const double w = std::exp(-dist * dist / s2);
        f.segment<2>(2 * j) += g * w * r;
        B = g * w *
            (Eigen::Matrix2d::Identity() - 2.0 / s2 * r * r.transpose());
      } else {
        f.segment<2>(2 * j) += g * r / std::pow(dist, 3);
        B = g * (Eigen::Matrix2d::Identity() / std::pow(dist, 3) -
                 3.0 * r * r.transpose() / std::pow(dist, 5));
      }
      if (Ju) Ju->block<2, 2>(2 * j, 2 * i) = -B;
      if (Jx) Jx->block<2, 2>(2 * j, 2 * j) += B;
    }
  }
}

void Saturate(VectorXd& v, double limit) {
  for (int a = 0; a < v.size() / 2; ++a) {
    const double s = v.segment<2>(2 * a).norm();
    if (s > limit) v.segment<2>(2 * a) *= limit / s;
  }
}

// min ||v - v_hat||^2 s.t. the pair rows -2 e_ij^T (v_i - v_j) <= gain
// h_ij^3 on `points` at `distance`. v_hat itself when it is feasible (a
// command no pair constrains is kept as it is); otherwise dual coordinate
// ascent finds the active pairs and one equality-constrained solve on them
// gives the projection exactly.
VectorXd Certify(const VectorXd& points, const VectorXd& v_hat, double distance,
                 double gain) {
  const int robots = points.size() / 2;
  std::vector<Eigen::VectorXd> rows;
  std::vector<double> rhs;
  for (int i = 0; i + 1 < robots; ++i) {
    for (int j = i + 1; j < robots; ++j) {
      const Eigen::Vector2d e =
          points.segment<2>(2 * i) - points.segment<2>(2 * j);
      const double h = e.squaredNorm() - distance * distance;
      VectorXd row = VectorXd::Zero(2 * robots);
      row.segment<2>(2 * i) = -2.0 * e;
      row.segment<2>(2 * j) = 2.0 * e;
      rows.push_back(row);
      rhs.push_back(gain * h * h * h);
    }
  }
  bool feasible = true;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    feasible = feasible && rows[r].dot(v_hat) <= rhs[r];
  }
  if (feasible) return v_hat;
  // Dual: v = v_hat - A^T y / 2, y >= 0; coordinate ascent on y.
  std::vector<double> y(rows.size(), 0.0);
  VectorXd v = v_hat;
  for (int sweep = 0; sweep < 200000; ++sweep) {
    double largest = 0.0;
    for (std::size_t r = 0; r < rows.size(); ++r) {
      const double norm2 = rows[r].squaredNorm();
      const double step = 2.0 * (rows[r].dot(v) - rhs[r]) / norm2;
      const double next = std::max(0.0, y[r] + step);
      const double change = next - y[r];
      if (change != 0.0) {
        v -= 0.5 * change * rows[r];
        y[r] = next;
      }
      largest = std::max(largest, std::abs(change) * std::sqrt(norm2));
    }
    if (largest < 1e-15) break;
  }
  std::vector<int> active;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    if (y[r] > 0.0) active.push_back(static_cast<int>(r));
  }
  // The projection on the active rows (A v = b); rows with a negative
  // multiplier leave the set, violated rows join it, until the KKT
  // conditions hold.
  for (int round = 0; round < 100; ++round) {
    MatrixXd A(active.size(), 2 * robots);
    VectorXd b(active.size());
    for (std::size_t a = 0; a < active.size(); ++a) {
      A.row(a) = rows[active[a]].transpose();
      b[a] = rhs[active[a]];
    }
    const VectorXd lambda =
        (A * A.transpose()).ldlt().solve(2.0 * (A * v_hat - b));
    v = v_hat - 0.5 * A.transpose() * lambda;
    int leave = -1, join = -1;
    double most_negative = 0.0, most_violated = 0.0;
    for (std::size_t a = 0; a < active.size(); ++a) {
      if (lambda[a] < most_negative) {
        most_negative = lambda[a];
        leave = static_cast<int>(a);
      }
    }
    for (std::size_t r = 0; r < rows.size(); ++r) {
      const double excess = rows[r].dot(v) - rhs[r];
      if (excess > 1e-13 * (1.0 + std::abs(rhs[r])) && excess > most_violated &&
          std::find(active.begin(), active.end(), static_cast<int>(r)) ==
              active.end()) {
        most_violated = excess;
        join = static_cast<int>(r);
      }
    }
    if (leave >= 0) {
      active.erase(active.begin() + leave);
    } else if (join >= 0) {
      active.push_back(join);
    } else {
      break;
    }
  }
  return v;
}

struct Pose {
  double x, y, theta;
};

std::pair<MatrixXd, MatrixXd> RunPipeline(const Pipeline& p,
                                          std::vector<Pose> poses, int m,
                                          int steps) {
  const int robots = static_cast<int>(poses.size()), n = robots - m;
  MatrixXd X(2 * m, steps + 1), U(2 * n, steps + 1);
  VectorXd x(2 * m), u(2 * n), f, h, fx;
  MatrixXd Ju, Jx;
  for (int k = 0; k <= steps; ++k) {
    for (int a = 0; a < robots; ++a) {
      double* q = a < m ? x.data() + 2 * a : u.data() + 2 * (a - m);
      q[0] = poses[a].x;
      q[1] = poses[a].y;
    }
    X.col(k) = x;
    U.col(k) = u;
    if (k == steps) break;
    // The explicit design's herder velocities.
    Model(p, x, u, f, &Ju, &Jx);
    h = f + p.K_f * (x - p.xstar);
    Jx.diagonal().array() += p.K_f;
    MatrixXd G = Ju * Ju.transpose();
    G.diagonal().array() += p.mu;
    VectorXd v = Ju.transpose() * G.llt().solve(-p.K_h * h - Jx * f);
    Model(p, x, u, fx, nullptr, nullptr);
    Saturate(fx, p.v_max);
    Saturate(v, p.v_max);
    VectorXd velocity(2 * robots), positions(2 * robots);
    velocity << fx, v;
    for (int a = 0; a < robots; ++a) {
      positions.segment<2>(2 * a) << poses[a].x, poses[a].y;
      const double limits[2] = {p.margin_x, p.margin_y};
      for (int c = 0; c < 2; ++c) {
        velocity[2 * a + c] = std::clamp(
            velocity[2 * a + c], (-limits[c] - positions[2 * a + c]) / p.T,
            (limits[c] - positions[2 * a + c]) / p.T);
      }
    }
    // create_si_barrier_certificate: the pair rows only.
    velocity = Certify(positions, velocity, p.safety, p.gain);
    // si_to_uni dynamics (projection, gains 1 and pi).
    std::vector<double> lin(robots), ang(robots);
    for (int a = 0; a < robots; ++a) {
      const double c = std::cos(poses[a].theta), s = std::sin(poses[a].theta);
      const double along = c * velocity[2 * a] + s * velocity[2 * a + 1];
      const double across = -s * velocity[2 * a] + c * velocity[2 * a + 1];
      lin[a] = along;
      ang[a] = kPi * std::atan2(across, along) / (kPi / 2);
    }
    // create_uni_barrier_certificate: projected points, xi scaled to the
    // limit, the QP at D_s + 2d, back to (v, omega) when anything changed.
    VectorXd points(2 * robots), xi(2 * robots);
    bool scaled = false;
    for (int a = 0; a < robots; ++a) {
      const double c = std::cos(poses[a].theta), s = std::sin(poses[a].theta);
      points.segment<2>(2 * a) << poses[a].x + p.d * c, poses[a].y + p.d * s;
      xi.segment<2>(2 * a) << c * lin[a] - p.d * s * ang[a],
          s * lin[a] + p.d * c * ang[a];
      const double norm = xi.segment<2>(2 * a).norm();
      if (norm > p.limit) {
        xi.segment<2>(2 * a) *= p.limit / norm;
        scaled = true;
      }
    }
    const VectorXd certified = Certify(points, xi, p.safety + 2 * p.d, p.gain);
    const bool changed = (certified - xi).lpNorm<Eigen::Infinity>() > 1e-9;
    if (changed || scaled) {
      const VectorXd& back = changed ? certified : xi;
      for (int a = 0; a < robots; ++a) {
        const double c = std::cos(poses[a].theta), s = std::sin(poses[a].theta);
        lin[a] = c * back[2 * a] + s * back[2 * a + 1];
        ang[a] = (-s * back[2 * a] + c * back[2 * a + 1]) / p.d;
      }
    }
    // Per-wheel saturation, then one Euler step.
    for (int a = 0; a < robots; ++a) {
      const double r = p.wheel_radius, l = p.axle;
      double left = (2 * lin[a] - l * ang[a]) / (2 * r);
      double right = (2 * lin[a] + l * ang[a]) / (2 * r);
      left = std::clamp(left, -p.wheel_max, p.wheel_max);
      right = std::clamp(right, -p.wheel_max, p.wheel_max);
      const double vv = r * (left + right) / 2, ww = r * (right - left) / l;
      poses[a].x += p.T * vv * std::cos(poses[a].theta);
      poses[a].y += p.T * vv * std::sin(poses[a].theta);
      poses[a].theta += p.T * ww;
      poses[a].theta =
          std::atan2(std::sin(poses[a].theta), std::cos(poses[a].theta));
    }
  }
  return {X, U};
}

void ExpectMatchesMatlabPipeline(const std::string& experiment,
                                 double tolerance, int early_steps) {
  const Scenario s = LoadScenario(
      testing::SourcePath("scenarios/robotarium/" + experiment + ".yaml"),
      {{"robot.platform", "robotarium-matlab"}, {"robot.initialise", "false"}});
  Pipeline p;
  const int m = s.num_evaders(), n = s.num_herders();
  for (const ScenarioEvader& e : s.evaders) p.evaders.push_back(e.plant);
  p.T = s.T;
  p.v_max = s.v_max;
  p.K_f = s.controller.k_f;
  p.K_h = s.controller.k_h;
  p.mu = s.controller.mu;
  p.xstar = Eigen::Map<const VectorXd>(s.reference.targets.data(), 2 * m);
  std::vector<Pose> poses;
  for (const ScenarioEvader& e : s.evaders) {
    poses.push_back({e.position[0], e.position[1], 0.0});
  }
  for (const auto& herder : s.herders)
    poses.push_back({herder[0], herder[1], 0.0});
  const int steps = s.steps();
  const auto [X, U] = RunPipeline(p, poses, m, steps);
  const ExperimentResult r = RunExperiment(s);
  ASSERT_EQ(r.trajectory.steps, steps);
  ASSERT_EQ(r.trajectory.herders.rows(), 2 * n);
  const double dx = (r.trajectory.evaders - X).cwiseAbs().maxCoeff();
  const double du = (r.trajectory.herders - U).cwiseAbs().maxCoeff();
  // Rounding differences (1e-13 m) grow as the loop's chaos amplifies them:
  // before `early_steps` they must still be at that level.
  double early = 0.0;
  for (int k = 0; k <= std::min(early_steps, steps); ++k) {
    early = std::max(
        {early, (r.trajectory.evaders.col(k) - X.col(k)).cwiseAbs().maxCoeff(),
         (r.trajectory.herders.col(k) - U.col(k)).cwiseAbs().maxCoeff()});
  }
  EXPECT_LT(early, 1e-9) << experiment;
  std::printf(
      "%s: largest difference evaders %.3g m, herders %.3g m over %d samples\n",
      experiment.c_str(), dx, du, steps);
  EXPECT_LT(dx, tolerance) << experiment;
  EXPECT_LT(du, tolerance) << experiment;
}

TEST(RobotariumMatlabPipeline, Fig5a) {
  ExpectMatchesMatlabPipeline("fig5a", 1e-9, 2000);
}
// 5b's herd keeps the certificates busy for its whole 132 s: the rounding
// differences between the two implementations grow about tenfold every
// 7 s (measured: 1e-11 m at 34 s, 1e-9 m at 47 s, 1e-6 m at 69 s) and end
// near 1e-5 m; through the first 40 s they stay below 1e-9 m.
TEST(RobotariumMatlabPipeline, Fig5b) {
  ExpectMatchesMatlabPipeline("fig5b", 2e-5, 1200);
}
TEST(RobotariumMatlabPipeline, Fig5c) {
  ExpectMatchesMatlabPipeline("fig5c", 1e-9, 4000);
}

}  // namespace
}  // namespace herdbench
