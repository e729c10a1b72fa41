#pragma once

// The sections of REPORT.md, in the order FormatReport (report_markdown.h)
// puts them; each returns its Markdown, ending with a blank line. A section
// whose benchmarks are not in the results says so instead of a table.

#include <string>

#include "bench/benchmark_names.h"
#include "bench/report/report_data.h"
#include "bench/report/report_markdown.h"

namespace herdbench::report {

// report_closed_loop_sections.cc
std::string Environment(const ResultsIndex& index, const ReportLinks& links);
std::string TableII(const ResultsIndex& index);
std::string ClosedLoopSummary(const ResultsIndex& index);
std::string MonteCarloSuccess(const ResultsIndex& index,
                              const ReportLinks& links);

// report_solver_sections.cc
std::string Replay(const ResultsIndex& index);
std::string Profile(const ResultsIndex& index, const ReportLinks& links);
std::string Jacobians(const ResultsIndex& index);
std::string Scaling(const ResultsIndex& index, const ReportLinks& links);
std::string Floor(const ResultsIndex& index);
std::string WrapperOverhead(const ResultsIndex& index);

// verdict_sections.cc
std::string WhichBackend(const ResultsIndex& index);
std::string TestSetRankings(const ResultsIndex& index);
std::string KnownLimitations(const ResultsIndex& index);
std::string SettingsTable(const ResultsIndex& index);

// quality_sections.cc
std::string TestSetQuality(const ResultsIndex& index);
/// The replay's quality table of one scenario at one level ("" when the
/// file has no quality counters for it).
std::string ReplayQuality(const ResultsIndex& index,
                          const bench_names::AccuracyLevel& level,
                          const std::string& stem);

// report_summary_sections.cc
std::string Goals(const ResultsIndex& index);
std::string RobotariumEmulation(const ResultsIndex& index);
std::string Figures(const ReportLinks& links);
std::string Errors(const ResultsIndex& index);

}  // namespace herdbench::report
