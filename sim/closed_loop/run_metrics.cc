#include <herdbench/sim/closed_loop/run_metrics.h>

#include <algorithm>
#include <cmath>

namespace herdbench {

void RunMetricsAccumulator::Moments::Add(double value) {
  ++count;
  sum += value;
  const double delta = value - mean;
  mean += delta / count;
  m2 += delta * (value - mean);
}

void RunMetricsAccumulator::Moments::Get(double* mean_out,
                                         double* std_out) const {
  if (count == 0) {
    *mean_out = *std_out = 0.0;
    return;
  }
  *mean_out = sum / count;
  *std_out = std::sqrt(std::max(0.0, m2) / count);
  if (std::isnan(m2)) *std_out = m2;
}

RunMetricsAccumulator::RunMetricsAccumulator(double sample_time,
                                             double success_radius,
                                             double settle_threshold,
                                             int error_at_every_s)
    : sample_time_(sample_time),
      success_radius_(success_radius),
      settle_threshold_(settle_threshold),
      every_s_(error_at_every_s < 1 ? 1 : error_at_every_s) {
  next_error_at_s_ = every_s_;
  next_error_at_k_ = std::llround(next_error_at_s_ / sample_time_);
}

// The next multiple of every_s_ whose nearest sample comes after `after_k`:
// the number of error_at entries grows with the samples, not with
// duration / every_s_.
void RunMetricsAccumulator::ScheduleErrorAt(int after_k) {
  const double every = every_s_;
  double s = std::ceil((after_k + 0.5) * sample_time_ / every) * every;
  if (s <= next_error_at_s_) s = next_error_at_s_ + every;
  while (std::llround(s / sample_time_) <= after_k) s += every;
  next_error_at_s_ = s;
  next_error_at_k_ = std::llround(s / sample_time_);
}

void RunMetricsAccumulator::OnSample(const ClosedLoopSample& sample) {
  const double norm = ErrorNorm(*sample.x, *sample.reference);
  const double max = ErrorMax(*sample.x, *sample.reference);
  Add(sample.k, sample.t, norm, max, sample.report);
  if (sample.tracking != nullptr) tracking_.Add(*sample.tracking);
  if (sample.report == nullptr) {
    ended_ = true;
    out_.final_p.assign(sample.x->data(), sample.x->data() + sample.x->size());
    out_.final_h.assign(sample.u->data(), sample.u->data() + sample.u->size());
    out_.final_error_norm = norm;
    out_.final_error_max = max;
  }
}

void RunMetricsAccumulator::Add(int k, double t, double error_norm,
                                double error_max, const SolveReport* report) {
  if (k == next_error_at_k_) {
    // Whole seconds fit an int: durations are at most 1e9 s (validation).
    if (next_error_at_s_ <= 2e9)
      out_.error_at[static_cast<int>(next_error_at_s_)] = error_norm;
    ScheduleErrorAt(k);
  }
  const bool missed = !(error_norm < settle_threshold_);  // NaN misses
  if (!missed && last_missed_) settle_candidate_t_ = t;
  last_missed_ = missed;
  const bool outside = !(error_max <= success_radius_);  // NaN is outside
  if (!outside && last_outside_) in_radius_candidate_t_ = t;
  last_outside_ = outside;
  if (!outside && k >= 1 && !out_.stopped_at_success_s) {
    out_.stopped_at_success_s = t;  // where the stopping rule ends the run
  }
  if (report == nullptr) return;
  k_.Add(static_cast<double>(report->iterations));
  eta_.Add(report->residual_norm);
  tau_.Add(report->solve_time_s);
  out_.k_max_seen = std::max(out_.k_max_seen, report->iterations);
  if (report->status != SolveStatus::kConverged) ++out_.failures;
  if (report->solve_time_s > sample_time_) ++out_.deadline_misses;
  ++out_.status_counts[std::string(ToString(report->status))];
  if (report->stopped_by != StopTest::kNone) {
    ++out_.stopped_by[StopLabel(*report)];
  }
}

RunMetrics RunMetricsAccumulator::Finish(
    const ClosedLoopOutcome& outcome) const {
  RunMetrics out = out_;
  out.steps = outcome.steps;
  out.non_finite_state = outcome.non_finite_state;
  // Only multiples of 5 s within the run (it may have ended early).
  const double duration = outcome.steps * sample_time_;
  for (auto it = out.error_at.begin(); it != out.error_at.end();) {
    it = it->first > duration + 1e-9 ? out.error_at.erase(it) : std::next(it);
  }
  if (ended_ && !last_missed_) out.settling_time_s = settle_candidate_t_;
  out.success = ended_ && !outcome.non_finite_state &&
                out.final_error_max <= success_radius_;
  if (out.success && !last_outside_) {
    out.in_radius_since_s = in_radius_candidate_t_;
    out.settled_and_stayed =
        in_radius_candidate_t_ <= (1.0 - kStayedFraction) * duration + 1e-9;
  }
  k_.Get(&out.k_mean, &out.k_std);
  eta_.Get(&out.eta_mean, &out.eta_std);
  tau_.Get(&out.tau_mean_s, &out.tau_std_s);
  if (tracking_.samples() > 0) {
    out.root_jump_p95_m = tracking_.root_jump_p95_m();
    out.saturated_share = tracking_.saturated_share();
    out.branch_switches = tracking_.branch_switches();
  }
  return out;
}

RunMetrics ComputeRunMetrics(const Trajectory& tr, double success_radius,
                             double settle_threshold, int error_at_every_s) {
  RunMetricsAccumulator accumulator(tr.sample_time, success_radius,
                                    settle_threshold, error_at_every_s);
  ForEachRecordedSample(tr, 1, [&](const ClosedLoopSample& sample) {
    accumulator.OnSample(sample);
  });
  ClosedLoopOutcome outcome;
  outcome.steps = tr.steps;
  outcome.non_finite_state = tr.non_finite_state;
  return accumulator.Finish(outcome);
}

}  // namespace herdbench
