#include "bench/report/plot_scripts.h"

#include <cstdlib>
#include <filesystem>
#include <vector>

#include "bench/process/child_process.h"

#ifndef HERDBENCH_SOURCE_DIR
#define HERDBENCH_SOURCE_DIR "."
#endif

namespace herdbench::report {
namespace {

namespace fs = std::filesystem;

/// True when `python -c "import matplotlib"` exits 0 (its output discarded).
bool ImportsMatplotlib(const std::string& python) {
  process::ChildSpec spec;
  spec.argv = {python, "-c", "import matplotlib"};
  spec.stdout_path = "/dev/null";
  spec.stderr_path = "/dev/null";
  try {
    return process::RunChild(spec) == 0;
  } catch (const process::ChildError&) {
    return false;
  }
}

std::string ExistingScript(const std::string& path) {
  if (!fs::is_regular_file(path)) {
    throw FigureError(path + ": plotting script not found");
  }
  return path;
}

}  // namespace

std::string FindPlotInterpreter() {
  std::vector<std::string> candidates;
  if (const char* env = std::getenv("HERDBENCH_PYTHON"); env && *env) {
    candidates.push_back(env);
  }
  candidates.push_back("/usr/bin/python3");
  candidates.push_back("python3");
  std::string tried;
  for (const std::string& c : candidates) {
    if (ImportsMatplotlib(c)) return c;
    tried += (tried.empty() ? "" : ", ") + c;
  }
  throw FigureError(
      "no Python interpreter that imports matplotlib (tried " + tried +
      "); install Debian's python3-matplotlib, set HERDBENCH_PYTHON, or "
      "pass --no-figures");
}

std::string PlotScriptPath() {
  if (const char* env = std::getenv("HERDBENCH_PLOT_SCRIPT"); env && *env) {
    return ExistingScript(env);
  }
  return PlotScriptBeside("plot_figures.py");
}

std::string PlotScriptBeside(const std::string& file_name) {
  return ExistingScript(HERDBENCH_SOURCE_DIR "/bench/report/" + file_name);
}

}  // namespace herdbench::report
