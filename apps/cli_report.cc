// `herdbench report RESULTS.json`: regenerates the report and its figures
// from a results file without rerunning anything.
#include <cstdio>
#include <memory>

#include "apps/cli_commands.h"
#include "bench/report/report_writer.h"

namespace herdbench::cli {
namespace {

struct ReportArgs {
  report::ReportFiles files;
  bool no_figures = false;
};

}  // namespace

Command AddReportCommand(CLI::App& app) {
  auto args = std::make_shared<ReportArgs>();
  CLI::App* cmd = app.add_subcommand(
      "report",
      "Regenerate the report (tables and figures) from a results file "
      "written by `herdbench run`, without rerunning");
  cmd->add_option("results", args->files.results_path,
                  "results JSON, e.g. results/<machine>/<date>-<commit>.json")
      ->required();
  cmd->add_option("--out", args->files.report_path,
                  "report to write (default results/REPORT.md)");
  cmd->add_option(
      "--figures-dir", args->files.figures_dir,
      "folder of the PNG figures (default: <report folder>/figures)");
  cmd->add_option(
      "--trajectories", args->files.trajectories_dir,
      "figure trajectories (default: <results without .json>-trajectories)");
  cmd->add_flag("--no-figures", args->no_figures,
                "tables only: do not draw figures (no matplotlib needed)");
  return [args]() {
    args->files.figures = !args->no_figures;
    try {
      report::WriteReport(args->files);
    } catch (const report::FigureError& e) {
      std::fprintf(stderr, "herdbench report: error: %s\n", e.what());
      return 3;
    }
    std::printf("report: %s\n", args->files.report_path.c_str());
    return 0;
  };
}

}  // namespace herdbench::cli
