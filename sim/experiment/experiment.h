#pragma once

#include <memory>
#include <string>

#include <herdbench/control/controller.h>
#include <herdbench/models/herd.h>
#include <herdbench/models/herding_problem.h>
#include <herdbench/models/reference.h>
#include <herdbench/sim/closed_loop/closed_loop_simulator.h>
#include <herdbench/sim/robotarium/robotarium_simulator.h>
#include <herdbench/sim/closed_loop/run_metrics.h>
#include <herdbench/sim/scenario/scenario.h>
#include <herdbench/sim/closed_loop/trajectory.h>

namespace herdbench {

/// A scenario turned into runnable parts. Build() throws ScenarioError
/// naming the scenario field when a part cannot be built (e.g. an option the
/// solver rejects -> "solver.options.lambda"). The controller is built with
/// the scenario's T and owns it from then on (control/controller.h): the
/// runs below step at controller->sample_time().
struct Experiment {
  Herd plant;                              ///< true evader dynamics
  std::shared_ptr<const Reference> reference;
  std::unique_ptr<Controller> controller;
  Eigen::VectorXd x0, u0;
  std::string solver_name;        ///< "none" for the explicit design
  std::string solver_library;     ///< library and version, "none" likewise
  std::string integrator;         ///< "none" for the implicit design

  static Experiment Build(const Scenario& scenario);
};

/// The controller's herding problem exactly as the scenario describes it:
/// its model herd, its reference, K_f and Jacobian method (no sample set).
std::unique_ptr<HerdingProblem> MakeControllerProblem(const Scenario& scenario);

/// Herds and reference exactly as the scenario describes them.
Herd MakePlantHerd(const Scenario& scenario);
Herd MakeModelHerd(const Scenario& scenario);
std::shared_ptr<const Reference> MakeReference(const Scenario& scenario);

struct ExperimentResult {
  Trajectory trajectory;
  RunMetrics metrics;
  std::string solver_name, solver_library, integrator;
  /// Robot experiments (NeedsRobotLoop): checks, barrier activity,
  /// initialisation; `used` false otherwise.
  RobotRunReport robot;
};

/// Builds and runs the closed loop, then computes the metrics.
ExperimentResult RunExperiment(const Scenario& scenario);

/// Runs a built experiment without keeping its trajectory: every column
/// goes to `observer` (e.g. a RunOutputWriter) as the run goes; returns the
/// metrics. Memory does not grow with the number of samples.
RunMetrics RunExperimentStreamed(const Scenario& scenario, Experiment& experiment,
                                 ClosedLoopObserver& observer,
                                 RobotRunReport* robot = nullptr);

}  // namespace herdbench
