// The metric schema (sim/metrics/metric_schema.h): its rows are consistent (unique
// names and keys, every deterministic counter gated or explicitly reported
// only, timed metrics never gated), its counter patterns match what the
// suite writes and nothing else, and the writers that loop over it
// (summary.json, the Monte Carlo timing keys) produce the keys it lists.
#include <herdbench/sim/metrics/metric_schema.h>

#include <gtest/gtest.h>

#include <cstring>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <herdbench/sim/experiment/experiment.h>
#include <herdbench/sim/montecarlo/monte_carlo_file.h>
#include <herdbench/sim/closed_loop/run_metric_values.h>
#include <herdbench/sim/closed_loop/run_metrics.h>
#include <herdbench/sim/output/run_outputs.h>
#include <herdbench/sim/scenario/scenario_file.h>
#include "tests/support/test_paths.h"

namespace herdbench::metrics {
namespace {

bool Empty(const char* text) {
  return *text == '\0';
}

TEST(MetricSchema, NamesKeysAndCountersAreUnique) {
  std::set<std::string> names, summary, row, aggregate, counters;
  for (const MetricSpec& s : kMetricSchema) {
    EXPECT_TRUE(names.insert(s.name).second) << s.name;
    if (!Empty(s.summary_key)) {
      EXPECT_TRUE(summary.insert(s.summary_key).second) << s.summary_key;
    }
    if (s.montecarlo_place == MonteCarloPlace::kRow) {
      EXPECT_TRUE(row.insert(s.montecarlo_key).second) << s.montecarlo_key;
    }
    if (s.montecarlo_place == MonteCarloPlace::kAggregate) {
      EXPECT_TRUE(aggregate.insert(s.montecarlo_key).second)
          << s.montecarlo_key;
    }
    EXPECT_EQ(s.montecarlo_place == MonteCarloPlace::kNone,
              Empty(s.montecarlo_key))
        << s.name;
    if (!Empty(s.counter)) {
      EXPECT_TRUE(counters.insert(s.counter).second) << s.counter;
    }
  }
}

TEST(MetricSchema, EveryDeterministicCounterIsGatedOrSaysWhyNot) {
  for (const MetricSpec& s : kMetricSchema) {
    if (Empty(s.counter)) continue;
    if (s.kind == MetricKind::kTimed) {
      // Wall time is never a verdict: at most reported or a suppressor.
      EXPECT_TRUE(s.gate == GateRule::kNotGated ||
                  s.gate == GateRule::kReportedIfChanged ||
                  s.gate == GateRule::kSuppressesVerdicts)
          << s.name;
      continue;
    }
    if (s.gate == GateRule::kNotGated) {
      EXPECT_FALSE(Empty(s.not_gated))
          << s.name << ": a deterministic counter the gate does not read "
          << "needs its reason in not_gated";
    } else {
      EXPECT_TRUE(Empty(s.not_gated)) << s.name;
    }
  }
}

TEST(MetricSchema, GateRulesHaveTheirTolerance) {
  for (const MetricSpec& s : kMetricSchema) {
    switch (s.gate) {
      case GateRule::kHigherIsWorse:
      case GateRule::kLowerIsWorse:
        EXPECT_TRUE(s.tolerance == GateTolerance::kExact ||
                    s.tolerance == GateTolerance::kRelative1e9)
            << s.name;
        // Counts and flags are exact; means within a relative 1e-9.
        EXPECT_EQ(s.tolerance == GateTolerance::kExact,
                  s.type != ValueType::kReal)
            << s.name;
        break;
      case GateRule::kFinalError:
        EXPECT_EQ(s.tolerance, GateTolerance::kFinalErrorTolerance) << s.name;
        break;
      case GateRule::kInstructions:
        EXPECT_EQ(s.tolerance, GateTolerance::kInstructionsThreshold) << s.name;
        break;
      default:
        EXPECT_EQ(s.tolerance, GateTolerance::kNone) << s.name;
    }
    if (s.gate != GateRule::kNotGated) {
      EXPECT_FALSE(Empty(s.counter)) << s.name << ": the gate reads counters";
    }
  }
}

TEST(MetricSchema, EveryRowHasAUnitAndAFormat) {
  for (const MetricSpec& s : kMetricSchema) {
    EXPECT_FALSE(Empty(s.unit)) << s.name;
    EXPECT_EQ(s.format[0], '%') << s.name;
  }
}

TEST(MetricSchema, TheRunMetricsColumnReadsEveryMemberItNames) {
  RunMetrics m;
  m.root_jump_p95_m = 0.5;
  m.saturated_share = 0.25;
  m.branch_switches = 3;
  m.settling_time_s = 12.0;
  m.stopped_at_success_s = 9.0;
  for (const MetricSpec& s : kMetricSchema) {
    const bool reads = !Empty(s.run_member) && s.type != ValueType::kRecord;
    EXPECT_EQ(RunMetricValue(s.id, m).has_value(), reads) << s.name;
    // A row written from RunMetrics by the closed-loop counter writer.
    if (s.run_counter != RunCounter::kNone) {
      EXPECT_TRUE(reads) << s.name;
      EXPECT_FALSE(Empty(s.counter)) << s.name;
    }
  }
  EXPECT_EQ(*RunMetricValue(Metric::kBranchSwitches, m), 3.0);
  EXPECT_FALSE(RunMetricValue(Metric::kBranchSwitches, RunMetrics{}));
}

TEST(MetricSchema, CounterPatternsMatchWhatTheSuiteWritesOnly) {
  const auto id = [](const char* counter) {
    const MetricSpec* s = FindMetricByCounter(counter);
    return s == nullptr ? std::string("none") : std::string(s->name);
  };
  EXPECT_EQ(id("k_mean"), "k_mean");
  EXPECT_EQ(id("runs"), "runs");
  EXPECT_EQ(id("runs_near_miss"), "runs_of_class");
  EXPECT_EQ(id("status:converged"), "status");
  EXPECT_EQ(id("stopped_by:NLOPT_FORCED_STOP__residual_evaluation_failed_"),
            "stopped_by_share");
  EXPECT_EQ(id("size:10x20:sgm_time_s"), "class_sgm_time_s");
  EXPECT_EQ(id("origin:planted:success_rate"), "class_success_rate");
  // Placeholders take at least one character and no ':'.
  EXPECT_EQ(id("status:"), "none");
  EXPECT_EQ(id("size::applicable"), "none");
  EXPECT_EQ(id("a:b:c:applicable"), "none");
  EXPECT_EQ(id("k_mean_typo"), "none");
  EXPECT_EQ(id("tau_mean_s"), "none");  // the summary key, not the counter
  EXPECT_STREQ(CounterSuffix(Metric::kClassApplicable), "applicable");
  EXPECT_STREQ(CounterSuffix(Metric::kKMean), "k_mean");
}

TEST(MetricSchema, SummaryJsonHasTheSchemasKeysInItsOrder) {
  Scenario s =
      LoadScenario(testing::SourcePath("scenarios/paper/table1-inverse.yaml"),
                   {{"duration", "1"}});
  const ExperimentResult r = RunExperiment(s);
  const nlohmann::ordered_json j =
      nlohmann::ordered_json::parse(FormatSummaryJson(s, r));
  std::vector<std::string> keys;
  for (const auto& [key, value] : j.items()) keys.push_back(key);
  std::size_t at = 0;
  for (const MetricSpec& spec : kMetricSchema) {
    if (Empty(spec.summary_key)) continue;
    std::size_t found = at;
    while (found < keys.size() && keys[found] != spec.summary_key) ++found;
    ASSERT_LT(found, keys.size())
        << spec.summary_key << " missing or out of the schema's order";
    at = found + 1;
    if (spec.type == ValueType::kFlag) {
      EXPECT_TRUE(j[spec.summary_key].is_boolean()) << spec.summary_key;
    } else if (spec.type == ValueType::kCount) {
      EXPECT_TRUE(j[spec.summary_key].is_number_integer() ||
                  j[spec.summary_key].is_null())
          << spec.summary_key;
    }
  }
}

TEST(MetricSchema, MonteCarloTimingKeysAreTheTimedRows) {
  EXPECT_EQ(MonteCarloTimingKeys(),
            (std::vector<std::string>{"rows.tau_mean_s",
                                      "aggregate.median_tau_mean_s"}));
}

TEST(MetricSchema, TheTableListsEveryRow) {
  const std::string table = MetricSchemaTable();
  std::size_t lines = 0;
  for (char c : table) lines += c == '\n';
  EXPECT_EQ(lines, kMetricCount + 1);
  EXPECT_NE(table.find("\nk_mean\titerations\tdeterministic\t"),
            std::string::npos);
}

}  // namespace
}  // namespace herdbench::metrics
