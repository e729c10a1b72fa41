// `herdbench merge FILE... (--out FILE | --results-dir DIR)`: joins the
// results of `herdbench run --shard K/N` into one file that `herdbench
// report` and `herdbench compare` read like an unsharded run's
// (bench/shard/shard_merge.h). Exit 0 merged, 2 refused (files of different
// runs, overlaps, missing parts, unreadable input; the message names the
// files). Monte Carlo files ("format": "herdbench-montecarlo", from
// `herdbench montecarlo --shard K/N`) are merged by
// sim/montecarlo/monte_carlo_file.h into --out FILE.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "apps/cli_commands.h"
#include "bench/shard/shard_merge.h"
#include <herdbench/sim/montecarlo/monte_carlo_file.h>
#include <herdbench/sim/scenario/scenario_file.h>

namespace herdbench::cli {
namespace {

struct MergeArgs {
  std::vector<std::string> inputs;
  std::string out;
  std::string results_dir;
};

}  // namespace

Command AddMergeCommand(CLI::App& app) {
  auto args = std::make_shared<MergeArgs>();
  CLI::App* cmd = app.add_subcommand(
      "merge",
      "Join the shards of one suite run (herdbench run --shard K/N) or of one "
      "Monte Carlo run (herdbench montecarlo --shard K/N) into one file; "
      "refuses shards of different runs, overlaps and missing parts (exit 2)");
  cmd->add_option("FILE", args->inputs, "the shard files, all N of them")
      ->required();
  auto* out = cmd->add_option("--out", args->out, "merged results file");
  auto* dir = cmd->add_option(
      "--results-dir", args->results_dir,
      "write where an unsharded run would: DIR/<machine>/<date>-<commit>"
      "[-quick].json");
  out->excludes(dir);
  dir->excludes(out);
  return [args]() {
    if (args->out.empty() && args->results_dir.empty()) {
      std::fprintf(stderr,
                   "herdbench merge: error: expected --out FILE or "
                   "--results-dir DIR\n");
      return 2;
    }
    try {
      int monte_carlo = 0;
      for (const std::string& path : args->inputs) {
        monte_carlo +=
            bench::DetectResultsKind(path) == bench::ResultsKind::kMonteCarlo;
      }
      if (monte_carlo > 0 &&
          monte_carlo != static_cast<int>(args->inputs.size())) {
        throw bench::MergeError(
            "cannot merge Monte Carlo files (\"format\": "
            "\"herdbench-montecarlo\") with suite results files");
      }
      if (monte_carlo > 0) {
        if (args->out.empty()) {
          throw bench::MergeError(
              "Monte Carlo files merge into --out FILE (--results-dir is for "
              "suite results)");
        }
        MergeMonteCarloFiles(args->inputs, args->out);
        std::printf("merged: %s (%zu Monte Carlo shard files)\n",
                    args->out.c_str(), args->inputs.size());
        return 0;
      }
      const std::string output =
          args->out.empty() ? bench::DefaultMergedPath(args->inputs.front(),
                                                       args->results_dir)
                            : args->out;
      const bench::MergeSummary summary =
          bench::MergeSuiteShards(args->inputs, output);
      std::printf("merged: %s (%d benchmarks from %d shards)\n",
                  summary.output.c_str(), summary.benchmarks, summary.shards);
      if (summary.trajectories.empty()) {
        std::printf(
            "note: shard 1 wrote no figure trajectories; `herdbench report "
            "--no-figures` still works\n");
      } else {
        std::printf("figure trajectories: %s/\n", summary.trajectories.c_str());
      }
      return 0;
    } catch (const bench::MergeError& e) {
      std::fprintf(stderr, "herdbench merge: error: %s\n", e.what());
      return 2;
    } catch (const MonteCarloMergeError& e) {
      std::fprintf(stderr, "herdbench merge: error: %s\n", e.what());
      return 2;
    }
  };
}

}  // namespace herdbench::cli
