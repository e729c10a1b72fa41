// robot.platform: each Robotarium simulator's conventions as one preset,
// every field still overridable, and the checks counted as each simulator
// counts them.
#include <herdbench/sim/scenario/robot_platform.h>

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <herdbench/sim/experiment/experiment.h>
#include <herdbench/sim/scenario/scenario_error.h>
#include <herdbench/sim/scenario/scenario_file.h>
#include "tests/support/test_paths.h"

namespace herdbench {
namespace {

Scenario Load(const std::vector<ScenarioOverride>& overrides) {
  return LoadScenario(testing::SourcePath("scenarios/robotarium/fig5a.yaml"),
                      overrides);
}

TEST(RobotPlatform, MatlabIsTheDefaultWithTheAuthorsValues) {
  const Scenario s = Load({});
  EXPECT_EQ(s.robot.platform, RobotPlatform::kRobotariumMatlab);
  EXPECT_EQ(s.barrier.safety_radius, 0.14);
  EXPECT_EQ(s.barrier.gain, 30.0);
  EXPECT_EQ(s.barrier.speed_limit, BarrierSpeedLimit::kNone);
  EXPECT_EQ(s.barrier.unicycle_speed_limit, BarrierSpeedLimit::kScale);
  EXPECT_EQ(s.robot.axle_length, 0.105);
  EXPECT_EQ(s.robot.collision_distance, 0.11);
  EXPECT_EQ(s.robot.collision_offset, 0.0);
  EXPECT_EQ(s.robot.count_collisions, CheckCounting::kPerOccurrence);
  EXPECT_EQ(s.robot.count_outside, CheckCounting::kPerOccurrence);
}

TEST(RobotPlatform, PythonSetsEveryFieldItNames) {
  const Scenario s = Load({{"robot.platform", "robotarium-python"}});
  EXPECT_EQ(s.robot.platform, RobotPlatform::kRobotariumPython);
  EXPECT_EQ(s.barrier.safety_radius, 0.15);
  EXPECT_EQ(s.barrier.gain, 100.0);
  EXPECT_EQ(s.barrier.speed_limit, BarrierSpeedLimit::kOctagon);
  EXPECT_EQ(s.barrier.unicycle_speed_limit, BarrierSpeedLimit::kOctagon);
  EXPECT_EQ(s.robot.axle_length, 0.11);
  EXPECT_EQ(s.robot.collision_distance, 0.135);
  EXPECT_EQ(s.robot.collision_offset, 0.025);
  EXPECT_EQ(s.robot.count_outside, CheckCounting::kPerSample);
  // And back: the MATLAB values again.
  ScenarioRobot robot = s.robot;
  ScenarioBarrier barrier = s.barrier;
  ApplyRobotPlatform(RobotPlatform::kRobotariumMatlab, robot, barrier);
  EXPECT_EQ(barrier.safety_radius, 0.14);
  EXPECT_EQ(barrier.speed_limit, BarrierSpeedLimit::kNone);
  EXPECT_EQ(robot.collision_distance, 0.11);
}

TEST(RobotPlatform, EveryFieldStaysOverridable) {
  const Scenario s = Load({{"robot.platform", "robotarium-python"},
                           {"robot.axle_length", "0.1"},
                           {"barrier.gain", "50"},
                           {"robot.count_collisions", "per-sample"},
                           {"barrier.speed_limit", "scale"},
                           {"barrier.unicycle_speed_limit", "scale"}});
  EXPECT_EQ(s.robot.axle_length, 0.1);
  EXPECT_EQ(s.barrier.gain, 50.0);
  EXPECT_EQ(s.robot.count_collisions, CheckCounting::kPerSample);
  EXPECT_EQ(s.barrier.speed_limit, BarrierSpeedLimit::kScale);
  EXPECT_EQ(s.barrier.unicycle_speed_limit, BarrierSpeedLimit::kScale);
  EXPECT_EQ(s.robot.collision_distance, 0.135);  // still the platform's
}

TEST(RobotPlatform, BadValuesNameTheFieldAndTheChoices) {
  const auto error_of = [](const std::vector<ScenarioOverride>& o) {
    try {
      Load(o);
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string platform = error_of({{"robot.platform", "robotarium"}});
  EXPECT_NE(platform.find("robot.platform"), std::string::npos) << platform;
  EXPECT_NE(platform.find("robotarium-matlab"), std::string::npos) << platform;
  const std::string limit =
      error_of({{"barrier.unicycle_speed_limit", "none"}});
  EXPECT_NE(limit.find("barrier.unicycle_speed_limit"), std::string::npos)
      << limit;
  const std::string counting = error_of({{"robot.count_outside", "per-pair"}});
  EXPECT_NE(counting.find("per-occurrence"), std::string::npos) << counting;
}

// Both platforms run the experiment through their certificates.
TEST(RobotPlatform, BothPlatformsRunFig5a) {
  for (const char* platform : {"robotarium-matlab", "robotarium-python"}) {
    const ExperimentResult r =
        RunExperiment(Load({{"robot.platform", platform}, {"duration", "20"}}));
    EXPECT_EQ(r.trajectory.steps, 606) << platform;
    EXPECT_TRUE(r.robot.used) << platform;
    EXPECT_EQ(r.robot.barrier_failures, 0) << platform;
    EXPECT_GT(r.robot.barrier_active_fraction, 0.0) << platform;
  }
}

}  // namespace
}  // namespace herdbench
