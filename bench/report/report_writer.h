#pragma once

// `herdbench report`'s work: results file -> results/REPORT.md + PNG figures.
//
// Inputs: the Google Benchmark JSON of a suite run and, beside it, the
// folder of figure trajectories `herdbench run` wrote
// (<results without .json>-trajectories/). The figures are drawn by
// bench/report/plot_figures.py with a Python interpreter that imports
// matplotlib. Outputs are replaced atomically: a failure leaves the previous
// report and figures as they were.

#include <stdexcept>
#include <string>

namespace herdbench::report {

/// A figure could not be drawn (no interpreter with matplotlib, the script
/// failed). The message says what to install or look at.
class FigureError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ReportFiles {
  std::string results_path;  ///< the JSON
  std::string report_path = "results/REPORT.md";
  std::string figures_dir;       ///< default: <report folder>/figures
  std::string trajectories_dir;  ///< default: TrajectoriesDirFor(results)
  bool figures = true;           ///< false: tables only, no figure links
};

/// "<results_path without .json>-trajectories".
std::string TrajectoriesDirFor(const std::string& results_path);

/// "<results_path without .json>-report/REPORT.md": where the report of a
/// run that is not the whole suite goes (figures in its figures/), so it
/// never replaces results/REPORT.md.
std::string ReportPathBeside(const std::string& results_path);

/// The first of $HERDBENCH_PYTHON, /usr/bin/python3, python3 (PATH) that
/// imports matplotlib. Throws FigureError listing what was tried.
std::string FindPlotInterpreter();

/// The plotting script ($HERDBENCH_PLOT_SCRIPT or the source tree's
/// bench/report/plot_figures.py). Throws FigureError when it is missing.
std::string PlotScriptPath();

/// Loads the results, writes the figures (unless disabled) and the report.
/// Throws results::ResultsError, OutputError or FigureError.
void WriteReport(const ReportFiles& files);

}  // namespace herdbench::report
