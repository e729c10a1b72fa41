#include <herdbench/sim/metrics/metric_schema.h>

#include <cstring>
#include <utility>

namespace herdbench::metrics {
namespace {

/// Matches `text` against `pattern` from the given positions: literal
/// characters must be equal, a placeholder <...> takes one or more
/// characters other than ':'.
bool Matches(const char* pattern, const char* text) {
  if (*pattern == '\0') return *text == '\0';
  if (*pattern != '<')
    return *pattern == *text && Matches(pattern + 1, text + 1);
  const char* after = std::strchr(pattern, '>');
  if (after == nullptr) return false;  // not a pattern the table may hold
  ++after;
  for (const char* end = text; *end != '\0' && *end != ':';) {
    ++end;  // at least one character
    if (Matches(after, end)) return true;
  }
  return false;
}

bool IsPattern(const char* counter) {
  return std::strchr(counter, '<') != nullptr;
}

}  // namespace

bool CounterMatches(const MetricSpec& spec, const char* name) {
  if (*spec.counter == '\0') return false;
  if (!IsPattern(spec.counter)) return std::strcmp(spec.counter, name) == 0;
  return Matches(spec.counter, name);
}

const MetricSpec* FindMetricByCounter(const char* name) {
  for (const MetricSpec& spec : kMetricSchema) {
    if (!IsPattern(spec.counter) && CounterMatches(spec, name)) return &spec;
  }
  for (const MetricSpec& spec : kMetricSchema) {
    if (IsPattern(spec.counter) && CounterMatches(spec, name)) return &spec;
  }
  return nullptr;
}

std::vector<const MetricSpec*> RowsWithGate(GateRule rule) {
  std::vector<const MetricSpec*> out;
  for (const MetricSpec& spec : kMetricSchema) {
    if (spec.gate == rule) out.push_back(&spec);
  }
  return out;
}

std::vector<std::string> TimedMonteCarloKeys() {
  std::vector<std::string> out;
  for (const auto& [place, prefix] :
       {std::pair{MonteCarloPlace::kRow, "rows."},
        std::pair{MonteCarloPlace::kAggregate, "aggregate."}}) {
    for (const MetricSpec& spec : kMetricSchema) {
      if (spec.kind == MetricKind::kTimed && spec.montecarlo_place == place) {
        out.push_back(prefix + std::string(spec.montecarlo_key));
      }
    }
  }
  return out;
}

const char* ToString(MetricKind kind) {
  return kind == MetricKind::kTimed ? "timed" : "deterministic";
}

const char* ToString(GateRule rule) {
  switch (rule) {
    case GateRule::kNotGated:
      return "not-gated";
    case GateRule::kHigherIsWorse:
      return "higher-is-worse";
    case GateRule::kLowerIsWorse:
      return "lower-is-worse";
    case GateRule::kFinalError:
      return "final-error";
    case GateRule::kInstructions:
      return "instructions";
    case GateRule::kReportedIfChanged:
      return "reported";
    case GateRule::kSuppressesVerdicts:
      return "suppresses-verdicts";
  }
  return "?";
}

const char* ToString(GateTolerance tolerance) {
  switch (tolerance) {
    case GateTolerance::kNone:
      return "-";
    case GateTolerance::kExact:
      return "exact";
    case GateTolerance::kRelative1e9:
      return "relative-1e-9";
    case GateTolerance::kFinalErrorTolerance:
      return "--final-error-tolerance";
    case GateTolerance::kInstructionsThreshold:
      return "--threshold-instructions";
  }
  return "?";
}

namespace {

const char* ToString(ValueType type) {
  switch (type) {
    case ValueType::kReal:
      return "real";
    case ValueType::kCount:
      return "count";
    case ValueType::kFlag:
      return "flag";
    case ValueType::kRecord:
      return "record";
  }
  return "?";
}

std::string MonteCarloKey(const MetricSpec& s) {
  switch (s.montecarlo_place) {
    case MonteCarloPlace::kNone:
      return "";
    case MonteCarloPlace::kRow:
      return std::string("rows.") + s.montecarlo_key;
    case MonteCarloPlace::kAggregate:
      return std::string("aggregate.") + s.montecarlo_key;
  }
  return "";
}

const char* ToString(RunCounter c) {
  switch (c) {
    case RunCounter::kNone:
      return "-";
    case RunCounter::kEveryClosedLoop:
      return "every-closed-loop";
    case RunCounter::kClosedLoopOnly:
      return "closed_loop-only";
  }
  return "?";
}

}  // namespace

std::string MetricSchemaTable() {
  std::string out =
      "name\tunit\tkind\ttype\trun_member\tsummary_key\tmontecarlo_key\t"
      "counter\trun_counter\tgate\ttolerance\tformat\tnot_gated\n";
  const auto cell = [&](const std::string& text, char end) {
    out += text.empty() ? "-" : text;
    out += end;
  };
  for (const MetricSpec& s : kMetricSchema) {
    cell(s.name, '\t');
    cell(s.unit, '\t');
    cell(ToString(s.kind), '\t');
    cell(ToString(s.type), '\t');
    cell(s.run_member, '\t');
    cell(s.summary_key, '\t');
    cell(MonteCarloKey(s), '\t');
    cell(s.counter, '\t');
    cell(ToString(s.run_counter), '\t');
    cell(ToString(s.gate), '\t');
    cell(ToString(s.tolerance), '\t');
    cell(s.format, '\t');
    cell(s.not_gated, '\n');
  }
  return out;
}

}  // namespace herdbench::metrics
