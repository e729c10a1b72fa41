#include "bench/suite/per_solve_stats.h"

#include <algorithm>
#include <cmath>

#include "bench/benchmark_names.h"
#include <herdbench/sim/metrics/metric_schema.h>

namespace herdbench::bench {

void PerSolveStats::Add(const SolveReport& report, double tau) {
  tau_.push_back(tau);
  sgm_tau_.push_back(
      report.status == SolveStatus::kConverged ? tau : testset::kUnsolvedTime);
  iterations_ += report.iterations;
  residual_evals_ += report.residual_evaluations;
  jacobian_evals_ += report.jacobian_evaluations;
  converged_ += report.status == SolveStatus::kConverged ? 1.0 : 0.0;
  stopped_by_[StopLabel(report)] += 1.0;
  statuses_[std::string(ToString(report.status))] += 1.0;
}

void PerSolveStats::AddQuality(const SolveReport& report,
                               const SolutionQuality& quality) {
  quality_.Add(report.status == SolveStatus::kConverged, quality.residual_norm,
               quality.stationarity, report.step_norm);
  has_quality_ = true;
}

void SetShareCounters(benchmark::State& state, const std::string& prefix,
                      const std::map<std::string, double>& counts,
                      double total) {
  if (!(total > 0)) return;
  for (const auto& [key, count] : counts) {
    state.counters[prefix + key] = count / total;
  }
}

void PerSolveStats::SetCounters(benchmark::State& state) const {
  const double n = static_cast<double>(tau_.size());
  if (tau_.empty()) return;
  std::vector<double> sorted = tau_;
  std::sort(sorted.begin(), sorted.end());
  const std::size_t mid = sorted.size() / 2;
  const double median = sorted.size() % 2 == 1
                            ? sorted[mid]
                            : 0.5 * (sorted[mid - 1] + sorted[mid]);
  double sum = 0, log_sum = 0;
  for (double t : tau_) sum += t;
  for (double t : sgm_tau_) log_sum += std::log(t + testset::kTimeShift);
  auto& c = state.counters;
  c[bench_names::counter::kSolverIterations] = iterations_ / n;
  c[bench_names::counter::kResidualEvals] = residual_evals_ / n;
  c[bench_names::counter::kJacobianEvals] = jacobian_evals_ / n;
  c[bench_names::counter::kSuccessRate] = converged_ / n;
  c[bench_names::counter::kTauMean] = sum / n;
  c[bench_names::counter::kTauMedian] = median;
  c[bench_names::counter::kTauSgm] =
      std::exp(log_sum / n) - testset::kTimeShift;
  c[metrics::CounterName(metrics::Metric::kSolves)] = n;
  if (has_quality_) {
    c[bench_names::counter::kResidualSgm] = quality_.sgm_residual();
    c[bench_names::counter::kMedianResidualUnsolved] =
        quality_.median_residual_unsolved();
    c[bench_names::counter::kMedianStationarityUnsolved] =
        quality_.median_stationarity_unsolved();
    c[bench_names::counter::kMedianStepFromStart] =
        quality_.median_step_from_start();
    c[bench_names::counter::kQualitySolves] = quality_.solves();
    c[bench_names::counter::kQualityUnsolved] = quality_.unsolved();
  }
  SetShareCounters(state, bench_names::kStoppedByPrefix, stopped_by_, n);
  SetShareCounters(state, bench_names::kStatusPrefix, statuses_, n);
}

}  // namespace herdbench::bench
