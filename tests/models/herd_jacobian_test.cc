// Property tests of the herd's Jacobians: analytic, central differences and
// autodiff agree (relative 1e-6) at random, near-root and close-range
// configurations and on both sides of the exponential model's scared switch;
// the analytic Jacobians, the herding problem's J_u, J_x and dh/dt, and the
// sinusoid and waypoint references' time derivatives pass first-order Taylor
// checks, and the checks reject deliberately wrong derivatives.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <herdbench/models/herd.h>
#include <herdbench/models/herd_evaluator.h>
#include <herdbench/models/herding_problem.h>
#include <herdbench/models/sinusoid_reference.h>
#include <herdbench/models/static_reference.h>
#include <herdbench/models/waypoint_reference.h>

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

// ---------------------------------------------------------------------------
// First-order Taylor checks of the herding problem and the references.

/// A vector function of a scalar step s, evaluated around s = 0.
using Path = std::function<Eigen::VectorXd(double)>;

/// The first-order Taylor remainder R(s) = |g(s) - g(0) - s g'(0)| of a
/// correct derivative falls like s^2: by 4 each time s halves (by 8 where
/// g'' vanishes). A wrong derivative leaves a term linear in s, which falls
/// by only 2. Over three halvings from s0 the remainder must therefore fall
/// by at least 32 (64 expected). When R(s0) or R(s0/8) is already at
/// rounding level (g linear, e.g. piecewise-constant references, or locally
/// linear to within rounding) there is nothing left to shrink and the
/// derivative is accepted. s0 is best a power of two, so that t + s is
/// exact.
::testing::AssertionResult TaylorRemainderIsQuadratic(const Path& g,
                                                      const Eigen::VectorXd& dg,
                                                      double s0) {
  const Eigen::VectorXd g0 = g(0.0);
  auto remainder = [&](double s) { return (g(s) - g0 - s * dg).norm(); };
  const double r0 = remainder(s0);
  const double r3 = remainder(s0 / 8.0);
  const double scale =
      std::max({1.0, g0.cwiseAbs().maxCoeff(), s0 * dg.cwiseAbs().maxCoeff()});
  const double rounding =
      64.0 * std::numeric_limits<double>::epsilon() * scale *
      std::sqrt(static_cast<double>(g0.size()));
  if (!std::isfinite(r0) || !std::isfinite(r3)) {
    return ::testing::AssertionFailure() << "non-finite remainder";
  }
  if (r0 <= rounding || r3 <= rounding) return ::testing::AssertionSuccess();
  if (r3 * 32.0 <= r0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "remainder " << r0 << " at s = " << s0 << " but " << r3
         << " at s/8: falls by " << r0 / r3 << ", expected >= 32 (64)";
}

/// A random herd of m evaders: all inverse, all exponential, or mixed.
enum class HerdMix { kInverse, kExponential, kMixed };

Herd RandomHerd(int m, HerdMix mix, std::mt19937& rng) {
  std::uniform_real_distribution<double> gain(0.5, 1.5), calm(0.2, 0.8);
  std::vector<EvaderParameters> evaders;
  for (int j = 0; j < m; ++j) {
    EvaderParameters p;
    const bool inverse = mix == HerdMix::kInverse ||
                         (mix == HerdMix::kMixed && j % 2 == 0);
    p.kind = inverse ? EvaderModelKind::kInverse
                     : EvaderModelKind::kExponential;
    p.gamma = gain(rng);
    p.alpha = 0.6 * gain(rng);
    p.beta = calm(rng);
    p.sigma = 1.0 + gain(rng);
    p.scare_radius = gain(rng);
    evaders.push_back(p);
  }
  return Herd(evaders);
}

/// The exponential evaders' scared flags at (x, u), as a string of 0/1.
std::string ScaredPattern(const Herd& herd, const Eigen::VectorXd& x,
                          const Eigen::VectorXd& u) {
  const int m = herd.num_evaders();
  std::unique_ptr<bool[]> flags(new bool[m]);
  herd.ScaredFlags(x.data(), u.data(), static_cast<int>(u.size()) / kDim,
                   flags.get());
  std::string pattern;
  for (int j = 0; j < m; ++j) pattern += flags[j] ? '1' : '0';
  return pattern;
}

Eigen::VectorXd RandomDirection(int size, std::mt19937& rng) {
  std::normal_distribution<double> normal;
  Eigen::VectorXd d(size);
  for (int k = 0; k < size; ++k) d[k] = normal(rng);
  return d;
}

/// Random sinusoid tracks around the paper's Fig. 4 values (faster and
/// larger, so the second derivatives are not tiny).
std::shared_ptr<SinusoidReference> RandomSinusoid(int m, std::mt19937& rng) {
  std::uniform_real_distribution<double> start(-3.0, 3.0), speed(-0.2, 0.2),
      frequency(0.05, 1.0), amplitude(0.1, 1.0), phase(0.0, 6.283);
  std::vector<SinusoidReference::Track> tracks(m);
  for (SinusoidReference::Track& tr : tracks) {
    tr.start[0] = start(rng);
    tr.start[1] = start(rng);
    tr.speed = speed(rng);
    tr.frequency = frequency(rng);
    tr.amplitude = amplitude(rng);
    tr.phase = phase(rng);
  }
  return std::make_shared<SinusoidReference>(tracks);
}

/// Three waypoints at 0, 10 and 25 s with random targets.
std::shared_ptr<WaypointReference> RandomWaypoints(int m, std::mt19937& rng) {
  std::uniform_real_distribution<double> pos(-3.0, 3.0);
  std::vector<WaypointReference::Waypoint> waypoints;
  for (double time : {0.0, 10.0, 25.0}) {
    WaypointReference::Waypoint w;
    w.time = time;
    for (int k = 0; k < kDim * m; ++k) w.targets.push_back(pos(rng));
    waypoints.push_back(w);
  }
  return std::make_shared<WaypointReference>(waypoints);
}

/// x*(t), dx*/dt or d2x*/dt2 of a reference as a vector.
enum class RefOutput { kPosition, kVelocity, kAcceleration };

Eigen::VectorXd EvaluateReference(const Reference& ref, double t,
                                  RefOutput which) {
  Eigen::VectorXd p(kDim * ref.num_evaders()), v(p.size()), a(p.size());
  ref.Evaluate(t, p.data(), v.data(), a.data());
  return which == RefOutput::kPosition   ? p
         : which == RefOutput::kVelocity ? v
                                         : a;
}

/// h(x, u, t) of a problem as a function, with J_u, J_x at the point.
struct ProblemPoint {
  Eigen::VectorXd h;
  Eigen::MatrixXd J_u, J_x;
};

ProblemPoint EvaluateProblem(HerdingProblem& problem, const Eigen::VectorXd& x,
                             const Eigen::VectorXd& u, double t) {
  problem.SetSample(x, t);
  ProblemPoint p{
      Eigen::VectorXd(problem.state_size()),
      Eigen::MatrixXd(problem.state_size(), problem.action_size()),
      Eigen::MatrixXd(problem.state_size(), problem.state_size())};
  EXPECT_TRUE(problem.Evaluate(u.data(), p.h.data(), p.J_u.data(),
                               p.J_x.data()));
  return p;
}

constexpr double kTaylorStep = 1.0 / 1024.0;  // s0, a power of two

/// A herding problem with a random herd of `mix`, m evaders, n herders, a
/// reference and K_f = 0.25, and a point (x, u) with herders >= 0.5 m away
/// from every evader.
struct TaylorCase {
  std::unique_ptr<HerdingProblem> problem;
  Config c;
};

TaylorCase MakeTaylorCase(int m, int n, HerdMix mix,
                          std::shared_ptr<const Reference> reference,
                          JacobianMethod method, std::mt19937& rng) {
  TaylorCase tc;
  tc.problem = std::make_unique<HerdingProblem>(
      RandomHerd(m, mix, rng), n, std::move(reference), 0.25, method);
  tc.c = RandomConfig(m, n, 0.5, rng);
  return tc;
}

const HerdMix kMixes[] = {HerdMix::kInverse, HerdMix::kExponential,
                          HerdMix::kMixed};
const int kSizes[] = {1, 2, 3, 5, 8};

TEST(HerdingProblemTaylor, JxAndJuPassATaylorCheck) {
  // J_x = df/dx + K_f I and J_u = df/du of h, every Jacobian method, random
  // herds of each mix and several sizes, square and wide.
  std::vector<JacobianMethod> methods = {JacobianMethod::kAnalytic};
  for (JacobianMethod method : OtherMethods()) methods.push_back(method);
  std::mt19937 rng(1301);
  int checked = 0, skipped = 0;
  for (JacobianMethod method : methods) {
    for (HerdMix mix : kMixes) {
      for (int m : kSizes) {
        for (int n : {m, m + 2}) {
          SCOPED_TRACE(std::string(ToString(method)) + " mix " +
                       std::to_string(static_cast<int>(mix)) + " m " +
                       std::to_string(m) + " n " + std::to_string(n));
          auto ref = RandomSinusoid(m, rng);
          TaylorCase tc = MakeTaylorCase(m, n, mix, ref, method, rng);
          const double t = 3.0;
          const ProblemPoint base = EvaluateProblem(*tc.problem, tc.c.x,
                                                    tc.c.u, t);
          const Eigen::VectorXd dx = RandomDirection(kDim * m, rng);
          const Eigen::VectorXd du = RandomDirection(kDim * n, rng);
          // The switch is held fixed by the Jacobians; a step that crosses
          // it is not a Taylor question.
          const Herd& herd = tc.problem->herd();
          const std::string pattern = ScaredPattern(herd, tc.c.x, tc.c.u);
          if (ScaredPattern(herd, tc.c.x + kTaylorStep * dx, tc.c.u) !=
                  pattern ||
              ScaredPattern(herd, tc.c.x, tc.c.u + kTaylorStep * du) !=
                  pattern) {
            ++skipped;
            continue;
          }
          const Path along_x = [&](double s) {
            return EvaluateProblem(*tc.problem, tc.c.x + s * dx, tc.c.u, t).h;
          };
          const Path along_u = [&](double s) {
            return EvaluateProblem(*tc.problem, tc.c.x, tc.c.u + s * du, t).h;
          };
          EXPECT_TRUE(TaylorRemainderIsQuadratic(along_x, base.J_x * dx,
                                                 kTaylorStep));
          EXPECT_TRUE(TaylorRemainderIsQuadratic(along_u, base.J_u * du,
                                                 kTaylorStep));
          ++checked;
        }
      }
    }
  }
  EXPECT_GT(checked, 9 * skipped) << "too many steps crossed the switch";
}

TEST(HerdingProblemTaylor, ResidualTimeDerivativePassesATaylorCheck) {
  // dh/dt at fixed (x, u) = -d2x*/dt2 - K_f dx*/dt, for sinusoid references
  // (non-zero) and waypoints between their switch times (zero).
  std::mt19937 rng(1302);
  std::uniform_real_distribution<double> time(0.0, 100.0);
  for (HerdMix mix : kMixes) {
    for (int m : kSizes) {
      SCOPED_TRACE("mix " + std::to_string(static_cast<int>(mix)) + " m " +
                   std::to_string(m));
      const std::shared_ptr<const Reference> refs[] = {
          RandomSinusoid(m, rng), RandomWaypoints(m, rng)};
      for (const auto& ref : refs) {
        SCOPED_TRACE(std::string(ref->type()));
        TaylorCase tc = MakeTaylorCase(m, m + 1, mix, ref,
                                       JacobianMethod::kAnalytic, rng);
        const double t0 =
            ref->type() == "waypoints" ? 17.0 : time(rng);  // between switches
        EvaluateProblem(*tc.problem, tc.c.x, tc.c.u, t0);
        const Eigen::VectorXd dh_dt = tc.problem->residual_time_derivative();
        if (ref->type() == "waypoints") {
          EXPECT_EQ(dh_dt.norm(), 0.0);
        }
        const Path along_t = [&](double s) {
          return EvaluateProblem(*tc.problem, tc.c.x, tc.c.u, t0 + s).h;
        };
        EXPECT_TRUE(TaylorRemainderIsQuadratic(along_t, dh_dt, kTaylorStep));
      }
    }
  }
}

TEST(ReferenceTaylor, SinusoidDerivativesPassATaylorCheck) {
  // d/dt x* = dx*/dt and d/dt dx*/dt = d2x*/dt2 at random times.
  std::mt19937 rng(1303);
  std::uniform_real_distribution<double> time(0.0, 100.0);
  for (int m : kSizes) {
    for (int trial = 0; trial < 5; ++trial) {
      const auto ref = RandomSinusoid(m, rng);
      const double t0 = time(rng);
      SCOPED_TRACE("m " + std::to_string(m) + " t " + std::to_string(t0));
      const Path position = [&](double s) {
        return EvaluateReference(*ref, t0 + s, RefOutput::kPosition);
      };
      const Path velocity = [&](double s) {
        return EvaluateReference(*ref, t0 + s, RefOutput::kVelocity);
      };
      EXPECT_TRUE(TaylorRemainderIsQuadratic(
          position, velocity(0.0), kTaylorStep));
      EXPECT_TRUE(TaylorRemainderIsQuadratic(
          velocity, EvaluateReference(*ref, t0, RefOutput::kAcceleration),
          kTaylorStep));
    }
    // x*(0) is the start of every track.
    const auto ref = RandomSinusoid(m, rng);
    const Eigen::VectorXd p0 = EvaluateReference(*ref, 0.0,
                                                 RefOutput::kPosition);
    for (int j = 0; j < m; ++j) {
      EXPECT_DOUBLE_EQ(p0[kDim * j], ref->tracks()[j].start[0]);
      EXPECT_NEAR(p0[kDim * j + 1], ref->tracks()[j].start[1], 1e-15);
    }
  }
}

TEST(ReferenceTaylor, WaypointDerivativesPassATaylorCheck) {
  // Between switch times the targets are constant: zero derivatives.
  std::mt19937 rng(1304);
  for (int m : kSizes) {
    const auto ref = RandomWaypoints(m, rng);
    for (double t0 : {-5.0, 0.0, 4.0, 10.0, 12.5, 24.0, 25.0, 300.0}) {
      SCOPED_TRACE("m " + std::to_string(m) + " t " + std::to_string(t0));
      const Eigen::VectorXd v = EvaluateReference(*ref, t0,
                                                  RefOutput::kVelocity);
      const Eigen::VectorXd a = EvaluateReference(*ref, t0,
                                                  RefOutput::kAcceleration);
      EXPECT_EQ(v.norm(), 0.0);
      EXPECT_EQ(a.norm(), 0.0);
      const Path position = [&](double s) {
        return EvaluateReference(*ref, t0 + s, RefOutput::kPosition);
      };
      EXPECT_TRUE(TaylorRemainderIsQuadratic(position, v, kTaylorStep));
    }
  }
}

TEST(TaylorCheck, RejectsDeliberatelyWrongDerivatives) {
  std::mt19937 rng(1305);
  for (int m : {1, 3, 5}) {
    SCOPED_TRACE("m " + std::to_string(m));
    const auto sinusoid = RandomSinusoid(m, rng);
    TaylorCase tc = MakeTaylorCase(m, m + 1, HerdMix::kMixed, sinusoid,
                                   JacobianMethod::kAnalytic, rng);
    const double t = 7.0;
    const ProblemPoint base = EvaluateProblem(*tc.problem, tc.c.x, tc.c.u, t);
    const Eigen::VectorXd dx = RandomDirection(kDim * m, rng);
    const Eigen::VectorXd du = RandomDirection(kDim * (m + 1), rng);
    const Path along_x = [&](double s) {
      return EvaluateProblem(*tc.problem, tc.c.x + s * dx, tc.c.u, t).h;
    };
    const Path along_u = [&](double s) {
      return EvaluateProblem(*tc.problem, tc.c.x, tc.c.u + s * du, t).h;
    };
    const Path along_t = [&](double s) {
      return EvaluateProblem(*tc.problem, tc.c.x, tc.c.u, t + s).h;
    };
    EvaluateProblem(*tc.problem, tc.c.x, tc.c.u, t);
    const Eigen::VectorXd dh_dt = tc.problem->residual_time_derivative();
    // J_x without its K_f I term (df/dx alone).
    EXPECT_FALSE(TaylorRemainderIsQuadratic(
        along_x, (base.J_x - 0.25 * Eigen::MatrixXd::Identity(kDim * m,
                                                               kDim * m)) *
                     dx,
        kTaylorStep));
    // J_u with the first herder's columns of the wrong sign.
    Eigen::MatrixXd wrong_J_u = base.J_u;
    wrong_J_u.leftCols(kDim) *= -1.0;
    EXPECT_FALSE(
        TaylorRemainderIsQuadratic(along_u, wrong_J_u * du, kTaylorStep));
    // dh/dt with the feed-forward's sign flipped, or 1 % off.
    EXPECT_FALSE(TaylorRemainderIsQuadratic(along_t, -dh_dt, kTaylorStep));
    EXPECT_FALSE(
        TaylorRemainderIsQuadratic(along_t, 1.01 * dh_dt, kTaylorStep));
    // The sinusoid's velocity 1 % off, and its acceleration with the wrong
    // sign.
    const Path position = [&](double s) {
      return EvaluateReference(*sinusoid, t + s, RefOutput::kPosition);
    };
    const Path velocity = [&](double s) {
      return EvaluateReference(*sinusoid, t + s, RefOutput::kVelocity);
    };
    EXPECT_FALSE(TaylorRemainderIsQuadratic(position, 1.01 * velocity(0.0),
                                            kTaylorStep));
    EXPECT_FALSE(TaylorRemainderIsQuadratic(
        velocity, -EvaluateReference(*sinusoid, t, RefOutput::kAcceleration),
        kTaylorStep));
    // A waypoint reference claimed to move.
    const auto waypoints = RandomWaypoints(m, rng);
    const Path targets = [&](double s) {
      return EvaluateReference(*waypoints, 12.0 + s, RefOutput::kPosition);
    };
    EXPECT_FALSE(TaylorRemainderIsQuadratic(
        targets, Eigen::VectorXd::Constant(kDim * m, 1e-3), kTaylorStep));
  }
}

}  // namespace
}  // namespace herdbench
