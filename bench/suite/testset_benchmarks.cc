// testset/<solver>/<profile>/<level>: every backend under each settings
// profile on the problems of the herd-v1 test set (bench/testset/,
// docs/testset.md) at each accuracy level (bench_names::kAccuracyLevels:
// low ||h|| <= 1e-2 with epsilon 1e-4, mid 1e-3 / 1e-6, high 1e-6 / 1e-9).
// One benchmark iteration is one pass: every selected problem solved once,
// cold (ResetWarmState) from its stored warm start u0, with the comparison's
// protocol at the level's tolerances (TestSetRunner; k_max removed:
// iteration cap, 1 s per solve). The manual time is the summed solve time
// of the pass. One pass and one repetition per benchmark in both modes: the
// verdicts and iteration counts are deterministic, and the SGM over hundreds
// of problems averages the timing noise of single solves (a pass of a slow
// or often failing backend takes 5-20 s here, as failures run to the
// iteration cap or the time limit). With more passes (kPasses) a problem's
// time would be the median over them.
//
// Counters: problems, not_applicable, applicable, solved, success_rate
// (solved / applicable), sgm_time_s (shifted geometric mean of the solve
// time, shift 10 us, a failure entering at the 1 s time limit),
// sgm_time_solved_s (solved problems only), sgm_iterations (shift 1, a
// failure entering at the iteration cap), the returned points' quality
// (residual_sgm, median_residual_unsolved, median_stationarity_unsolved,
// median_step_from_start; solvers/solution_quality.h), passes,
// generation_time_s, and
// per class "<class>:<value>:<stat>" with class size (m:<m>,n:<n> written
// <m>x<n>), distance, model and origin and stat applicable, solved,
// success_rate, sgm_time_s, sgm_iterations. The per-problem results are in
// the label (test_set_results.h).
//
// Quick runs give every backend the fixed half of the set with instance 0 of
// every label combination (162 problems), at the mid level only.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <stdexcept>

#include "bench/benchmark_names.h"
#include "bench/suite/benchmark_suite.h"
#include "bench/testset/test_set.h"
#include "bench/testset/test_set_results.h"
#include "bench/testset/test_set_runner.h"
#include <herdbench/sim/metrics/metric_schema.h>

namespace herdbench::bench {
namespace {

using testset::ClassStats;
using testset::ProblemResult;
using testset::TestProblem;

constexpr int kPasses = 1;

struct TestSetCase {
  std::string solver, profile;
  testset::RunSettings settings;
  int passes = 1;
  bool half = false;  ///< instance 0 only
};

struct ClassFilter {
  std::string kind, value;
};

std::string SizeValue(const TestProblem& p) {
  return std::to_string(p.num_evaders()) + "x" + std::to_string(p.num_herders);
}

bool InClass(const TestProblem& p, const void* context) {
  const auto& f = *static_cast<const ClassFilter*>(context);
  if (f.kind == "size") return SizeValue(p) == f.value;
  if (f.kind == "distance") return ToString(p.distance_class) == f.value;
  if (f.kind == "model") return ToString(p.model) == f.value;
  return ToString(p.origin) == f.value;
}

void SetClassCounters(benchmark::State& state, const std::string& prefix,
                      const ClassStats& s) {
  state.counters[prefix +
                 metrics::CounterSuffix(metrics::Metric::kClassApplicable)] =
      s.applicable;
  state.counters[prefix + metrics::CounterSuffix(
                              metrics::Metric::kClassSolved)] = s.solved;
  state.counters[prefix +
                 metrics::CounterSuffix(metrics::Metric::kClassSuccessRate)] =
      s.success_rate;
  state.counters[prefix + metrics::CounterSuffix(
                              metrics::Metric::kClassSgmTime)] = s.sgm_time_s;
  state.counters[prefix +
                 metrics::CounterSuffix(metrics::Metric::kClassSgmIterations)] =
      s.sgm_iterations;
}

void RunTestSet(benchmark::State& state, const TestSetCase& c) {
  const testset::TestSet* set = nullptr;
  std::unique_ptr<testset::TestSetRunner> runner;
  try {
    set = &testset::DefaultTestSet();
    std::vector<int> indices;
    for (const TestProblem& p : set->problems) {
      if (!c.half || p.instance == 0) indices.push_back(p.index);
    }
    runner =
        std::make_unique<testset::TestSetRunner>(*set, indices, c.settings);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  std::vector<std::vector<ProblemResult>> passes;
  for (auto _ : state) {
    passes.emplace_back();
    state.SetIterationTime(runner->RunPass(&passes.back()));
  }
  if (passes.empty()) return;
  // Per problem: the first pass's verdict, the median time over the passes.
  std::vector<ProblemResult> results = passes.front();
  std::vector<double> times(passes.size());
  for (std::size_t i = 0; i < results.size(); ++i) {
    for (std::size_t k = 0; k < passes.size(); ++k) {
      times[k] = passes[k][i].time_s;
    }
    std::nth_element(times.begin(), times.begin() + times.size() / 2,
                     times.end());
    results[i].time_s = times[times.size() / 2];
  }
  const ClassStats all = testset::Summarise(*set, results, c.settings);
  state.counters[metrics::CounterName(metrics::Metric::kProblems)] =
      all.problems;
  state.counters[bench_names::counter::kNotApplicable] = all.not_applicable;
  state.counters[bench_names::counter::kApplicable] = all.applicable;
  state.counters[bench_names::counter::kSolved] = all.solved;
  state.counters[bench_names::counter::kSuccessRate] = all.success_rate;
  state.counters[bench_names::counter::kSgmTimeS] = all.sgm_time_s;
  state.counters[bench_names::counter::kSgmTimeSolvedS] = all.sgm_time_solved_s;
  state.counters[bench_names::counter::kSgmIterations] = all.sgm_iterations;
  state.counters[bench_names::counter::kResidualSgm] = all.sgm_residual;
  // NaN medians (nothing unsolved) are written as Google Benchmark writes
  // NaN (a bare NaN token, which the results reader accepts).
  state.counters[bench_names::counter::kMedianResidualUnsolved] =
      all.median_residual_unsolved;
  state.counters[bench_names::counter::kMedianStationarityUnsolved] =
      all.median_stationarity_unsolved;
  state.counters[bench_names::counter::kMedianStepFromStart] =
      all.median_step_from_start;
  // Problems whose verdict the per-solve time limit decided (first pass):
  // the regression gate does not compare a benchmark's verdicts exactly
  // when either side has any.
  state.counters[bench_names::counter::kTimeLimited] = static_cast<double>(
      std::count_if(results.begin(), results.end(),
                    [](const ProblemResult& r) { return r.time_limited; }));
  state.counters[metrics::CounterName(metrics::Metric::kPasses)] =
      static_cast<double>(passes.size());
  state.counters[metrics::CounterName(metrics::Metric::kGenerationTime)] =
      set->generation_time_s;
  std::vector<ClassFilter> classes;
  for (const auto& [m, n] : testset::HerdV1Sizes()) {
    classes.push_back({"size", std::to_string(m) + "x" + std::to_string(n)});
  }
  for (const char* d : {"near", "mid", "far"})
    classes.push_back({"distance", d});
  for (const char* mo : {"inverse", "exponential", "mixed"}) {
    classes.push_back({"model", mo});
  }
  for (const char* o : {"planted", "snapshot"})
    classes.push_back({"origin", o});
  for (const ClassFilter& f : classes) {
    SetClassCounters(
        state, f.kind + ":" + f.value + ":",
        testset::Summarise(*set, results, c.settings, InClass, &f));
  }
  state.SetLabel(
      testset::FormatResultsLabel(*set, runner->library_version(), results));
}

}  // namespace

int RegisterTestSetBenchmarks(const SuiteConfig& config) {
  benchmark::AddCustomContext(
      "testset", std::string(testset::kHerdV1) +
                     " seed=" + std::to_string(testset::kDefaultSeed) +
                     " generator=" + testset::kGeneratorVersion);
  int count = 0;
  for (const bench_names::AccuracyLevel& level : bench_names::kAccuracyLevels) {
    // --quick (and so the CI gate) runs the mid level only.
    if (config.quick && std::string(level.name) != bench_names::kDefaultLevel) {
      continue;
    }
    for (const std::string& solver : config.solvers) {
      for (const char* profile : bench_names::kProfiles) {
        TestSetCase c;
        c.solver = solver;
        c.profile = profile;
        c.settings.solver = solver;
        if (!ParseSettingsProfile(profile, &c.settings.profile)) {
          throw std::logic_error(std::string("unknown profile ") + profile);
        }
        c.settings.residual_tolerance = level.residual_tolerance;
        c.settings.step_tolerance = level.step_tolerance;
        c.settings.iteration_cap = config.iteration_cap;
        c.passes = kPasses;
        c.half = config.quick;
        const int passes = c.passes;
        benchmark::RegisterBenchmark(
            bench_names::TestSet(solver, profile, level.name).c_str(),
            RunTestSet, std::move(c))
            ->UseManualTime()
            ->Iterations(passes)
            ->Repetitions(1)
            ->Unit(benchmark::kMillisecond);
        ++count;
      }
    }
  }
  return count;
}

}  // namespace herdbench::bench
