// montecarlo/...: one iteration = a whole Monte Carlo experiment, N
// closed-loop runs of a Table I scenario from initial positions perturbed
// uniformly in a disc of SuiteConfig::montecarlo_perturb metres, seeded per
// run (sim/montecarlo/monte_carlo.h), in worker processes.
//
// montecarlo/<scenario>/implicit/<solver>/<profile>: Table II's protocol at
// T = 10 ms (ComparisonOverrides). montecarlo/<scenario>/explicit/
// <integrator>: the scenario file as written, as closed_loop/'s explicit
// runs. Every row has the same N (SuiteConfig::montecarlo_runs) and the same
// seeds; the rows of SuiteConfig::montecarlo_not_run are registered but not
// run. .../perturb:<r>: the same at the sweep's other radii
// (SuiteConfig::montecarlo_sweep_radii) for euler and the sweep's solvers.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "bench/benchmark_names.h"
#include "bench/suite/benchmark_suite.h"
#include "bench/suite/comparison_overrides.h"
#include "bench/suite/problem_sets.h"
#include <herdbench/sim/metrics/metric_schema.h>
#include <herdbench/sim/montecarlo/monte_carlo.h>
#include <herdbench/sim/montecarlo/monte_carlo_aggregate.h>
#include <herdbench/sim/scenario/scenario_file.h>
#include <herdbench/solvers/solver_registry.h>

namespace herdbench::bench {
namespace {

struct MonteCarloCase {
  std::string scenario_path;  // e.g. paper/table1-inverse
  std::vector<ScenarioOverride> overrides;
  MonteCarloSettings settings;
  int jobs = 1;
  std::string skip_reason;  // non-empty: not run in this mode
};

/// A median, or -1 when there is none (a NaN would not be JSON).
double OrMinusOne(const std::optional<double>& v) {
  return v ? *v : -1.0;
}

void SetCounters(benchmark::State& state, const Scenario& s,
                 const MonteCarloCase& c, const MonteCarloAggregate& a,
                 double cpu_seconds) {
  using metrics::CounterName;
  using metrics::Metric;
  auto& k = state.counters;
  k[bench_names::counter::kRuns] = a.runs;
  k[bench_names::counter::kSuccesses] = a.successes;
  k[bench_names::counter::kSuccessRate] = a.success_rate;
  k[bench_names::counter::kSuccessCiLow] = a.success_ci95.low;
  k[bench_names::counter::kSuccessCiHigh] = a.success_ci95.high;
  k[bench_names::counter::kStayedSuccesses] = a.stayed_successes;
  k[bench_names::counter::kStayedSuccessRate] = a.stayed_success_rate;
  k[bench_names::counter::kStayedCiLow] = a.stayed_success_ci95.low;
  k[bench_names::counter::kStayedCiHigh] = a.stayed_success_ci95.high;
  k[CounterName(Metric::kStopRuleSuccesses)] = a.stop_rule_successes;
  k[CounterName(Metric::kStopRuleSuccessRate)] = a.stop_rule_success_rate;
  k[CounterName(Metric::kStopRuleCiLow)] = a.stop_rule_success_ci95.low;
  k[CounterName(Metric::kStopRuleCiHigh)] = a.stop_rule_success_ci95.high;
  for (FailureClass fc : kFailureClasses) {
    if (fc == FailureClass::kSuccess) continue;  // = successes
    k[std::string(bench_names::counter::kRunsOfClassPrefix) +
      std::string(ToString(fc))] =
        a.failure_classes[static_cast<std::size_t>(fc)];
  }
  k[CounterName(Metric::kSettledRuns)] = a.settled_runs;
  k[bench_names::counter::kCpuLimitedRuns] = a.cpu_limited_runs;
  k[CounterName(Metric::kRunCpuLimit)] = c.settings.run_cpu_limit_s;
  k[bench_names::counter::kMedianFinalErrorMax] =
      OrMinusOne(a.median_final_error_max);
  k[bench_names::counter::kMedianSettlingTime] =
      OrMinusOne(a.median_settling_time_s);
  k[bench_names::counter::kMedianKMean] = OrMinusOne(a.median_k_mean);
  k[CounterName(Metric::kMedianEtaMean)] = OrMinusOne(a.median_eta_mean);
  k[bench_names::counter::kMedianTauMean] = OrMinusOne(a.median_tau_mean_s);
  k[bench_names::counter::kMedianRootJumpP95] =
      OrMinusOne(a.median_root_jump_p95_m);
  k[bench_names::counter::kMedianSaturatedShare] =
      OrMinusOne(a.median_saturated_share);
  k[bench_names::counter::kMedianBranchSwitches] =
      OrMinusOne(a.median_branch_switches);
  k[CounterName(Metric::kPerturb)] = c.settings.perturb;
  // CPU seconds of one run (mean; all worker processes): the cost of a run,
  // little affected by other load on the machine.
  k[bench_names::counter::kCpuTimePerRun] =
      a.runs > 0 ? cpu_seconds / a.runs : 0.0;
  k[CounterName(Metric::kSampleTime)] = s.T;
  k[CounterName(Metric::kVMax)] = s.v_max;
}

void RunMonteCarloBenchmark(benchmark::State& state, const MonteCarloCase& c) {
  if (!c.skip_reason.empty()) {
    state.SkipWithError(c.skip_reason.c_str());
    return;
  }
  const std::optional<Scenario> loaded =
      LoadRunnableScenario(state, c.scenario_path, c.overrides);
  if (!loaded) return;
  const Scenario& scenario = *loaded;
  MonteCarloResult result;
  for (auto _ : state) {
    try {
      result = RunMonteCarlo(scenario, c.settings, c.jobs);
    } catch (const std::exception& e) {
      // A worker that crashed or a scenario that does not build: an
      // infrastructure failure, not a solver result.
      state.SkipWithError(e.what());
      break;
    }
  }
  if (state.error_occurred()) return;
  SetCounters(state, scenario, c, AggregateMonteCarlo(result.rows),
              result.cpu_seconds);
  state.SetLabel(result.solver_library);
}

int Register(const std::string& name, MonteCarloCase c) {
  benchmark::RegisterBenchmark(name.c_str(), RunMonteCarloBenchmark,
                               std::move(c))
      ->Iterations(1)
      ->Repetitions(1)
      ->Unit(benchmark::kMillisecond);
  return 1;
}

MonteCarloCase MakeCase(const SuiteConfig& config, const std::string& stem,
                        std::vector<ScenarioOverride> overrides,
                        const std::string& not_run_reason, double perturb) {
  MonteCarloCase c;
  c.scenario_path = "paper/" + stem;
  c.overrides = std::move(overrides);
  c.settings.runs = config.montecarlo_runs;
  c.settings.seed = config.montecarlo_seed;
  c.settings.perturb = perturb;
  c.settings.run_cpu_limit_s = config.montecarlo_run_cpu_limit_s;
  c.jobs = config.montecarlo_jobs > 0 ? config.montecarlo_jobs
                                      : DefaultMonteCarloJobs();
  if (!not_run_reason.empty()) {
    c.skip_reason = not_run_reason + " (SuiteConfig::montecarlo_not_run)";
  }
  return c;
}

std::string RadiusText(double r) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", r);
  return text;
}

MonteCarloCase MakeTrackingCase(const SuiteConfig& config,
                                const std::string& path,
                                std::vector<ScenarioOverride> overrides) {
  MonteCarloCase c = MakeCase(config, "", std::move(overrides), "",
                              config.montecarlo_perturb);
  c.scenario_path = path;
  c.settings.runs = config.tracking_runs;
  return c;
}

}  // namespace

int RegisterTrackingBenchmarks(const SuiteConfig& config) {
  if (config.quick) return 0;
  int count = 0;
  for (const char* stem : {"table1-inverse", "table1-exponential"}) {
    const std::string paper = std::string("paper/") + stem;
    for (const TrackingConfiguration& t : TrackingGrid(config)) {
      const std::string limit(ToString(t.step_limit));
      count += Register(
          bench_names::TrackingImplicit(stem, t.solver, t.predictor, limit),
          MakeTrackingCase(config, paper,
                           {{"solver.name", t.solver},
                            {"controller.predictor", t.predictor},
                            {"controller.step_limit", limit}}));
    }
    const std::string& reference = config.tracking_reference_solver;
    count += Register(
        bench_names::TrackingImplicit(stem, reference, "nearest", "none"),
        MakeTrackingCase(config, paper,
                         {{"solver.name", reference},
                          {"controller.predictor", "nearest"}}));
    count += Register(bench_names::TrackingExplicit(stem, "euler"),
                      MakeTrackingCase(config, paper,
                                       {{"controller.design", "explicit"},
                                        {"controller.integrator", "euler"}}));
    count += Register(bench_names::TrackingRecommended(stem),
                      MakeTrackingCase(config, std::string("tracking/") + stem,
                                       {}));
  }
  return count;
}

int RegisterMonteCarloBenchmarks(const SuiteConfig& config) {
  int count = 0;
  const double radius = config.montecarlo_perturb;
  for (const char* stem : {"table1-inverse", "table1-exponential"}) {
    for (const std::string& solver : config.solvers) {
      for (const char* profile : bench_names::kProfiles) {
        count += Register(
            bench_names::MonteCarloImplicit(stem, solver, profile),
            MakeCase(config, stem,
                     ComparisonOverrides(config, solver, profile, 0.01),
                     config.MonteCarloNotRunReason(solver, profile), radius));
      }
    }
    for (const char* integrator : bench_names::kIntegrators) {
      count += Register(bench_names::MonteCarloExplicit(stem, integrator),
                        MakeCase(config, stem,
                                 {{"controller.design", "explicit"},
                                  {"controller.integrator", integrator}},
                                 "", radius));
    }
    // The success rate against the perturbation radius.
    for (const double r : config.montecarlo_sweep_radii) {
      count += Register(
          bench_names::AtPerturbation(
              bench_names::MonteCarloExplicit(stem, "euler"), RadiusText(r)),
          MakeCase(config, stem,
                   {{"controller.design", "explicit"},
                    {"controller.integrator", "euler"}},
                   "", r));
      for (const std::string& solver : config.montecarlo_sweep_solvers) {
        if (std::find(config.solvers.begin(), config.solvers.end(), solver) ==
            config.solvers.end()) {
          continue;
        }
        count += Register(
            bench_names::AtPerturbation(
                bench_names::MonteCarloImplicit(stem, solver, "warm-start"),
                RadiusText(r)),
            MakeCase(config, stem,
                     ComparisonOverrides(config, solver, "warm-start", 0.01),
                     config.MonteCarloNotRunReason(solver, "warm-start"), r));
      }
    }
  }
  return count;
}

}  // namespace herdbench::bench
