#include "bench/results/run_coverage.h"

#include <herdbench/sim/text/text_safety.h>

namespace herdbench::results {

std::string RunFilter(const BenchmarkResults& results) {
  return results.Context("benchmark_filter", "");
}

std::string WhyNotAWholeRun(const BenchmarkResults& results) {
  if (results.context.count("shard_index") > 0) {
    return "one shard of a run (shard_index " +
           Excerpt(results.Context("shard_index"), 40) + ")";
  }
  const std::string filter = RunFilter(results);
  if (!filter.empty()) {
    return "a filtered run (benchmark_filter '" + Excerpt(filter, 200) + "')";
  }
  return "";
}

}  // namespace herdbench::results
