// `herdbench baseline`: placeholder until its issue lands (exits 3).
#include <cstdio>

#include "bench/cli_commands.h"

namespace herdbench::cli {

Command AddBaselineCommand(CLI::App& app) {
  app.add_subcommand("baseline", "Measure the regression-gate suite (regenerates results/baseline/) (not yet implemented)");
  return []() {
    std::fprintf(stderr, "herdbench baseline: not implemented yet\n");
    return 3;
  };
}

}  // namespace herdbench::cli
