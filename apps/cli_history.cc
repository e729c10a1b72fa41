// `herdbench history RESULTS_DIR --out DIR`: the results history as a
// static site (bench/history/history_site.h, docs/history.md). Exit 0
// written, 2 unusable input or output folder (RESULTS_DIR missing, no
// results files, a file that is not a results file, DIR holding other
// files; the message names the file and what was expected), 3 Chart.js
// missing. On any error DIR is left as it was.
#include <cstdio>
#include <memory>
#include <string>

#include "apps/cli_commands.h"
#include "bench/history/history_site.h"
#include <herdbench/sim/output/output_error.h>

namespace herdbench::cli {

Command AddHistoryCommand(CLI::App& app) {
  auto options = std::make_shared<history::SiteOptions>();
  CLI::App* cmd = app.add_subcommand(
      "history",
      "Write the results history of every machine folder of RESULTS_DIR as a "
      "static site: each benchmark's counters over the results files, and "
      "the regression gate's verdict between consecutive files");
  cmd->add_option("RESULTS_DIR", options->results_dir,
                  "results folder: one folder per machine with its results "
                  "files (results/)")
      ->required();
  CLI::Option* out = cmd->add_option(
      "--out", options->out_dir,
      "site folder to write (replaced as a whole; must be new, empty or an "
      "earlier history site)");
  out->required();
  return [options]() {
    try {
      const history::SiteSummary summary = history::WriteHistorySite(*options);
      std::printf("history: %d results files of %d machine%s: %s\n",
                  summary.files, summary.machines,
                  summary.machines == 1 ? "" : "s", summary.index.c_str());
      return 0;
    } catch (const history::SiteToolError& e) {
      std::fprintf(stderr, "herdbench history: error: %s\n", e.what());
      return 3;
    }
  };
}

}  // namespace herdbench::cli
