// The backends for Python: Problem (a scenario's herding problem at one
// sample) and solve (one RootSolver solve of it, the Python lock released).
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <map>
#include <optional>
#include <string>
#include <utility>

#include "python/bindings.h"
#include "python/override_pairs.h"
#include "python/python_problem.h"
#include <herdbench/control/herding_residual.h>
#include <herdbench/sim/experiment/experiment.h>
#include <herdbench/sim/scenario/scenario_file.h>
#include <herdbench/solvers/solver_options.h>
#include <herdbench/solvers/solver_registry.h>

namespace py = pybind11;

namespace herdbench::python {
namespace {

/// The scenario's controller problem at (x, t); x defaults to the
/// scenario's evader start, u0 is its herder start.
PythonProblem ProblemOfScenario(const std::string& scenario, double t,
                                const std::optional<Eigen::VectorXd>& x,
                                py::handle overrides_given) {
  const py::none none;
  const std::vector<ScenarioOverride> overrides =
      OverridesOf(none, none, none, none, overrides_given);
  const Scenario loaded =
      LoadScenario(ResolveScenarioPath(scenario), overrides);
  const Experiment experiment = Experiment::Build(loaded);
  std::unique_ptr<HerdingProblem> problem = MakeControllerProblem(loaded);
  const Eigen::VectorXd& state = x ? *x : experiment.x0;
  if (state.size() != problem->state_size()) {
    throw std::invalid_argument(
        "x: expected " + std::to_string(problem->state_size()) +
        " evader coordinates (2m), got " + std::to_string(state.size()));
  }
  problem->SetSample(state, t);
  return PythonProblem(std::move(problem), experiment.u0,
                       "scenario " + loaded.name);
}

/// One solve from u0; the options not given keep CommonOptions' defaults.
py::dict Solve(PythonProblem& problem, Eigen::VectorXd u,
               const std::string& solver_name,
               std::optional<double> residual_tolerance,
               std::optional<double> step_tolerance,
               std::optional<int> max_iterations,
               std::optional<double> time_limit_s,
               std::optional<std::string> profile,
               const py::dict& backend_given) {
  problem.CheckAction(u, "u0");
  std::map<std::string, std::string> backend_options;
  for (const auto& [key, value] : backend_given) {
    const std::string name = py::str(key).cast<std::string>();
    backend_options[name] = ValueText("options." + name, value);
  }
  auto solver = MakeRootSolverOrThrow(solver_name);
  CommonOptions common;
  if (residual_tolerance) common.residual_tolerance = *residual_tolerance;
  if (step_tolerance) common.step_tolerance = *step_tolerance;
  if (max_iterations) common.max_iterations = *max_iterations;
  if (time_limit_s) common.time_limit_s = *time_limit_s;
  if (profile && !ParseSettingsProfile(*profile, &common.profile)) {
    throw OptionError("profile",
                      "option 'profile': expected warm-start or "
                      "library-defaults, got '" +
                          *profile + "'");
  }
  ValidateCommonOptions(common);
  solver->Setup({problem.num_unknowns(), problem.num_equations()}, common,
                BackendOptions(backend_options));
  HerdingResidual residual(problem.problem());
  SolveReport report;
  {
    py::gil_scoped_release unlocked;
    report = solver->Solve(residual, u);
  }
  py::dict out;
  out["status"] = std::string(ToString(report.status));
  out["stopped_by"] = StopLabel(report);
  out["iterations"] = report.iterations;
  out["residual"] = report.residual_norm;
  out["u"] = u;
  out["step_norm"] = report.step_norm;
  out["solve_time_s"] = report.solve_time_s;
  out["residual_evaluations"] = report.residual_evaluations;
  out["jacobian_evaluations"] = report.jacobian_evaluations;
  out["native_code"] = report.native_code;
  out["native_message"] = std::string(report.native_message.view());
  return out;
}

}  // namespace

void BindSolvers(py::module_& module) {
  py::class_<PythonProblem>(module, "Problem")
      .def_property_readonly("num_equations", &PythonProblem::num_equations,
                             "2m: x and y of each evader")
      .def_property_readonly("num_unknowns", &PythonProblem::num_unknowns,
                             "2n: x and y of each herder")
      .def_property_readonly("x", &PythonProblem::x, "evader positions (2m)")
      .def_property_readonly("t", &PythonProblem::t, "time of the sample (s)")
      .def_property_readonly("u0", &PythonProblem::u0,
                             "the herders' start (2n)")
      .def_property_readonly("origin", &PythonProblem::origin)
      .def("residual", &PythonProblem::Residual, py::arg("u"),
           "h(u) = f(x, u) - f*(x, t), 2m values (m/s)")
      .def("jacobian", &PythonProblem::Jacobian, py::arg("u"), "dh/du, 2m x 2n")
      .def(py::init(&ProblemOfScenario), py::arg("scenario"), py::kw_only(),
           py::arg("t") = 0.0, py::arg("x") = py::none(),
           py::arg("overrides") = py::none(),
           "The controller's herding problem of a scenario (a name or a "
           "path) at time t with the evaders at x (default: the "
           "scenario's start)")
      .def("__repr__", [](const PythonProblem& p) {
        return "<herdbench.Problem " + p.origin() + ": " +
               std::to_string(p.num_equations()) + " equations, " +
               std::to_string(p.num_unknowns()) +
               " unknowns, t = " + std::to_string(p.t()) + ">";
      });
  module.def("solve", &Solve, py::arg("problem"), py::arg("u0"),
             py::arg("solver"), py::arg("residual_tolerance"),
             py::arg("step_tolerance"), py::arg("max_iterations"),
             py::arg("time_limit_s"), py::arg("profile"),
             py::arg("backend_options"));
}

}  // namespace herdbench::python
