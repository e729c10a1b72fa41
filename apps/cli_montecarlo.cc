// `herdbench montecarlo SCENARIO --runs N --seed S ... --out DIR`: N
// closed-loop runs of a scenario from perturbed initial positions, in worker
// processes, written to DIR/montecarlo.json (docs/contracts.md).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "apps/cli_commands.h"
#include "apps/cli_scenario_flags.h"
#include "apps/cli_seed.h"
#include "apps/progress_line.h"
#include <herdbench/sim/experiment/experiment.h>
#include <herdbench/sim/montecarlo/monte_carlo.h>
#include <herdbench/sim/montecarlo/monte_carlo_file.h>
#include <herdbench/sim/output/atomic_file.h>
#include <herdbench/sim/scenario/scenario_file.h>
#include <herdbench/sim/text/text_safety.h>

namespace herdbench::cli {
namespace {

struct MonteCarloArgs {
  std::string scenario;
  int runs = 0;
  std::string seed;
  double perturb = 0.3;
  std::string shard = "1/1";
  int run_cpu_limit_s = 0;
  int jobs = DefaultMonteCarloJobs();
  ScenarioFlags flags;
  std::string out;
};

std::string Number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", v);
  return text;
}

/// "<value> <unit>", or `none` when there is no value.
std::string OptionalNumber(const std::optional<double>& v, const char* unit,
                           const char* none) {
  if (!v) return none;
  return *unit != '\0' ? Number(*v) + " " + unit : Number(*v);
}

std::uint64_t ParseSeed(const std::string& text) {
  const std::optional<std::uint64_t> seed = ParseSeedText(text);
  if (!seed) throw MonteCarloError(SeedErrorMessage(text));
  return *seed;
}

int Run(const MonteCarloArgs& args) {
  MonteCarloSettings settings;
  settings.runs = args.runs;
  settings.seed = ParseSeed(args.seed);
  settings.perturb = args.perturb;
  settings.shard = ParseMonteCarloShard(args.shard);
  settings.run_cpu_limit_s = args.run_cpu_limit_s;
  ValidateMonteCarloSettings(settings);
  if (args.jobs < 1) {
    throw MonteCarloError("--jobs: expected a whole number >= 1, got " +
                          std::to_string(args.jobs));
  }
  const std::vector<ScenarioOverride> overrides = args.flags.Overrides();
  const Scenario scenario =
      LoadScenario(ResolveScenarioPath(args.scenario), overrides);
  const bool is_explicit =
      scenario.controller.design == ControllerDesign::kExplicit;
  const std::string method =
      std::string(ToString(scenario.controller.design)) + "/" +
      (is_explicit ? std::string(ToString(scenario.controller.integrator))
                   : scenario.solver.name);
  // Everything that can be refused is refused before the runs: the settings
  // above, the scenario and its solver options (Build), the output folder.
  Experiment::Build(scenario);
  PrepareOutputDirectory(args.out);
  const std::string path = args.out + "/montecarlo.json";
  CheckOutputFile(path);

  const MonteCarloRunRange range = ShardRunRange(settings.runs, settings.shard);
  const int jobs = std::min(args.jobs, range.size());
  std::fprintf(stderr,
               "herdbench montecarlo: %s %s, %d of %d runs (%d-%d, shard "
               "%d/%d), seed %llu, perturb %s m, %d worker%s\n",
               Excerpt(scenario.name, 100).c_str(), method.c_str(),
               range.size(), settings.runs, range.first, range.end - 1,
               settings.shard.index, settings.shard.count,
               static_cast<unsigned long long>(settings.seed),
               Number(settings.perturb).c_str(), jobs,
               jobs == 1 && settings.run_cpu_limit_s == 0 ? " (this process)"
               : jobs == 1                                ? " process"
                                                          : " processes");
  if (settings.run_cpu_limit_s > 0) {
    std::fprintf(stderr,
                 "herdbench montecarlo: a run that uses %d CPU s is stopped "
                 "and counted as failed\n",
                 settings.run_cpu_limit_s);
  }
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&start]() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                         start)
        .count();
  };
  const MonteCarloResult result = RunMonteCarlo(
      scenario, settings, jobs,
      [&](const MonteCarloRow& row, int done, int total) {
        std::fprintf(stderr,
                     "%s run %-5d %-11s final_error_max=%s m "
                     "settling=%s k_mean=%s failures=%d\n",
                     ProgressStamp(done, total, elapsed(),
                                   static_cast<double>(done) / total)
                         .c_str(),
                     row.run, std::string(ToString(row.failure_class)).c_str(),
                     Number(row.final_error_max).c_str(),
                     OptionalNumber(row.settling_time_s, "s", "never").c_str(),
                     Number(row.k_mean).c_str(), row.failures);
        std::fflush(stderr);
      });
  WriteFileAtomically(
      path, FormatMonteCarloJson(scenario, overrides, settings, result));
  const MonteCarloAggregate a = AggregateMonteCarlo(result.rows);
  std::fprintf(stderr,
               "herdbench montecarlo: %d runs in %.0f s (%.3g CPU s per run)\n",
               a.runs, elapsed(), result.cpu_seconds / a.runs);
  std::printf(
      "%s: %s success %d/%d = %s (95 %% Wilson interval %s-%s), settled "
      "and stayed %d/%d, median final_error_max=%s settling=%s k_mean=%s "
      "-> %s\n",
      Excerpt(scenario.name, 100).c_str(), method.c_str(), a.successes, a.runs,
      Number(a.success_rate).c_str(), Number(a.success_ci95.low).c_str(),
      Number(a.success_ci95.high).c_str(), a.stayed_successes, a.runs,
      OptionalNumber(a.median_final_error_max, "m", "n/a").c_str(),
      OptionalNumber(a.median_settling_time_s, "s", "never").c_str(),
      OptionalNumber(a.median_k_mean, "", "n/a").c_str(), path.c_str());
  return 0;
}

}  // namespace

Command AddMonteCarloCommand(CLI::App& app) {
  auto args = std::make_shared<MonteCarloArgs>();
  CLI::App* cmd = app.add_subcommand(
      "montecarlo",
      "Run a scenario N times in closed loop from perturbed initial "
      "positions (in parallel) and write DIR/montecarlo.json with every run "
      "and the success rate");
  cmd->add_option("SCENARIO", args->scenario,
                  "scenario file, or a name under scenarios/ such as "
                  "paper/table1-inverse")
      ->required();
  cmd->add_option("--runs", args->runs, "runs of the whole experiment (>= 1)")
      ->required();
  cmd->add_option("--seed", args->seed,
                  "seed of the experiment; run i uses a seed derived from "
                  "(seed, i)")
      ->required();
  cmd->add_option("--perturb", args->perturb,
                  "radius (m) of the disc in which every initial evader and "
                  "herder position is moved, uniformly (default 0.3)");
  args->flags.AddTo(cmd);
  cmd->add_option("--shard", args->shard,
                  "run only the K-th of N contiguous blocks of the runs, "
                  "K/N (default 1/1); join the files with herdbench merge");
  cmd->add_option("--run-cpu-limit", args->run_cpu_limit_s,
                  "CPU seconds a run may use; a run that reaches it is "
                  "stopped and counted as failed (cpu_limited in its row), "
                  "for libraries that can loop inside one call (default 0: "
                  "no limit)");
  cmd->add_option("--jobs", args->jobs,
                  "worker processes (default: the number of CPUs); the file "
                  "does not depend on it");
  cmd->add_option("--out", args->out, "output folder for montecarlo.json")
      ->required();
  return [args]() {
    try {
      return Run(*args);
    } catch (const MonteCarloError& e) {
      std::fprintf(stderr, "herdbench: error: %s\n",
                   Excerpt(e.what(), 2000).c_str());
      return 2;
    }
  };
}

}  // namespace herdbench::cli
