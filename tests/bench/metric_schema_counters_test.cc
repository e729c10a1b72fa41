// Every counter the suite writes is in the metric schema
// (sim/metrics/metric_schema.h): the committed results files (every family of the
// full suite and the gate's baseline), the shared closed-loop counter writer
// run in process, and a fake counter that the same check must refuse.
#include <benchmark/benchmark.h>
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>
#include <vector>

#include "bench/results/benchmark_results.h"
#include "bench/results/schema_counters.h"
#include "bench/suite/run_metric_counters.h"
#include <herdbench/sim/experiment/experiment.h>
#include <herdbench/sim/metrics/metric_schema.h>
#include <herdbench/sim/scenario/scenario_file.h>
#include "tests/compare/results_json.h"
#include "tests/support/test_paths.h"

namespace herdbench::bench {
namespace {

using metrics::Metric;

std::string Join(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& item : items) out += item + "\n";
  return out;
}

TEST(MetricSchemaCounters, TheCommittedResultsHaveNoCounterOutsideTheSchema) {
  for (const char* file : {"results/amd-epyc-2c/2026-12-22-6c8f15ae12b9.json",
                           "results/baseline/baseline.json"}) {
    const results::BenchmarkResults r =
        results::LoadBenchmarkResults(testing::SourcePath(file));
    ASSERT_GT(r.entries.size(), 100u) << file;
    EXPECT_EQ(Join(results::CountersNotInSchema(r)), "") << file;
  }
}

TEST(MetricSchemaCounters, ACounterMissingFromTheSchemaFailsTheCheck) {
  const std::string text = testing::ResultsFile(testing::Repetitions(
      "closed_loop/s/implicit/lm/T:10", 2,
      "\"k_mean\": 3, \"status:converged\": 1, \"k_maen\": 3"));
  const results::BenchmarkResults r = testing::Parse(text, "fake.json");
  EXPECT_EQ(
      results::CountersNotInSchema(r),
      (std::vector<std::string>{"closed_loop/s/implicit/lm/T:10: k_maen"}));
}

/// Captures the counters of every run it is given.
class CounterCapture : public benchmark::BenchmarkReporter {
 public:
  bool ReportContext(const Context&) override { return true; }
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      for (const auto& [name, counter] : run.counters) {
        counters[run.run_name.function_name].insert(name);
      }
    }
  }
  std::map<std::string, std::set<std::string>> counters;
};

TEST(MetricSchemaCounters, TheSharedClosedLoopWriterWritesSchemaCountersOnly) {
  const Scenario implicit =
      LoadScenario(testing::SourcePath("scenarios/paper/table1-inverse.yaml"),
                   {{"duration", "0.5"}});
  Scenario explicit_design = implicit;
  explicit_design.controller.design = ControllerDesign::kExplicit;
  const ExperimentResult a = RunExperiment(implicit);
  const ExperimentResult b = RunExperiment(explicit_design);
  struct Case {
    const char* name;
    const Scenario* scenario;
    const ExperimentResult* result;
    ClosedLoopFamily family;
  };
  for (const Case& c : {Case{"schema/implicit/closed_loop", &implicit, &a,
                             ClosedLoopFamily::kClosedLoop},
                        Case{"schema/implicit/robotarium", &implicit, &a,
                             ClosedLoopFamily::kRobotarium},
                        Case{"schema/explicit/closed_loop", &explicit_design,
                             &b, ClosedLoopFamily::kClosedLoop}}) {
    benchmark::RegisterBenchmark(c.name, [c](benchmark::State& state) {
      for (auto _ : state) {
      }
      SetRunMetricCounters(state, *c.scenario, *c.result, c.family);
    })->Iterations(1);
  }
  CounterCapture capture;
  benchmark::RunSpecifiedBenchmarks(&capture, "^schema/");
  ASSERT_EQ(capture.counters.size(), 3u);
  for (const auto& [benchmark_name, names] : capture.counters) {
    for (const std::string& counter : names) {
      EXPECT_NE(metrics::FindMetricByCounter(counter.c_str()), nullptr)
          << benchmark_name << ": " << counter;
    }
  }
  // The implicit design has the root tracking; robotarium has no eta_std;
  // the explicit design never settles here (-1) and has no tracking.
  const auto& closed = capture.counters["schema/implicit/closed_loop"];
  EXPECT_TRUE(closed.count(metrics::CounterName(Metric::kRootJumpP95)));
  EXPECT_TRUE(closed.count(metrics::CounterName(Metric::kEtaStd)));
  EXPECT_TRUE(closed.count(metrics::CounterName(Metric::kSamples)));
  EXPECT_FALSE(capture.counters["schema/implicit/robotarium"].count(
      metrics::CounterName(Metric::kEtaStd)));
  EXPECT_FALSE(capture.counters["schema/explicit/closed_loop"].count(
      metrics::CounterName(Metric::kRootJumpP95)));
  EXPECT_TRUE(capture.counters["schema/explicit/closed_loop"].count(
      metrics::CounterName(Metric::kSettlingTime)));
}

}  // namespace
}  // namespace herdbench::bench
