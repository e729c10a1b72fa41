// closed_loop/...: one whole closed-loop run per iteration (scenario build,
// simulation, metrics).
//
// Table II (closed_loop/<scenario>/implicit/<solver>/<profile>/T:<ms>): the
// comparison's protocol on the Table I scenario files, T replaced, k_max
// removed (capped at SuiteConfig::iteration_cap), residual tolerance and
// epsilon from SuiteConfig (1e-3 m/s, 1e-6), every backend stopping on the
// residual test (lm included), under each settings profile. Explicit runs
// and the Fig. 4 run use the scenario files as written (the paper's
// protocol).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "bench/benchmark_names.h"
#include "bench/suite/benchmark_suite.h"
#include "bench/suite/comparison_overrides.h"
#include "bench/suite/per_solve_stats.h"
#include "bench/suite/problem_sets.h"
#include "bench/suite/run_metric_counters.h"
#include <herdbench/sim/experiment/experiment.h>
#include <herdbench/sim/scenario/scenario_file.h>
#include <herdbench/solvers/solver_registry.h>

namespace herdbench::bench {
namespace {

struct ClosedLoopCase {
  std::string scenario_path;  // e.g. paper/table1-inverse
  std::vector<ScenarioOverride> overrides;
  /// Non-empty: registered but not run in this mode (the reason).
  std::string skip_reason;
};

/// The shared closed-loop counters (run_metric_counters.h), the run totals
/// of the evaluations and the shares of samples per stopping test and
/// status.
void SetCounters(benchmark::State& state, const Scenario& s,
                 const ExperimentResult& r) {
  SetRunMetricCounters(state, s, r, ClosedLoopFamily::kClosedLoop);
  long residual_evals = 0, jacobian_evals = 0;
  for (const SolveReport& rep : r.trajectory.reports) {
    residual_evals += rep.residual_evaluations;
    jacobian_evals += rep.jacobian_evaluations;
  }
  auto& c = state.counters;
  c[bench_names::counter::kResidualEvals] = static_cast<double>(residual_evals);
  c[bench_names::counter::kJacobianEvals] = static_cast<double>(jacobian_evals);
  const double samples = static_cast<double>(r.trajectory.reports.size());
  std::map<std::string, double> stopped, statuses;
  for (const auto& [label, count] : r.metrics.stopped_by) {
    stopped[label] = count;
  }
  for (const SolveReport& rep : r.trajectory.reports) {
    statuses[std::string(ToString(rep.status))] += 1.0;
  }
  SetShareCounters(state, bench_names::kStoppedByPrefix, stopped, samples);
  SetShareCounters(state, bench_names::kStatusPrefix, statuses, samples);
}

void RunClosedLoop(benchmark::State& state, const ClosedLoopCase& c) {
  if (!c.skip_reason.empty()) {
    state.SkipWithError(c.skip_reason.c_str());
    return;
  }
  const std::optional<Scenario> loaded =
      LoadRunnableScenario(state, c.scenario_path, c.overrides);
  if (!loaded) return;
  const Scenario& scenario = *loaded;
  ExperimentResult result;
  for (auto _ : state) {
    // The result feeds the counters below, so the run cannot be optimised
    // away. (No DoNotOptimize on a double here: with GCC 12, 1.7.1's "+r,m"
    // constraint garbled the value it was given.)
    result = RunExperiment(scenario);
  }
  SetCounters(state, scenario, result);
  state.SetLabel(result.solver_library);
}

int Register(const std::string& name, ClosedLoopCase c, int repetitions) {
  benchmark::RegisterBenchmark(name.c_str(), RunClosedLoop, std::move(c))
      ->Iterations(1)
      ->Repetitions(repetitions)
      ->Unit(benchmark::kMillisecond);
  return 1;
}

}  // namespace

int RegisterClosedLoopBenchmarks(const SuiteConfig& config) {
  int count = 0;
  const std::string cap = std::to_string(config.iteration_cap);
  // Table II: both Table I scenarios, implicit, T in {10, 100, 500} ms,
  // every backend under each settings profile.
  for (const char* stem : {"table1-inverse", "table1-exponential"}) {
    for (const std::string& solver : config.solvers) {
      for (const char* profile : bench_names::kProfiles) {
        for (double T : {0.01, 0.1, 0.5}) {
          const int T_ms = static_cast<int>(std::lround(T * 1000));
          const std::vector<ScenarioOverride> overrides =
              ComparisonOverrides(config, solver, profile, T);
          ClosedLoopCase c{std::string("paper/") + stem, overrides, ""};
          if (config.SkipsClosedLoop(solver, T_ms)) {
            c.skip_reason =
                "not run in --quick mode: one closed loop of this backend at "
                "this T takes tens of seconds "
                "(SuiteConfig::quick_skipped_closed_loops)";
          }
          count += Register(
              bench_names::TableII(stem, solver, profile, T_ms), std::move(c),
              config.RepetitionsOf(solver, config.closed_loop_repetitions));
        }
      }
    }
    // The explicit design with each integrator at the paper's T.
    for (const char* integrator : {"euler", "rk4", "adaptive"}) {
      const std::string name =
          bench_names::ClosedLoopExplicit(stem, integrator, 10);
      count += Register(name,
                        {std::string("paper/") + stem,
                         {{"controller.design", "explicit"},
                          {"controller.integrator", integrator}},
                         ""},
                        config.closed_loop_repetitions);
    }
  }
  // The root-tracking grid's configurations, one unperturbed closed loop
  // each on the scenario file as written (full runs only; the report shows
  // each backend's best Monte Carlo configuration).
  if (!config.quick) {
    for (const char* stem : {"table1-inverse", "table1-exponential"}) {
      for (const TrackingConfiguration& t : TrackingGrid(config)) {
        const std::string limit(ToString(t.step_limit));
        count += Register(
            bench_names::TrackingClosedLoop(stem, t.solver, t.predictor, limit),
            {std::string("paper/") + stem,
             {{"solver.name", t.solver},
              {"controller.predictor", t.predictor},
              {"controller.step_limit", limit}},
             ""},
            1);
      }
    }
  }
  // Fig. 4: the time-varying reference, 500 s, both designs.
  count +=
      Register(bench_names::ClosedLoopImplicit("fig4-time-varying", "lm", 10),
               {"paper/fig4-time-varying",
                {{"controller.design", "implicit"},
                 {"solver.name", "lm"},
                 {"solver.k_max", cap}},
                ""},
               config.closed_loop_repetitions);
  count += Register(
      bench_names::ClosedLoopExplicit("fig4-time-varying", "euler", 10),
      {"paper/fig4-time-varying",
       {{"controller.design", "explicit"}, {"controller.integrator", "euler"}},
       ""},
      config.closed_loop_repetitions);
  return count;
}

}  // namespace herdbench::bench
