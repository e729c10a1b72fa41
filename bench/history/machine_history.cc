#include "bench/history/machine_history.h"

#include <algorithm>
#include <limits>
#include <set>
#include <utility>

#include "bench/history/run_values.h"

namespace herdbench::history {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Collects the benchmarks in order of first appearance, each sized for
/// `runs` runs.
class HistoryBuilder {
 public:
  explicit HistoryBuilder(std::size_t runs) : runs_(runs) {}

  BenchmarkHistory& Benchmark(const std::string& name) {
    const auto it = index_.find(name);
    if (it != index_.end()) return benchmarks_[it->second];
    index_.emplace(name, benchmarks_.size());
    BenchmarkHistory b;
    b.name = name;
    b.status.assign(runs_, "");
    b.steps.assign(runs_, StepVerdict{});
    benchmarks_.push_back(std::move(b));
    return benchmarks_.back();
  }

  CounterSeries& Series(BenchmarkHistory& b, const std::string& counter) {
    CounterSeries& s = b.counters[counter];
    if (s.values.empty()) {
      s.values.assign(runs_, kNaN);
      s.steps.assign(runs_, StepVerdict{});
    }
    return s;
  }

  /// Records the values of run `i`.
  void AddValues(std::size_t i, const RunValues& values) {
    for (const std::string& name : values.order) {
      const BenchmarkValues& v = values.benchmarks.at(name);
      BenchmarkHistory& b = Benchmark(name);
      b.status[i] = v.errored ? "errored: " + v.error : "ok";
      for (const auto& [counter, value] : v.counters) {
        Series(b, counter).values[i] = value;
      }
    }
  }

  /// Records the steps runs[i - 1] -> runs[i].
  void AddSteps(std::size_t i, const PairVerdicts& pair,
                const RunValues& previous, const RunValues& current) {
    std::vector<std::string> names = previous.order;
    names.insert(names.end(), current.order.begin(), current.order.end());
    std::set<std::string> done;
    for (const std::string& name : names) {
      if (!done.insert(name).second) continue;
      BenchmarkHistory& b = Benchmark(name);
      b.steps[i] = BenchmarkStep(pair, name, previous, current);
      std::set<std::string> counters;
      for (const RunValues* run : {&previous, &current}) {
        const auto it = run->benchmarks.find(name);
        if (it == run->benchmarks.end()) continue;
        for (const auto& [counter, value] : it->second.counters) {
          (void)value;
          counters.insert(counter);
        }
      }
      for (const std::string& counter : counters) {
        Series(b, counter).steps[i] =
            CounterStep(pair, name, counter, previous, current);
      }
      // A counter of this benchmark that neither file has keeps kNone.
    }
  }

  std::vector<BenchmarkHistory> Take() { return std::move(benchmarks_); }

 private:
  std::size_t runs_;
  std::map<std::string, std::size_t> index_;
  std::vector<BenchmarkHistory> benchmarks_;
};

}  // namespace

MachineHistory BuildMachineHistory(const MachineFolder& folder) {
  MachineHistory history;
  history.machine = folder.machine;
  for (const std::string& path : folder.files) {
    history.runs.push_back(
        DescribeRun(results::LoadBenchmarkResults(path), path));
  }
  std::sort(history.runs.begin(), history.runs.end(), RunsInOrder);
  HistoryBuilder builder(history.runs.size());
  results::BenchmarkResults previous;
  RunValues previous_values;
  for (std::size_t i = 0; i < history.runs.size(); ++i) {
    results::BenchmarkResults current =
        results::LoadBenchmarkResults(history.runs[i].path);
    RunValues current_values = ExtractRunValues(current);
    builder.AddValues(i, current_values);
    if (i > 0) {
      PairVerdicts pair = ComparePair(previous, current);
      builder.AddSteps(i, pair, previous_values, current_values);
      pair.rows.clear();
      pair.errored.clear();
      history.pairs.push_back(std::move(pair));
    }
    previous = std::move(current);
    previous_values = std::move(current_values);
  }
  history.benchmarks = builder.Take();
  return history;
}

}  // namespace herdbench::history
