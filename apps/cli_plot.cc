// `herdbench plot RUN_DIR --out FILE`: one figure of a run folder of
// `herdbench simulate` (trajectories, distances to the references, the
// solver's iterations and residual per sample), drawn by
// bench/report/plot_run.py (docs/plotting.md).
#include <cstdio>
#include <memory>
#include <string>

#include "apps/cli_commands.h"
#include "apps/run_drawing.h"

namespace herdbench::cli {
namespace {

struct PlotArgs {
  std::string run_dir;
  std::string out;
};

}  // namespace

Command AddPlotCommand(CLI::App& app) {
  auto args = std::make_shared<PlotArgs>();
  CLI::App* cmd = app.add_subcommand(
      "plot",
      "Draw a run folder of `herdbench simulate` as one figure (PNG, PDF or "
      "SVG)");
  cmd->add_option("RUN_DIR", args->run_dir,
                  "run folder with summary.json and trajectory.csv")
      ->required();
  cmd->add_option("--out", args->out,
                  "figure to write; its extension (.png, .pdf, .svg) is the "
                  "format")
      ->required();
  return [args]() {
    RunDrawing drawing;
    drawing.command = "plot";
    drawing.format = OutputFormat(args->out, {"png", "pdf", "svg"});
    CheckRunFolder(args->run_dir);
    drawing.run_dir = args->run_dir;
    drawing.out = args->out;
    drawing.script = "plot_run.py";
    const int rc = DrawRun(drawing);
    if (rc == 0) std::printf("plot: %s\n", args->out.c_str());
    return rc;
  };
}

}  // namespace herdbench::cli
