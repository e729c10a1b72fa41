#include "bench/history/history_data.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "bench/compare/gate_rules.h"
#include "bench/history/run_values.h"
#include <herdbench/sim/metrics/metric_schema.h>

namespace herdbench::history {
namespace {

using Json = nlohmann::ordered_json;

/// A value for the page: null when not finite, else 10 significant digits.
Json Value(double v) {
  if (!std::isfinite(v)) return nullptr;
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", v);
  return std::strtod(text, nullptr);
}

/// Gated counters first, in the gate's order, after the wall time.
std::vector<std::string> CounterOrder(const MachineHistory& m) {
  std::set<std::string> present;
  for (const BenchmarkHistory& b : m.benchmarks) {
    for (const auto& [counter, series] : b.counters) {
      (void)series;
      present.insert(counter);
    }
  }
  std::vector<std::string> order;
  std::set<std::string> placed;
  auto place = [&](const std::string& c) {
    if (present.count(c) > 0 && placed.insert(c).second) order.push_back(c);
  };
  place(kWallTimeCounter);
  for (const compare::DeterministicMetric& d : compare::DeterministicMetrics())
    place(d.name);
  for (const char* c : compare::InstructionCounters()) place(c);
  for (const char* c : compare::ReportedCounters()) place(c);
  for (const std::string& c : present) place(c);
  return order;
}

Json Runs(const MachineHistory& m) {
  Json runs = Json::array();
  for (const HistoryRun& r : m.runs) {
    runs.push_back({{"file", r.file},
                    {"commit", r.commit},
                    {"date", r.date},
                    {"kind", r.kind},
                    {"setup", r.setup},
                    {"benchmarks", r.benchmarks}});
  }
  return runs;
}

Json Pairs(const MachineHistory& m) {
  Json pairs = Json::array();
  for (const PairVerdicts& p : m.pairs) {
    pairs.push_back({{"comparable", p.comparable},
                     {"reasons", p.reasons},
                     {"notes", p.notes},
                     {"regressions", p.regressions},
                     {"improvements", p.improvements},
                     {"warnings", p.warnings},
                     {"unchanged", p.unchanged},
                     {"matched", p.matched},
                     {"added", p.added},
                     {"removed", p.removed}});
  }
  return pairs;
}

/// The step codes of a series as one string, one character per run ('-'
/// for kNone), and the notes of the steps that have one.
void Steps(const std::vector<StepVerdict>& steps, std::string& codes,
           Json& notes) {
  codes.clear();
  notes = Json::object();
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const char* code = StepCode(steps[i].step);
    codes += *code == '\0' ? '-' : *code;
    if (!steps[i].note.empty()) notes[std::to_string(i)] = steps[i].note;
  }
}

Json Benchmark(const BenchmarkHistory& b,
               const std::map<std::string, std::size_t>& counter_index) {
  std::string codes;
  Json notes;
  Steps(b.steps, codes, notes);
  Json out = {{"name", b.name}, {"status", b.status}, {"steps", codes}};
  if (!notes.empty()) out["notes"] = notes;
  Json series = Json::array();
  std::vector<std::pair<std::size_t, const CounterSeries*>> ordered;
  for (const auto& [counter, s] : b.counters) {
    ordered.emplace_back(counter_index.at(counter), &s);
  }
  std::sort(ordered.begin(), ordered.end());
  for (const auto& [index, s] : ordered) {
    Json values = Json::array();
    for (double v : s->values) values.push_back(Value(v));
    std::string step_codes;
    Json step_notes;
    Steps(s->steps, step_codes, step_notes);
    Json one = {{"c", index}, {"v", values}, {"s", step_codes}};
    if (!step_notes.empty()) one["n"] = step_notes;
    series.push_back(one);
  }
  out["series"] = series;
  return out;
}

Json Machine(const MachineHistory& m) {
  const std::vector<std::string> order = CounterOrder(m);
  std::map<std::string, std::size_t> counter_index;
  Json counters = Json::array();
  for (const std::string& c : order) {
    counter_index.emplace(c, counters.size());
    counters.push_back(
        {{"name", c}, {"unit", CounterUnit(c)}, {"gate", CounterGate(c)}});
  }
  Json benchmarks = Json::array();
  for (const BenchmarkHistory& b : m.benchmarks) {
    benchmarks.push_back(Benchmark(b, counter_index));
  }
  return {{"machine", m.machine},
          {"runs", Runs(m)},
          {"pairs", Pairs(m)},
          {"counters", counters},
          {"benchmarks", benchmarks}};
}

}  // namespace

std::string CounterUnit(const std::string& counter) {
  if (counter == kWallTimeCounter) return "s";
  const metrics::MetricSpec* spec =
      metrics::FindMetricByCounter(counter.c_str());
  return spec == nullptr ? "" : spec->unit;
}

std::string CounterGate(const std::string& counter) {
  if (counter == kWallTimeCounter) return "reported";
  const metrics::MetricSpec* spec =
      metrics::FindMetricByCounter(counter.c_str());
  return spec == nullptr ? metrics::ToString(metrics::GateRule::kNotGated)
                         : metrics::ToString(spec->gate);
}

std::string HistoryDataScript(const std::vector<MachineHistory>& machines) {
  Json data = {{"format", "herdbench-history"}, {"version", 1}};
  Json list = Json::array();
  for (const MachineHistory& m : machines) list.push_back(Machine(m));
  data["machines"] = list;
  // ensure_ascii keeps the file plain ASCII whatever a name holds; "<" is
  // escaped too so the text stays inert if it is ever inlined in a page.
  std::string text = data.dump(-1, ' ', true);
  std::string out = "window.HERDBENCH_HISTORY = ";
  out.reserve(text.size() + 64);
  for (char c : text) {
    if (c == '<') {
      out += "\\u003c";
    } else {
      out += c;
    }
  }
  out += ";\n";
  return out;
}

}  // namespace herdbench::history
