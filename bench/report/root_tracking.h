#pragma once

// REPORT.md's "Root tracking" section: the tracking/ Monte Carlo grid
// (backend x predictor x step limit, the explicit design, the multi-start
// reference and the recommended scenarios), whether any configuration
// reaches the goal on both Table I herds, and what the reference says
// about why not. Every sentence is computed from the results file.

#include <string>
#include <vector>

#include "bench/report/report_data.h"
#include "bench/report/report_markdown.h"

namespace herdbench::report {

/// The goal of a tracked implicit configuration, per herd.
inline constexpr double kTrackingGoalRate = 0.95;
inline constexpr double kTrackingGoalCiLow = 0.90;
inline constexpr double kTrackingGoalTauS = 10e-6;

struct TrackingRow {
  std::string name;      ///< the benchmark's base name
  std::string scenario;  ///< file stem, e.g. table1-inverse
  /// "explicit", "recommended", or "<solver> / <predictor> / <step limit>"
  std::string method;
  std::string solver, predictor, step_limit;  ///< "" unless implicit
  const BenchmarkSummary* summary = nullptr;
};

/// The tracking/ rows in file order; empty without any.
std::vector<TrackingRow> TrackingRows(const ResultsIndex& index);

/// "scenario,method,runs,successes,rate,ci_low,ci_high" for the figure
/// (rows that ran).
std::string FormatRootTrackingCsv(const std::vector<TrackingRow>& rows);

/// The section ("" without tracking/ rows).
std::string RootTracking(const ResultsIndex& index, const ReportLinks& links);

}  // namespace herdbench::report
