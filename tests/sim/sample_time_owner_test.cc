// The sample time has one owner during a run: the controller. A scenario's
// T reaches the controller once (Experiment::Build); the simulators and the
// metrics step at Controller::sample_time(); the robot loop, whose settings
// are the scenario, refuses a controller built for another T.
#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <herdbench/control/explicit_controller.h>
#include <herdbench/control/implicit_controller.h>
#include <herdbench/models/static_reference.h>
#include <herdbench/sim/closed_loop/closed_loop_simulator.h>
#include <herdbench/sim/experiment/experiment.h>
#include <herdbench/sim/robotarium/robotarium_simulator.h>
#include <herdbench/sim/scenario/scenario_file.h>
#include <herdbench/solvers/solver_registry.h>
#include "tests/support/test_paths.h"

namespace herdbench {
namespace {

Scenario TableOne(const std::vector<ScenarioOverride>& overrides) {
  return LoadScenario(
      testing::SourcePath("scenarios/paper/table1-inverse.yaml"), overrides);
}

TEST(SampleTimeOwner, TheControllerGetsTheScenariosT) {
  for (const char* design : {"implicit", "explicit"}) {
    const Scenario s = TableOne(
        {{"controller.design", design}, {"T", "0.02"}, {"duration", "1"}});
    const Experiment e = Experiment::Build(s);
    EXPECT_EQ(e.controller->sample_time(), 0.02) << design;
    EXPECT_EQ(ToString(e.controller->design()), design);
  }
}

TEST(SampleTimeOwner, RunsAndMetricsStepAtTheControllersT) {
  const Scenario s = TableOne(
      {{"controller.design", "explicit"}, {"T", "0.05"}, {"duration", "1"}});
  const ExperimentResult r = RunExperiment(s);
  EXPECT_EQ(r.trajectory.sample_time, 0.05);
  ASSERT_EQ(r.trajectory.steps, 20);
  for (int k = 0; k <= r.trajectory.steps; ++k)
    EXPECT_EQ(r.trajectory.t[k], k * 0.05);
  EXPECT_EQ(r.metrics.steps, 20);
}

/// The closed loop applies u_{k+1} = u_k + T sat(v_k) with the controller's T.
TEST(SampleTimeOwner, TheSimulatorIntegratesWithTheControllersT) {
  const std::vector<EvaderParameters> herd(1);
  auto reference =
      std::make_shared<StaticReference>(std::vector<double>{0.0, 0.0});
  ExplicitControllerOptions o;
  o.sample_time = 0.04;
  ExplicitController controller(
      std::make_unique<HerdingProblem>(Herd(herd), 1, reference, 0.25), o);
  EXPECT_EQ(controller.sample_time(), 0.04);
  Eigen::VectorXd x0(2), u0(2);
  x0 << 1.0, 0.5;
  u0 << 2.5, 0.3;
  SimulationSettings settings;
  settings.steps = 3;
  settings.v_max = 1e3;  // no saturation: the step is exactly T v
  const Trajectory tr =
      SimulateClosedLoop(controller, Herd(herd), *reference, x0, u0, settings);
  EXPECT_EQ(tr.sample_time, 0.04);
  for (int k = 0; k < tr.steps; ++k) {
    EXPECT_EQ(tr.t[k + 1], (k + 1) * 0.04);
    const Eigen::VectorXd step = tr.herders.col(k + 1) - tr.herders.col(k);
    EXPECT_NEAR((step - 0.04 * tr.command.col(k)).norm(), 0.0, 1e-15) << k;
  }
}

TEST(SampleTimeOwner, ControllersRefuseANonPositiveT) {
  const std::vector<EvaderParameters> herd(1);
  auto reference =
      std::make_shared<StaticReference>(std::vector<double>{0.0, 0.0});
  for (const double T : {0.0, -0.01}) {
    ExplicitControllerOptions o;
    o.sample_time = T;
    EXPECT_THROW(ExplicitController(std::make_unique<HerdingProblem>(
                                        Herd(herd), 1, reference, 0.25),
                                    o),
                 std::invalid_argument);
    auto solver = MakeRootSolverOrThrow("lm");
    solver->Setup({2, 2}, CommonOptions{});
    EXPECT_THROW(ImplicitController(std::make_unique<HerdingProblem>(
                                        Herd(herd), 1, reference, 0.25),
                                    std::move(solver), T),
                 std::invalid_argument);
  }
}

class Discard : public ClosedLoopObserver {
 public:
  void OnSample(const ClosedLoopSample&) override {}
};

TEST(SampleTimeOwner, TheRobotLoopRefusesAControllerBuiltForAnotherT) {
  const Scenario s =
      LoadScenario(testing::SourcePath("scenarios/robotarium/fig5a.yaml"),
                   {{"duration", "0.5"}, {"robot.initialise", "false"}});
  Experiment e = Experiment::Build(s);
  Scenario other = s;
  other.T = 2.0 * s.T;
  Discard discard;
  try {
    RunRobotLoop(*e.controller, e.plant, *e.reference, e.x0, e.u0, other,
                 discard, nullptr);
    ADD_FAILURE() << "a mismatched T was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("differs from the scenario's T"),
              std::string::npos)
        << error.what();
  }
  // The scenario it was built from runs.
  EXPECT_NO_THROW(RunRobotLoop(*e.controller, e.plant, *e.reference, e.x0, e.u0,
                               s, discard, nullptr));
}

}  // namespace
}  // namespace herdbench
