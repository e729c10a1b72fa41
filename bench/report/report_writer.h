#pragma once

// `herdbench report`'s work: results file -> results/REPORT.md + figures (PNG,
// and PDF or SVG copies when asked).
//
// Inputs: the Google Benchmark JSON of a suite run and, beside it, the
// folder of figure trajectories `herdbench run` wrote
// (<results without .json>-trajectories/). The figures are drawn by
// bench/report/plot_figures.py with a Python interpreter that imports
// matplotlib. Outputs are replaced atomically: a failure leaves the previous
// report and figures as they were.

#include <string>
#include <vector>

#include "bench/report/plot_scripts.h"

namespace herdbench::report {

struct ReportFiles {
  std::string results_path;  ///< the JSON
  std::string report_path = "results/REPORT.md";
  std::string figures_dir;       ///< default: <report folder>/figures
  std::string trajectories_dir;  ///< default: TrajectoriesDirFor(results)
  bool figures = true;           ///< false: tables only, no figure links
  /// The file formats every figure is written in (FigureFormats()); the
  /// report links the PNGs, so "png" should be among them.
  std::vector<std::string> formats = {"png"};
  /// Progress lines on stderr: each step with its elapsed time, the figures
  /// one by one with the time still expected.
  bool progress = false;
};

/// The figure formats `herdbench report --formats` accepts: png, pdf, svg.
const std::vector<std::string>& FigureFormats();

/// "<results_path without .json>-trajectories".
std::string TrajectoriesDirFor(const std::string& results_path);

/// "<results_path without .json>-report/REPORT.md": where the report of a
/// run that is not the whole suite goes (figures in its figures/), so it
/// never replaces results/REPORT.md.
std::string ReportPathBeside(const std::string& results_path);

/// Loads the results, writes the figures (unless disabled) and the report.
/// Throws results::ResultsError, OutputError or FigureError.
void WriteReport(const ReportFiles& files);

}  // namespace herdbench::report
