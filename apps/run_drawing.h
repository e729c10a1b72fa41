#pragma once

// What `herdbench plot` and `herdbench animate` share: checking a run
// folder of `herdbench simulate` and the output file, and running a drawing
// script of bench/report/ into a staged file that is renamed over the
// output only when the script succeeded (docs/plotting.md).

#include <string>
#include <vector>

namespace herdbench::cli {

/// The format of `out` from its extension (".png" -> "png"; lowercase
/// only), which must be one of `formats`. Throws OutputError naming --out
/// and the accepted extensions, also for an empty name or a folder.
std::string OutputFormat(const std::string& out,
                         const std::vector<std::string>& formats);

/// Throws OutputError naming the file when `run_dir` is not a folder or
/// lacks summary.json or trajectory.csv (regular files, links followed).
void CheckRunFolder(const std::string& run_dir);

struct RunDrawing {
  std::string command;  ///< "plot" or "animate", for messages
  std::string run_dir;  ///< checked by CheckRunFolder
  std::string out;      ///< checked by OutputFormat
  std::string format;   ///< OutputFormat(out)
  std::string script;   ///< a script beside plot_figures.py, e.g. plot_run.py
  /// Passed after --run RUN_DIR --out STAGED --format FORMAT.
  std::vector<std::string> script_args;
};

/// Creates the output's folder, runs the script with the plotting
/// interpreter (report::FindPlotInterpreter) into `.<name>.tmp.<pid>`
/// beside `out`, and renames that over `out` when the script exits 0; on any
/// failure, or SIGINT, SIGTERM or SIGHUP meanwhile, the staged file is
/// removed and `out` is left as it was. Returns the command's exit code: 0,
/// 2 when the script refused its input (it says why on stderr), 3 when it
/// failed or the interpreter is missing, 128 + N after signal N. Throws
/// OutputError when the output's folder cannot be created or the rename
/// fails.
int DrawRun(const RunDrawing& drawing);

}  // namespace herdbench::cli
