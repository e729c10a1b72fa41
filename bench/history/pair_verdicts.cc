#include "bench/history/pair_verdicts.h"

#include <set>

#include "bench/compare/compare_results.h"
#include "bench/compare/gate_rules.h"

namespace herdbench::history {
namespace {

using compare::ComparisonResult;
using compare::ComparisonRow;
using compare::Verdict;

Step FromVerdict(Verdict v) {
  switch (v) {
    case Verdict::kRegression:
      return Step::kRegression;
    case Verdict::kImprovement:
      return Step::kImprovement;
    case Verdict::kWarning:
      return Step::kWarning;
    case Verdict::kNotAvailable:
      return Step::kNotAvailable;
    case Verdict::kNewData:
      return Step::kNewData;
    case Verdict::kReported:
      return Step::kReported;
    case Verdict::kUnchanged:
      return Step::kUnchanged;
  }
  return Step::kNone;
}

/// The note of a row: the gate's note, then its values.
std::string RowNote(const ComparisonRow& row) {
  std::string note = row.note;
  std::string values;
  if (!row.baseline.empty() || !row.current.empty()) {
    values = "previous " + row.baseline + ", this " + row.current;
    if (!row.change.empty()) values += ", change " + row.change;
  }
  if (!values.empty())
    note += (note.empty() ? "" : " (") + values + (note.empty() ? "" : ")");
  return note;
}

/// Keeps the more severe of `into` and `step`; notes of both are kept.
void Merge(StepVerdict& into, Step step, const std::string& note) {
  if (into.step == Step::kNone ||
      StepSeverity(step) < StepSeverity(into.step)) {
    into.step = step;
  }
  if (step == Step::kUnchanged || note.empty()) return;
  into.note += (into.note.empty() ? "" : "; ") + note;
}

/// The counters the gate reads (any rule).
const std::set<std::string>& GatedCounters() {
  static const std::set<std::string> gated = [] {
    std::set<std::string> s;
    for (const compare::DeterministicMetric& m :
         compare::DeterministicMetrics())
      s.insert(m.name);
    for (const char* c : compare::InstructionCounters()) s.insert(c);
    for (const char* c : compare::ReportedCounters()) s.insert(c);
    return s;
  }();
  return gated;
}

const BenchmarkValues* Find(const RunValues& run, const std::string& name) {
  const auto it = run.benchmarks.find(name);
  return it == run.benchmarks.end() ? nullptr : &it->second;
}

/// kNotComparable / kAbsent for a benchmark, or kNone when it can be
/// compared.
StepVerdict PairLevel(const PairVerdicts& pair, const std::string& benchmark,
                      const RunValues& previous, const RunValues& current) {
  const bool before = Find(previous, benchmark) != nullptr;
  const bool now = Find(current, benchmark) != nullptr;
  if (!before && !now) return {Step::kNone, ""};
  if (!pair.comparable) {
    std::string why;
    for (const std::string& r : pair.reasons) {
      why += (why.empty() ? "" : "; ") + r;
    }
    return {Step::kNotComparable, why};
  }
  if (!before) return {Step::kAbsent, "not in the previous file"};
  if (!now) return {Step::kAbsent, "not in this file"};
  return {Step::kNone, ""};
}

}  // namespace

int StepSeverity(Step step) {
  switch (step) {
    case Step::kRegression:
      return 0;
    case Step::kImprovement:
      return 1;
    case Step::kWarning:
      return 2;
    case Step::kNotAvailable:
      return 3;
    case Step::kNewData:
      return 4;
    case Step::kReported:
      return 5;
    case Step::kUnchanged:
      return 6;
    case Step::kNotComparable:
      return 7;
    case Step::kAbsent:
      return 8;
    case Step::kNone:
      return 9;
  }
  return 9;
}

const char* StepCode(Step step) {
  switch (step) {
    case Step::kNone:
      return "";
    case Step::kUnchanged:
      return "U";
    case Step::kRegression:
      return "R";
    case Step::kImprovement:
      return "I";
    case Step::kWarning:
      return "W";
    case Step::kNotAvailable:
      return "N";
    case Step::kNewData:
      return "D";
    case Step::kReported:
      return "P";
    case Step::kNotComparable:
      return "X";
    case Step::kAbsent:
      return "A";
  }
  return "";
}

PairVerdicts ComparePair(const results::BenchmarkResults& previous,
                         const results::BenchmarkResults& current) {
  PairVerdicts pair;
  compare::CompareOptions options;  // the gate's defaults
  options.keep_unchanged_rows = true;
  ComparisonResult result;
  try {
    result = compare::CompareBenchmarkResults(previous, current, options);
  } catch (const results::ResultsError& e) {
    pair.comparable = false;
    pair.reasons.push_back(std::string("the gate cannot compare them: ") +
                           e.what());
    return pair;
  }
  pair.reasons = result.warnings;
  pair.comparable = result.warnings.empty();
  pair.regressions = result.Count(Verdict::kRegression);
  pair.improvements = result.Count(Verdict::kImprovement);
  pair.warnings = result.Count(Verdict::kWarning);
  pair.unchanged = result.Count(Verdict::kUnchanged);
  pair.matched = result.matched;
  pair.added = static_cast<int>(result.added.size());
  pair.removed = static_cast<int>(result.removed.size());
  for (const ComparisonRow& row : result.rows) {
    const Step step = FromVerdict(row.verdict);
    if (row.benchmark == "(all)") {
      pair.notes.push_back(row.metric + ": " + row.note);
      continue;
    }
    const std::string note =
        step == Step::kUnchanged ? std::string() : RowNote(row);
    Merge(pair.rows[row.benchmark][row.metric], step, note);
    if (row.gate == compare::Gate::kErrored) {
      Merge(pair.errored[row.benchmark], step, note);
    }
  }
  return pair;
}

StepVerdict CounterStep(const PairVerdicts& pair, const std::string& benchmark,
                        const std::string& counter, const RunValues& previous,
                        const RunValues& current) {
  StepVerdict level = PairLevel(pair, benchmark, previous, current);
  if (level.step != Step::kNone) return level;
  const auto rows = pair.rows.find(benchmark);
  if (rows != pair.rows.end()) {
    const auto row = rows->second.find(counter);
    if (row != rows->second.end()) return row->second;
  }
  const auto errored = pair.errored.find(benchmark);
  if (errored != pair.errored.end()) return errored->second;
  const BenchmarkValues& before = *Find(previous, benchmark);
  const BenchmarkValues& now = *Find(current, benchmark);
  const bool on_both =
      before.counters.count(counter) > 0 && now.counters.count(counter) > 0;
  if (on_both && GatedCounters().count(counter) > 0) {
    return {Step::kUnchanged, ""};
  }
  return {Step::kNone, ""};
}

StepVerdict BenchmarkStep(const PairVerdicts& pair,
                          const std::string& benchmark,
                          const RunValues& previous, const RunValues& current) {
  StepVerdict level = PairLevel(pair, benchmark, previous, current);
  if (level.step != Step::kNone) return level;
  StepVerdict out;
  const auto rows = pair.rows.find(benchmark);
  if (rows != pair.rows.end()) {
    for (const char* metric : {"status", "name"}) {
      const auto row = rows->second.find(metric);
      if (row != rows->second.end()) {
        Merge(out, row->second.step, row->second.note);
      }
    }
  }
  if (out.step == Step::kNone) out.step = Step::kUnchanged;
  return out;
}

}  // namespace herdbench::history
