// `herdbench testset list|export FILE [--seed S]`: shows or writes the
// problems of the herd-v1 test set (docs/testset.md).
#include <chrono>
#include <cstdio>
#include <map>
#include <memory>

#include "apps/cli_commands.h"
#include "apps/cli_seed.h"
#include "apps/progress_line.h"
#include "bench/testset/test_set.h"
#include "bench/testset/test_set_json.h"
#include <herdbench/sim/output/atomic_file.h>

namespace herdbench::cli {
namespace {

struct TestSetArgs {
  std::string seed = std::to_string(testset::kDefaultSeed);
  std::string file;
};

void PrintList(const testset::TestSet& set) {
  std::printf("%s seed=%llu generator=%s: %zu problems\n", set.name.c_str(),
              static_cast<unsigned long long>(set.seed),
              set.generator_version.c_str(), set.problems.size());
  std::printf("%-12s %-12s %-10s %-7s %-9s %-9s %9s %10s %10s\n", "id", "model",
              "size", "shape", "distance", "origin", "|u0-u*|", "||h(u0)||",
              "||h(u*)||");
  std::map<std::string, int> counts;
  for (const testset::TestProblem& p : set.problems) {
    std::printf("%-12s %-12s %-10s %-7s %-9s %-9s %8.3fm %10.3g %10.2e\n",
                p.id.c_str(), ToString(p.model), p.size_class().c_str(),
                p.shape(), ToString(p.distance_class), ToString(p.origin),
                p.start_distance, p.start_residual, p.root_residual);
    ++counts[std::string("model ") + ToString(p.model)];
    ++counts["size " + p.size_class()];
    ++counts[std::string("shape ") + p.shape()];
    ++counts[std::string("distance ") + ToString(p.distance_class)];
    ++counts[std::string("origin ") + ToString(p.origin)];
  }
  std::printf("\nsummary: %zu problems;", set.problems.size());
  std::string kind;
  for (const auto& [key, count] : counts) {
    const std::string k = key.substr(0, key.find(' '));
    std::printf("%s %s %d", k == kind ? "," : (kind.empty() ? "" : ";"),
                key.c_str() + (k == kind ? k.size() + 1 : 0), count);
    kind = k;
  }
  std::printf(
      "\nroots verified to ||h(u*)|| <= %g; rejected candidates: %d "
      "snapshots, %d planted; generated in %.2f s\n",
      testset::kRootTolerance, set.rejected_snapshots, set.rejected_planted,
      set.generation_time_s);
}

}  // namespace

Command AddTestSetCommand(CLI::App& app) {
  auto args = std::make_shared<TestSetArgs>();
  CLI::App* cmd = app.add_subcommand(
      "testset",
      "The herd-v1 test set of root problems: list them or export them as "
      "JSON for other tools");
  cmd->require_subcommand(1);
  CLI::App* list = cmd->add_subcommand(
      "list", "One line per problem with its labels, then a count summary");
  CLI::App* exp = cmd->add_subcommand(
      "export", "Write every problem (herd, x, f*, u0, u*) to a JSON file");
  exp->add_option("file", args->file, "JSON file to write (atomically)")
      ->required();
  for (CLI::App* sub : {list, exp}) {
    sub->add_option("--seed", args->seed, "seed of the set (default 1)");
  }
  return [args, list, exp]() {
    // A bad seed or output path fails at once, not after the set is
    // generated.
    const std::optional<std::uint64_t> seed = ParseSeedText(args->seed);
    if (!seed) {
      std::fprintf(stderr, "herdbench: error: %s\n",
                   SeedErrorMessage(args->seed).c_str());
      return 2;
    }
    if (exp->parsed()) CheckOutputFile(args->file);
    const auto start = std::chrono::steady_clock::now();
    const testset::TestSet set = testset::GenerateTestSet(
        testset::kHerdV1, *seed,
        [&start](int done, int total, double fraction,
                 const std::string& what) {
          const double elapsed = std::chrono::duration<double>(
                                     std::chrono::steady_clock::now() - start)
                                     .count();
          std::fprintf(stderr, "%s generated %s\n",
                       ProgressStamp(done, total, elapsed, fraction).c_str(),
                       what.c_str());
          std::fflush(stderr);
        });
    if (list->parsed()) {
      PrintList(set);
      return 0;
    }
    if (exp->parsed()) {
      testset::ExportTestSet(set, args->file);
      std::printf("testset: %zu problems of %s seed=%llu written to %s\n",
                  set.problems.size(), set.name.c_str(),
                  static_cast<unsigned long long>(set.seed),
                  args->file.c_str());
      return 0;
    }
    return 2;
  };
}

}  // namespace herdbench::cli
