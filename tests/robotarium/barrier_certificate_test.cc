#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/support/test_paths.h"
#include <herdbench/control/barrier_certificate.h>
#include <herdbench/control/unicycle_mapping.h>

namespace herdbench {
namespace {

// One case of tests/data/robotarium/barrier_fixture.csv (written by
// tools/robotarium/make_barrier_fixture.py with cvxopt).
struct FixtureCase {
  bool unicycle = false;
  int n = 0;
  double safety_radius = 0, gain = 0, limit = 0, d = 0, margins = 0;
  int active = 0;
  std::vector<double> state, nominal, solution;
  int line = 0;
};

std::vector<FixtureCase> ReadFixture() {
  const std::string path =
      testing::SourcePath("tests/data/robotarium/barrier_fixture.csv");
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::vector<FixtureCase> cases;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ss(line);
    std::string field;
    std::vector<std::string> f;
    while (std::getline(ss, field, ',')) f.push_back(field);
    FixtureCase c;
    c.line = number;
    c.unicycle = f.at(0) == "uni";
    c.n = std::stoi(f.at(1));
    c.safety_radius = std::stod(f.at(2));
    c.gain = std::stod(f.at(3));
    c.limit = std::stod(f.at(4));
    c.d = std::stod(f.at(5));
    c.margins = std::stod(f.at(6));
    c.active = std::stoi(f.at(7));
    const size_t state_size = static_cast<size_t>((c.unicycle ? 3 : 2) * c.n);
    const size_t expected = 8 + state_size + 4 * static_cast<size_t>(c.n);
    if (f.size() != expected) {
      throw std::runtime_error(path + ":" + std::to_string(number) +
                               ": expected " + std::to_string(expected) +
                               " fields, got " + std::to_string(f.size()));
    }
    size_t k = 8;
    for (size_t i = 0; i < state_size; ++i)
      c.state.push_back(std::stod(f[k++]));
    for (int i = 0; i < 2 * c.n; ++i) c.nominal.push_back(std::stod(f[k++]));
    for (int i = 0; i < 2 * c.n; ++i) c.solution.push_back(std::stod(f[k++]));
    cases.push_back(std::move(c));
  }
  return cases;
}

class CertificateBackendTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    auto probe = MakeQpSolver(GetParam());
    ASSERT_NE(probe, nullptr);
    if (!probe->available()) GTEST_SKIP() << GetParam() << " not built in";
  }
};

TEST_P(CertificateBackendTest, MatchesCvxoptFixture) {
  const std::vector<FixtureCase> cases = ReadFixture();
  ASSERT_GE(cases.size(), 1000u);
  int with_active = 0, unicycle = 0;
  double max_diff_si = 0.0, max_diff_uni = 0.0;
  for (const FixtureCase& c : cases) {
    with_active += c.active > 0;
    std::vector<double> got;
    if (!c.unicycle) {
      SingleIntegratorBarrierCertificate cert(
          {c.safety_radius, c.gain, c.limit}, MakeQpSolver(GetParam()));
      const Eigen::VectorXd x =
          Eigen::Map<const Eigen::VectorXd>(c.state.data(), 2 * c.n);
      Eigen::VectorXd v =
          Eigen::Map<const Eigen::VectorXd>(c.nominal.data(), 2 * c.n);
      const BarrierOutcome out = cert.Apply(x, v);
      ASSERT_EQ(out.status, QpStatus::kOptimal) << "fixture line " << c.line;
      got.assign(v.data(), v.data() + v.size());
      if (c.active > 0) {
        EXPECT_TRUE(out.changed) << "fixture line " << c.line;
      }
    } else {
      ++unicycle;
      UnicycleBarrierCertificate cert(
          {c.safety_radius, c.gain, c.d, c.limit, c.margins},
          MakeQpSolver(GetParam()));
      std::vector<UnicyclePose> poses;
      std::vector<UnicycleCommand> commands;
      for (int i = 0; i < c.n; ++i) {
        poses.push_back(
            {c.state[3 * i], c.state[3 * i + 1], c.state[3 * i + 2]});
        commands.push_back({c.nominal[2 * i], c.nominal[2 * i + 1]});
      }
      const BarrierOutcome out = cert.Apply(poses, &commands);
      ASSERT_EQ(out.status, QpStatus::kOptimal) << "fixture line " << c.line;
      for (const UnicycleCommand& cmd : commands) {
        got.push_back(cmd.v);
        got.push_back(cmd.omega);
      }
    }
    double diff = 0.0;
    for (size_t i = 0; i < got.size(); ++i) {
      diff = std::max(diff, std::abs(got[i] - c.solution[i]));
    }
    EXPECT_LE(diff, 1e-6) << "fixture line " << c.line << " ("
                          << (c.unicycle ? "uni" : "si") << ", N = " << c.n
                          << ")";
    (c.unicycle ? max_diff_uni : max_diff_si) =
        std::max(c.unicycle ? max_diff_uni : max_diff_si, diff);
  }
  EXPECT_GE(with_active, 500);
  EXPECT_GE(unicycle, 300);
  std::cout << GetParam() << ": " << cases.size() << " cases (" << with_active
            << " with active constraints); max |difference| to cvxopt: "
               "single-integrator "
            << max_diff_si << ", unicycle " << max_diff_uni << "\n";
  ::testing::Test::RecordProperty("max_diff_si", std::to_string(max_diff_si));
  ::testing::Test::RecordProperty("max_diff_uni", std::to_string(max_diff_uni));
}

// Random configurations with many robots close together and nominal
// velocities aimed at each other.
Eigen::VectorXd ClusteredPositions(std::mt19937* rng, int n, double spread) {
  std::uniform_real_distribution<double> u(-spread, spread);
  Eigen::VectorXd x(2 * n);
  while (true) {
    for (int i = 0; i < 2 * n; ++i) x(i) = u(*rng);
    double min_d = 1e9;
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j)
        min_d =
            std::min(min_d, (x.segment<2>(2 * i) - x.segment<2>(2 * j)).norm());
    if (min_d > 0.02) return x;
  }
}

TEST_P(CertificateBackendTest, NeverReturnsAViolatingCommand) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  SingleIntegratorBarrierCertificate si(
      SingleIntegratorBarrierOptions::PythonV1WithAuthorsValues(),
      MakeQpSolver(GetParam()));
  UnicycleBarrierCertificate uni(UnicycleBarrierOptions::RobotariumMatlab(),
                                 MakeQpSolver(GetParam()));
  int changed = 0;
  for (int k = 0; k < 300; ++k) {
    const int n = 2 + k % 15;
    // dlib's first-order dual method needs up to ~1e6 iterations on the
    // degenerate duals of large clusters (docs/robotarium.md): N <= 8 only.
    if (GetParam() == "dlib" && n > 8) continue;
    const Eigen::VectorXd x = ClusteredPositions(&rng, n, 0.15 * std::sqrt(n));
    Eigen::VectorXd v(2 * n);
    for (int i = 0; i < n; ++i)
      v.segment<2>(2 * i) = -0.2 * x.segment<2>(2 * i) / 0.3;
    const BarrierOutcome out = si.Apply(x, v);
    ASSERT_EQ(out.status, QpStatus::kOptimal);
    changed += out.changed;
    const DenseQp& qp = si.last_qp();
    const Eigen::VectorXd residual = qp.A * v - qp.b;
    EXPECT_LE(residual.maxCoeff(), 1e-8 * (1.0 + qp.b.cwiseAbs().maxCoeff()))
        << "case " << k;

    std::vector<UnicyclePose> poses;
    std::vector<UnicycleCommand> cmds;
    for (int i = 0; i < n; ++i) {
      poses.push_back({x(2 * i), x(2 * i + 1), 3.14159 * u(rng)});
      cmds.push_back({0.2 * u(rng), 3.0 * u(rng)});
    }
    const BarrierOutcome uo = uni.Apply(poses, &cmds);
    ASSERT_EQ(uo.status, QpStatus::kOptimal);
    // The certified commands, mapped to the projected points, satisfy every
    // pair constraint at D = D_s + 2d.
    const double d = 0.05, D = 0.14 + 2 * d;
    for (int i = 0; i < n; ++i) {
      for (int j = i + 1; j < n; ++j) {
        const Eigen::Vector2d e =
            NearIdentityPoint(poses[i], d) - NearIdentityPoint(poses[j], d);
        const Eigen::Vector2d vi =
            NearIdentityToSingleIntegrator(cmds[i], poses[i].theta, d);
        const Eigen::Vector2d vj =
            NearIdentityToSingleIntegrator(cmds[j], poses[j].theta, d);
        const double h = e.squaredNorm() - D * D;
        EXPECT_LE(-2.0 * e.dot(vi - vj),
                  30.0 * h * h * h + 1e-8 * (1.0 + std::abs(30 * h * h * h)))
            << "case " << k << " pair " << i << "," << j;
      }
    }
  }
  EXPECT_GT(changed, GetParam() == "dlib" ? 50 : 100);
}

INSTANTIATE_TEST_SUITE_P(Backends, CertificateBackendTest,
                         ::testing::ValuesIn(RegisteredQpSolverNames()),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

TEST(SingleIntegratorBarrierTest, FarApartIsUnchangedHeadOnIsChanged) {
  SingleIntegratorBarrierCertificate cert(
      SingleIntegratorBarrierOptions::PythonV1WithAuthorsValues(),
      MakeQpSolver("active-set"));
  Eigen::VectorXd x(4), v(4);
  x << -1.0, 0.0, 1.0, 0.0;
  v << 0.1, 0.05, -0.1, 0.0;
  const Eigen::VectorXd nominal = v;
  BarrierOutcome out = cert.Apply(x, v);
  EXPECT_FALSE(out.changed);
  EXPECT_FALSE(out.scaled);
  EXPECT_EQ(v, nominal);
  // Head on, 0.2 m apart (h = 0.04 - 0.0196 = 0.0204; gamma h^3 = 2.5e-4):
  // closing speed is limited, the symmetric solution splits it.
  x << -0.1, 0.0, 0.1, 0.0;
  v << 0.2, 0.0, -0.2, 0.0;
  out = cert.Apply(x, v);
  EXPECT_TRUE(out.changed);
  EXPECT_EQ(out.active_constraints, 1);
  const double h = 0.04 - 0.14 * 0.14;
  // -2 (x1 - x2) (v1 - v2) = 0.4 (v1x - v2x) <= 30 h^3, symmetric: v1x = -v2x.
  EXPECT_NEAR(v(0), 30.0 * h * h * h / 0.8, 1e-12);
  EXPECT_NEAR(v(2), -30.0 * h * h * h / 0.8, 1e-12);
  EXPECT_NEAR(v(1), 0.0, 1e-15);
}

TEST(SingleIntegratorBarrierTest, ScalesNominalAndHandlesSmallN) {
  // The Python simulator v1's defaults, which scale before the QP.
  SingleIntegratorBarrierCertificate cert(
      {0.17, 100.0, 0.2, BarrierSpeedLimit::kScale},
      MakeQpSolver("active-set"));
  Eigen::VectorXd x(2), v(2);
  x << 0.0, 0.0;
  v << 1.0, 0.0;
  BarrierOutcome out = cert.Apply(x, v);  // N = 1: unchanged, not even scaled
  EXPECT_FALSE(out.changed);
  EXPECT_EQ(v(0), 1.0);
  Eigen::VectorXd x2(4), v2(4);
  x2 << -1.0, 0.0, 1.0, 0.5;
  v2 << 0.3, 0.4, 0.0, 0.1;
  out = cert.Apply(x2, v2);
  EXPECT_TRUE(out.scaled);
  EXPECT_FALSE(out.changed);
  EXPECT_NEAR(v2.segment<2>(0).norm(), 0.2, 1e-15);
  EXPECT_THROW(cert.Apply(x2, v), std::invalid_argument);
}

TEST(SingleIntegratorBarrierTest, CoincidentRobotsStopEveryone) {
  SingleIntegratorBarrierCertificate cert(
      SingleIntegratorBarrierOptions::PythonV1WithAuthorsValues(),
      MakeQpSolver("active-set"));
  Eigen::VectorXd x(6), v(6);
  x << 0.0, 0.0, 0.0, 0.0, 1.0, 0.0;
  v << 0.1, 0.0, 0.0, 0.1, 0.1, 0.1;
  const BarrierOutcome out = cert.Apply(x, v);
  EXPECT_EQ(out.status, QpStatus::kInfeasible);
  EXPECT_TRUE(out.changed);
  EXPECT_EQ(v.norm(), 0.0);
}

// The Python simulator 2.x keeps the speed limit inside the QP: eight rows
// per robot after the pair rows, the +x facet at the limit, the others at
// the limit times cos(pi/8), as it ships. Far apart robots keep their
// commands inside the octagon and are clipped to its facets outside it.
TEST(SingleIntegratorBarrierTest,
     OctagonSpeedLimitAsThePythonSimulatorShipsIt) {
  SingleIntegratorBarrierCertificate cert(
      SingleIntegratorBarrierOptions::RobotariumPython(),
      MakeQpSolver("active-set"));
  Eigen::VectorXd x(6), v(6);
  x << -1.2, 0.0, 0.0, 0.6, 1.2, -0.4;
  v << 0.3, 0.0, -0.3, 0.0, 0.05, 0.1;
  const BarrierOutcome out = cert.Apply(x, v);
  ASSERT_EQ(out.status, QpStatus::kOptimal);
  EXPECT_FALSE(out.scaled);
  EXPECT_TRUE(out.changed);
  const DenseQp& qp = cert.last_qp();
  ASSERT_EQ(qp.num_constraints(), 3 + 8 * 3);
  const double c = std::cos(3.14159265358979323846 / 8);
  for (int i = 0; i < 3; ++i) {
    const int row = 3 + 8 * i;
    EXPECT_EQ(qp.A(row, 2 * i), 1.0);
    EXPECT_EQ(qp.A(row, 2 * i + 1), 0.0);
    EXPECT_EQ(qp.b(row), 0.2);
    EXPECT_EQ(qp.A(row + 4, 2 * i), -1.0);      // -x
    EXPECT_EQ(qp.A(row + 6, 2 * i + 1), -1.0);  // -y
    for (int f = 1; f < 8; ++f) EXPECT_EQ(qp.b(row + f), 0.2 * c) << f;
    EXPECT_EQ(qp.A.row(row).head(2 * i).norm(), 0.0);
  }
  EXPECT_NEAR(v(0), 0.2, 1e-12);       // +x facet: the limit itself
  EXPECT_NEAR(v(2), -0.2 * c, 1e-12);  // -x facet: 0.185 m/s
  EXPECT_NEAR(v(1), 0.0, 1e-12);
  EXPECT_NEAR(v(4), 0.05, 1e-12);  // inside: unchanged
  EXPECT_NEAR(v(5), 0.1, 1e-12);
}

TEST(BarrierOptionsTest, UnicycleNeedsASpeedLimit) {
  UnicycleBarrierOptions u = UnicycleBarrierOptions::RobotariumPython();
  u.speed_limit = BarrierSpeedLimit::kNone;
  EXPECT_THROW(UnicycleBarrierCertificate(u, MakeQpSolver("active-set")),
               std::invalid_argument);
}

TEST(BarrierOptionsTest, Validation) {
  EXPECT_THROW(SingleIntegratorBarrierCertificate({-0.1, 30, 0.2},
                                                  MakeQpSolver("active-set")),
               std::invalid_argument);
  EXPECT_THROW(SingleIntegratorBarrierCertificate({0.14, 0.0, 0.2},
                                                  MakeQpSolver("active-set")),
               std::invalid_argument);
  EXPECT_THROW(SingleIntegratorBarrierCertificate({0.14, 30, 0.2}, nullptr),
               std::invalid_argument);
  EXPECT_NO_THROW(SingleIntegratorBarrierCertificate(
      {0.14, 30, std::numeric_limits<double>::infinity()},
      MakeQpSolver("active-set")));
  UnicycleBarrierOptions u = UnicycleBarrierOptions::RobotariumMatlab();
  u.projection_distance = 0.0;
  EXPECT_THROW(UnicycleBarrierCertificate(u, MakeQpSolver("active-set")),
               std::invalid_argument);
  u = UnicycleBarrierOptions::RobotariumMatlab();
  u.projection_margins = -1.0;
  EXPECT_THROW(UnicycleBarrierCertificate(u, MakeQpSolver("active-set")),
               std::invalid_argument);
}

TEST(UnicycleBarrierTest, UnchangedCommandsAreBitExact) {
  UnicycleBarrierCertificate cert(UnicycleBarrierOptions::RobotariumMatlab(),
                                  MakeQpSolver("active-set"));
  std::vector<UnicyclePose> poses = {{-1.0, 0.0, 0.3}, {1.0, 0.5, -2.0}};
  std::vector<UnicycleCommand> cmds = {{0.1, 0.7}, {-0.05, 1.1}};
  const std::vector<UnicycleCommand> nominal = cmds;
  const BarrierOutcome out = cert.Apply(poses, &cmds);
  EXPECT_FALSE(out.changed);
  EXPECT_FALSE(out.scaled);
  EXPECT_EQ(cmds[0].v, nominal[0].v);
  EXPECT_EQ(cmds[1].omega, nominal[1].omega);
  std::vector<UnicycleCommand> wrong(1);
  EXPECT_THROW(cert.Apply(poses, &wrong), std::invalid_argument);
}

}  // namespace
}  // namespace herdbench
