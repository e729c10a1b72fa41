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
#include <utility>
#include <vector>

#include "bench/results/benchmark_results.h"

namespace herdbench::report {

/// A benchmark's repetitions folded into one row.
struct BenchmarkSummary {
  std::string name;      ///< base name, e.g. "replay/table1-inverse/lm"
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
  /// The smallest and the largest value of each counter over the successful
  /// repetitions (NaN values left out; both NaN when every one was NaN).
  std::map<std::string, std::pair<double, double>> counter_ranges;

  /// counters[key] or NaN.
  double Get(const std::string& key) const;
  /// counter_ranges[key] or (NaN, NaN).
  std::pair<double, double> Range(const std::string& key) const;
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

/// The closed-loop Table II benchmark name of a backend under a profile.
std::string TableIIName(const std::string& scenario, const std::string& solver,
                        const std::string& profile, int T_ms);

/// The settings profiles of the comparison, in report order.
const std::vector<std::string>& Profiles();

/// "<solver>/<profile>" for every backend of the run and every profile: the
/// entries the comparison tables and the performance profile rank.
std::vector<std::string> ProfileEntries(const ResultsIndex& index);

/// Dolan–Moré performance profile over the Table II problems (scenario, T):
/// cost = tau_mean of the run; a run that failed (success = 0, error or
/// missing) has ratio +inf. One curve per backend and settings profile.
struct PerformanceProfile {
  std::vector<std::string> problems;  ///< "table1-inverse T=10 ms", ...
  /// ratio["<solver>/<profile>"][problem] (>= 1, or +inf).
  std::map<std::string, std::vector<double>> ratio;
  /// not_run["<solver>/<profile>"]: problems on which the entry did not run
  /// (missing or an infrastructure error; counted as not solved). Problems
  /// no entry ran on are left out of `problems` altogether.
  std::map<std::string, int> not_run;
  /// Fraction of problems solved (finite ratio) with ratio <= factor.
  double Fraction(const std::string& solver, double factor) const;
};
PerformanceProfile ComputePerformanceProfile(const ResultsIndex& index);

/// CSV of the profile's step points: solver,factor,fraction with solver =
/// "<solver>/<profile>" (factor "inf" for problems never solved).
std::string FormatProfileCsv(const PerformanceProfile& profile,
                             const std::vector<std::string>& entries);

/// One line on why a closed-loop run failed, from its counters: how far the
/// herd ended from its targets, the share of unconverged solves by status
/// and the stopping tests that ended most of them. "" for a successful run.
std::string WhyItFails(const BenchmarkSummary& run);

/// The stopping tests of a run as "residual 97 %, step 3 %" (largest
/// first, shares below 0.5 % left out).
std::string StoppedBy(const BenchmarkSummary& run);

/// The scaling family's sizes present in the file, square first then wide.
std::vector<std::pair<int, int>> ScalingSizes(const ResultsIndex& index);
/// CSV: solver,m,n,tau_median_s,success_rate,tau_low_s,tau_high_s,repetitions
/// (rows only for runs that ran): tau_median_s is the median over the
/// repetitions of each repetition's median solve time, tau_low_s and
/// tau_high_s the smallest and the largest of them, repetitions how many
/// there were.
std::string FormatScalingCsv(const ResultsIndex& index);

/// True when `csv` (one of the Format*Csv texts) has a data row after its
/// header: plot_figures.py draws a figure from it, so the report links it.
bool CsvHasRows(const std::string& csv);

}  // namespace herdbench::report
