#include "bench/results/schema_counters.h"

#include <set>

#include <herdbench/sim/metrics/metric_schema.h>

namespace herdbench::results {

std::vector<std::string> CountersNotInSchema(const BenchmarkResults& results) {
  std::vector<std::string> out;
  std::set<std::string> seen;
  for (const BenchmarkEntry& e : results.entries) {
    for (const auto& [counter, value] : e.counters) {
      if (metrics::FindMetricByCounter(counter.c_str()) != nullptr) continue;
      std::string item = e.run_name + ": " + counter;
      if (seen.insert(item).second) out.push_back(std::move(item));
    }
  }
  return out;
}

}  // namespace herdbench::results
