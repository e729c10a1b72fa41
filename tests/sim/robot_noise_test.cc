// robot.noise: seeded Gaussian noise on the measured poses and the applied
// wheel speeds; the same seed repeats a run exactly, zero noise is no noise.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "tests/support/test_paths.h"
#include <herdbench/sim/experiment/experiment.h>
#include <herdbench/sim/robotarium/robot_noise.h>
#include <herdbench/sim/scenario/scenario_error.h>
#include <herdbench/sim/scenario/scenario_file.h>

namespace herdbench {
namespace {

Scenario Load(std::vector<ScenarioOverride> overrides) {
  overrides.push_back({"duration", "10"});
  return LoadScenario(testing::SourcePath("scenarios/robotarium/fig5c.yaml"),
                      overrides);
}

const std::vector<ScenarioOverride> kNoisy = {
    {"robot.noise.position_sd", "0.005"},
    {"robot.noise.heading_sd", "0.02"},
    {"robot.noise.wheel_sd", "0.2"}};

TEST(RobotNoise, TheSameSeedRepeatsTheRunAnotherDoesNot) {
  const ExperimentResult a = RunExperiment(Load(kNoisy));
  const ExperimentResult b = RunExperiment(Load(kNoisy));
  EXPECT_EQ(a.trajectory.evaders, b.trajectory.evaders);
  EXPECT_EQ(a.trajectory.herders, b.trajectory.herders);
  std::vector<ScenarioOverride> other = kNoisy;
  other.push_back({"seed", "2"});
  const ExperimentResult c = RunExperiment(Load(other));
  EXPECT_NE(a.trajectory.evaders, c.trajectory.evaders);
}

TEST(RobotNoise, ZeroNoiseIsNoNoise) {
  const ExperimentResult plain = RunExperiment(Load({}));
  const ExperimentResult zero = RunExperiment(
      Load({{"robot.noise.position_sd", "0"}, {"robot.noise.wheel_sd", "0"}}));
  EXPECT_EQ(plain.trajectory.evaders, zero.trajectory.evaders);
  EXPECT_EQ(plain.trajectory.herders, zero.trajectory.herders);
  // Each kind of noise alone changes the run.
  for (const char* field : {"robot.noise.position_sd", "robot.noise.heading_sd",
                            "robot.noise.wheel_sd"}) {
    const ExperimentResult noisy = RunExperiment(Load({{field, "0.01"}}));
    EXPECT_NE(plain.trajectory.herders, noisy.trajectory.herders) << field;
  }
}

TEST(RobotNoise, MeasuredPosesScatterAroundTheTruth) {
  RobotNoise noise;
  noise.position_sd = 0.01;
  noise.heading_sd = 0.1;
  RobotNoiseSource source(noise, 7);
  const std::vector<UnicyclePose> truth(4, UnicyclePose{0.5, -0.2, 3.1});
  std::vector<UnicyclePose> measured;
  double sum = 0, sum2 = 0, heading2 = 0;
  const int draws = 5000;
  for (int k = 0; k < draws; ++k) {
    source.Measure(truth, &measured);
    ASSERT_EQ(measured.size(), truth.size());
    for (const UnicyclePose& m : measured) {
      sum += m.x - 0.5;
      sum2 += (m.x - 0.5) * (m.x - 0.5);
      EXPECT_LE(std::abs(m.theta), 3.14159265358979323846);  // wrapped
      heading2 +=
          std::pow(std::remainder(m.theta - 3.1, 2 * 3.14159265358979), 2);
    }
  }
  const double n = draws * 4.0;
  EXPECT_NEAR(sum / n, 0.0, 5 * 0.01 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.01, 0.0005);
  EXPECT_NEAR(std::sqrt(heading2 / n), 0.1, 0.005);
}

TEST(RobotNoise, BadValuesNameTheField) {
  try {
    Load({{"robot.noise.wheel_sd", "-1"}});
    ADD_FAILURE() << "a negative standard deviation was accepted";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("robot.noise.wheel_sd"),
              std::string::npos)
        << e.what();
  }
  try {
    Load({{"robot.noise.position", "0.01"}});
    ADD_FAILURE() << "an unknown noise field was accepted";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("position_sd"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace herdbench
