#pragma once

// Where the history's input is: a results folder holds one folder per
// machine (results/<machine>/, as `herdbench run` writes them), each with
// its results files (*.json; the -trajectories folders beside them and
// hidden or staging files are not results).

#include <string>
#include <vector>

namespace herdbench::history {

struct MachineFolder {
  std::string machine;             ///< the folder's name
  std::vector<std::string> files;  ///< its results files, by name
};

/// The machine folders of `results_dir` that hold at least one results
/// file, by name: every non-hidden subfolder, and in it every non-hidden
/// regular file (or link to one) whose name ends in ".json". Throws
/// results::ResultsError naming `results_dir` when it is not a folder or
/// when no machine folder holds a results file.
std::vector<MachineFolder> FindMachineFolders(const std::string& results_dir);

}  // namespace herdbench::history
