// The robot.platform presets against the simulators themselves:
// tests/data/robotarium/platform_fixture.csv holds what the Robotarium
// Python simulator's own certificate and mapping functions return (solved
// exactly) and the MATLAB simulator's QPs solved by cvxopt, on seeded
// configurations (tools/robotarium/make_platform_fixture.py). Each preset,
// through the options the robot loop builds its certificates from, must
// give the same commands to 1e-6.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/test_paths.h"
#include <herdbench/control/barrier_certificate.h>
#include <herdbench/control/unicycle_mapping.h>
#include <herdbench/sim/scenario/robot_platform.h>
#include <herdbench/solvers/qp/dense_qp.h>

namespace herdbench {
namespace {

struct FixtureCase {
  std::string kind;
  int n = 0;
  std::vector<double> positions, headings, nominal, expected;
  int line = 0;
};

std::vector<FixtureCase> ReadFixture() {
  std::ifstream in(
      testing::SourcePath("tests/data/robotarium/platform_fixture.csv"));
  std::vector<FixtureCase> cases;
  std::string text;
  for (int line = 1; std::getline(in, text); ++line) {
    if (text.empty() || text[0] == '#') continue;
    std::stringstream row(text);
    std::string cell;
    FixtureCase c;
    c.line = line;
    std::getline(row, c.kind, ',');
    std::getline(row, cell, ',');
    c.n = std::stoi(cell);
    std::vector<double> values;
    while (std::getline(row, cell, ',')) values.push_back(std::stod(cell));
    EXPECT_EQ(values.size(), static_cast<std::size_t>(7 * c.n)) << line;
    if (values.size() != static_cast<std::size_t>(7 * c.n)) continue;
    auto take = [&values](std::size_t from, std::size_t count) {
      return std::vector<double>(values.begin() + from,
                                 values.begin() + from + count);
    };
    c.positions = take(0, 2 * c.n);
    c.headings = take(2 * c.n, c.n);
    c.nominal = take(3 * c.n, 2 * c.n);
    c.expected = take(5 * c.n, 2 * c.n);
    cases.push_back(c);
  }
  return cases;
}

ScenarioBarrier BarrierOf(RobotPlatform platform) {
  ScenarioRobot robot;
  ScenarioBarrier barrier;
  ApplyRobotPlatform(platform, robot, barrier);
  return barrier;
}

std::vector<UnicyclePose> Poses(const FixtureCase& c) {
  std::vector<UnicyclePose> poses;
  for (int i = 0; i < c.n; ++i) {
    poses.push_back(
        {c.positions[2 * i], c.positions[2 * i + 1], c.headings[i]});
  }
  return poses;
}

/// The output the preset gives for case `c`, stacked like the fixture's.
Eigen::VectorXd PresetOutput(const FixtureCase& c) {
  const bool python = c.kind.rfind("python-", 0) == 0;
  const ScenarioBarrier barrier =
      BarrierOf(python ? RobotPlatform::kRobotariumPython
                       : RobotPlatform::kRobotariumMatlab);
  const std::string what = c.kind.substr(c.kind.find('-') + 1);
  Eigen::VectorXd out(2 * c.n);
  if (what == "si") {
    SingleIntegratorBarrierCertificate cert(SingleIntegratorOptionsOf(barrier),
                                            MakeQpSolver("active-set"));
    const Eigen::Map<const Eigen::VectorXd> x(c.positions.data(), 2 * c.n);
    out = Eigen::Map<const Eigen::VectorXd>(c.nominal.data(), 2 * c.n);
    EXPECT_EQ(cert.Apply(x, out).status, QpStatus::kOptimal) << c.line;
    return out;
  }
  const std::vector<UnicyclePose> poses = Poses(c);
  std::vector<UnicycleCommand> commands(c.n);
  for (int i = 0; i < c.n; ++i) {
    const Eigen::Vector2d xi(c.nominal[2 * i], c.nominal[2 * i + 1]);
    if (what == "uni") {
      commands[i] = {c.nominal[2 * i], c.nominal[2 * i + 1]};
    } else if (what == "projection") {
      commands[i] = ProjectionDynamics(xi, poses[i], {});
    } else {
      commands[i] = NearIdentityToUnicycle(xi, poses[i].theta,
                                           barrier.projection_distance);
    }
  }
  if (what == "uni") {
    UnicycleBarrierCertificate cert(UnicycleOptionsOf(barrier),
                                    MakeQpSolver("active-set"));
    EXPECT_EQ(cert.Apply(poses, &commands).status, QpStatus::kOptimal)
        << c.line;
  }
  for (int i = 0; i < c.n; ++i) {
    out[2 * i] = commands[i].v;
    out[2 * i + 1] = commands[i].omega;
  }
  return out;
}

TEST(RobotPlatformFixture, EveryPresetReturnsWhatItsSimulatorReturns) {
  const std::vector<FixtureCase> cases = ReadFixture();
  std::map<std::string, int> count;
  std::map<std::string, double> worst;
  std::map<std::string, int> moved;  // cases whose output differs from input
  for (const FixtureCase& c : cases) {
    const Eigen::VectorXd got = PresetOutput(c);
    const Eigen::Map<const Eigen::VectorXd> want(c.expected.data(), 2 * c.n);
    const double error = (got - want).lpNorm<Eigen::Infinity>();
    EXPECT_LE(error, 1e-6) << c.kind << " at line " << c.line;
    ++count[c.kind];
    worst[c.kind] = std::max(worst[c.kind], error);
    const Eigen::Map<const Eigen::VectorXd> nominal(c.nominal.data(), 2 * c.n);
    moved[c.kind] += (want - nominal).lpNorm<Eigen::Infinity>() > 1e-6;
  }
  for (const char* kind : {"python-si", "python-uni", "python-projection",
                           "python-near-identity", "matlab-si", "matlab-uni"}) {
    EXPECT_GE(count[kind], 300) << kind;
    // The certificates' cases are not trivial: most of them change the
    // command (a speed facet or a pair binds).
    if (std::string(kind).find("si") != std::string::npos ||
        std::string(kind).find("uni") != std::string::npos) {
      EXPECT_GE(moved[kind], count[kind] / 4) << kind;
    }
    std::printf("%-22s %4d cases, largest difference %.3g\n", kind, count[kind],
                worst[kind]);
  }
}

}  // namespace
}  // namespace herdbench
