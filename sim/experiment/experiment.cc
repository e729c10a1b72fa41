#include <herdbench/sim/experiment/experiment.h>

#include <stdexcept>

#include <herdbench/control/explicit_controller.h>
#include <herdbench/control/implicit_controller.h>
#include <herdbench/models/sinusoid_reference.h>
#include <herdbench/models/static_reference.h>
#include <herdbench/models/waypoint_reference.h>
#include <herdbench/sim/closed_loop/closed_loop_simulator.h>
#include <herdbench/sim/scenario/scenario_error.h>
#include <herdbench/sim/scenario/scenario_solver_options.h>
#include <herdbench/solvers/solver_registry.h>

namespace herdbench {

std::unique_ptr<HerdingProblem> MakeControllerProblem(const Scenario& s) {
  return std::make_unique<HerdingProblem>(MakeModelHerd(s), s.num_herders(),
                                          MakeReference(s), s.controller.k_f,
                                          s.controller.jacobian);
}

namespace {

std::unique_ptr<Controller> MakeImplicit(const Scenario& s, Experiment& e) {
  auto solver = MakeRootSolverOrThrow(s.solver.name);
  const CommonOptions common = CommonOptionsOf(s.solver);
  // Checked here, so that an option error of Setup below is one of the
  // backend's options: each error names the field it came from.
  try {
    ValidateCommonOptions(common);
  } catch (const OptionError& error) {
    throw ScenarioError(s.source_file,
                        ScenarioFieldOfCommonOption(error.option()),
                        error.what());
  }
  auto problem = MakeControllerProblem(s);
  try {
    // Under penalty the solver minimises the stacked residual [h; penalty]:
    // m + n equations in n unknowns (ImplicitController).
    const int equations =
        problem->state_size() + (s.controller.step_limit == StepLimit::kPenalty
                                     ? problem->action_size()
                                     : 0);
    solver->Setup({problem->action_size(), equations}, common,
                  BackendOptions(s.solver.SelectedOptions()));
  } catch (const OptionError& error) {
    throw ScenarioError(s.source_file,
                        ScenarioFieldOfBackendOption(s.solver, error.option()),
                        error.what());
  } catch (const CannotSolveError& error) {
    throw ScenarioError(s.source_file, "solver.name", error.what());
  } catch (const std::invalid_argument& error) {
    // The library refused a combination of otherwise valid options.
    throw ScenarioError(s.source_file, "solver.options." + s.solver.name,
                        error.what());
  }
  e.solver_name = s.solver.name;
  e.solver_library = solver->library_version();
  e.integrator = "none";
  ImplicitControllerOptions o;
  o.sample_time = s.T;
  o.predictor = s.controller.predictor;
  o.step_limit = s.controller.step_limit;
  o.step_limit_factor = s.controller.step_limit_factor;
  o.penalty_weight = s.controller.penalty_weight;
  o.v_max = s.v_max;
  o.multistart_starts = s.controller.multistart_starts;
  o.multistart_radius = s.controller.multistart_radius;
  return std::make_unique<ImplicitController>(std::move(problem),
                                              std::move(solver), o);
}

std::unique_ptr<Controller> MakeExplicit(const Scenario& s, Experiment& e) {
  ExplicitControllerOptions o;
  o.k_h = s.controller.k_h;
  o.mu = s.controller.mu;
  o.sample_time = s.T;
  o.v_max = s.v_max;
  o.abs_tol = s.controller.integrator_abs_tol;
  o.rel_tol = s.controller.integrator_rel_tol;
  o.integrator = s.controller.integrator;
  e.solver_name = "none";
  e.solver_library = "none";
  e.integrator = std::string(ToString(o.integrator));
  return std::make_unique<ExplicitController>(MakeControllerProblem(s), o);
}

}  // namespace

Herd MakePlantHerd(const Scenario& s) {
  std::vector<EvaderParameters> params;
  for (const auto& ev : s.evaders) params.push_back(ev.plant);
  return Herd(std::move(params));
}

Herd MakeModelHerd(const Scenario& s) {
  std::vector<EvaderParameters> params;
  for (const auto& ev : s.evaders) params.push_back(ev.model);
  return Herd(std::move(params));
}

std::shared_ptr<const Reference> MakeReference(const Scenario& s) {
  const ScenarioReference& r = s.reference;
  switch (r.type) {
    case ReferenceKind::kSinusoid:
      return std::make_shared<SinusoidReference>(r.tracks);
    case ReferenceKind::kWaypoints:
      return std::make_shared<WaypointReference>(r.waypoints);
    case ReferenceKind::kStatic:
      break;
  }
  return std::make_shared<StaticReference>(r.targets);
}

Experiment Experiment::Build(const Scenario& s) {
  Experiment e;
  e.plant = MakePlantHerd(s);
  e.reference = MakeReference(s);
  e.x0.resize(kDim * s.num_evaders());
  e.u0.resize(kDim * s.num_herders());
  for (int j = 0; j < s.num_evaders(); ++j) {
    for (int c = 0; c < kDim; ++c)
      e.x0[kDim * j + c] = s.evaders[j].position[c];
  }
  for (int i = 0; i < s.num_herders(); ++i) {
    for (int c = 0; c < kDim; ++c) e.u0[kDim * i + c] = s.herders[i][c];
  }
  try {
    e.controller = s.controller.design == ControllerDesign::kExplicit
                       ? MakeExplicit(s, e)
                       : MakeImplicit(s, e);
  } catch (const ScenarioError&) {
    throw;
  } catch (const std::invalid_argument& error) {
    throw ScenarioError(s.source_file, "controller", error.what());
  }
  return e;
}

namespace {

SimulationSettings SettingsOf(const Scenario& s) {
  SimulationSettings settings;
  settings.steps = s.steps();
  settings.v_max = s.v_max;
  settings.stop_at_success = s.stop_at_success;
  settings.success_radius = s.success_radius;
  return settings;
}

/// Hands each column to two observers.
class Tee : public ClosedLoopObserver {
 public:
  Tee(ClosedLoopObserver& a, ClosedLoopObserver& b) : a_(a), b_(b) {}
  void OnSample(const ClosedLoopSample& sample) override {
    a_.OnSample(sample);
    b_.OnSample(sample);
  }

 private:
  ClosedLoopObserver& a_;
  ClosedLoopObserver& b_;
};

}  // namespace

RunMetrics RunExperimentStreamed(const Scenario& s, Experiment& e,
                                 ClosedLoopObserver& observer,
                                 RobotRunReport* robot) {
  RunMetricsAccumulator metrics(e.controller->sample_time(), s.success_radius);
  Tee both(metrics, observer);
  const ClosedLoopOutcome outcome =
      NeedsRobotLoop(s) ? RunRobotLoop(*e.controller, e.plant, *e.reference,
                                       e.x0, e.u0, s, both, robot)
                        : RunClosedLoop(*e.controller, e.plant, *e.reference,
                                        e.x0, e.u0, SettingsOf(s), both);
  return metrics.Finish(outcome);
}

ExperimentResult RunExperiment(const Scenario& s) {
  Experiment e = Experiment::Build(s);
  const SimulationSettings settings = SettingsOf(s);
  ExperimentResult result;
  result.trajectory =
      NeedsRobotLoop(s)
          ? SimulateRobotLoop(*e.controller, e.plant, *e.reference, e.x0, e.u0,
                              s, &result.robot)
          : SimulateClosedLoop(*e.controller, e.plant, *e.reference, e.x0, e.u0,
                               settings);
  result.metrics = ComputeRunMetrics(result.trajectory, s.success_radius);
  result.solver_name = e.solver_name;
  result.solver_library = e.solver_library;
  result.integrator = e.integrator;
  return result;
}

}  // namespace herdbench
