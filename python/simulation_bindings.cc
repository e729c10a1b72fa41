// simulate and montecarlo for Python: the same runs as `herdbench simulate`
// and `herdbench montecarlo`, with the Python lock released while they run.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "python/bindings.h"
#include "python/override_pairs.h"
#include <herdbench/sim/experiment/experiment.h>
#include <herdbench/sim/montecarlo/monte_carlo.h>
#include <herdbench/sim/montecarlo/monte_carlo_file.h>
#include <herdbench/sim/output/simulate_into_folder.h>
#include <herdbench/sim/scenario/scenario_file.h>

namespace py = pybind11;

namespace herdbench::python {
namespace {

/// `herdbench simulate SCENARIO --set ... --out DIR`, without its output
/// line: returns the line.
std::string SimulateInto(const std::string& scenario, py::handle controller,
                         py::handle solver, py::handle integrator,
                         py::handle jacobian, py::handle overrides,
                         const std::string& dir) {
  const std::vector<ScenarioOverride> list =
      OverridesOf(controller, solver, integrator, jacobian, overrides);
  py::gil_scoped_release unlocked;
  const Scenario loaded = LoadScenario(ResolveScenarioPath(scenario), list);
  return SimulateIntoFolder(loaded, dir, nullptr);
}

/// `herdbench montecarlo` of every run (one shard), returning the text of
/// montecarlo.json instead of writing it.
std::string MonteCarloJson(const std::string& scenario, py::handle controller,
                           py::handle solver, py::handle integrator,
                           py::handle jacobian, py::handle overrides_given,
                           int runs, std::uint64_t seed, double perturb,
                           int jobs, int run_cpu_limit_s) {
  const std::vector<ScenarioOverride> overrides =
      OverridesOf(controller, solver, integrator, jacobian, overrides_given);
  py::gil_scoped_release unlocked;
  MonteCarloSettings settings;
  settings.runs = runs;
  settings.seed = seed;
  settings.perturb = perturb;
  settings.run_cpu_limit_s = run_cpu_limit_s;
  ValidateMonteCarloSettings(settings);
  if (jobs < 1) {
    throw MonteCarloError("jobs: expected a whole number >= 1, got " +
                          std::to_string(jobs));
  }
  const Scenario loaded =
      LoadScenario(ResolveScenarioPath(scenario), overrides);
  Experiment::Build(loaded);  // bad solver options are refused before any run
  const MonteCarloResult result =
      RunMonteCarlo(loaded, settings, std::min(jobs, runs));
  return FormatMonteCarloJson(loaded, overrides, settings, result);
}

}  // namespace

void BindSimulation(py::module_& module) {
  module.def("simulate_into", &SimulateInto, py::arg("scenario"),
             py::arg("controller"), py::arg("solver"), py::arg("integrator"),
             py::arg("jacobian"), py::arg("overrides"), py::arg("folder"),
             "Runs a scenario and writes trajectory.csv and summary.json "
             "into folder, as `herdbench simulate --out folder`; returns "
             "the one-line summary");
  module.def("montecarlo_json", &MonteCarloJson, py::arg("scenario"),
             py::arg("controller"), py::arg("solver"), py::arg("integrator"),
             py::arg("jacobian"), py::arg("overrides"), py::arg("runs"),
             py::arg("seed"), py::arg("perturb"), py::arg("jobs"),
             py::arg("run_cpu_limit_s"),
             "montecarlo.json's text for the runs of a scenario");
  module.def("default_jobs", &DefaultMonteCarloJobs);
}

}  // namespace herdbench::python
