// `herdbench baseline [--out FILE] [--solvers a,b] [--instructions-only]
// [--skip-instructions]`: measures the regression gate's suite (the quick
// Google Benchmark suite and, per backend, the callgrind instruction count
// of a fixed workload) and writes one results file, by default
// results/baseline/baseline.json (the committed CI baseline). See
// bench/gate/baseline.h. Exit codes: 0 written, 2 bad flags or output
// folder, 3 a tool missing (valgrind, a sibling binary) or failing.
#include <memory>

#include "apps/cli_commands.h"
#include "bench/gate/baseline.h"
#include <herdbench/sim/output/atomic_file.h>

namespace herdbench::cli {

Command AddBaselineCommand(CLI::App& app) {
  auto options = std::make_shared<gate::BaselineOptions>();
  CLI::App* cmd = app.add_subcommand(
      "baseline",
      "Measure the regression-gate suite (benchmarks + callgrind instruction "
      "counts) into one results file; regenerates the CI baseline");
  CLI::Option* out_option = cmd->add_option(
      "--out", options->out,
      "results file to write (default results/baseline/baseline.json)");
  cmd->add_option("--solvers", options->solvers,
                  "backends to measure, comma-separated (default: all)")
      ->delimiter(',');
  auto* only = cmd->add_flag("--instructions-only", options->instructions_only,
                             "only the instruction counts (no benchmark "
                             "suite)");
  cmd->add_flag("--skip-instructions", options->skip_instructions,
                "only the benchmark suite (no valgrind)")
      ->excludes(only);
  return [options, out_option]() {
    // An empty path would silently mean the default file.
    if (out_option->count() > 0 && options->out.empty()) {
      throw OutputError("--out: expected a file path, got an empty value");
    }
    return gate::RunBaseline(*options);
  };
}

}  // namespace herdbench::cli
