// `herdbench report`: placeholder until its issue lands (exits 3).
#include <cstdio>

#include "bench/cli_commands.h"

namespace herdbench::cli {

Command AddReportCommand(CLI::App& app) {
  app.add_subcommand("report", "Regenerate results/REPORT.md and figures from a results file (not yet implemented)");
  return []() {
    std::fprintf(stderr, "herdbench report: not implemented yet\n");
    return 3;
  };
}

}  // namespace herdbench::cli
