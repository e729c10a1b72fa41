#include "bench/report/report_writer.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <system_error>
#include <vector>

#include "bench/process/child_process.h"
#include "bench/report/montecarlo_sweep.h"
#include "bench/report/plot_scripts.h"
#include "bench/report/report_data.h"
#include "bench/report/report_markdown.h"
#include "bench/report/root_tracking.h"
#include "bench/report/testset_report.h"
#include "bench/results/benchmark_results.h"
#include <herdbench/sim/output/atomic_file.h>
#include <herdbench/sim/output/staged_write.h>

namespace herdbench::report {
namespace {

namespace fs = std::filesystem;

/// Runs args[0] (searched in PATH) through the gate's child-process
/// helper; stdout (and stderr when `quiet`) discarded when asked. Returns the
/// exit status, -1 when it could not be started.
int Spawn(const std::vector<std::string>& args, bool quiet,
          bool quiet_stdout = false) {
  process::ChildSpec spec;
  spec.argv = args;
  if (quiet || quiet_stdout) spec.stdout_path = "/dev/null";
  if (quiet) spec.stderr_path = "/dev/null";
  try {
    return process::RunChild(spec);
  } catch (const process::ChildError&) {
    return -1;
  }
}

/// A fresh, empty folder next to `near` (same file system, so renames out
/// of it are atomic), removed when it goes out of scope. Throws OutputError.
StagedEntry MakeStagingDir(const fs::path& near, const std::string& tag) {
  std::error_code ec;
  fs::create_directories(near, ec);
  return StagedEntry::NewFolder(
      near, ".herdbench-" + tag + "-",
      near.string() + ": cannot create a temporary folder");
}

/// Draws every figure into `figures_dir`: the plot data and trajectories
/// are staged in a temporary folder, the figures drawn into another and moved
/// over the old ones only when the script succeeded.
void DrawFigures(const ResultsIndex& index, const ReportFiles& files,
                 const std::string& figures_dir) {
  const std::string python = FindPlotInterpreter();
  const std::string script = PlotScriptPath();
  if (!fs::is_directory(files.trajectories_dir)) {
    throw FigureError(files.trajectories_dir +
                      ": figure trajectories not found (herdbench run writes "
                      "them beside the results file)");
  }
  const fs::path parent = fs::path(figures_dir).parent_path().empty()
                              ? fs::path(".")
                              : fs::path(figures_dir).parent_path();
  const StagedEntry data_dir = MakeStagingDir(parent, "figdata");
  const StagedEntry out_dir = MakeStagingDir(parent, "figures");
  const std::string data = data_dir.path().string();
  const std::string out = out_dir.path().string();
  try {
    for (const auto& entry : fs::directory_iterator(files.trajectories_dir)) {
      if (entry.path().extension() == ".csv") {
        fs::copy_file(entry.path(), fs::path(data) / entry.path().filename());
      }
    }
    WriteFileAtomically(data + "/scaling.csv", FormatScalingCsv(index));
    WriteFileAtomically(data + "/profile.csv",
                        FormatProfileCsv(ComputePerformanceProfile(index),
                                         ProfileEntries(index)));
    WriteFileAtomically(data + "/montecarlo-sweep.csv",
                        FormatMonteCarloSweepCsv(MonteCarloSweep(index)));
    WriteFileAtomically(data + "/root-tracking.csv",
                        FormatRootTrackingCsv(TrackingRows(index)));
    WriteFileAtomically(
        data + "/testset-profile.csv",
        FormatProfileCsv(ComputeTestSetProfile(index), ProfileEntries(index)));
    std::string formats;
    for (const std::string& f : files.formats) {
      formats += (formats.empty() ? "" : ",") + f;
    }
    std::vector<std::string> command = {python,  script, "--data",    data,
                                        "--out", out,    "--formats", formats};
    if (files.progress) command.push_back("--progress");
    const int rc = Spawn(command, /*quiet=*/false,
                         /*quiet_stdout=*/true);  // it lists the staging paths
    if (rc != 0) {
      throw FigureError(script + " failed (exit " + std::to_string(rc) +
                        "); the previous figures are unchanged");
    }
    fs::create_directories(figures_dir);
    for (const auto& entry : fs::directory_iterator(out)) {
      fs::rename(entry.path(), fs::path(figures_dir) / entry.path().filename());
    }
  } catch (const fs::filesystem_error& e) {
    throw OutputError(std::string("figures: ") + e.what());
  }
}

std::string WithoutJsonExtension(std::string path) {
  if (path.size() > 5 && path.compare(path.size() - 5, 5, ".json") == 0) {
    path.resize(path.size() - 5);
  }
  return path;
}

}  // namespace

const std::vector<std::string>& FigureFormats() {
  static const std::vector<std::string> formats = {"png", "pdf", "svg"};
  return formats;
}

std::string TrajectoriesDirFor(const std::string& results_path) {
  return WithoutJsonExtension(results_path) + "-trajectories";
}

std::string ReportPathBeside(const std::string& results_path) {
  return WithoutJsonExtension(results_path) + "-report/REPORT.md";
}

void WriteReport(const ReportFiles& given) {
  ReportFiles files = given;
  if (files.trajectories_dir.empty()) {
    files.trajectories_dir = TrajectoriesDirFor(files.results_path);
  }
  const fs::path report_dir = fs::path(files.report_path).parent_path();
  if (files.figures_dir.empty()) {
    files.figures_dir =
        (report_dir.empty() ? fs::path("figures") : report_dir / "figures")
            .string();
  }
  if (files.figures) FindPlotInterpreter();  // fail before any work
  const auto start = std::chrono::steady_clock::now();
  const auto step = [&](const char* what) {
    if (!files.progress) return;
    std::fprintf(
        stderr, "report: %s (%.1f s)\n", what,
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
            .count());
    std::fflush(stderr);
  };
  const results::BenchmarkResults results =
      results::LoadBenchmarkResults(files.results_path);
  const ResultsIndex index(results);
  step("results read");
  PrepareOutputDirectory(report_dir.empty() ? "." : report_dir.string());
  if (files.figures) {
    DrawFigures(index, files, files.figures_dir);
    step("figures drawn");
  }

  ReportLinks links;
  links.figures = files.figures;
  std::error_code ec;
  const fs::path base = report_dir.empty() ? fs::path(".") : report_dir;
  links.figures_dir =
      fs::proximate(files.figures_dir, base, ec).generic_string();
  if (ec) links.figures_dir = files.figures_dir;
  links.results_file =
      fs::proximate(files.results_path, base, ec).generic_string();
  if (ec) links.results_file = files.results_path;
  WriteFileAtomically(files.report_path, FormatReport(index, links));
  step("report written");
}

}  // namespace herdbench::report
