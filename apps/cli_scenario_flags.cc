#include "apps/cli_scenario_flags.h"

namespace herdbench::cli {

void ScenarioFlags::AddTo(CLI::App* cmd) {
  controller_option_ =
      cmd->add_option("--controller", controller_,
                      "design: implicit or explicit (default: the scenario's)");
  solver_option_ = cmd->add_option(
      "--solver", solver_,
      "root solver of the implicit design (see `herdbench list`)");
  integrator_option_ =
      cmd->add_option("--integrator", integrator_,
                      "explicit design integrator: euler, rk4 or adaptive");
  jacobian_option_ = cmd->add_option(
      "--jacobian", jacobian_, "Jacobians: analytic, numeric or autodiff");
  cmd->add_option("--set", sets_,
                  "override a scenario field by dotted path, e.g. --set T=0.1 "
                  "--set solver.k_max=10000 (repeatable)");
}

std::vector<ScenarioOverride> ScenarioFlags::Overrides() const {
  std::vector<ScenarioOverride> overrides;
  // A flag given with an empty value ("--solver ''") is applied too, so
  // validation reports it rather than silently using the file's value.
  auto flag = [&](const CLI::Option* option, const std::string& value,
                  const char* path) {
    if (option != nullptr && option->count() > 0) {
      overrides.push_back({path, value.empty() ? "''" : value});
    }
  };
  flag(controller_option_, controller_, kControllerDesignPath);
  flag(solver_option_, solver_, kSolverNamePath);
  flag(integrator_option_, integrator_, kIntegratorPath);
  flag(jacobian_option_, jacobian_, kJacobianPath);
  for (const std::string& s : sets_) overrides.push_back(ParseOverride(s));
  return overrides;
}

}  // namespace herdbench::cli
