#include "bench/suite/run_metric_counters.h"

#include <optional>

#include <herdbench/sim/metrics/metric_schema.h>
#include <herdbench/sim/closed_loop/run_metric_values.h>

namespace herdbench::bench {

void SetRunMetricCounters(benchmark::State& state, const Scenario& scenario,
                          const ExperimentResult& result,
                          ClosedLoopFamily family) {
  using metrics::RunCounter;
  auto& c = state.counters;
  for (const metrics::MetricSpec& spec : metrics::kMetricSchema) {
    if (spec.run_counter == RunCounter::kNone) continue;
    if (spec.run_counter == RunCounter::kClosedLoopOnly &&
        family != ClosedLoopFamily::kClosedLoop) {
      continue;
    }
    const std::optional<double> value =
        metrics::RunMetricValue(spec.id, result.metrics);
    if (value) {
      c[spec.counter] = *value;
    } else if (spec.when_absent == metrics::WhenAbsent::kMinusOne) {
      c[spec.counter] = -1.0;
    }
  }
  c[metrics::CounterName(metrics::Metric::kSamples)] = result.trajectory.steps;
  c[metrics::CounterName(metrics::Metric::kSampleTime)] = scenario.T;
}

}  // namespace herdbench::bench
