// Entry point of the `herdbench` command.
#include <cstdio>
#include <exception>

#include "bench/cli_commands.h"
#include "bench/results/benchmark_results.h"
#include "sim/atomic_file.h"
#include "sim/scenario_file.h"

int main(int argc, char** argv) {
  CLI::App app{
      "herdbench: implicit control of herds, and a benchmark of the root "
      "solvers behind it"};
  app.require_subcommand(1);
  auto simulate = herdbench::cli::AddSimulateCommand(app);
  auto list = herdbench::cli::AddListCommand(app);
  auto run = herdbench::cli::AddRunCommand(app);
  auto report = herdbench::cli::AddReportCommand(app);
  auto compare = herdbench::cli::AddCompareCommand(app);
  auto baseline = herdbench::cli::AddBaselineCommand(app);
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
  } catch (const herdbench::ScenarioError& e) {
    std::fprintf(stderr, "herdbench: error: %s\n", e.what());
    return 2;
  } catch (const herdbench::results::ResultsError& e) {
    std::fprintf(stderr, "herdbench: error: %s\n", e.what());
    return 2;
  } catch (const herdbench::OutputError& e) {
    std::fprintf(stderr, "herdbench: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "herdbench: internal error: %s\n", e.what());
    return 3;
  }
  return 2;
}
