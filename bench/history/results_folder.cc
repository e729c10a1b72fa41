#include "bench/history/results_folder.h"

#include <algorithm>
#include <filesystem>
#include <system_error>

#include "bench/results/benchmark_results.h"

namespace herdbench::history {
namespace {

namespace fs = std::filesystem;

bool Hidden(const fs::path& p) {
  const std::string name = p.filename().string();
  return name.empty() || name[0] == '.';
}

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/// The entries of `folder`, by name; a folder that cannot be listed gives
/// a ResultsError naming it.
std::vector<fs::path> Entries(const fs::path& folder) {
  std::error_code ec;
  std::vector<fs::path> out;
  fs::directory_iterator it(folder, ec), end;
  for (; !ec && it != end; it.increment(ec)) out.push_back(it->path());
  if (ec) {
    throw results::ResultsError(folder.string(), "",
                                "cannot list the folder: " + ec.message());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

std::vector<MachineFolder> FindMachineFolders(const std::string& results_dir) {
  std::error_code ec;
  if (!fs::is_directory(results_dir, ec)) {
    throw results::ResultsError(
        results_dir, "",
        fs::exists(results_dir, ec)
            ? "not a folder; expected the results folder (results/, one "
              "folder per machine with its results files)"
            : "not found; expected the results folder (results/, one folder "
              "per machine with its results files)");
  }
  std::vector<MachineFolder> machines;
  for (const fs::path& dir : Entries(results_dir)) {
    if (Hidden(dir) || !fs::is_directory(dir, ec)) continue;
    MachineFolder machine;
    machine.machine = dir.filename().string();
    for (const fs::path& file : Entries(dir)) {
      if (Hidden(file) || !EndsWith(file.filename().string(), ".json") ||
          !fs::is_regular_file(file, ec)) {
        continue;
      }
      machine.files.push_back(file.string());
    }
    if (!machine.files.empty()) machines.push_back(std::move(machine));
  }
  if (machines.empty()) {
    throw results::ResultsError(
        results_dir, "",
        "no results files; expected <machine>/*.json inside it (the files "
        "`herdbench run` writes)");
  }
  return machines;
}

}  // namespace herdbench::history
