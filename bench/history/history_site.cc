#include "bench/history/history_site.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "bench/history/history_data.h"
#include "bench/history/machine_history.h"
#include "bench/history/results_folder.h"
#include "bench/history/site_assets.h"
#include "bench/history/site_folder.h"
#include <herdbench/sim/output/output_error.h>
#include <herdbench/sim/output/staged_write.h>

namespace herdbench::history {
namespace {

namespace fs = std::filesystem;

constexpr char kDebianChartJs[] = "/usr/share/javascript/chart.js/chart.min.js";

/// The whole file, or false when it cannot be read.
bool ReadFile(const std::string& path, std::string* text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) return false;
  *text = s.str();
  return true;
}

void Write(const fs::path& folder, const std::string& name,
           const std::string& text) {
  const fs::path path = folder / name;
  if (!WriteSynced(path.string(), text)) {
    throw OutputError(path.string() + ": cannot write (" +
                      std::strerror(errno) + ")");
  }
}

}  // namespace

std::string FindChartJs() {
  std::vector<std::string> candidates;
  if (const char* env = std::getenv("HERDBENCH_CHARTJS"); env && *env) {
    candidates.push_back(env);
  } else {
    candidates.push_back(kDebianChartJs);
  }
  std::error_code ec;
  for (const std::string& c : candidates) {
    if (fs::is_regular_file(c, ec)) return c;
  }
  throw SiteToolError(candidates.front() +
                      ": Chart.js not found; install Debian's libjs-chart.js "
                      "(tools/setup.sh does) or set HERDBENCH_CHARTJS to "
                      "chart.min.js");
}

SiteSummary WriteHistorySite(const SiteOptions& options) {
  const std::string chartjs =
      options.chartjs.empty() ? FindChartJs() : options.chartjs;
  std::string chart_text;
  if (!ReadFile(chartjs, &chart_text) || chart_text.empty()) {
    throw SiteToolError(chartjs + ": cannot read Chart.js");
  }
  const fs::path target = CheckSiteFolder(options.out_dir);
  std::vector<MachineHistory> machines;
  SiteSummary summary;
  for (const MachineFolder& folder : FindMachineFolders(options.results_dir)) {
    machines.push_back(BuildMachineHistory(folder));
    summary.files += static_cast<int>(folder.files.size());
  }
  summary.machines = static_cast<int>(machines.size());
  const std::string data = HistoryDataScript(machines);

  const fs::path staged = MakeStagingFolder(target);
  StagedEntry cleanup(staged, {});  // removes the staging folder on error
  for (std::size_t i = 0; i < kSiteAssetCount; ++i) {
    Write(staged, kSiteAssets[i].name, kSiteAssets[i].text);
  }
  Write(staged, "history-data.js", data);
  Write(staged, "chart.min.js", chart_text);
  Write(staged, kSiteMarker,
        "A results history written by `herdbench history`; the command "
        "replaces this folder as a whole.\n");
  PublishSiteFolder(staged, target);
  cleanup.Keep();  // published: nothing left to remove
  summary.index = (target / "index.html").string();
  return summary;
}

}  // namespace herdbench::history
