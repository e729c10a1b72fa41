// direct/<backend>/<scenario> and wrapped/<backend>/<scenario>: the wrapper
// overhead of each library backend. Both solve the same problems with the
// same budget: every 10th sample of the scenario's reference run (200 solves
// of table1-inverse), in order, each warm-started from the recorded u_k,
// with PerSolveOptions (the scenario's tolerances, k_max removed, the
// warm-start profile) and the backend's default options
// (direct_call_workload.h). `wrapped` calls RootSolver::Solve on a solver
// from the registry; `direct` calls the library itself (direct_call.h). One
// benchmark iteration is one pass; the manual time is the sum of the solve
// calls only. A direct solve's status is decided after the timed call:
// converged iff ||h(u)||_2 <= residual_tolerance (kStalled otherwise).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "bench/benchmark_names.h"
#include "bench/suite/benchmark_suite.h"
#include "bench/suite/direct_call.h"
#include "bench/suite/direct_call_workload.h"
#include "bench/suite/per_solve_stats.h"
#include "bench/suite/problem_sets.h"
#include <herdbench/control/herding_residual.h>
#include <herdbench/solvers/solver_registry.h>

namespace herdbench::bench {
namespace {

using Workload = DirectCallWorkload;
using Backend = DirectCallBackend;

/// Runs the passes. `start_pass()` runs before each pass, `solve(u)` is the
/// timed call and returns its report, `judge(sample, u, report)` completes
/// the report after the clock has stopped.
template <typename StartFn, typename SolveFn, typename JudgeFn>
void RunPasses(benchmark::State& state, Workload& w, StartFn&& start_pass,
               SolveFn&& solve, JudgeFn&& judge, PerSolveStats& stats) {
  Eigen::VectorXd u(w.problem->action_size());
  for (auto _ : state) {
    start_pass();
    double pass_time = 0;
    for (const RecordedSample* s : w.samples) {
      w.problem->SetSample(s->x, s->t);
      u = s->u;
      const auto t0 = std::chrono::steady_clock::now();
      SolveReport report = solve(u);
      const double tau =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0)
              .count();
      judge(*s, u, report);
      pass_time += tau;
      stats.Add(report, tau);
    }
    state.SetIterationTime(pass_time);
  }
}

void SkipNotBuiltIn(benchmark::State& state, const Backend& backend) {
  state.SkipWithError((std::string(backend.name) + ": not built in").c_str());
}

void RunWrapped(benchmark::State& state, const Backend& backend,
                int iteration_cap) {
  Workload w;
  std::unique_ptr<RootSolver> solver;
  try {
    w = LoadDirectCallWorkload(iteration_cap);
    solver = MakeRootSolverOrThrow(backend.name);
    if (!solver->available()) {
      SkipNotBuiltIn(state, backend);
      return;
    }
    solver->Setup({w.problem->action_size(), w.problem->state_size()}, w.common,
                  BackendOptions());
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  HerdingResidual residual(*w.problem);
  PerSolveStats stats;
  RunPasses(
      state, w, [&] { solver->ResetWarmState(); },
      [&](Eigen::VectorXd& u) { return solver->Solve(residual, u); },
      [](const RecordedSample&, const Eigen::VectorXd&, SolveReport&) {},
      stats);
  stats.SetCounters(state);
  state.SetLabel(solver->library_version());
}

void RunDirect(benchmark::State& state, const Backend& backend,
               int iteration_cap) {
  Workload w;
  std::unique_ptr<HerdingResidual> residual;
  std::unique_ptr<DirectCall> direct;
  std::string label;
  try {
    w = LoadDirectCallWorkload(iteration_cap);
    residual = std::make_unique<HerdingResidual>(*w.problem);
    direct = DirectCall::Make(*backend.descriptor, *residual, w.common);
    label = MakeRootSolverOrThrow(backend.name)->library_version();
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  if (!direct) {
    SkipNotBuiltIn(state, backend);
    return;
  }
  Eigen::VectorXd h(w.problem->state_size());
  const double tolerance = w.common.residual_tolerance;
  PerSolveStats stats;
  RunPasses(
      state, w, [] {},
      [&](Eigen::VectorXd& u) {
        SolveReport report;
        direct->Solve(u, report);
        return report;
      },
      [&](const RecordedSample& s, const Eigen::VectorXd& u,
          SolveReport& report) {
        const bool evaluated =
            u.allFinite() && residual->Evaluate(u.data(), h.data(), nullptr);
        report.residual_norm = evaluated ? h.norm() : std::nan("");
        report.step_norm = (u - s.u).norm();
        report.status = evaluated && report.residual_norm <= tolerance
                            ? SolveStatus::kConverged
                            : SolveStatus::kStalled;
      },
      stats);
  stats.SetCounters(state);
  state.SetLabel(label);
}

}  // namespace

int RegisterDirectCallBenchmarks(const SuiteConfig& config) {
  using RunFn = void (*)(benchmark::State&, const Backend&, int);
  using NameFn = std::string (*)(const std::string&, const std::string&);
  const std::pair<NameFn, RunFn> kinds[] = {
      {&bench_names::DirectCall, &RunDirect},
      {&bench_names::WrappedCall, &RunWrapped}};
  int count = 0;
  for (const Backend& backend : DirectCallBackends()) {
    if (std::find(config.solvers.begin(), config.solvers.end(), backend.name) ==
        config.solvers.end()) {
      continue;
    }
    for (const auto& [name_of, run] : kinds) {
      const std::string name = name_of(backend.name, kDirectCallScenario);
      benchmark::RegisterBenchmark(name.c_str(), run, backend,
                                   config.iteration_cap)
          ->UseManualTime()
          ->MinTime(config.min_time)
          ->Repetitions(config.repetitions)
          ->Unit(benchmark::kMillisecond);
      ++count;
    }
  }
  return count;
}

}  // namespace herdbench::bench
