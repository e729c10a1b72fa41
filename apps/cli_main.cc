// Entry point of the `herdbench` command.
#include <cstdio>
#include <cstring>
#include <exception>
#include <new>
#include <string>

#include "apps/cli_commands.h"
#include "bench/results/benchmark_results.h"
#include <herdbench/sim/output/atomic_file.h>
#include <herdbench/sim/scenario/scenario_file.h>
#include <herdbench/sim/text/text_safety.h>

namespace {

// Messages quote user input: print them cut and with control characters
// escaped, so a huge or hostile input cannot flood or drive the terminal.
void PrintError(const char* kind, const char* what) {
  std::fprintf(stderr, "herdbench: %s: %s\n", kind,
               herdbench::Excerpt(what, 2000).c_str());
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "herdbench: implicit control of herds, and a benchmark of the root "
      "solvers behind it"};
  app.require_subcommand(1);
  app.set_version_flag("--version", herdbench::cli::VersionText,
                       "Print the version, commit, compiler and backends, "
                       "then exit");
  auto simulate = herdbench::cli::AddSimulateCommand(app);
  auto list = herdbench::cli::AddListCommand(app);
  auto run = herdbench::cli::AddRunCommand(app);
  auto report = herdbench::cli::AddReportCommand(app);
  auto compare = herdbench::cli::AddCompareCommand(app);
  auto baseline = herdbench::cli::AddBaselineCommand(app);
  auto merge = herdbench::cli::AddMergeCommand(app);
  auto montecarlo = herdbench::cli::AddMonteCarloCommand(app);
  auto testset = herdbench::cli::AddTestSetCommand(app);
  auto plot = herdbench::cli::AddPlotCommand(app);
  auto animate = herdbench::cli::AddAnimateCommand(app);
  auto history = herdbench::cli::AddHistoryCommand(app);
  // CLI11 would report an unknown command as "A subcommand is required".
  if (argc > 1 && argv[1][0] != '-') {
    bool known = false;
    std::string names;
    for (const CLI::App* sub : app.get_subcommands({})) {
      known = known || sub->get_name() == argv[1];
      names += (names.empty() ? "" : ", ") + sub->get_name();
    }
    if (!known) {
      std::fprintf(
          stderr,
          "herdbench: error: unknown command '%s'; expected one of: %s\n",
          herdbench::Excerpt(argv[1], 60).c_str(), names.c_str());
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    if (app.got_subcommand("simulate")) return simulate();
    if (app.got_subcommand("list")) return list();
    if (app.got_subcommand("run")) return run();
    if (app.got_subcommand("report")) return report();
    if (app.got_subcommand("compare")) return compare();
    if (app.got_subcommand("baseline")) return baseline();
    if (app.got_subcommand("merge")) return merge();
    if (app.got_subcommand("montecarlo")) return montecarlo();
    if (app.got_subcommand("testset")) return testset();
    if (app.got_subcommand("plot")) return plot();
    if (app.got_subcommand("animate")) return animate();
    if (app.got_subcommand("history")) return history();
  } catch (const herdbench::ScenarioError& e) {
    PrintError("error", e.what());
    return 2;
  } catch (const herdbench::results::ResultsError& e) {
    PrintError("error", e.what());
    return 2;
  } catch (const herdbench::OutputError& e) {
    PrintError("error", e.what());
    return 2;
  } catch (const std::bad_alloc&) {
    PrintError("internal error", "out of memory");
    return 3;
  } catch (const std::exception& e) {
    PrintError("internal error", e.what());
    return 3;
  }
  return 2;
}
