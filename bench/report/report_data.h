#pragma once

// What the report reads out of a results file: one summary per benchmark
// (repetitions folded), the paper's published Table II, and the derived data
// of the performance profile and the scaling plot. Pure functions of a
// BenchmarkResults, so regenerating a report from the same file gives the
// same text.

#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "bench/results/benchmark_results.h"

namespace herdbench::report {

/// A benchmark's repetitions folded into one row.
struct BenchmarkSummary {
  std::string name;  ///< base name, e.g. "replay/table1-inverse/lm"
  bool present = false;  ///< false: not in the file at all
  bool ok = false;       ///< at least one repetition ran without error
  std::string error;     ///< the error message when !ok
  int repetitions = 0;   ///< successful repetitions
  double real_time_s = std::numeric_limits<double>::quiet_NaN();  ///< median
  double real_time_min_s = std::numeric_limits<double>::quiet_NaN();
  double real_time_max_s = std::numeric_limits<double>::quiet_NaN();
  std::string label;
  /// Counters of the successful repetitions: the median of each.
  std::map<std::string, double> counters;

  /// counters[key] or NaN.
  double Get(const std::string& key) const;
};

/// Summarises every base name of the file (missing names: present = false).
class ResultsIndex {
 public:
  explicit ResultsIndex(const results::BenchmarkResults& results);
  const BenchmarkSummary& Get(const std::string& base_name) const;
  const results::BenchmarkResults& results() const { return *results_; }
  /// The backends the run covered (context "solvers"), in suite order.
  const std::vector<std::string>& solvers() const { return solvers_; }
  /// Base names that start with `prefix`, in file order.
  std::vector<std::string> WithPrefix(const std::string& prefix) const;

 private:
  const results::BenchmarkResults* results_;
  std::map<std::string, BenchmarkSummary> by_name_;
  std::vector<std::string> order_;
  std::vector<std::string> solvers_;
  BenchmarkSummary missing_;
};

/// One row of the paper's Table II (Sebastián & Montijano, Table II).
struct PaperTableIIRow {
  const char* scenario;  ///< file stem
  int T_ms;
  double tau_ms, k_mean, k_std, eta_mean_e3, eta_std_e3;
  bool failed;  ///< the row the paper marks as failing
};
const std::vector<PaperTableIIRow>& PaperTableII();

/// The closed-loop Table II benchmark name of a backend.
std::string TableIIName(const std::string& scenario, const std::string& solver,
                        int T_ms);

/// Dolan–Moré performance profile over the Table II problems (scenario, T):
/// cost = tau_mean of the run; a run that failed (success = 0, error or
/// missing) has ratio +inf.
struct PerformanceProfile {
  std::vector<std::string> problems;  ///< "table1-inverse T=10 ms", ...
  /// ratio[solver][problem] (>= 1, or +inf).
  std::map<std::string, std::vector<double>> ratio;
  /// Fraction of problems solved (finite ratio) with ratio <= factor.
  double Fraction(const std::string& solver, double factor) const;
};
PerformanceProfile ComputePerformanceProfile(const ResultsIndex& index);

/// CSV of the profile's step points: solver,factor,fraction (factor "inf"
/// for problems never solved).
std::string FormatProfileCsv(const PerformanceProfile& profile,
                             const std::vector<std::string>& solvers);

/// The scaling family's sizes present in the file, square first then wide.
std::vector<std::pair<int, int>> ScalingSizes(const ResultsIndex& index);
/// CSV: solver,m,n,tau_median_s,success_rate (rows only for runs that ran).
std::string FormatScalingCsv(const ResultsIndex& index);

}  // namespace herdbench::report
