// `herdbench report RESULTS.json`: regenerates the report and its figures
// from a results file without rerunning anything.
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "apps/cli_commands.h"
#include "bench/report/report_writer.h"
#include "bench/results/run_coverage.h"
#include <herdbench/sim/output/atomic_file.h>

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
  const std::vector<std::pair<const char*, CLI::Option*>> paths = {
      {"--out", cmd->add_option("--out", args->files.report_path,
                                "report to write (default results/REPORT.md "
                                "for a whole run; for a filtered run or a "
                                "shard <results without .json>-report/"
                                "REPORT.md)")},
      {"--figures-dir",
       cmd->add_option(
           "--figures-dir", args->files.figures_dir,
           "folder of the PNG figures (default: <report folder>/figures)")},
      {"--trajectories",
       cmd->add_option("--trajectories", args->files.trajectories_dir,
                       "figure trajectories (default: <results without "
                       ".json>-trajectories)")}};
  cmd->add_flag("--no-figures", args->no_figures,
                "tables only: do not draw figures (no matplotlib needed)");
  return [args, paths]() {
    // An empty path would silently mean the default (or the current
    // folder).
    for (const auto& [flag, option] : paths) {
      if (option->count() > 0 && option->as<std::string>().empty()) {
        throw OutputError(std::string(flag) +
                          ": expected a path, got an empty value");
      }
    }
    args->files.figures = !args->no_figures;
    if (paths.front().second->count() == 0) {
      // Only a whole run's report replaces the committed one.
      const std::string why_not = results::WhyNotAWholeRun(
          results::LoadBenchmarkResults(args->files.results_path));
      if (!why_not.empty()) {
        args->files.report_path =
            report::ReportPathBeside(args->files.results_path);
        std::printf("note: %s is %s; its report goes beside it\n",
                    args->files.results_path.c_str(), why_not.c_str());
      }
    }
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
