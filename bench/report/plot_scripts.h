#pragma once

// The Python side of the figures: the interpreter that runs the plotting
// scripts and where the scripts are. `herdbench report` runs
// bench/report/plot_figures.py; `herdbench plot` and `herdbench animate`
// run plot_run.py and animate_run.py beside it (docs/plotting.md). All of
// them import the figure modules of bench/report/plotting/.

#include <stdexcept>
#include <string>

namespace herdbench::report {

/// A figure could not be drawn (no interpreter with matplotlib, a script
/// missing or failing, a tool such as ffmpeg missing). The message says
/// what to install or look at.
class FigureError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The first of $HERDBENCH_PYTHON, /usr/bin/python3, python3 (PATH) that
/// imports matplotlib. Throws FigureError listing what was tried.
std::string FindPlotInterpreter();

/// The report's plotting script ($HERDBENCH_PLOT_SCRIPT or the source
/// tree's bench/report/plot_figures.py). Throws FigureError when it is
/// missing.
std::string PlotScriptPath();

/// The source tree's bench/report/<file_name> (a script beside
/// plot_figures.py). Throws FigureError when it is missing.
std::string PlotScriptBeside(const std::string& file_name);

}  // namespace herdbench::report
