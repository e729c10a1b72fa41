#include "apps/run_drawing.h"

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "bench/process/child_process.h"
#include "bench/report/plot_scripts.h"
#include <herdbench/sim/output/output_error.h>
#include <herdbench/sim/output/staged_write.h>
#include <herdbench/sim/text/text_safety.h>

namespace herdbench::cli {
namespace {

namespace fs = std::filesystem;

volatile std::sig_atomic_t g_signal = 0;

void RecordSignal(int signal) {
  g_signal = signal;
}

/// Records SIGINT, SIGTERM and SIGHUP while it lives instead of dying of
/// them, so the staged file can be removed. (A handler, not SIG_IGN: the
/// script starts with the default actions and stops on Ctrl-C as usual.)
class SignalsRecorded {
 public:
  SignalsRecorded() {
    g_signal = 0;
    struct sigaction action {};
    action.sa_handler = RecordSignal;
    sigemptyset(&action.sa_mask);
    for (int k = 0; k < 3; ++k) sigaction(kSignals[k], &action, &old_[k]);
  }
  ~SignalsRecorded() {
    for (int k = 0; k < 3; ++k) sigaction(kSignals[k], &old_[k], nullptr);
  }
  SignalsRecorded(const SignalsRecorded&) = delete;
  SignalsRecorded& operator=(const SignalsRecorded&) = delete;

 private:
  static constexpr int kSignals[3] = {SIGINT, SIGTERM, SIGHUP};
  struct sigaction old_[3];
};

std::string Quoted(const std::string& path) {
  return "'" + Excerpt(path, 200) + "'";
}

}  // namespace

std::string OutputFormat(const std::string& out,
                         const std::vector<std::string>& formats) {
  std::string accepted;
  for (std::size_t k = 0; k < formats.size(); ++k) {
    accepted += (k == 0                    ? "."
                 : k + 1 == formats.size() ? " or ."
                                           : ", .") +
                formats[k];
  }
  const std::string expected = "expected a file name ending in " + accepted;
  if (out.empty()) throw OutputError("--out: " + expected + ", got nothing");
  std::error_code ec;
  if (fs::is_directory(out, ec)) {
    throw OutputError("--out: " + Quoted(out) + " is a folder; " + expected);
  }
  const std::string extension = fs::path(out).extension().string();
  for (const std::string& f : formats) {
    if (extension == "." + f) return f;
  }
  throw OutputError("--out: " + Quoted(out) + ": " + expected);
}

void CheckRunFolder(const std::string& run_dir) {
  std::error_code ec;
  if (run_dir.empty() || !fs::is_directory(run_dir, ec)) {
    throw OutputError(Quoted(run_dir) +
                      ": expected a run folder written by herdbench simulate "
                      "(with summary.json and trajectory.csv), found none");
  }
  for (const char* name : {"summary.json", "trajectory.csv"}) {
    const fs::path file = fs::path(run_dir) / name;
    if (!fs::is_regular_file(file, ec)) {
      throw OutputError(Quoted(file.string()) + ": expected the run's " + name +
                        " (herdbench simulate writes it), found none");
    }
  }
}

int DrawRun(const RunDrawing& d) {
  const std::string prefix = "herdbench " + d.command + ": error: ";
  std::string python, script;
  try {
    python = report::FindPlotInterpreter();
    script = report::PlotScriptBeside(d.script);
  } catch (const report::FigureError& e) {
    std::fprintf(stderr, "%s%s\n", prefix.c_str(), e.what());
    return 3;
  }
  const fs::path target = fs::absolute(d.out);
  std::error_code ec;
  fs::create_directories(target.parent_path(), ec);
  if (!fs::is_directory(target.parent_path())) {
    throw OutputError("--out: " + Quoted(d.out) +
                      ": cannot create its folder (" + ec.message() + ")");
  }
  StagedEntry staged(StagingPathBeside(target), target);
  process::ChildSpec spec;
  spec.argv = {python,     script,  "--run",
               d.run_dir,  "--out", staged.path().string(),
               "--format", d.format};
  spec.argv.insert(spec.argv.end(), d.script_args.begin(), d.script_args.end());
  int rc = 0;
  {
    SignalsRecorded signals;
    try {
      rc = process::RunChild(spec);
    } catch (const process::ChildError& e) {
      std::fprintf(stderr, "%s%s\n", prefix.c_str(), e.what());
      return 3;
    }
    if (g_signal != 0) return 128 + g_signal;  // staged file removed
  }
  if (rc == 2) return 2;  // the script named the bad input
  if (rc != 0 || !fs::is_regular_file(staged.path(), ec) ||
      fs::file_size(staged.path(), ec) == 0) {
    std::fprintf(stderr, "%s%s failed (exit %d); %s is unchanged\n",
                 prefix.c_str(), script.c_str(), rc, Quoted(d.out).c_str());
    return rc >= 128 ? rc : 3;
  }
  if (!staged.Publish(ec)) {
    throw OutputError("--out: " + Quoted(d.out) + ": cannot write it (" +
                      ec.message() + ")");
  }
  return 0;
}

}  // namespace herdbench::cli
