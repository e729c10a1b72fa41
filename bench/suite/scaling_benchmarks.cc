// scaling/<solver>/m:<m>,n:<n>: seeded random herds with a root 0.1 m per
// herder from the start (problem_sets.h). One benchmark iteration solves each
// of the kInstances instances once, so the per-solve counters do not depend
// on the iteration count; the manual time is the mean solve-call time of the
// iteration (time per solve). Square sizes m = n in {5, 10, 20, 50, 100} and
// wide ones n = 2m (m evaders, n herders: a 2m x 2n system).

#include <benchmark/benchmark.h>

#include <chrono>
#include <string>

#include "bench/benchmark_names.h"
#include "bench/suite/benchmark_suite.h"
#include "bench/suite/per_solve_stats.h"
#include "bench/suite/problem_sets.h"
#include <herdbench/control/herding_residual.h>
#include <herdbench/sim/metrics/metric_schema.h>
#include <herdbench/solvers/solver_registry.h>

namespace herdbench::bench {
namespace {

constexpr int kInstances = 4;
/// Converged when ||h|| <= 1e-6 m/s; epsilon as in the paper scenarios.
constexpr double kResidualTolerance = 1e-6;
constexpr double kStepTolerance = 1e-10;

void RunScaling(benchmark::State& state, const std::string& solver_name, int m,
                int n, int iteration_cap) {
  std::vector<RandomHerdProblem> instances;
  std::unique_ptr<RootSolver> solver;
  try {
    for (int i = 0; i < kInstances; ++i) {
      instances.push_back(MakeRandomHerdProblem(m, n, 1000u * m + n + i));
    }
    solver = MakeRootSolverOrThrow(solver_name);
    const std::string reason = CannotRunReason(*solver, m, n);
    if (!reason.empty()) {
      state.SkipWithError(reason.c_str());
      return;
    }
    CommonOptions common;
    common.residual_tolerance = kResidualTolerance;
    common.step_tolerance = kStepTolerance;
    common.max_iterations = iteration_cap;
    solver->Setup({kDim * n, kDim * m}, common);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  std::vector<HerdingResidual> residuals;
  residuals.reserve(kInstances);
  for (auto& inst : instances) residuals.emplace_back(*inst.problem);
  Eigen::VectorXd u(kDim * n);
  PerSolveStats stats;
  for (auto _ : state) {
    double total = 0;
    for (int i = 0; i < kInstances; ++i) {
      u = instances[i].start;
      solver->ResetWarmState();
      const auto t0 = std::chrono::steady_clock::now();
      const SolveReport report = solver->Solve(residuals[i], u);
      const double tau =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0)
              .count();
      total += tau;
      stats.Add(report, tau);
    }
    state.SetIterationTime(total / kInstances);
  }
  stats.SetCounters(state);
  state.counters[metrics::CounterName(metrics::Metric::kEvaders)] = m;
  state.counters[metrics::CounterName(metrics::Metric::kHerders)] = n;
  state.SetLabel(solver->library_version());
}

}  // namespace

std::vector<std::pair<int, int>> ScalingSizes(const SuiteConfig& config) {
  if (config.quick) {
    // m = n = 100 too: its goal is checked in the quick run as well.
    return {{5, 5}, {10, 10}, {20, 20}, {100, 100}, {5, 10}, {10, 20}};
  }
  return {{5, 5},  {10, 10}, {20, 20}, {50, 50}, {100, 100},
          {5, 10}, {10, 20}, {20, 40}, {50, 100}};
}

int RegisterScalingBenchmarks(const SuiteConfig& config) {
  int count = 0;
  for (const std::string& solver : config.solvers) {
    for (const auto& [m, n] : ScalingSizes(config)) {
      const std::string name = bench_names::Scaling(solver, m, n);
      benchmark::RegisterBenchmark(name.c_str(), RunScaling, solver, m, n,
                                   config.iteration_cap)
          ->UseManualTime()
          ->MinTime(config.min_time)
          ->Repetitions(config.repetitions)
          ->Unit(benchmark::kMicrosecond);
      ++count;
    }
  }
  return count;
}

}  // namespace herdbench::bench
