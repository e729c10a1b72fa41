#include "bench/compare/compare_values.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>

namespace herdbench::compare {

using results::BenchmarkEntry;
using results::BenchmarkResults;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

std::string Printf(const char* format, double value) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

std::string FormatValue(double v) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "Infinity" : "-Infinity";
  if (v == std::floor(v) && std::fabs(v) < 1e15) return Printf("%.0f", v);
  return Printf("%.10g", v);
}

std::string FormatSeconds(double s) {
  if (std::isnan(s)) return "NaN";
  if (std::isinf(s)) return s > 0 ? "Infinity" : "-Infinity";
  const double a = std::fabs(s);
  if (a == 0) return "0 s";
  if (a < 1e-6) return Printf("%.4g ns", s * 1e9);
  if (a < 1e-3) return Printf("%.4g us", s * 1e6);
  if (a < 1) return Printf("%.4g ms", s * 1e3);
  return Printf("%.4g s", s);
}

/// Relative change in percent; the absolute difference when the baseline
/// is 0; "n/a" when either value is not finite.
std::string FormatChange(double b, double c) {
  if (!std::isfinite(b) || !std::isfinite(c)) return b == c ? "0" : "n/a";
  if (b == c) return "0";
  if (b == 0) return Printf("%+.6g", c - b);
  return Printf("%+.3g %%", 100.0 * (c - b) / std::fabs(b));
}

std::string FormatP(double p) {
  return Printf("%.2g", p);
}

std::string FormatDelta(double d) {
  return Printf("%+.2f", d);
}

std::string ErrorText(const std::vector<const BenchmarkEntry*>& reps) {
  for (const BenchmarkEntry* e : reps) {
    if (e->error_occurred) {
      return "error: " + (e->error_message.empty() ? std::string("(no message)")
                                                   : e->error_message);
    }
  }
  return "error";
}

bool SameValue(double a, double b, bool mean) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  if (a == b) return true;
  return mean && std::isfinite(a) && std::isfinite(b) &&
         std::fabs(a - b) <= kMeanSlack * std::max(std::fabs(a), std::fabs(b));
}

/// Median of the non-NaN values; NaN when there are none.
double Median(std::vector<double> values) {
  values.erase(std::remove_if(values.begin(), values.end(),
                              [](double v) { return std::isnan(v); }),
               values.end());
  if (values.empty()) return kNaN;
  std::sort(values.begin(), values.end());
  const std::size_t mid = values.size() / 2;
  return values.size() % 2 == 1 ? values[mid]
                                : 0.5 * (values[mid - 1] + values[mid]);
}

bool Side::Has(const std::string& counter) const {
  return !ok.empty() && ok.front()->counters.count(counter) > 0;
}

double Side::First(const std::string& counter) const {
  return ok.front()->Counter(counter, kNaN);
}

std::vector<double> Side::Values(const std::string& counter) const {
  std::vector<double> v;
  for (const BenchmarkEntry* e : ok) v.push_back(e->Counter(counter, kNaN));
  return v;
}

std::vector<double> Side::RealTimes() const {
  std::vector<double> v;
  for (const BenchmarkEntry* e : ok) v.push_back(e->real_time_s);
  return v;
}

RepetitionIndex IndexRepetitions(const BenchmarkResults& r) {
  RepetitionIndex index;
  for (const BenchmarkEntry& e : r.entries) {
    if (!e.is_aggregate()) index[e.base_name].push_back(&e);
  }
  return index;
}

Side MakeSide(const RepetitionIndex& index, std::string_view name) {
  Side s;
  const auto it = index.find(name);
  if (it != index.end()) s.all = it->second;
  for (const BenchmarkEntry* e : s.all) {
    if (!e->error_occurred) s.ok.push_back(e);
  }
  return s;
}

/// Base names that have at least one per-repetition entry, in file order.
std::vector<std::string_view> RepeatedBenchmarks(const BenchmarkResults& r) {
  if (r.entries.empty()) {
    throw results::ResultsError(
        r.source, "benchmarks",
        "empty; expected the benchmark entries of a Google Benchmark run");
  }
  std::vector<std::string_view> names;
  std::set<std::string_view> seen;
  for (const BenchmarkEntry& e : r.entries) {
    if (!e.is_aggregate() && seen.insert(e.base_name).second)
      names.push_back(e.base_name);
  }
  if (names.empty()) {
    throw results::ResultsError(
        r.source, "benchmarks",
        "no per-repetition entries (run_type \"iteration\"), only "
        "aggregates; expected the repetitions (do not use "
        "--benchmark_report_aggregates_only)");
  }
  return names;
}

}  // namespace herdbench::compare
