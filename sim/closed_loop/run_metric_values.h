#pragma once

// The RunMetrics column of the metric schema (sim/metrics/metric_schema.h): the
// value of each row that names a run_member, for the writers that loop over
// the schema (summary.json, the closed-loop counters).

#include <optional>

#include <herdbench/sim/metrics/metric_schema.h>

namespace herdbench {
struct RunMetrics;
}  // namespace herdbench

namespace herdbench::metrics {

/// The value of a row with a run_member in `m` as a number (a flag as 1 or
/// 0); empty when the member is an empty optional, or the row has no
/// run_member or is a record (the writers build records themselves).
std::optional<double> RunMetricValue(Metric id, const RunMetrics& m);

}  // namespace herdbench::metrics
