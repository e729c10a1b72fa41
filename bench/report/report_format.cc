#include "bench/report/report_format.h"

#include <cmath>
#include <cstdio>

#include "bench/benchmark_names.h"
#include <herdbench/sim/closed_loop/failure_class.h>

namespace herdbench::report {

/// Three significant digits without exponents for everyday magnitudes.
std::string Num(double v) {
  if (std::isnan(v)) return "n/a";
  if (std::isinf(v)) return v > 0 ? "∞" : "-∞";
  char b[48];
  const double a = std::fabs(v);
  if (a == 0) return "0";
  if (a >= 1e6 || a < 1e-3) {
    std::snprintf(b, sizeof b, "%.2e", v);
  } else if (a >= 100) {
    std::snprintf(b, sizeof b, "%.0f", v);
  } else if (a >= 10) {
    std::snprintf(b, sizeof b, "%.1f", v);
  } else if (a >= 1) {
    std::snprintf(b, sizeof b, "%.2f", v);
  } else {
    std::snprintf(b, sizeof b, "%.3g", v);
  }
  return b;
}

std::string Int(double v) {
  if (std::isnan(v)) return "n/a";
  char b[32];
  std::snprintf(b, sizeof b, "%.0f", v);
  return b;
}

std::string Us(double seconds) {
  return Num(seconds * 1e6);
}
std::string Ms(double seconds) {
  return Num(seconds * 1e3);
}

std::string Ratio(double r) {
  if (std::isnan(r)) return "n/a";
  if (std::isinf(r)) return "∞";
  return Num(r) + "×";
}

/// "failed: <why>" for a run that did not produce numbers.
std::string NotRun(const BenchmarkSummary& s) {
  if (!s.present) return "missing";
  return "not run: " + s.error;
}

std::string ScenarioTitle(const std::string& stem) {
  if (stem == "table1-inverse") return "Inverse";
  if (stem == "table1-exponential") return "Exponential";
  return stem;
}

/// "0.62 [0.52, 0.71]": a success rate with its 95 % Wilson interval.
std::string RateWithInterval(const BenchmarkSummary& s) {
  return Num(s.Get(bench_names::counter::kSuccessRate)) + " [" +
         Num(s.Get(bench_names::counter::kSuccessCiLow)) + ", " +
         Num(s.Get(bench_names::counter::kSuccessCiHigh)) + "]";
}

std::string StayedRateWithInterval(const BenchmarkSummary& s) {
  const double rate = s.Get(bench_names::counter::kStayedSuccessRate);
  if (std::isnan(rate)) return "n/a";
  return Num(rate) + " [" + Num(s.Get(bench_names::counter::kStayedCiLow)) +
         ", " + Num(s.Get(bench_names::counter::kStayedCiHigh)) + "]";
}

/// A median counter (-1 = none: never settled, or no finite value).
std::string Median(double v, double scale) {
  if (std::isnan(v)) return "n/a";
  if (v < 0) return "—";
  return Num(v * scale);
}

/// "successes", with "(k stopped at the CPU limit)" when runs were.
std::string Successes(const BenchmarkSummary& s) {
  std::string text = Int(s.Get(bench_names::counter::kSuccesses));
  const double stopped = s.Get(bench_names::counter::kCpuLimitedRuns);
  if (stopped > 0) {
    text += " (" + Int(stopped) + " stopped at the CPU limit)";
  }
  return text;
}

/// "near n, stalled n, lost n" over the failure classes of the row's runs
/// ("n/a" for a file without them).
std::string FailureClasses(const BenchmarkSummary& s) {
  std::string text;
  for (FailureClass fc : kFailureClasses) {
    if (fc == FailureClass::kSuccess) continue;
    const double n =
        s.Get(std::string(bench_names::counter::kRunsOfClassPrefix) +
              std::string(ToString(fc)));
    if (std::isnan(n)) return "n/a";
    if (n == 0) continue;
    if (!text.empty()) text += ", ";
    text += std::string(ToString(fc)) + " " + Int(n);
  }
  return text.empty() ? "—" : text;
}

}  // namespace herdbench::report
