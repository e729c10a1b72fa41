// `herdbench report RESULTS.json`: regenerates the report and its figures
// from a results file without rerunning anything.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "apps/cli_commands.h"
#include "bench/report/report_writer.h"
#include "bench/results/run_coverage.h"
#include <herdbench/sim/output/atomic_file.h>
#include <herdbench/sim/text/text_safety.h>

namespace herdbench::cli {
namespace {

struct ReportArgs {
  report::ReportFiles files;
  bool no_figures = false;
  std::string formats = "png";
};

/// The formats of a --formats list ("png,pdf"), each once, png always
/// first (the report links the PNGs). Throws OutputError naming the flag on
/// an unknown or empty entry.
std::vector<std::string> ParseFormats(const std::string& list) {
  const std::vector<std::string>& known = report::FigureFormats();
  std::string accepted;
  for (const std::string& f : known) {
    accepted += (accepted.empty() ? "" : ", ") + f;
  }
  std::vector<std::string> out = {"png"};
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    const std::string item = list.substr(start, comma - start);
    if (std::find(known.begin(), known.end(), item) == known.end()) {
      throw OutputError("--formats: expected a comma-separated list of " +
                        accepted + ", got '" + Excerpt(item, 40) + "' in '" +
                        Excerpt(list, 80) + "'");
    }
    if (std::find(out.begin(), out.end(), item) == out.end()) {
      out.push_back(item);
    }
    start = comma + 1;
  }
  return out;
}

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
           "folder of the figures (default: <report folder>/figures)")},
      {"--trajectories",
       cmd->add_option("--trajectories", args->files.trajectories_dir,
                       "figure trajectories (default: <results without "
                       ".json>-trajectories)")}};
  cmd->add_option("--formats", args->formats,
                  "figure file formats, comma separated: png, pdf, svg "
                  "(default png; png is always written, the report links "
                  "it)");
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
    args->files.formats = ParseFormats(args->formats);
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
      args->files.progress = true;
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
