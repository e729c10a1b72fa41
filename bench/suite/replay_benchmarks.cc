// replay/<scenario>/<solver>/<profile>/<level>: every backend solves the same
// recorded (x_k, u_k) sequence of the scenario's reference run (implicit
// `lm`, the paper's protocol), each solve warm-started from the recorded u_k,
// in order. One benchmark iteration is one pass over the sequence; the
// manual time is the sum of the solve calls only (SetSample and bookkeeping
// excluded). Budget: the accuracy level's tolerances
// (bench_names::kAccuracyLevels: low ||h|| <= 1e-2 m/s with epsilon 1e-4,
// mid 1e-3 / 1e-6 as the comparison's closed loops, high 1e-6 / 1e-9; every
// backend stopping on the residual test) with k_max removed (iteration
// cap), under the named settings profile; --quick runs mid only.
// Each solve's returned point is measured after the timing
// (solvers/solution_quality.h) for the quality counters, and the label
// carries the returned ||h||_2 of every unconverged sample
// (bench/results/replay_label.h) so the report can find, per sample, the
// best residual any entry reached.
// SuiteConfig::replay_stride > 1 (quick runs) solves every stride-th sample
// only, still in order from their recorded warm starts.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <limits>
#include <memory>
#include <stdexcept>
#include <utility>

#include "bench/benchmark_names.h"
#include "bench/suite/benchmark_suite.h"
#include "bench/suite/per_solve_stats.h"
#include "bench/suite/problem_sets.h"
#include "bench/results/replay_label.h"
#include <herdbench/control/herding_residual.h>
#include <herdbench/sim/scenario/scenario.h>
#include <herdbench/solvers/penalized_residual.h>
#include <herdbench/solvers/solution_quality.h>
#include <herdbench/solvers/solver_registry.h>

namespace herdbench::bench {
namespace {

struct ReplayCase {
  std::string stem, solver, profile;
  int iteration_cap = 0;
  int stride = 1;
  double residual_tolerance = 0, step_tolerance = 0;
  /// tracking/replay/: each solve under the controller's step limit around
  /// the recorded u_k (scenario defaults kappa and mu).
  StepLimit step_limit = StepLimit::kNone;
};

void RunReplay(benchmark::State& state, const ReplayCase& c) {
  const std::string& stem = c.stem;
  const std::string& solver_name = c.solver;
  const int stride = c.stride;
  const ReferenceSequence* seq = nullptr;
  std::unique_ptr<HerdingProblem> problem;
  std::unique_ptr<RootSolver> solver;
  try {
    seq = &GetReferenceSequence(stem);
    problem = MakeScenarioProblem(seq->scenario);
    solver = MakeRootSolverOrThrow(solver_name);
    const std::string reason =
        CannotRunReason(*solver, seq->scenario.num_evaders(),
                        seq->scenario.num_herders());
    if (!reason.empty()) {
      state.SkipWithError(reason.c_str());
      return;
    }
    const auto& options = seq->scenario.solver.options;
    const auto it = options.find(solver_name);
    BackendOptions backend(it == options.end()
                               ? std::map<std::string, std::string>{}
                               : it->second);
    if (solver_name == "lm") backend.Set("stop_on_residual", "true");
    CommonOptions common = PerSolveOptions(seq->scenario, c.iteration_cap);
    common.residual_tolerance = c.residual_tolerance;
    common.step_tolerance = c.step_tolerance;
    if (!ParseSettingsProfile(c.profile, &common.profile)) {
      throw std::invalid_argument("unknown profile " + c.profile);
    }
    const bool penalty = c.step_limit == StepLimit::kPenalty;
    solver->Setup({problem->action_size(),
                   problem->state_size() + (penalty ? problem->action_size() : 0)},
                  common, std::move(backend));
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  HerdingResidual residual(*problem);
  const ScenarioController defaults;
  PenalizedResidual penalized(residual, defaults.penalty_weight);
  const double reach =
      defaults.step_limit_factor * seq->scenario.v_max * seq->scenario.T;
  Eigen::VectorXd u(problem->action_size());
  Eigen::VectorXd lower(u.size()), upper(u.size()), h(problem->state_size());
  PerSolveStats stats;
  std::vector<double> first_pass_residuals;
  bool first_pass = true;
  for (auto _ : state) {
    solver->ResetWarmState();
    double pass_time = 0;
    for (std::size_t k = 0; k < seq->samples.size(); k += stride) {
      const RecordedSample& s = seq->samples[k];
      problem->SetSample(s.x, s.t);
      u = s.u;
      if (c.step_limit == StepLimit::kReachableBox) {
        lower = s.u.array() - reach;
        upper = s.u.array() + reach;
        solver->SetBounds(lower, upper);
      }
      if (c.step_limit == StepLimit::kPenalty) penalized.SetAnchor(s.u);
      const auto t0 = std::chrono::steady_clock::now();
      SolveReport report = c.step_limit == StepLimit::kPenalty
                               ? solver->Solve(penalized, u)
                               : solver->Solve(residual, u);
      const double tau = std::chrono::duration<double>(
                             std::chrono::steady_clock::now() - t0)
                             .count();
      if (c.step_limit == StepLimit::kPenalty) {
        // Judged on h alone, as the controller does (outside the time).
        const bool ok = residual.Evaluate(u.data(), h.data(), nullptr);
        JudgeOnTheResidualAlone(
            report,
            ok ? h.norm() : std::numeric_limits<double>::infinity(),
            c.residual_tolerance);
      }
      pass_time += tau;
      stats.Add(report, tau);
      if (first_pass) {
        // Deterministic: the first pass stands for all of them (outside
        // the manual time).
        const SolutionQuality q = MeasureSolutionQuality(residual, u);
        stats.AddQuality(report, q);
        first_pass_residuals.push_back(q.residual_norm);
      }
    }
    first_pass = false;
    state.SetIterationTime(pass_time);
  }
  stats.SetCounters(state);
  // Every call writes it: Google Benchmark reports only some calls (the
  // last of its iteration-count estimation, then each repetition).
  state.SetLabel(results::FormatReplayLabel(
      solver->library_version(), first_pass_residuals, c.residual_tolerance));
}

}  // namespace

namespace {

ReplayCase MakeReplayCase(const SuiteConfig& config, const std::string& stem,
                          const std::string& solver, const std::string& profile,
                          const bench_names::AccuracyLevel& level, int stride) {
  ReplayCase c;
  c.stem = stem;
  c.solver = solver;
  c.profile = profile;
  c.iteration_cap = config.iteration_cap;
  c.stride = stride;
  c.residual_tolerance = level.residual_tolerance;
  c.step_tolerance = level.step_tolerance;
  return c;
}

void Register(const SuiteConfig& config, const std::string& name,
              ReplayCase c) {
  const int repetitions = config.RepetitionsOf(c.solver, config.repetitions);
  benchmark::RegisterBenchmark(name.c_str(), RunReplay, std::move(c))
      ->UseManualTime()
      ->MinTime(config.min_time)
      ->Repetitions(repetitions)
      ->Unit(benchmark::kMillisecond);
}

}  // namespace

int RegisterReplayBenchmarks(const SuiteConfig& config) {
  int count = 0;
  const bench_names::AccuracyLevel* mid = nullptr;
  for (const bench_names::AccuracyLevel& level : bench_names::kAccuracyLevels) {
    if (std::string(level.name) == bench_names::kDefaultLevel) mid = &level;
    // --quick (and so the CI gate) runs the mid level only.
    if (config.quick && std::string(level.name) != bench_names::kDefaultLevel) {
      continue;
    }
    for (const char* stem : {"table1-inverse", "table1-exponential"}) {
      for (const std::string& solver : config.solvers) {
        for (const char* profile : bench_names::kProfiles) {
          Register(config, bench_names::Replay(stem, solver, profile, level.name),
                   MakeReplayCase(config, stem, solver, profile, level,
                                  std::max(1, config.replay_stride)));
          ++count;
        }
      }
    }
  }
  // The controller's step limits on the same inputs (full runs, mid level,
  // warm-start): the cost of a bounded or penalised solve, per backend that
  // can take it (tracking/replay/<scenario>/<solver>/<step_limit>). The
  // replay starts every solve at the recorded u_k, so the grid's predictor
  // plays no part: its first one stands for all.
  if (!config.quick && mid != nullptr) {
    for (const char* stem : {"table1-inverse", "table1-exponential"}) {
      for (const TrackingConfiguration& t : TrackingGrid(config)) {
        if (t.step_limit == StepLimit::kNone ||
            t.predictor != config.tracking_predictors.front()) {
          continue;
        }
        ReplayCase c = MakeReplayCase(config, stem, t.solver,
                                      bench_names::kProfiles[0], *mid, 1);
        c.step_limit = t.step_limit;
        Register(config,
                 bench_names::TrackingReplay(stem, t.solver,
                                             std::string(ToString(t.step_limit))),
                 std::move(c));
        ++count;
      }
    }
  }
  return count;
}

}  // namespace herdbench::bench
