// `herdbench compare`: placeholder until its issue lands (exits 3).
#include <cstdio>

#include "bench/cli_commands.h"

namespace herdbench::cli {

Command AddCompareCommand(CLI::App& app) {
  app.add_subcommand("compare", "Compare two results files (the CI regression gate) (not yet implemented)");
  return []() {
    std::fprintf(stderr, "herdbench compare: not implemented yet\n");
    return 3;
  };
}

}  // namespace herdbench::cli
