#pragma once

// How REPORT.md writes numbers and names in its tables (one place, so every
// section prints a value the same way).

#include <string>

#include "bench/report/report_data.h"

namespace herdbench::report {

/// Three significant digits without exponents for everyday magnitudes
/// ("n/a" for NaN, "∞" for infinity).
std::string Num(double v);
/// Rounded to a whole number ("n/a" for NaN).
std::string Int(double v);
/// Seconds shown in microseconds / milliseconds (as Num).
std::string Us(double seconds);
std::string Ms(double seconds);
/// "2.5×" ("n/a", "∞").
std::string Ratio(double r);
/// "missing" or "not run: <why>" for a benchmark without numbers.
std::string NotRun(const BenchmarkSummary& s);
/// "Inverse" / "Exponential" for the Table I scenarios, else the stem.
std::string ScenarioTitle(const std::string& stem);
/// "0.62 [0.52, 0.71]": a success rate with its 95 % Wilson interval.
std::string RateWithInterval(const BenchmarkSummary& s);
/// The same for the settled-and-stayed successes (Monte Carlo rows); "n/a"
/// for a results file written before those counters existed.
std::string StayedRateWithInterval(const BenchmarkSummary& s);
/// A median counter times `scale` ("—" for -1 = none: never settled, or no
/// finite value).
std::string Median(double v, double scale = 1.0);
/// A Monte Carlo row's successes, with "(k stopped at the CPU limit)".
std::string Successes(const BenchmarkSummary& s);
/// "near_miss n, stalled n, lost_herd n" over the failure classes of the
/// row's runs ("—" for none, "n/a" for a file without them).
std::string FailureClasses(const BenchmarkSummary& s);

}  // namespace herdbench::report
