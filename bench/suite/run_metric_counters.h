#pragma once

// The counters of one closed-loop run (closed_loop/ and
// closed_loop/robotarium/), written from the metric schema
// (sim/metrics/metric_schema.h): every row with a run_counter, plus samples and T.

#include <benchmark/benchmark.h>

#include <herdbench/sim/experiment/experiment.h>
#include <herdbench/sim/scenario/scenario.h>

namespace herdbench::bench {

/// Which closed-loop family the counters are for (the schema's run_counter
/// column says which rows each one gets).
enum class ClosedLoopFamily { kClosedLoop, kRobotarium };

/// Sets the RunMetrics counters of the schema for `family` (a metric that is
/// absent gets -1 or no counter, as its row says), `samples` (the run's
/// steps) and `T` (s).
void SetRunMetricCounters(benchmark::State& state, const Scenario& scenario,
                          const ExperimentResult& result,
                          ClosedLoopFamily family);

}  // namespace herdbench::bench
