#include "bench/compare/compare_results.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>
#include <utility>
#include <vector>

#include "bench/compare/compare_values.h"
#include "bench/compare/gate_rules.h"

namespace herdbench::compare {
namespace {

using results::BenchmarkEntry;
using results::BenchmarkResults;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// At most this many repetition values are quoted in a warning.
constexpr std::size_t kQuotedValues = 6;

// ---- Rows -------------------------------------------------------------------

class BenchmarkComparison {
 public:
  BenchmarkComparison(const std::string& name, const Side& base,
                      const Side& cur, const CompareOptions& options,
                      ComparisonResult& out)
      : name_(name), base_(base), cur_(cur), options_(options), out_(out) {}

  void Run() {
    NameCollisions();
    if (!Status()) return;
    for (const DeterministicMetric& m : DeterministicMetrics()) {
      Deterministic(m);
    }
    bool instructions = false;
    for (const char* counter : InstructionCounters()) {
      Instructions(counter);
      instructions |= base_.Has(counter) || cur_.Has(counter);
    }
    for (const char* counter : ReportedCounters()) {
      ReportedIfChanged(counter);
    }
    if (!instructions) WallTime();
  }

 private:
  ComparisonRow& Add(const std::string& metric, Gate gate, Verdict verdict,
                     double b, double c, const std::string& note) {
    if (verdict == Verdict::kUnchanged && !options_.keep_unchanged_rows) {
      ++out_.unchanged_not_kept;
      out_.wall_time_unchanged_not_kept += gate == Gate::kWallTime;
      unkept_ = ComparisonRow{};
      return unkept_;
    }
    ComparisonRow row;
    row.benchmark = name_;
    row.metric = metric;
    row.gate = gate;
    row.verdict = verdict;
    row.baseline_value = b;
    row.current_value = c;
    row.baseline = FormatValue(b);
    row.current = FormatValue(c);
    row.change = FormatChange(b, c);
    row.note = note;
    out_.rows.push_back(row);
    return out_.rows.back();
  }

  ComparisonRow& AddStatus(Gate gate, Verdict verdict, const std::string& b,
                           const std::string& c, const std::string& note) {
    ComparisonRow& row = Add("status", gate, verdict, kNaN, kNaN, note);
    row.baseline = b;
    row.current = c;
    row.change = "";
    return row;
  }

  void NameCollisions() {
    for (const Side* side : {&base_, &cur_}) {
      std::set<std::string> run_names;
      for (const BenchmarkEntry* e : side->all) run_names.insert(e->run_name);
      if (run_names.size() < 2) continue;
      std::string list;
      for (const std::string& n : run_names) {
        list += (list.empty() ? "" : ", ") + n;
      }
      ComparisonRow& row =
          AddStatus(Gate::kOther, Verdict::kWarning, "", "",
                    std::string(side == &base_ ? "baseline" : "current") +
                        ": several runs share this base name (" + list +
                        "); their repetitions are pooled");
      row.metric = "name";
    }
  }

  /// Error status rows; false when there is nothing further to compare.
  bool Status() {
    const bool base_ok = !base_.ok.empty(), cur_ok = !cur_.ok.empty();
    if (!base_ok && !cur_ok) {
      AddStatus(Gate::kErrored, Verdict::kUnchanged, ErrorText(base_.all),
                ErrorText(cur_.all), "errored on both sides");
      return false;
    }
    if (base_ok && !cur_ok) {
      AddStatus(Gate::kErrored, Verdict::kRegression, "ok", ErrorText(cur_.all),
                "every repetition errored: the benchmark stopped working");
      return false;
    }
    if (!base_ok && cur_ok) {
      AddStatus(Gate::kErrored, Verdict::kNewData, ErrorText(base_.all), "ok",
                "errored in the baseline, works now: nothing to compare");
      return false;
    }
    for (const Side* side : {&base_, &cur_}) {
      if (side->ok.size() == side->all.size()) continue;
      const int errored = static_cast<int>(side->all.size() - side->ok.size());
      AddStatus(Gate::kOther, Verdict::kWarning,
                side == &base_ ? ErrorText(side->all) : "ok",
                side == &cur_ ? ErrorText(side->all) : "ok",
                std::to_string(errored) + " of " +
                    std::to_string(side->all.size()) + " " +
                    (side == &base_ ? "baseline" : "current") +
                    " repetitions errored; the successful ones are compared");
    }
    return true;
  }

  /// The current side's value of a deterministic counter: the worst of its
  /// repetitions, so that a regressed repetition (or a pooled duplicate of
  /// the same name) cannot hide behind a good first one.
  double Worst(const Side& side, const DeterministicMetric& m) const {
    double worst = kNaN;
    for (double v : side.Values(m.name)) {
      if (std::isnan(v)) continue;
      const bool lower_is_worse = m.direction == Direction::kLowerIsWorse;
      if (std::isnan(worst) || (lower_is_worse ? v < worst : v > worst)) {
        worst = v;
      }
    }
    return std::isnan(worst) ? side.First(m.name) : worst;
  }

  void Disagreement(const Side& side, const char* which,
                    const DeterministicMetric& m) {
    const std::vector<double> values = side.Values(m.name);
    bool disagree = false;
    for (double v : values) disagree |= !SameValue(values.front(), v, m.mean);
    if (!disagree) return;
    std::string list;
    for (std::size_t i = 0; i < values.size() && i < kQuotedValues; ++i) {
      list += (i ? ", " : "") + FormatValue(values[i]);
    }
    if (values.size() > kQuotedValues) list += ", ...";
    const bool current = &side == &cur_;
    Add(m.name, Gate::kDeterministic, Verdict::kWarning, base_.First(m.name),
        cur_.Has(m.name) ? Worst(cur_, m) : kNaN,
        std::string(which) + " repetitions disagree (" + list + "); " +
            (current ? "the worst one is compared"
                     : "the first successful one is compared"));
  }

  /// A gated counter the baseline has a number for but current does not
  /// (`what` says how): fails the gate unless missing data is allowed, then
  /// it gets `allowed` (n/a for a NaN, a warning for an absent counter).
  void MissingValue(const std::string& metric, Gate gate, double b,
                    const std::string& what, Verdict allowed) {
    if (std::isnan(b) || options_.allow_missing) {
      Add(metric, gate, allowed, b, kNaN,
          what + (std::isnan(b) ? "" : " (accepted: --allow-missing)"));
    } else {
      Add(metric, Gate::kMissing, Verdict::kRegression, b, kNaN,
          what +
              " where the baseline has a number: missing data fails the "
              "gate (--allow-missing accepts it)");
    }
  }

  /// NaN handling shared by the gated metrics; true when a row was added.
  bool NotANumber(const std::string& metric, Gate gate, double b, double c) {
    if (!std::isnan(b) && !std::isnan(c)) return false;
    if (std::isnan(b) && std::isnan(c)) {
      Add(metric, gate, Verdict::kUnchanged, b, c, "NaN on both sides");
    } else if (std::isnan(c)) {
      MissingValue(metric, gate, b, "NaN in current: no verdict",
                   Verdict::kNotAvailable);
    } else {
      Add(metric, gate, Verdict::kNotAvailable, b, c,
          std::string("NaN in ") +
              (std::isnan(b) ? "the baseline" : "current") + ": no verdict");
    }
    return true;
  }

  void Deterministic(const DeterministicMetric& m) {
    if (!base_.Has(m.name)) return;  // new counters are not gated
    if (!cur_.Has(m.name)) {
      MissingValue(m.name, Gate::kDeterministic, base_.First(m.name),
                   "counter missing in current", Verdict::kWarning);
      return;
    }
    Disagreement(base_, "baseline", m);
    Disagreement(cur_, "current", m);
    const double b = base_.First(m.name), c = Worst(cur_, m);
    if (NotANumber(m.name, Gate::kDeterministic, b, c)) return;
    Verdict verdict = Verdict::kUnchanged;
    std::string note;
    switch (m.direction) {
      case Direction::kHigherIsWorse:
        if (!SameValue(b, c, m.mean)) {
          verdict = c > b ? Verdict::kRegression : Verdict::kImprovement;
        }
        note = "higher is worse";
        break;
      case Direction::kLowerIsWorse:
        if (!SameValue(b, c, m.mean)) {
          verdict = c < b ? Verdict::kRegression : Verdict::kImprovement;
        }
        note = "lower is worse";
        break;
      case Direction::kFinalError: {
        const double tol = options_.final_error_tolerance;
        if (c > b + tol) verdict = Verdict::kRegression;
        if (c < b - tol) verdict = Verdict::kImprovement;
        note = "higher is worse beyond " + Printf("%g", tol) + " m";
        break;
      }
    }
    if (verdict != Verdict::kUnchanged && TimeLimited()) {
      // A solve the wall-time limit stopped would have had another verdict
      // on a faster or quieter machine: the counter is not deterministic.
      verdict = Verdict::kWarning;
      note = "a per-solve time limit decided " +
             FormatValue(TimeLimitedMax(base_)) + " (baseline) / " +
             FormatValue(TimeLimitedMax(cur_)) +
             " (current) results: depends on the machine's load, not gated";
    }
    if (verdict != Verdict::kUnchanged) {
      Add(m.name, Gate::kDeterministic, verdict, b, c, note);
    }
  }

  /// The largest value of `counter` over a side's repetitions (0 if none).
  static double MaxOf(const Side& side, const char* counter) {
    double most = 0;
    for (double v : side.Values(counter)) {
      if (v > most) most = v;
    }
    return most;
  }

  /// The largest value of the time-limit counters over a side (0 if none).
  static double TimeLimitedMax(const Side& side) {
    double most = 0;
    for (const char* counter : TimeLimitedCounters()) {
      most = std::max(most, MaxOf(side, counter));
    }
    return most;
  }

  /// Whether a time limit decided any result of either side.
  bool TimeLimited() const {
    return TimeLimitedMax(base_) > 0 || TimeLimitedMax(cur_) > 0;
  }

  void Instructions(const char* counter) {
    if (!base_.Has(counter)) return;
    if (!cur_.Has(counter)) {
      MissingValue(counter, Gate::kInstructions, Median(base_.Values(counter)),
                   "counter missing in current", Verdict::kWarning);
      return;
    }
    const double b = Median(base_.Values(counter));
    const double c = Median(cur_.Values(counter));
    if (NotANumber(counter, Gate::kInstructions, b, c)) return;
    const double t = options_.threshold_instructions;
    Verdict verdict = Verdict::kUnchanged;
    if (c > b * (1 + t)) verdict = Verdict::kRegression;
    if (c < b * (1 - t)) verdict = Verdict::kImprovement;
    if (verdict != Verdict::kUnchanged) {
      Add(counter, Gate::kInstructions, verdict, b, c,
          "threshold " + Printf("%g", 100 * t) + " %");
    }
  }

  /// A timed counter the gate reports when it changed (deadline_misses).
  void ReportedIfChanged(const char* counter) {
    if (!base_.Has(counter) || !cur_.Has(counter)) return;
    const double b = base_.First(counter);
    const double c = cur_.First(counter);
    if (SameValue(b, c, false)) return;
    Add(counter, Gate::kOther, Verdict::kReported, b, c,
        "not gated: depends on wall time");
  }

  void WallTime() {
    const std::vector<double> b = base_.RealTimes(), c = cur_.RealTimes();
    const MannWhitneyResult test = MannWhitneyU(b, c);
    const double mb = Median(b), mc = Median(c);
    const std::string sizes = std::to_string(test.n_a) + " vs " +
                              std::to_string(test.n_b) + " repetitions";
    std::string note;
    Verdict verdict = Verdict::kUnchanged;
    const bool reachable =
        test.possible &&
        SmallestTwoSidedPValue(test.n_a, test.n_b) < options_.alpha;
    if (!reachable) ++out_.underpowered;
    if (!test.possible) {
      note = "U test not possible with " + sizes + " (needs 2 per side)";
    } else {
      const bool significant = test.p_value < options_.alpha;
      if (significant) {
        verdict = Verdict::kReported;
        note = test.cliffs_delta > 0 ? "slower" : "faster";
      } else {
        note = "no significant change";
      }
      note += ", p = " + FormatP(test.p_value) +
              (test.exact ? " (exact)" : " (normal approx.)") +
              ", Cliff's delta " + FormatDelta(test.cliffs_delta) + ", " +
              sizes;
      if (!reachable) {
        note += "; p < " + Printf("%g", options_.alpha) +
                " is not reachable with so few";
      }
      note += "; not gated";
    }
    ComparisonRow& row =
        Add("real_time", Gate::kWallTime, verdict, mb, mc, note);
    row.baseline = FormatSeconds(mb) + " (median)";
    row.current = FormatSeconds(mc) + " (median)";
    row.test = test;
  }

  const std::string& name_;
  const Side& base_;
  const Side& cur_;
  const CompareOptions& options_;
  ComparisonResult& out_;
  ComparisonRow unkept_;  // what Add returns for a row it does not keep
};

void ContextWarning(const BenchmarkResults& baseline,
                    const BenchmarkResults& current, const std::string& key,
                    ComparisonResult& out) {
  const auto b = baseline.context.find(key), c = current.context.find(key);
  const std::string bt =
      b == baseline.context.end() ? "(absent)" : "\"" + b->second + "\"";
  const std::string ct =
      c == current.context.end() ? "(absent)" : "\"" + c->second + "\"";
  if (bt == ct) return;
  out.warnings.push_back("context \"" + key + "\" differs (baseline " + bt +
                         ", current " + ct +
                         "): the numbers are not comparable");
}

/// The file-level row when more of the baseline's benchmarks are absent
/// from current than kMissingShare allows.
void MissingBenchmarks(std::size_t removed, std::size_t total,
                       const CompareOptions& options, ComparisonResult& out) {
  if (static_cast<double>(removed) <=
      kMissingShare * static_cast<double>(total)) {
    return;
  }
  ComparisonRow row;
  row.benchmark = "(all)";
  row.metric = "benchmarks";
  row.gate = Gate::kMissing;
  row.baseline = std::to_string(total);
  row.current = std::to_string(total - removed);
  row.change = "-" + std::to_string(removed);
  row.baseline_value = static_cast<double>(total);
  row.current_value = static_cast<double>(total - removed);
  const std::string what =
      std::to_string(removed) + " of the baseline's " + std::to_string(total) +
      " benchmarks are missing from current, more than the " +
      Printf("%g", 100 * kMissingShare) + " % allowed";
  if (options.allow_missing) {
    row.verdict = Verdict::kWarning;
    row.note = what + " (accepted: --allow-missing)";
  } else {
    row.verdict = Verdict::kRegression;
    row.note = what +
               ": missing benchmarks fail the gate (--allow-missing "
               "accepts them)";
  }
  out.rows.push_back(row);
}

std::string Setup(const BenchmarkResults& r) {
  std::string text;
  for (const char* key :
       {"suite_mode", "iteration_cap", "herdbench_commit", "machine", "date"}) {
    const auto it = r.context.find(key);
    if (it == r.context.end()) continue;
    text += (text.empty() ? "" : ", ") + std::string(key) + " " + it->second;
  }
  return text;
}

}  // namespace

int ComparisonResult::Count(Verdict verdict) const {
  int n = 0;
  for (const ComparisonRow& row : rows) n += row.verdict == verdict;
  if (verdict == Verdict::kWarning) n += static_cast<int>(warnings.size());
  if (verdict == Verdict::kUnchanged) n += unchanged_not_kept;
  return n;
}

int ComparisonResult::Regressions(Gate gate) const {
  int n = 0;
  for (const ComparisonRow& row : rows) {
    n += row.verdict == Verdict::kRegression && row.gate == gate;
  }
  return n;
}

ComparisonResult CompareBenchmarkResults(const BenchmarkResults& baseline,
                                         const BenchmarkResults& current,
                                         const CompareOptions& options) {
  ComparisonResult out;
  out.baseline_source = baseline.source;
  out.current_source = current.source;
  out.baseline_setup = Setup(baseline);
  out.current_setup = Setup(current);
  const RepetitionIndex base_index = IndexRepetitions(baseline);
  const RepetitionIndex cur_index = IndexRepetitions(current);
  const std::vector<std::string_view> base_names = RepeatedBenchmarks(baseline);
  const std::vector<std::string_view> cur_names = RepeatedBenchmarks(current);
  std::vector<std::string_view> matched;
  for (const std::string_view name : base_names) {
    if (cur_index.count(name)) {
      matched.push_back(name);
    } else {
      out.removed.emplace_back(name);
    }
  }
  for (const std::string_view name : cur_names) {
    if (base_index.count(name) == 0) out.added.emplace_back(name);
  }
  if (matched.empty()) {
    throw results::ResultsError(
        current.source, "benchmarks",
        "no benchmark in common with " + baseline.source +
            "; expected the same benchmark names (e.g. '" +
            std::string(base_names.front()) + "' in the baseline, '" +
            std::string(cur_names.front()) + "' here)");
  }
  out.matched = static_cast<int>(matched.size());
  MissingBenchmarks(out.removed.size(), base_names.size(), options, out);
  ContextWarning(baseline, current, "suite_mode", out);
  ContextWarning(baseline, current, "iteration_cap", out);
  ContextWarning(baseline, current, "replay_stride", out);
  for (const std::string_view view : matched) {
    const std::string name(view);
    const Side base = MakeSide(base_index, name),
               cur = MakeSide(cur_index, name);
    BenchmarkComparison(name, base, cur, options, out).Run();
  }
  return out;
}

}  // namespace herdbench::compare
