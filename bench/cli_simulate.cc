// `herdbench simulate SCENARIO ...`: one closed-loop run, written to
// DIR/trajectory.csv and DIR/summary.json, summarised on one line.
#include <cstdio>
#include <memory>

#include "bench/cli_commands.h"
#include "sim/atomic_file.h"
#include "sim/experiment.h"
#include "sim/run_outputs.h"
#include "sim/scenario_file.h"

namespace herdbench::cli {
namespace {

struct SimulateArgs {
  std::string scenario;
  std::string controller, solver, integrator, jacobian;
  std::vector<std::string> sets;
  std::string out;
};

}  // namespace

std::string Slug(const std::string& name) {
  std::string out;
  for (char c : name) out += (c == '/' || c == ' ') ? '-' : c;
  return out;
}

Command AddSimulateCommand(CLI::App& app) {
  auto args = std::make_shared<SimulateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "simulate", "Run one scenario in closed loop and write its trajectory "
                  "and summary");
  cmd->add_option("SCENARIO", args->scenario,
                  "scenario file, or a name under scenarios/ such as "
                  "paper/table1-inverse")
      ->required();
  cmd->add_option("--controller", args->controller,
                  "design: implicit or explicit (default: the scenario's)");
  cmd->add_option("--solver", args->solver,
                  "root solver of the implicit design (see `herdbench list`)");
  cmd->add_option("--integrator", args->integrator,
                  "explicit design integrator: euler, rk4 or adaptive");
  cmd->add_option("--jacobian", args->jacobian,
                  "Jacobians: analytic, numeric or autodiff");
  cmd->add_option("--set", args->sets,
                  "override a scenario field by dotted path, e.g. --set T=0.1 "
                  "--set solver.k_max=10000 (repeatable)");
  cmd->add_option("--out", args->out,
                  "output folder (default: out/<scenario>/<design>-<solver or "
                  "integrator>)");
  return [args]() {
    std::vector<ScenarioOverride> overrides;
    auto flag = [&](const std::string& value, const char* path) {
      if (!value.empty()) overrides.push_back({path, value});
    };
    flag(args->controller, "controller.design");
    flag(args->solver, "solver.name");
    flag(args->integrator, "controller.integrator");
    flag(args->jacobian, "controller.jacobian");
    for (const std::string& s : args->sets) overrides.push_back(ParseOverride(s));
    const std::string path = ResolveScenarioPath(args->scenario);
    const Scenario scenario = LoadScenario(path, overrides);
    const bool is_explicit = scenario.controller.design == "explicit";
    const std::string out =
        !args->out.empty()
            ? args->out
            : "out/" + Slug(scenario.name) + "/" + scenario.controller.design +
                  "-" + (is_explicit ? scenario.controller.integrator
                                     : scenario.solver.name);
    PrepareOutputDirectory(out);  // fail before the run, not after
    const ExperimentResult result = RunExperiment(scenario);
    WriteRunOutputs(out, scenario, result);
    std::printf("%s -> %s\n", FormatOneLineSummary(scenario, result).c_str(),
                out.c_str());
    return 0;
  };
}

}  // namespace herdbench::cli
