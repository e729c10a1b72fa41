#include "bench/testset/test_set_runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "bench/testset/quality_stats.h"
#include <herdbench/control/herding_residual.h>
#include <herdbench/solvers/solution_quality.h>
#include <herdbench/solvers/solver_registry.h>

namespace herdbench::testset {

struct TestSetRunner::Slot {
  const TestProblem* problem = nullptr;
  std::unique_ptr<HerdingProblem> herding;
  std::unique_ptr<HerdingResidual> residual;
  RootSolver* solver = nullptr;  // null: not applicable
};

TestSetRunner::TestSetRunner(const TestSet& set, std::vector<int> indices,
                             const RunSettings& settings)
    : set_(set), indices_(std::move(indices)) {
  if (indices_.empty()) {
    for (const TestProblem& p : set.problems) indices_.push_back(p.index);
  }
  CommonOptions common;
  common.residual_tolerance = settings.residual_tolerance;
  common.step_tolerance = settings.step_tolerance;
  common.max_iterations = settings.iteration_cap;
  common.time_limit_s = settings.time_limit_s;
  common.profile = settings.profile;
  std::map<std::pair<int, int>, RootSolver*> by_size;
  for (const int index : indices_) {
    if (index < 0 || index >= static_cast<int>(set.problems.size())) {
      throw std::invalid_argument("test set " + set.name + ": no problem " +
                                  std::to_string(index));
    }
    const TestProblem& p = set.problems[index];
    auto slot = std::make_unique<Slot>();
    slot->problem = &p;
    slot->herding = MakeHerdingProblem(p);
    slot->residual = std::make_unique<HerdingResidual>(*slot->herding);
    const std::pair<int, int> size{p.num_evaders(), p.num_herders};
    auto it = by_size.find(size);
    if (it == by_size.end()) {
      auto solver = MakeRootSolverOrThrow(settings.solver);
      if (!solver->available()) {
        throw std::runtime_error(settings.solver + ": not built in");
      }
      library_version_ = solver->library_version();
      RootSolver* raw = nullptr;
      if (!p.wide() || solver->capabilities().Has(Capability::kWideSystems)) {
        BackendOptions backend;
        if (settings.solver == "lm") backend.Set("stop_on_residual", "true");
        solver->Setup({kDim * p.num_herders, kDim * p.num_evaders()}, common,
                      std::move(backend));
        raw = solver.get();
        solvers_.push_back(std::move(solver));
      }
      it = by_size.emplace(size, raw).first;
    }
    slot->solver = it->second;
    slots_.push_back(std::move(slot));
  }
}

TestSetRunner::~TestSetRunner() = default;

double TestSetRunner::RunPass(std::vector<ProblemResult>* results) {
  results->resize(slots_.size());
  double total = 0;
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    Slot& slot = *slots_[i];
    ProblemResult& r = (*results)[i];
    r = ProblemResult{};
    r.index = slot.problem->index;
    if (slot.solver == nullptr) {
      r.applicable = false;
      continue;
    }
    Eigen::VectorXd u = slot.problem->u0;
    slot.solver->ResetWarmState();
    const auto t0 = std::chrono::steady_clock::now();
    const SolveReport report = slot.solver->Solve(*slot.residual, u);
    r.time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0)
            .count();
    total += r.time_s;
    r.solved = report.status == SolveStatus::kConverged;
    r.iterations = report.iterations;
    r.time_limited = report.status == SolveStatus::kTimeLimit;
    const SolutionQuality q = MeasureSolutionQuality(*slot.residual, u);
    r.residual_norm = q.residual_norm;
    r.stationarity = q.stationarity;
    r.step_from_start = (u - slot.problem->u0).norm();
  }
  return total;
}

double ShiftedGeometricMean(const std::vector<double>& values, double shift) {
  if (values.empty()) return 0;
  double sum = 0;
  for (const double v : values) sum += std::log(v + shift);
  return std::exp(sum / static_cast<double>(values.size())) - shift;
}

ClassStats Summarise(const TestSet& set,
                     const std::vector<ProblemResult>& results,
                     const RunSettings& settings,
                     bool (*keep)(const TestProblem&, const void*),
                     const void* context) {
  ClassStats s;
  std::vector<double> times, times_solved, iterations;
  QualityStats quality;
  for (const ProblemResult& r : results) {
    if (keep != nullptr && !keep(set.problems.at(r.index), context)) continue;
    ++s.problems;
    if (!r.applicable) {
      ++s.not_applicable;
      continue;
    }
    ++s.applicable;
    quality.Add(r.solved, r.residual_norm, r.stationarity, r.step_from_start);
    if (r.solved) {
      ++s.solved;
      times.push_back(r.time_s);
      times_solved.push_back(r.time_s);
      iterations.push_back(r.iterations);
    } else {
      times.push_back(std::max(r.time_s, settings.time_limit_s));
      iterations.push_back(settings.iteration_cap);
    }
  }
  if (s.applicable > 0) {
    s.success_rate = static_cast<double>(s.solved) / s.applicable;
  }
  s.sgm_time_s = ShiftedGeometricMean(times, kTimeShift);
  s.sgm_time_solved_s = ShiftedGeometricMean(times_solved, kTimeShift);
  s.sgm_iterations = ShiftedGeometricMean(iterations, kIterationShift);
  s.sgm_residual = quality.sgm_residual();
  s.median_residual_unsolved = quality.median_residual_unsolved();
  s.median_stationarity_unsolved = quality.median_stationarity_unsolved();
  s.median_step_from_start = quality.median_step_from_start();
  return s;
}

}  // namespace herdbench::testset
