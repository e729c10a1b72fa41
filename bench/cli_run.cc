// `herdbench run`: the main job. For now: every paper scenario, implicit
// design with `lm` and explicit design with `euler` (the reference
// protocol), outputs under out/run/, and a summary table. Exit 1 when a run
// misses its success criterion.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "bench/cli_commands.h"
#include "sim/atomic_file.h"
#include "sim/experiment.h"
#include "sim/run_outputs.h"
#include "sim/scenario_file.h"

namespace herdbench::cli {
namespace {

namespace fs = std::filesystem;

struct RunArgs {
  std::string out = "out/run";
};

std::vector<std::string> PaperScenarios() {
  std::vector<std::string> names;
  const fs::path dir = fs::path(ScenariosDirectory()) / "paper";
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (entry.path().extension() == ".yaml") {
      names.push_back("paper/" + entry.path().stem().string());
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

Command AddRunCommand(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand(
      "run", "Main job: simulate every paper scenario with both designs and "
             "print a summary table");
  cmd->add_option("--out", args->out, "output folder (default out/run)");
  return [args]() {
    PrepareOutputDirectory(args->out);
    std::printf("%-34s %-9s %-7s %-8s %12s %9s %10s %12s %9s\n", "scenario",
                "design", "method", "success", "final_err_m", "k_mean",
                "eta_mean", "tau_mean_us", "wall_s");
    int misses = 0;
    for (const std::string& name : PaperScenarios()) {
      for (const char* design : {"implicit", "explicit"}) {
        const Scenario s = LoadScenario(ResolveScenarioPath(name),
                                        {{"controller.design", design}});
        const auto start = std::chrono::steady_clock::now();
        const ExperimentResult r = RunExperiment(s);
        const double wall = std::chrono::duration<double>(
                                std::chrono::steady_clock::now() - start)
                                .count();
        const std::string method =
            s.controller.design == "explicit" ? r.integrator : r.solver_name;
        const std::string dir =
            args->out + "/" + Slug(s.name) + "/" + design + "-" + method;
        PrepareOutputDirectory(dir);
        WriteRunOutputs(dir, s, r);
        const RunMetrics& m = r.metrics;
        misses += m.success ? 0 : 1;
        std::printf("%-34s %-9s %-7s %-8s %12.3e %9.3f %10.3e %12.3f %9.2f\n",
                    s.name.c_str(), design, method.c_str(),
                    m.success ? "yes" : "NO", m.final_error_max, m.k_mean,
                    m.eta_mean, m.tau_mean_s * 1e6, wall);
        std::fflush(stdout);
      }
    }
    std::printf("\nOutputs: %s/<scenario>/<design>-<method>/{trajectory.csv,"
                "summary.json}\n",
                args->out.c_str());
    return misses == 0 ? 0 : 1;
  };
}

}  // namespace herdbench::cli
