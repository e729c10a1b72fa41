#pragma once

// The text of results/REPORT.md, a pure function of a results file: the
// same file always gives the same report.

#include <string>

#include "bench/report/report_data.h"

namespace herdbench::report {

struct ReportLinks {
  std::string results_file;  ///< shown as the source, e.g. "amd-epyc-2c/..."
  std::string figures_dir;   ///< relative to the report, e.g. "figures"
  bool figures = true;       ///< false: figures were not drawn, no links
};

std::string FormatReport(const ResultsIndex& index, const ReportLinks& links);

}  // namespace herdbench::report
