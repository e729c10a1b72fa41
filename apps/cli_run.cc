// `herdbench run`: the main job. Runs the Google Benchmark suite in-process
// with a progress display, writes the raw JSON to
// results/<machine>/<date>-<commit>.json, the figure trajectories beside it
// and regenerates results/REPORT.md with its figures. With --shard K/N it
// runs the K-th part of the suite only (bench/shard/suite_shard.h) and
// writes <date>-<commit>[-quick]-shard-K-of-N.json, no report; shard 1 also
// writes the figure trajectories. `herdbench merge` joins the parts.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <ctime>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "apps/cli_commands.h"
#include "apps/progress_reporter.h"
#include "bench/report/figure_runs.h"
#include "bench/report/report_writer.h"
#include "bench/results/benchmark_results.h"
#include "bench/shard/shard_costs.h"
#include "bench/shard/suite_shard.h"
#include "bench/suite/benchmark_suite.h"
#include "bench/suite/suite_reporters.h"
#include <herdbench/sim/output/atomic_file.h>
#include <herdbench/sim/output/staged_write.h>

namespace herdbench::cli {
namespace {

namespace fs = std::filesystem;

struct RunArgs {
  bool quick = false;
  std::string results_dir = "results";
  std::string filter;
  bool no_report = false;
  bool no_figures = false;
  std::string shard;        // "K/N", "" = whole suite
  std::string shard_costs;  // cost file, "" = FindCostFile's pick
  int shard_plan = 0;       // > 0: print the plan for this many shards
  std::string out;          // results path, "" = the default name
};

std::string TodayUtc() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char text[16];
  std::strftime(text, sizeof text, "%Y-%m-%d", &tm);
  return text;
}

// The expected cost of each benchmark to run, by name without run
// settings, for the progress line's ETA; none when there is no whole run to
// take them from.
std::map<std::string, double> ExpectedCosts(
    const std::vector<std::string>& names, const std::string& cost_file,
    int replay_stride) {
  std::map<std::string, double> costs;
  if (cost_file.empty()) return costs;
  try {
    const results::BenchmarkResults source =
        results::LoadBenchmarkResults(cost_file);
    bench::CheckCostSource(source);
    const std::vector<double> c =
        bench::EstimateCosts(names, &source, replay_stride);
    for (std::size_t i = 0; i < names.size(); ++i) {
      costs[results::StripBenchmarkSuffixes(names[i])] = c[i];
    }
  } catch (const std::exception&) {
    costs.clear();  // the ETA counts benchmarks instead
  }
  return costs;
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
  CLI::Option* results_dir_option = cmd->add_option(
      "--results-dir", args->results_dir,
      "where results/<machine>/ and REPORT.md go (default results)");
  cmd->add_option("--filter", args->filter,
                  "only benchmarks whose name matches this regex; the results "
                  "are named <date>-<commit>[-quick]-filtered.json and the "
                  "report (the rest shown as missing) goes beside them in "
                  "<results without .json>-report/, never over REPORT.md");
  cmd->add_flag("--no-report", args->no_report, "write the JSON only");
  cmd->add_flag("--no-figures", args->no_figures,
                "report without figures (no matplotlib needed)");
  cmd->add_option("--shard", args->shard,
                  "K/N: run only the K-th of N parts of the suite (balanced "
                  "by expected cost; JSON only, no report; shard 1 also "
                  "writes the figure trajectories); join with herdbench merge");
  cmd->add_option("--shard-costs", args->shard_costs,
                  "results file whose times weigh the shards (default: the "
                  "newest of the same mode in results/<machine>/)");
  cmd->add_option("--shard-plan", args->shard_plan,
                  "print how the suite splits into this many shards and "
                  "exit without running")
      ->check(CLI::PositiveNumber);
  CLI::Option* out_option =
      cmd->add_option("--out", args->out,
                      "results JSON to write (default results/<machine>/<date>-"
                      "<commit>[-quick][-filtered][-shard-K-of-N].json)");
  return [args, out_option, results_dir_option]() {
    // An empty path would silently mean the default (--out) or the root
    // folder (--results-dir).
    if (out_option->count() > 0 && args->out.empty()) {
      throw OutputError("--out: expected a file path, got an empty value");
    }
    if (results_dir_option->count() > 0 && args->results_dir.empty()) {
      throw OutputError("--results-dir: expected a folder, got an empty value");
    }
    bench::ShardSpec spec;
    try {
      if (!args->shard.empty()) spec = bench::ParseShardSpec(args->shard);
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "herdbench run: error: %s\n", e.what());
      return 2;
    }
    const bool sharded = !args->shard.empty() || args->shard_plan > 0;
    if (sharded) args->no_report = true;
    const bool figures = !args->no_report && !args->no_figures;
    if (figures) report::FindPlotInterpreter();  // fail before the long run
    const bench::SuiteConfig config = bench::DefaultSuiteConfig(args->quick);
    const std::string machine_dir =
        args->results_dir + "/" + bench::MachineSlug();
    // A filtered run is named as one, so nothing takes it for a whole run
    // (shard balancing, the default report).
    const std::string stem = TodayUtc() + "-" + bench::GitCommit() +
                             (args->quick ? "-quick" : "") +
                             (args->filter.empty() ? "" : "-filtered");
    const std::string results_path =
        args->out.empty()
            ? machine_dir + "/" + stem +
                  (args->shard.empty()
                       ? ""
                       : "-shard-" + std::to_string(spec.index) + "-of-" +
                             std::to_string(spec.count)) +
                  ".json"
            : args->out;
    if (args->shard_plan == 0) {
      const fs::path folder = fs::path(results_path).parent_path();
      PrepareOutputDirectory(folder.empty() ? "." : folder.string());
    }

    bench::RegisterSuite(config);
    bench::AddSuiteContext(config);
    benchmark::AddCustomContext("benchmark_filter", args->filter);
    const std::vector<std::string> registered =
        bench::ListRegisteredBenchmarks("");
    benchmark::AddCustomContext("suite_version",
                                bench::SuiteVersion(registered));
    benchmark::AddCustomContext("run_settings",
                                bench::RunSettingsSummary(registered));
    std::string filter = args->filter;
    std::vector<std::string> to_run =
        args->filter.empty() ? registered
                             : bench::ListRegisteredBenchmarks(args->filter);
    int expected = static_cast<int>(to_run.size());
    // Expected costs for the progress line's ETA: a shard has them from its
    // plan; a whole or filtered run reads them from the cost file.
    std::map<std::string, double> costs;
    if (sharded) {
      if (args->shard_plan > 0) spec = {1, args->shard_plan};
      bench::ShardSelection selection;
      try {
        selection = bench::SelectShard(
            spec, args->filter,
            args->shard_costs.empty()
                ? bench::FindCostFile(machine_dir, args->quick)
                : args->shard_costs,
            config.replay_stride);
      } catch (const std::invalid_argument& e) {
        std::fprintf(stderr, "herdbench run: error: %s\n", e.what());
        return 2;
      }
      if (args->shard_plan > 0) {
        std::fputs(bench::DescribePlan(selection).c_str(), stdout);
        return 0;
      }
      bench::AddShardContext(selection, args->filter);
      filter = bench::ExactNameFilter(selection.member_names);
      to_run = selection.member_names;
      expected = static_cast<int>(to_run.size());
      if (!selection.cost_source.empty()) {
        for (int i : selection.plan.Members(spec.index)) {
          costs[results::StripBenchmarkSuffixes(selection.names[i])] =
              selection.costs[i];
        }
      }
      std::printf(
          "shard %d/%d: %d of %zu benchmarks, expected %.1f s\n", spec.index,
          spec.count, expected, selection.names.size(),
          selection.plan.load[static_cast<std::size_t>(spec.index - 1)]);
    } else {
      costs = ExpectedCosts(to_run,
                            args->shard_costs.empty()
                                ? bench::FindCostFile(machine_dir, args->quick)
                                : args->shard_costs,
                            config.replay_stride);
    }
    // Google Benchmark writes the results under a staging name, which
    // becomes the results file once the file is complete and reads back.
    StagedEntry staged_results(results_path + ".partial", results_path);
    const std::string partial = staged_results.path().string();
    std::vector<std::string> flags = {
        "herdbench run", "--benchmark_out=" + partial,
        "--benchmark_out_format=json", "--benchmark_list_tests=false"};
    if (!filter.empty()) flags.push_back("--benchmark_filter=" + filter);
    std::vector<char*> argv;
    for (std::string& f : flags) argv.push_back(f.data());
    int argc = static_cast<int>(argv.size());
    benchmark::Initialize(&argc, argv.data());
    report::ProgressReporter progress(expected, stdout, std::move(costs));
    bench::SuiteJsonReporter json;
    const std::size_t ran = benchmark::RunSpecifiedBenchmarks(&progress, &json);
    benchmark::Shutdown();
    std::error_code ec;
    if (ran == 0) {
      staged_results.Discard();
      std::fprintf(stderr, "herdbench run: error: no benchmark matched\n");
      return 2;
    }
    try {
      const results::BenchmarkResults written =
          results::LoadBenchmarkResults(partial);  // complete and readable
      if (!args->shard.empty() &&
          static_cast<int>(written.BaseNames().size()) != expected) {
        throw results::ResultsError(
            partial, "benchmarks",
            "shard ran " + std::to_string(written.BaseNames().size()) +
                " benchmarks, its plan has " + std::to_string(expected));
      }
    } catch (const results::ResultsError& e) {
      staged_results.Discard();
      std::fprintf(stderr, "herdbench run: internal error: %s\n", e.what());
      return 3;
    }
    if (!staged_results.Publish(ec)) {
      staged_results.Keep();  // the complete results, under the staging name
      throw OutputError(results_path + ": cannot write (" + ec.message() + ")");
    }
    std::printf("results: %s\n", results_path.c_str());
    if (!args->shard.empty() && spec.index != 1) return 0;  // shard 1 draws
    const std::string trajectories = report::TrajectoriesDirFor(results_path);
    report::WriteFigureTrajectories(trajectories);
    std::printf("figure trajectories: %s/\n", trajectories.c_str());
    if (args->no_report) return 0;
    report::ReportFiles files;
    files.results_path = results_path;
    // Only a whole run replaces the committed report; a filtered one
    // writes its own beside its results.
    files.report_path = args->filter.empty()
                            ? args->results_dir + "/REPORT.md"
                            : report::ReportPathBeside(results_path);
    files.figures = figures;
    try {
      files.progress = true;
      report::WriteReport(files);
    } catch (const report::FigureError& e) {
      std::fprintf(stderr, "herdbench run: error: %s\n", e.what());
      return 3;
    }
    std::printf("report: %s (figures in %s/figures/)\n",
                files.report_path.c_str(),
                fs::path(files.report_path).parent_path().string().c_str());
    return 0;
  };
}

}  // namespace herdbench::cli
