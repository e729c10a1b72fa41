// `herdbench testset list|export` end to end and its bad input (the
// testset/ benchmark family is in testset_family_test.cc).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "bench/testset/test_set.h"
#include "tests/support/run_command.h"
#include "tests/support/test_paths.h"

namespace herdbench::testset {
namespace {

namespace fs = std::filesystem;
using ::herdbench::testing::CommandResult;
using ::herdbench::testing::RunCommand;

CommandResult Cli(const std::vector<std::string>& args) {
  return RunCommand(::herdbench::testing::CliPath(), args);
}

int CountLines(const std::string& text, const std::string& prefix) {
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) n += line.rfind(prefix, 0) == 0;
  return n;
}

TEST(TestSetCli, ListShowsEveryProblemAndASummary) {
  const CommandResult r = Cli({"testset", "list"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(CountLines(r.out, "herd-v1/"), 324);
  EXPECT_NE(r.out.find("summary: 324 problems"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("origin planted 162, snapshot 162"), std::string::npos);
  EXPECT_NE(r.out.find("generator=herd-v1-generator-1"), std::string::npos);
}

TEST(TestSetCli, ExportWritesTheSetAtomically) {
  const std::string dir = ::herdbench::testing::MakeTempDir("testset-export");
  const std::string file = dir + "/herd-v1.json";
  const CommandResult r = Cli({"testset", "export", file, "--seed", "3"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(file);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["seed"], 3);
  EXPECT_EQ(j["problems"].size(), 324u);
  EXPECT_FALSE(fs::exists(file + ".partial"));
  // The same command again gives the same bytes.
  std::stringstream first;
  first << std::ifstream(file).rdbuf();
  ASSERT_EQ(Cli({"testset", "export", file, "--seed", "3"}).exit_code, 0);
  std::stringstream second;
  second << std::ifstream(file).rdbuf();
  EXPECT_EQ(first.str(), second.str());
  fs::remove_all(dir);
}

TEST(TestSetCli, BadInputIsAnErrorWithExitCode2) {
  const std::string dir = ::herdbench::testing::MakeTempDir("testset-bad");
  // A folder that does not exist.
  CommandResult r = Cli({"testset", "export", dir + "/missing/x.json"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing/x.json"), std::string::npos) << r.err;
  // A path that is a folder: nothing written, the folder kept.
  r = Cli({"testset", "export", dir});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(fs::is_directory(dir));
  EXPECT_TRUE(fs::is_empty(dir));
  // No file, an unknown subcommand, a seed that is not a number.
  EXPECT_EQ(Cli({"testset", "export"}).exit_code, 2);
  EXPECT_EQ(Cli({"testset", "show"}).exit_code, 2);
  EXPECT_EQ(Cli({"testset"}).exit_code, 2);
  EXPECT_EQ(Cli({"testset", "list", "--seed", "abc"}).exit_code, 2);
  fs::remove_all(dir);
}

TEST(TestSetCli, NegativeOrOversizedSeedIsRefused) {
  // CLI11 alone would read "-1" as 2^64 - 1 and go on.
  for (const char* seed :
       {"-1", "-0", "18446744073709551616", "+-3", "1.5", ""}) {
    const CommandResult r = Cli({"testset", "list", "--seed", seed});
    EXPECT_EQ(r.exit_code, 2) << seed << ": " << r.out.substr(0, 200);
    EXPECT_NE(r.err.find("--seed"), std::string::npos) << seed << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << seed;
  }
  const std::string dir = ::herdbench::testing::MakeTempDir("testset-seed");
  EXPECT_EQ(
      Cli({"testset", "export", dir + "/x.json", "--seed", "-1"}).exit_code, 2);
  EXPECT_FALSE(fs::exists(dir + "/x.json"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace herdbench::testset
