// `herdbench simulate SCENARIO ...`: one closed-loop run, written to
// DIR/trajectory.csv and DIR/summary.json, summarised on one line.
#include <unistd.h>

#include <cctype>
#include <cstdio>
#include <memory>

#include "apps/cli_commands.h"
#include "apps/cli_scenario_flags.h"
#include <herdbench/sim/output/simulate_into_folder.h>
#include <herdbench/sim/scenario/scenario_file.h>

namespace herdbench::cli {
namespace {

struct SimulateArgs {
  std::string scenario;
  ScenarioFlags flags;
  std::string out;
};

}  // namespace

std::string Slug(const std::string& name) {
  // One safe path component: letters, digits and -_.+ kept, anything else
  // (a '/', a space, a control character, non-ASCII) becomes '-'; a result
  // that is empty or starts with '.' (".", "..", a hidden name) is prefixed
  // with '_', so the default output folder always stays under out/.
  std::string out;
  for (char c : name) {
    const unsigned char b = static_cast<unsigned char>(c);
    const bool keep =
        std::isalnum(b) != 0 || c == '-' || c == '_' || c == '.' || c == '+';
    out += keep && b < 0x80 ? c : '-';
  }
  if (out.size() > 100) out.resize(100);
  if (out.empty() || out[0] == '.') out.insert(out.begin(), '_');
  return out;
}

Command AddSimulateCommand(CLI::App& app) {
  auto args = std::make_shared<SimulateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "simulate",
      "Run one scenario in closed loop and write its trajectory "
      "and summary");
  cmd->add_option("SCENARIO", args->scenario,
                  "scenario file, or a name under scenarios/ such as "
                  "paper/table1-inverse")
      ->required();
  args->flags.AddTo(cmd);
  CLI::Option* out_option = cmd->add_option(
      "--out", args->out,
      "output folder (default: out/<scenario>/<design>-<solver or "
      "integrator>)");
  return [args, out_option]() {
    const std::vector<ScenarioOverride> overrides = args->flags.Overrides();
    const std::string path = ResolveScenarioPath(args->scenario);
    const Scenario scenario = LoadScenario(path, overrides);
    const bool is_explicit =
        scenario.controller.design == ControllerDesign::kExplicit;
    const std::string out =
        out_option->count() > 0  // an empty --out is refused below
            ? args->out
            : "out/" + Slug(scenario.name) + "/" +
                  Slug(std::string(ToString(scenario.controller.design)) + "-" +
                       (is_explicit ? std::string(ToString(
                                          scenario.controller.integrator))
                                    : scenario.solver.name));
    // A progress line on stderr for runs of more than a few seconds, only
    // when stderr is a terminal (logs and pipes get the one result line).
    const std::string line = SimulateIntoFolder(
        scenario, out, ::isatty(STDERR_FILENO) ? stderr : nullptr);
    std::printf("%s -> %s\n", line.c_str(), out.c_str());
    return 0;
  };
}

}  // namespace herdbench::cli
