// `herdbench run`: the main job. Runs the Google Benchmark suite in-process
// with a progress display, writes the raw JSON to
// results/<machine>/<date>-<commit>.json, the figure trajectories beside it
// and regenerates results/REPORT.md with its figures.
#include <benchmark/benchmark.h>

#include <ctime>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "bench/cli_commands.h"
#include "bench/report/figure_runs.h"
#include "bench/report/progress_reporter.h"
#include "bench/report/report_writer.h"
#include "bench/results/benchmark_results.h"
#include "bench/suite/benchmark_suite.h"
#include "sim/atomic_file.h"

namespace herdbench::cli {
namespace {

namespace fs = std::filesystem;

struct RunArgs {
  bool quick = false;
  std::string results_dir = "results";
  std::string filter;
  bool no_report = false;
  bool no_figures = false;
};

std::string TodayUtc() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char text[16];
  std::strftime(text, sizeof text, "%Y-%m-%d", &tm);
  return text;
}

}  // namespace

Command AddRunCommand(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand(
      "run",
      "Main job: run the benchmark suite (every backend, paper scenarios, "
      "Table II, replay, Jacobians, scaling), write results/<machine>/"
      "<date>-<commit>.json and results/REPORT.md with figures");
  cmd->add_flag("--quick", args->quick,
                "same tables with fewer repetitions and sizes (a few minutes)");
  cmd->add_option("--results-dir", args->results_dir,
                  "where results/<machine>/ and REPORT.md go (default results)");
  cmd->add_option("--filter", args->filter,
                  "only benchmarks whose name matches this regex (the report "
                  "then shows the rest as missing)");
  cmd->add_flag("--no-report", args->no_report, "write the JSON only");
  cmd->add_flag("--no-figures", args->no_figures,
                "report without figures (no matplotlib needed)");
  return [args]() {
    const bool figures = !args->no_report && !args->no_figures;
    if (figures) report::FindPlotInterpreter();  // fail before the long run
    const bench::SuiteConfig config = bench::DefaultSuiteConfig(args->quick);
    const std::string machine_dir =
        args->results_dir + "/" + bench::MachineSlug();
    PrepareOutputDirectory(machine_dir);
    const std::string stem = TodayUtc() + "-" + bench::GitCommit() +
                             (args->quick ? "-quick" : "");
    const std::string results_path = machine_dir + "/" + stem + ".json";
    const std::string partial = results_path + ".partial";

    const int total = bench::RegisterSuite(config);
    bench::AddSuiteContext(config);
    std::vector<std::string> flags = {
        "herdbench run", "--benchmark_out=" + partial,
        "--benchmark_out_format=json"};
    if (!args->filter.empty()) {
      flags.push_back("--benchmark_filter=" + args->filter);
    }
    std::vector<char*> argv;
    for (std::string& f : flags) argv.push_back(f.data());
    int argc = static_cast<int>(argv.size());
    benchmark::Initialize(&argc, argv.data());
    report::ProgressReporter progress(args->filter.empty() ? total : -1,
                                      stdout);
    const std::size_t ran = benchmark::RunSpecifiedBenchmarks(&progress);
    benchmark::Shutdown();
    std::error_code ec;
    if (ran == 0) {
      fs::remove(partial, ec);
      std::fprintf(stderr, "herdbench run: error: no benchmark matched\n");
      return 2;
    }
    try {
      results::LoadBenchmarkResults(partial);  // complete and readable
    } catch (const results::ResultsError& e) {
      fs::remove(partial, ec);
      std::fprintf(stderr, "herdbench run: internal error: %s\n", e.what());
      return 3;
    }
    fs::rename(partial, results_path, ec);
    if (ec) {
      throw OutputError(results_path + ": cannot write (" + ec.message() + ")");
    }
    std::printf("results: %s\n", results_path.c_str());
    const std::string trajectories = report::TrajectoriesDirFor(results_path);
    report::WriteFigureTrajectories(trajectories);
    std::printf("figure trajectories: %s/\n", trajectories.c_str());
    if (args->no_report) return 0;
    report::ReportFiles files;
    files.results_path = results_path;
    files.report_path = args->results_dir + "/REPORT.md";
    files.figures = figures;
    try {
      report::WriteReport(files);
    } catch (const report::FigureError& e) {
      std::fprintf(stderr, "herdbench run: error: %s\n", e.what());
      return 3;
    }
    std::printf("report: %s (figures in %s/figures/)\n",
                files.report_path.c_str(), args->results_dir.c_str());
    return 0;
  };
}

}  // namespace herdbench::cli
