// The gate reads its rules from the metric schema (sim/metrics/metric_schema.h):
// every counter the schema gates gets a verdict from `compare` when it gets
// worse, and a deterministic counter the schema leaves ungated gets none.
#include <gtest/gtest.h>

#include <string>

#include "bench/compare/compare_results.h"
#include <herdbench/sim/metrics/metric_schema.h>
#include "tests/compare/results_json.h"

namespace herdbench::compare {
namespace {

using ::herdbench::testing::Parse;
using ::herdbench::testing::Repetitions;
using ::herdbench::testing::ResultsFile;
using metrics::GateRule;
using metrics::MetricSpec;

const char kName[] = "closed_loop/s/implicit/lm/T:10";

ComparisonResult CompareCounter(const std::string& counter,
                                const std::string& base, const std::string& cur,
                                const std::string& more = "") {
  const auto file = [&](const std::string& v) {
    return ResultsFile(
        Repetitions(kName, 3, "\"" + counter + "\": " + v + more));
  };
  return CompareBenchmarkResults(Parse(file(base), "base.json"),
                                 Parse(file(cur), "cur.json"), {});
}

int RowsOf(const ComparisonResult& r, const std::string& counter) {
  int n = 0;
  for (const ComparisonRow& row : r.rows) n += row.metric == counter;
  return n;
}

/// A worse value than 10 for a row's rule (instructions: beyond 2 %).
const char* Worse(const MetricSpec& spec) {
  return spec.gate == GateRule::kLowerIsWorse ? "5" : "20";
}

TEST(CompareSchema, EveryGatedCounterOfTheSchemaIsGated) {
  int gated = 0;
  for (const MetricSpec& spec : metrics::kMetricSchema) {
    if (spec.gate == GateRule::kNotGated ||
        spec.gate == GateRule::kSuppressesVerdicts) {
      continue;
    }
    ++gated;
    const ComparisonResult r = CompareCounter(spec.counter, "10", Worse(spec));
    ASSERT_EQ(RowsOf(r, spec.counter), 1) << spec.counter;
    for (const ComparisonRow& row : r.rows) {
      if (row.metric != spec.counter) continue;
      if (spec.gate == GateRule::kReportedIfChanged) {
        EXPECT_EQ(row.verdict, Verdict::kReported) << spec.counter;
        EXPECT_FALSE(r.failed()) << spec.counter;
      } else {
        EXPECT_EQ(row.verdict, Verdict::kRegression) << spec.counter;
        EXPECT_EQ(row.gate, spec.gate == GateRule::kInstructions
                                ? Gate::kInstructions
                                : Gate::kDeterministic)
            << spec.counter;
      }
    }
  }
  // solver_iterations ... final_error_max, instructions, deadline_misses.
  EXPECT_EQ(gated, 12);
}

TEST(CompareSchema, DeterministicCountersTheSchemaLeavesUngatedGetNoRow) {
  for (const MetricSpec& spec : metrics::kMetricSchema) {
    if (spec.gate != GateRule::kNotGated || *spec.counter == '\0' ||
        std::string(spec.counter).find('<') != std::string::npos) {
      continue;
    }
    const ComparisonResult r = CompareCounter(spec.counter, "10", "20");
    EXPECT_EQ(RowsOf(r, spec.counter), 0) << spec.counter;
    EXPECT_FALSE(r.failed()) << spec.counter;
  }
}

TEST(CompareSchema, TheSchemasTimeLimitCounterTurnsVerdictsIntoWarnings) {
  for (const MetricSpec& spec : metrics::kMetricSchema) {
    if (spec.gate != GateRule::kSuppressesVerdicts) continue;
    const ComparisonResult r =
        CompareCounter("success_rate", "0.5", "0.4",
                       std::string(", \"") + spec.counter + "\": 1");
    EXPECT_FALSE(r.failed()) << spec.counter;
    EXPECT_EQ(r.Count(Verdict::kWarning), 1) << spec.counter;
  }
}

}  // namespace
}  // namespace herdbench::compare
