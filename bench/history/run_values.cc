#include "bench/history/run_values.h"

#include <set>
#include <string_view>

#include "bench/compare/compare_values.h"

namespace herdbench::history {

RunValues ExtractRunValues(const results::BenchmarkResults& results) {
  RunValues out;
  const compare::RepetitionIndex index = compare::IndexRepetitions(results);
  for (const std::string_view view : compare::RepeatedBenchmarks(results)) {
    const std::string name(view);
    const compare::Side side = compare::MakeSide(index, view);
    BenchmarkValues values;
    if (side.ok.empty()) {
      values.errored = true;
      values.error = side.all.front()->error_message;
    } else {
      std::set<std::string> counters;
      for (const results::BenchmarkEntry* e : side.ok) {
        for (const auto& [counter, value] : e->counters) {
          (void)value;
          counters.insert(counter);
        }
      }
      for (const std::string& counter : counters) {
        values.counters[counter] = compare::Median(side.Values(counter));
      }
      values.counters[kWallTimeCounter] = compare::Median(side.RealTimes());
    }
    out.order.push_back(name);
    out.benchmarks.emplace(name, std::move(values));
  }
  return out;
}

}  // namespace herdbench::history
