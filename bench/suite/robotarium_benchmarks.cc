// closed_loop/robotarium/<experiment>/...: the Robotarium emulation of the
// paper's Sec. V (scenarios/robotarium/), one whole run per iteration
// (scenario build, initialisation, experiment, metrics), as the scenario
// files give them:
//   closed_loop/robotarium/<exp>/explicit/euler/T:33        (the authors'
//   design) closed_loop/robotarium/<exp>/implicit/<solver>/<profile>/T:33
// The implicit runs use the scenario's solver settings (k_max 20,
// residual tolerance 1e-3 m/s) with each backend under the warm-start
// profile (the slow backends on fig5a only), and for every backend a
// per-solve time limit of one sample time (kSolveTimeLimit): a solve that
// runs longer has missed its deadline on the robot, and without a limit
// nlopt-slsqp loops without end inside one call on some fig5b samples
// (NLopt checks its maxtime between evaluations). Counters: those of the
// closed_loop family plus the Robotarium checks (samples), the barrier activity
// and the initialisation time.

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "bench/benchmark_names.h"
#include "bench/suite/benchmark_suite.h"
#include "bench/suite/problem_sets.h"
#include "bench/suite/run_metric_counters.h"
#include <herdbench/sim/experiment/experiment.h>
#include <herdbench/sim/metrics/metric_schema.h>
#include <herdbench/sim/scenario/scenario_file.h>
#include <herdbench/solvers/solver_registry.h>

namespace herdbench::bench {
namespace {

/// T of every scenarios/robotarium experiment (the names' T:33), s.
constexpr char kSolveTimeLimit[] = "0.033";

struct RobotariumCase {
  std::string experiment;  // e.g. fig5a
  std::vector<ScenarioOverride> overrides;
};

/// The shared closed-loop counters (run_metric_counters.h) and the
/// Robotarium checks, barrier activity and initialisation.
void SetCounters(benchmark::State& state, const Scenario& s,
                 const ExperimentResult& r) {
  using metrics::CounterName;
  using metrics::Metric;
  SetRunMetricCounters(state, s, r, ClosedLoopFamily::kRobotarium);
  auto& c = state.counters;
  c[CounterName(Metric::kOutsideArena)] =
      static_cast<double>(r.robot.checks.outside_arena);
  c[CounterName(Metric::kTooClose)] =
      static_cast<double>(r.robot.checks.too_close);
  c[CounterName(Metric::kWheelLimit)] =
      static_cast<double>(r.robot.checks.wheel_limit);
  c[CounterName(Metric::kBarrierActiveFraction)] =
      r.robot.barrier_active_fraction;
  c[CounterName(Metric::kBarrierFailures)] =
      static_cast<double>(r.robot.barrier_failures);
  c[CounterName(Metric::kInitialisationTime)] = r.robot.initialisation_time_s;
  c[CounterName(Metric::kMinPairDistance)] = r.robot.min_pair_distance;
}

void RunRobotarium(benchmark::State& state, const RobotariumCase& c) {
  const std::optional<Scenario> loaded =
      LoadRunnableScenario(state, "robotarium/" + c.experiment, c.overrides);
  if (!loaded) return;
  const Scenario& scenario = *loaded;
  ExperimentResult result;
  for (auto _ : state) result = RunExperiment(scenario);
  SetCounters(state, scenario, result);
  state.SetLabel(result.solver_library);
}

int Register(const std::string& name, RobotariumCase c, int repetitions) {
  benchmark::RegisterBenchmark(name.c_str(), RunRobotarium, std::move(c))
      ->Iterations(1)
      ->Repetitions(repetitions)
      ->Unit(benchmark::kMillisecond);
  return 1;
}

}  // namespace

int RegisterRobotariumBenchmarks(const SuiteConfig& config) {
  int count = 0;
  const std::string profile = bench_names::kProfiles[0];  // warm-start
  for (const char* exp : bench_names::kRobotariumExperiments) {
    count += Register(bench_names::RobotariumExplicit(exp),
                      {exp, {{"controller.design", "explicit"}}},
                      config.closed_loop_repetitions);
    // Quick runs keep the authors' design and the paper's LM family only;
    // the slow backends (SuiteConfig::single_repetition_solvers: one
    // 2000-sample fig5a run with ipopt takes 45-85 s here) run fig5a only.
    for (const std::string& solver : config.solvers) {
      if (config.quick && solver != "lm" && solver != "lm-adaptive") continue;
      if (config.RepetitionsOf(solver, 2) == 1 && std::string(exp) != "fig5a")
        continue;
      count += Register(bench_names::RobotariumImplicit(exp, solver, profile),
                        {exp,
                         {{"controller.design", "implicit"},
                          {"solver.name", solver},
                          {"solver.profile", profile},
                          {"solver.time_limit", kSolveTimeLimit}}},
                        1);
    }
    // The recommended tracked configuration on the same experiment (full
    // runs), with the family's per-solve time limit.
    if (!config.quick) {
      std::vector<ScenarioOverride> tracked = {
          {"controller.design", "implicit"},
          {"solver.profile", profile},
          {"solver.time_limit", kSolveTimeLimit}};
      std::string solver = "lm";
      for (const auto& [path, value] : config.tracking_recommended) {
        tracked.push_back({path, value});
        if (path == "solver.name") solver = value;
      }
      count += Register(bench_names::TrackingRobotarium(exp, solver),
                        {exp, std::move(tracked)}, 1);
    }
  }
  return count;
}

}  // namespace herdbench::bench
