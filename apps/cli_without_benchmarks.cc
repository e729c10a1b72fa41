// `herdbench run` and `herdbench baseline` in a build configured with
// HERDBENCH_BUILD_BENCHMARKS=OFF: such a build leaves out the benchmark
// suite and Google Benchmark, so the two commands exist (and appear in
// --help) but refuse to run, with exit code 2 and a message saying how to
// get them. Every other command works as in a full build.
#include <cstdio>
#include <memory>
#include <string>

#include "apps/cli_commands.h"

namespace herdbench::cli {
namespace {

Command AddUnavailableCommand(CLI::App& app, const std::string& name,
                              const std::string& description) {
  CLI::App* cmd = app.add_subcommand(
      name,
      description + " (not in this build: HERDBENCH_BUILD_BENCHMARKS=OFF)");
  // Whatever flags the full command takes: the answer is the same.
  cmd->allow_extras();
  return [name]() {
    std::fprintf(stderr,
                 "herdbench %s: error: this build leaves out the benchmark "
                 "suite (configured with HERDBENCH_BUILD_BENCHMARKS=OFF); "
                 "reconfigure with -DHERDBENCH_BUILD_BENCHMARKS=ON (needs "
                 "Google Benchmark) to use it\n",
                 name.c_str());
    return 2;
  };
}

}  // namespace

Command AddRunCommand(CLI::App& app) {
  return AddUnavailableCommand(app, "run",
                               "Run the benchmark suite and write the report");
}

Command AddBaselineCommand(CLI::App& app) {
  return AddUnavailableCommand(
      app, "baseline", "Measure the regression-gate suite into one file");
}

}  // namespace herdbench::cli
