#include "sim/run_metrics.h"

#include <algorithm>
#include <cmath>

namespace herdbench {
namespace {

/// Mean and population standard deviation (two-pass, for accuracy).
template <typename Get>
void MeanStd(int count, Get get, double* mean, double* stddev) {
  if (count == 0) {
    *mean = *stddev = 0.0;
    return;
  }
  double sum = 0.0;
  for (int k = 0; k < count; ++k) sum += get(k);
  *mean = sum / count;
  double sq = 0.0;
  for (int k = 0; k < count; ++k) {
    const double d = get(k) - *mean;
    sq += d * d;
  }
  *stddev = std::sqrt(sq / count);
}

}  // namespace

RunMetrics ComputeRunMetrics(const Trajectory& tr, double success_radius,
                             double settle_threshold, int error_at_every_s) {
  RunMetrics out;
  const int last = tr.steps;
  out.final_error_norm = tr.ErrorNorm(last);
  out.final_error_max = tr.ErrorMax(last);
  out.success = out.final_error_max <= success_radius;
  const double duration = tr.steps * tr.sample_time;
  for (int s = error_at_every_s; s <= duration + 1e-9; s += error_at_every_s) {
    const int k = static_cast<int>(std::lround(s / tr.sample_time));
    if (k <= last) out.error_at[s] = tr.ErrorNorm(k);
  }
  int settled_from = last + 1;
  for (int k = last; k >= 0 && tr.ErrorNorm(k) < settle_threshold; --k) {
    settled_from = k;
  }
  if (settled_from <= last) out.settling_time_s = tr.t[settled_from];

  const auto& r = tr.reports;
  const int n = static_cast<int>(r.size());
  MeanStd(n, [&](int k) { return double(r[k].iterations); }, &out.k_mean,
          &out.k_std);
  MeanStd(n, [&](int k) { return r[k].residual_norm; }, &out.eta_mean,
          &out.eta_std);
  MeanStd(n, [&](int k) { return r[k].solve_time_s; }, &out.tau_mean_s,
          &out.tau_std_s);
  for (const SolveReport& rep : r) {
    out.k_max_seen = std::max(out.k_max_seen, rep.iterations);
    if (rep.status != SolveStatus::kConverged) ++out.failures;
    if (rep.solve_time_s > tr.sample_time) ++out.deadline_misses;
    if (rep.stopped_by != StopTest::kNone) ++out.stopped_by[StopLabel(rep)];
  }
  return out;
}

}  // namespace herdbench
