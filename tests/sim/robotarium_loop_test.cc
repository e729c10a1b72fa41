// The Robotarium emulation's closed loop on the paper's Sec. V scenarios:
// the Robotarium's checks must stay clean after the initialisation and every
// applied wheel speed within its limit, with either design.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "tests/support/test_paths.h"
#include <herdbench/sim/experiment/experiment.h>
#include <herdbench/sim/output/run_outputs.h>
#include <herdbench/sim/robotarium/robotarium_simulator.h>
#include <herdbench/sim/scenario/scenario_file.h>

namespace herdbench {
namespace {

Scenario Load(const std::string& name,
              const std::vector<ScenarioOverride>& overrides = {}) {
  return LoadScenario(
      testing::SourcePath("scenarios/robotarium/" + name + ".yaml"), overrides);
}

// Every robot within |x| <= wx, |y| <= wy at every sample (counted per
// failing coordinate so a failure prints once).
void ExpectInside(const Trajectory& tr, double wx, double wy) {
  int outside = 0;
  double worst = 0.0;
  for (int k = 0; k <= tr.steps; ++k) {
    for (const Eigen::MatrixXd* block : {&tr.evaders, &tr.herders}) {
      for (Eigen::Index a = 0; a < block->rows(); a += 2) {
        const double ex = std::abs((*block)(a, k)) - wx,
                     ey = std::abs((*block)(a + 1, k)) - wy;
        if (ex > 1e-9 || ey > 1e-9) ++outside;
        worst = std::max({worst, ex, ey});
      }
    }
  }
  EXPECT_EQ(outside, 0) << "largest excess " << worst << " m";
}

void ExpectCleanRun(const Scenario& s) {
  const ExperimentResult r = RunExperiment(s);
  ASSERT_TRUE(r.robot.used);
  EXPECT_FALSE(r.metrics.non_finite_state);
  EXPECT_TRUE(r.robot.initialisation_reached);
  EXPECT_GT(r.robot.initialisation_time_s, 0.0);
  EXPECT_EQ(r.robot.checks.outside_arena, 0);
  EXPECT_EQ(r.robot.checks.too_close, 0);
  EXPECT_EQ(r.robot.barrier_failures, 0);
  EXPECT_GT(r.robot.min_pair_distance, 0.11);
  EXPECT_LE(r.robot.max_applied_wheel_speed,
            s.robot.max_wheel_speed * (1.0 + 1e-12));
  EXPECT_GT(r.robot.max_applied_wheel_speed, 0.0);
  ExpectInside(r.trajectory, s.arena.half_width, s.arena.half_height);
}

class RobotariumScenario : public ::testing::TestWithParam<const char*> {};

TEST_P(RobotariumScenario, ExplicitDesignKeepsTheChecksClean) {
  ExpectCleanRun(Load(GetParam()));
}

TEST_P(RobotariumScenario, ImplicitLmAdaptiveKeepsTheChecksClean) {
  ExpectCleanRun(Load(GetParam(), {{"controller.design", "implicit"},
                                   {"solver.name", "lm-adaptive"}}));
}

INSTANTIATE_TEST_SUITE_P(Sec5, RobotariumScenario,
                         ::testing::Values("fig5a", "fig5b", "fig5c", "fig5d",
                                           "fig6-time-varying"),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& c : name)
                             c = std::isalnum(static_cast<unsigned char>(c))
                                     ? c
                                     : '_';
                           return name;
                         });

TEST(RobotariumLoop, WithoutTheCertificateRobotsCanCollideAndTheCheckCountsIt) {
  // Two evaders placed 0.12 m apart and herders pushing them together: with
  // the certificates off, the too_close check must see it.
  const Scenario s =
      Load("fig5a",
           {{"duration", "20"},
            {"barrier.enabled", "false"},
            {"robot.initialise", "false"},
            {"evaders.0.position", "[0.05, 0.0]"},
            {"evaders.2.position", "[-0.05, 0.0]"},
            {"reference.targets", "[[-0.1, 0.0], [-0.2, -0.3], [0.1, 0.0]]"}});
  const ExperimentResult r = RunExperiment(s);
  EXPECT_GT(r.robot.checks.too_close, 0);
  EXPECT_EQ(r.robot.barrier_active_samples, 0);
}

TEST(RobotariumLoop, PointRobotsInTheArenaStayInsideTheClippingBox) {
  // The paper's Table I herd is larger than the arena: with point robots and
  // the arena on, clipping holds every robot inside +-1.5 x +-0.9 although
  // the controller asks for more.
  Scenario s = Load("fig5a", {{"duration", "30"},
                              {"robot.model", "single-integrator"},
                              {"barrier.certificate", "single-integrator"}});
  const ExperimentResult r = RunExperiment(s);
  ExpectInside(r.trajectory, s.arena.margin_x, s.arena.margin_y);
  EXPECT_EQ(r.robot.checks.outside_arena, 0);
  EXPECT_EQ(r.robot.checks.wheel_limit, 0);
  EXPECT_DOUBLE_EQ(r.robot.initialisation_time_s,
                   0.0);  // points start in place
  EXPECT_DOUBLE_EQ(r.robot.max_applied_wheel_speed, 0.0);
}

TEST(RobotariumLoop, OutputsCarryHeadingsCommandsAndTheChecks) {
  const Scenario s = Load("fig5a", {{"duration", "2"}});
  Experiment e = Experiment::Build(s);
  const std::string dir = testing::MakeTempDir("robotarium-outputs") + "/run";
  RobotRunReport robot;
  {
    RunOutputWriter writer(dir, s.num_evaders(), s.num_herders(),
                           s.robot.unicycle());
    const RunMetrics metrics = RunExperimentStreamed(s, e, writer, &robot);
    writer.Commit(
        FormatSummaryJson(s, metrics, {"none", "none", "euler"}, &robot));
  }
  std::ifstream csv(dir + "/trajectory.csv");
  std::string header, row, last;
  std::getline(csv, header);
  std::getline(csv, row);
  for (std::string line; std::getline(csv, line);) last = line;
  EXPECT_NE(header.find(",status,root_jump,p1_th,p2_th,p3_th,h1_th,h2_th,h3_th,"
                        "p1_v,p1_omega,"),
            std::string::npos)
      << header;
  EXPECT_NE(header.find(",h3_v,h3_omega"), std::string::npos);
  const auto columns = [](const std::string& line) {
    return std::count(line.begin(), line.end(), ',') + 1;
  };
  EXPECT_EQ(columns(row), columns(header));
  EXPECT_EQ(columns(last), columns(header));
  EXPECT_NE(last.find(",end,"), std::string::npos);
  EXPECT_NE(last.find(",nan"),
            std::string::npos);  // no command in the final row
  std::ifstream json(dir + "/summary.json");
  const std::string summary((std::istreambuf_iterator<char>(json)),
                            std::istreambuf_iterator<char>());
  for (const char* key :
       {"\"robotarium_checks\"", "\"outside_arena\"", "\"too_close\"",
        "\"wheel_limit\"", "\"barrier_active_fraction\"", "\"initialisation\"",
        "\"time_s\"", "\"robot_model\": \"unicycle\""}) {
    EXPECT_NE(summary.find(key), std::string::npos) << key;
  }
}

// The authors' stopping rule ends the run at its first sample with every
// evader inside the radius; a full-duration run reports the same time as
// where the rule would have stopped it, and goes on.
TEST(RobotariumLoop, StopAtSuccessEndsTheRunInsideTheRadius) {
  const ExperimentResult stopped =
      RunExperiment(Load("fig5c", {{"stop_at_success", "true"}}));
  EXPECT_TRUE(stopped.metrics.success);
  EXPECT_LE(stopped.metrics.final_error_max, 0.05);
  ASSERT_TRUE(stopped.metrics.stopped_at_success_s.has_value());
  EXPECT_GT(*stopped.metrics.stopped_at_success_s, 0.0);
  EXPECT_LT(stopped.trajectory.steps, 4000);
  EXPECT_NEAR(*stopped.metrics.stopped_at_success_s,
              stopped.trajectory.steps * 0.033, 1e-9);
  const ExperimentResult full = RunExperiment(Load("fig5c", {}));
  EXPECT_EQ(full.trajectory.steps, 4000);
  ASSERT_TRUE(full.metrics.stopped_at_success_s.has_value());
  EXPECT_EQ(*full.metrics.stopped_at_success_s,
            *stopped.metrics.stopped_at_success_s);
}

TEST(RobotariumLoop, TheOldStopFieldPointsToTheNewOne) {
  try {
    Load("fig5c", {{"robot.stop_when_herded", "true"}});
    ADD_FAILURE() << "robot.stop_when_herded was accepted";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("robot.stop_when_herded"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("stop_at_success"), std::string::npos)
        << e.what();
  }
}

// What the initialisation leaves at the start poses is reported, within the
// tolerances it drives to (tighter tolerances leave less); without an
// initialisation the robots start exactly there and nothing is reported.
TEST(RobotariumLoop, TheInitialisationReportsWhatItLeft) {
  const ExperimentResult loose =
      RunExperiment(Load("fig5a", {{"duration", "1"}}));
  ASSERT_TRUE(loose.robot.initialisation_reached);
  ASSERT_TRUE(loose.robot.initialisation_error_m.has_value());
  ASSERT_TRUE(loose.robot.initialisation_heading_error_rad.has_value());
  EXPECT_GT(*loose.robot.initialisation_error_m, 0.0);
  EXPECT_LE(*loose.robot.initialisation_error_m, 0.05);
  EXPECT_LE(*loose.robot.initialisation_heading_error_rad, 0.05);
  const ExperimentResult tight =
      RunExperiment(Load("fig5a", {{"duration", "1"},
                                   {"robot.position_tolerance", "0.005"},
                                   {"robot.heading_tolerance", "0.01"}}));
  ASSERT_TRUE(tight.robot.initialisation_reached);
  EXPECT_LE(*tight.robot.initialisation_error_m, 0.005);
  EXPECT_LE(*tight.robot.initialisation_heading_error_rad, 0.01);
  EXPECT_LT(*tight.robot.initialisation_error_m,
            *loose.robot.initialisation_error_m);
  const ExperimentResult none = RunExperiment(
      Load("fig5a", {{"duration", "1"}, {"robot.initialise", "false"}}));
  EXPECT_FALSE(none.robot.initialisation_error_m.has_value());
  EXPECT_FALSE(none.robot.initialisation_heading_error_rad.has_value());
}

TEST(RobotariumLoop, TheInitialisationIsReproducibleFromTheSeed) {
  const Scenario a = Load("fig5a", {{"duration", "1"}});
  const Scenario b = Load("fig5a", {{"duration", "1"}, {"seed", "2"}});
  const double ta = RunExperiment(a).robot.initialisation_time_s;
  EXPECT_EQ(ta, RunExperiment(a).robot.initialisation_time_s);
  EXPECT_NE(ta, RunExperiment(b).robot.initialisation_time_s);
}

}  // namespace
}  // namespace herdbench
