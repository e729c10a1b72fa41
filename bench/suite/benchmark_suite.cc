#include "bench/suite/benchmark_suite.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <thread>

#include "bench/benchmark_names.h"
#include <herdbench/control/implicit_controller.h>
#include <herdbench/sim/build_info.h>
#include <herdbench/solvers/solver_registry.h>

#ifndef HERDBENCH_COMPILER
#define HERDBENCH_COMPILER "unknown"
#endif
#ifndef HERDBENCH_CXX_FLAGS
#define HERDBENCH_CXX_FLAGS "unknown"
#endif
#ifndef HERDBENCH_BUILD_TYPE
#define HERDBENCH_BUILD_TYPE "unknown"
#endif
#ifndef HERDBENCH_BENCHMARK_VERSION
#define HERDBENCH_BENCHMARK_VERSION "unknown"
#endif

namespace herdbench::bench {

SuiteConfig DefaultSuiteConfig(bool quick) {
  SuiteConfig c;
  c.quick = quick;
  c.repetitions = quick ? 1 : 3;
  c.closed_loop_repetitions = quick ? 1 : 3;
  c.replay_stride = quick ? 5 : 1;
  c.min_time = quick ? 0.05 : 0.2;
  c.iteration_cap = 1000;
  c.solvers = RegisteredSolverNames();
  c.montecarlo_runs = quick ? 10 : 50;
  return c;
}

int RegisterSuite(const SuiteConfig& config) {
  int count = 0;
  count += RegisterClosedLoopBenchmarks(config);
  count += RegisterReplayBenchmarks(config);
  count += RegisterJacobianBenchmarks(config);
  count += RegisterScalingBenchmarks(config);
  count += RegisterDirectCallBenchmarks(config);
  count += RegisterQpBarrierBenchmarks(config);
  count += RegisterFloorBenchmarks(config);
  count += RegisterMonteCarloBenchmarks(config);
  count += RegisterTrackingBenchmarks(config);
  count += RegisterRobotariumBenchmarks(config);
  count += RegisterTestSetBenchmarks(config);
  return count;
}

std::string CpuModel() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon == std::string::npos) break;
      std::string value = line.substr(colon + 1);
      const auto first = value.find_first_not_of(" \t");
      return first == std::string::npos ? "unknown" : value.substr(first);
    }
  }
  return "unknown";
}

std::string MachineSlug() {
  std::string slug;
  bool dash = false;
  for (char ch : CpuModel()) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (std::isalnum(c)) {
      slug += static_cast<char>(std::tolower(c));
      dash = false;
    } else if (!dash && !slug.empty()) {
      slug += '-';
      dash = true;
    }
  }
  // Drop the frequency and noise words that add nothing to identity.
  for (const std::string word : {"-cpu", "-processor"}) {
    for (auto pos = slug.find(word); pos != std::string::npos;
         pos = slug.find(word)) {
      slug.erase(pos, word.size());
    }
  }
  while (!slug.empty() && slug.back() == '-') slug.pop_back();
  if (slug.empty()) slug = "unknown-cpu";
  const unsigned cores = std::thread::hardware_concurrency();
  return slug + "-" + std::to_string(cores == 0 ? 1 : cores) + "c";
}

std::string GitCommit() {
  return BuildCommit();
}

std::string FormatMilliseconds(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", seconds * 1e3);
  return text;
}

namespace {

/// "settings:<backend>:<profile>" = "option=value;..." for both profiles:
/// the backend options each profile runs with (given none, on a 4 x 4
/// system), for the report's settings table.
void AddSettingsContext(const std::string& name, RootSolver& solver) {
  if (!solver.available()) return;
  for (const char* profile : bench_names::kProfiles) {
    CommonOptions common;
    if (!ParseSettingsProfile(profile, &common.profile)) continue;
    try {
      solver.Setup({4, 4}, common);
    } catch (const std::exception&) {
      continue;
    }
    std::string text;
    for (const auto& [option, value] : solver.effective_options()) {
      text += (text.empty() ? "" : ";") + option + "=" + value;
    }
    benchmark::AddCustomContext(
        std::string(bench_names::kSettingsContextPrefix) + name + ":" + profile,
        text);
  }
}

}  // namespace

void AddSuiteContext(const SuiteConfig& config) {
  benchmark::AddCustomContext("herdbench_commit", BuildCommit());
  benchmark::AddCustomContext("compiler", HERDBENCH_COMPILER);
  benchmark::AddCustomContext("cxx_flags", HERDBENCH_CXX_FLAGS);
  benchmark::AddCustomContext("build_type", HERDBENCH_BUILD_TYPE);
  benchmark::AddCustomContext("benchmark_library",
                              "Google Benchmark " HERDBENCH_BENCHMARK_VERSION);
  benchmark::AddCustomContext("cpu_model", CpuModel());
  benchmark::AddCustomContext("machine", MachineSlug());
  benchmark::AddCustomContext("suite_mode", config.quick ? "quick" : "full");
  benchmark::AddCustomContext("suite_repetitions",
                              std::to_string(config.repetitions));
  benchmark::AddCustomContext("suite_closed_loop_repetitions",
                              std::to_string(config.closed_loop_repetitions));
  benchmark::AddCustomContext("suite_min_time_s",
                              std::to_string(config.min_time));
  benchmark::AddCustomContext("replay_stride",
                              std::to_string(config.replay_stride));
  benchmark::AddCustomContext("iteration_cap",
                              std::to_string(config.iteration_cap));
  char text[64];
  std::snprintf(text, sizeof text, "%g", config.residual_tolerance);
  benchmark::AddCustomContext("residual_tolerance", text);
  std::snprintf(text, sizeof text, "%g", config.step_tolerance);
  benchmark::AddCustomContext("step_tolerance", text);
  benchmark::AddCustomContext("profiles", "warm-start,library-defaults");
  std::string single;
  for (const std::string& name : config.single_repetition_solvers) {
    single += (single.empty() ? "" : ",") + name;
  }
  benchmark::AddCustomContext("single_repetition_solvers", single);
  std::string solvers;
  for (const std::string& name : config.solvers) {
    solvers += (solvers.empty() ? "" : ",") + name;
    const auto solver = MakeRootSolver(name);
    if (solver) {
      benchmark::AddCustomContext(
          "library:" + name,
          solver->available() ? solver->library_version() : "not built in");
      AddSettingsContext(name, *solver);
    }
  }
  benchmark::AddCustomContext("solvers", solvers);
  benchmark::AddCustomContext("montecarlo_runs",
                              std::to_string(config.montecarlo_runs));
  benchmark::AddCustomContext("tracking_runs",
                              std::to_string(config.tracking_runs));
  std::snprintf(text, sizeof text, "%g", config.montecarlo_perturb);
  benchmark::AddCustomContext("montecarlo_perturb", text);
  benchmark::AddCustomContext("montecarlo_seed",
                              std::to_string(config.montecarlo_seed));
  std::string not_run;
  for (const SuiteConfig::MonteCarloNotRun& c : config.montecarlo_not_run) {
    not_run += (not_run.empty() ? "" : ",") + std::string(c.solver) +
               (*c.profile ? std::string("/") + c.profile : "");
  }
  benchmark::AddCustomContext("montecarlo_not_run", not_run);
  std::string radii;
  for (double r : config.montecarlo_sweep_radii) {
    std::snprintf(text, sizeof text, "%g", r);
    radii += (radii.empty() ? "" : ",") + std::string(text);
  }
  benchmark::AddCustomContext("montecarlo_sweep_radii", radii);
  benchmark::AddCustomContext(
      "montecarlo_run_cpu_limit_s",
      std::to_string(config.montecarlo_run_cpu_limit_s));
}

std::vector<TrackingConfiguration> TrackingGrid(const SuiteConfig& config) {
  std::vector<TrackingConfiguration> grid;
  for (const std::string& solver : config.tracking_solvers) {
    if (std::find(config.solvers.begin(), config.solvers.end(), solver) ==
        config.solvers.end()) {
      continue;
    }
    const auto made = MakeRootSolver(solver);
    if (!made || !made->available()) continue;
    for (const std::string& predictor : config.tracking_predictors) {
      for (const StepLimit limit : kStepLimits) {
        if (TakesStepLimit(made->capabilities(), limit)) {
          grid.push_back({solver, predictor, limit});
        }
      }
    }
  }
  return grid;
}

}  // namespace herdbench::bench
