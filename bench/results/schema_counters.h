#pragma once

// Which counters of a results file the metric schema (sim/metrics/metric_schema.h)
// does not declare: a counter the suite writes must have a row there, so
// that the gate, the report and the docs know its unit and rule.

#include <string>
#include <vector>

#include "bench/results/benchmark_results.h"

namespace herdbench::results {

/// "<benchmark>: <counter>" for every counter of the file's entries that
/// matches no counter (or counter pattern) of the schema, each pair once,
/// in file order.
std::vector<std::string> CountersNotInSchema(const BenchmarkResults& results);

}  // namespace herdbench::results
