// Which files of a results folder are results: one folder per machine,
// *.json in it, nothing hidden, no trajectories; and the errors for a
// folder that is missing or holds none.
#include "bench/history/results_folder.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "bench/results/benchmark_results.h"
#include "tests/support/test_paths.h"

namespace herdbench::history {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> Names(const std::vector<std::string>& paths) {
  std::vector<std::string> out;
  for (const std::string& p : paths) {
    out.push_back(fs::path(p).filename().string());
  }
  return out;
}

TEST(FindMachineFolders, MachinesAndTheirResultsFiles) {
  const std::vector<MachineFolder> machines =
      FindMachineFolders(testing::SourcePath("tests/history/data/results"));
  ASSERT_EQ(machines.size(), 2u);  // notes/ holds no results file
  EXPECT_EQ(machines[0].machine, "m1");
  EXPECT_EQ(Names(machines[0].files),
            (std::vector<std::string>{"a-full.json", "b-full.json",
                                      "c-full.json", "d-quick.json"}));
  EXPECT_EQ(machines[1].machine, "m2");
  EXPECT_EQ(Names(machines[1].files), (std::vector<std::string>{"only.json"}));
}

TEST(FindMachineFolders, NoResultsFilesIsAnError) {
  const std::string dir = testing::SourcePath("tests/history/data/empty");
  try {
    FindMachineFolders(dir);
    FAIL() << "no error";
  } catch (const results::ResultsError& e) {
    EXPECT_EQ(e.file(), dir);
    EXPECT_NE(std::string(e.what()).find("no results files"),
              std::string::npos);
  }
}

TEST(FindMachineFolders, AMissingFolderOrAFileIsAnError) {
  const std::string missing =
      testing::SourcePath("tests/history/data/no-such-folder");
  EXPECT_THROW(FindMachineFolders(missing), results::ResultsError);
  try {
    FindMachineFolders(
        testing::SourcePath("tests/history/data/results/m2/only.json"));
    FAIL() << "no error";
  } catch (const results::ResultsError& e) {
    EXPECT_NE(std::string(e.what()).find("not a folder"), std::string::npos);
  }
}

}  // namespace
}  // namespace herdbench::history
