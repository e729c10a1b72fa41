#include "bench/compare/gate_rules.h"

#include <utility>

#include <herdbench/sim/metrics/metric_schema.h>

namespace herdbench::compare {
namespace {

using metrics::GateRule;

std::vector<const char*> CountersWithRule(GateRule rule) {
  std::vector<const char*> out;
  for (const metrics::MetricSpec* spec : metrics::RowsWithGate(rule)) {
    out.push_back(spec->counter);
  }
  return out;
}

}  // namespace

const std::vector<DeterministicMetric>& DeterministicMetrics() {
  static const std::vector<DeterministicMetric> list = [] {
    std::vector<DeterministicMetric> out;
    for (const auto& [rule, direction] :
         {std::pair{GateRule::kHigherIsWorse, Direction::kHigherIsWorse},
          std::pair{GateRule::kLowerIsWorse, Direction::kLowerIsWorse},
          std::pair{GateRule::kFinalError, Direction::kFinalError}}) {
      for (const metrics::MetricSpec* spec : metrics::RowsWithGate(rule)) {
        out.push_back(
            {spec->counter, direction,
             spec->tolerance == metrics::GateTolerance::kRelative1e9});
      }
    }
    return out;
  }();
  return list;
}

const std::vector<const char*>& InstructionCounters() {
  static const std::vector<const char*> list =
      CountersWithRule(GateRule::kInstructions);
  return list;
}

const std::vector<const char*>& ReportedCounters() {
  static const std::vector<const char*> list =
      CountersWithRule(GateRule::kReportedIfChanged);
  return list;
}

const std::vector<const char*>& TimeLimitedCounters() {
  static const std::vector<const char*> list =
      CountersWithRule(GateRule::kSuppressesVerdicts);
  return list;
}

}  // namespace herdbench::compare
