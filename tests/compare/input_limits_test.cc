// The limits every results input goes through (sim/text/json_input.h): only a
// regular file is read, at most 512 MiB of it, nested at most 64 levels.
// `herdbench report /dev/zero` used to read until memory ran out; `merge`
// crashed on a Monte Carlo file nested 100 000 arrays deep.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "bench/results/benchmark_results.h"
#include <herdbench/sim/text/json_input.h>
#include "tests/compare/results_json.h"
#include "tests/support/bounded_run.h"
#include "tests/support/test_paths.h"

namespace herdbench {
namespace {

namespace fs = std::filesystem;

std::string LoadError(const std::string& path) {
  try {
    results::LoadBenchmarkResults(path);
  } catch (const results::ResultsError& e) {
    return e.what();
  }
  return "";
}

class InputLimits : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::MakeTempDir(
        std::string("limits-") +
        ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  std::string Write(const std::string& name, const std::string& text) {
    const std::string path = dir_ + "/" + name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  std::string Fifo() {
    const std::string path = dir_ + "/pipe.json";
    EXPECT_EQ(::mkfifo(path.c_str(), 0600), 0);
    return path;
  }
  /// A sparse file just over the limit: no disk space, no reading needed.
  std::string Huge() {
    const std::string path = dir_ + "/huge.json";
    std::ofstream(path) << "{";
    fs::resize_file(path, kMaxJsonInputBytes + 1);
    return path;
  }
  std::string dir_;
};

TEST_F(InputLimits, AFifoIsRefusedWithoutWaitingForAWriter) {
  const std::string fifo = Fifo();
  const auto r = testing::RunBounded(
      [&] { return LoadError(fifo).find("FIFO") != std::string::npos ? 0 : 1; },
      60, 1024);
  EXPECT_TRUE(r.finished) << "hung on the FIFO";
  EXPECT_EQ(r.exit_code, 0);
}

TEST_F(InputLimits, ADeviceIsRefusedUpFront) {
  const auto r = testing::RunBounded(
      [] {
        const std::string m = LoadError("/dev/zero");
        return m.find("/dev/zero") != std::string::npos &&
                       m.find("character device") != std::string::npos
                   ? 0
                   : 1;
      },
      60, 1024);
  EXPECT_TRUE(r.finished) << "read /dev/zero: timed out " << r.timed_out
                          << ", too big " << r.too_big;
  EXPECT_EQ(r.exit_code, 0);
}

TEST_F(InputLimits, AFolderIsRefused) {
  EXPECT_NE(LoadError(dir_).find("is a folder"), std::string::npos);
}

TEST_F(InputLimits, AFileOverTheSizeLimitIsRefusedUnread) {
  const std::string huge = Huge();
  const auto r = testing::RunBounded(
      [&] {
        const std::string m = LoadError(huge);
        return m.find("512 MiB") != std::string::npos ? 0 : 1;
      },
      60, 256);  // reading it would need more than 512 MiB
  EXPECT_TRUE(r.finished) << "too big " << r.too_big;
  EXPECT_EQ(r.exit_code, 0);
}

TEST_F(InputLimits, TheTextCheckCountsBracketsOutsideStringsOnly) {
  EXPECT_NO_THROW(
      CheckJsonText("{\"a\": \"" + std::string(1000, '[') + "\"}", "t.json"));
  EXPECT_NO_THROW(
      CheckJsonText(std::string(64, '[') + std::string(64, ']'), "t.json"));
  try {
    CheckJsonText("{\n\"a\": " + std::string(65, '['), "t.json");
    ADD_FAILURE() << "65 levels accepted";
  } catch (const JsonInputError& e) {
    EXPECT_NE(std::string(e.what()).find("t.json: nested deeper than 64"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos);
  }
  // An escaped quote does not end the string.
  EXPECT_NO_THROW(
      CheckJsonText("[\"\\\"" + std::string(100, '{') + "\"]", "t.json"));
}

// ---- The commands
// ------------------------------------------------------------

struct Case {
  const char* what;
  std::vector<std::string> args;  // {INPUT} is replaced by the input
};

TEST_F(InputLimits, EveryResultsCommandRefusesNonRegularAndHugeInputs) {
  const std::string good =
      testing::SourcePath("tests/compare/data/suite_results.json");
  const std::string out = dir_ + "/out";
  const std::vector<std::pair<std::string, std::string>> inputs = {
      {"/dev/zero", "character device"},
      {Fifo(), "FIFO"},
      {dir_, "folder"},
      {Huge(), "512 MiB"},
  };
  const std::vector<std::vector<std::string>> commands = {
      {"report", "{INPUT}", "--no-figures", "--out", out + "/REPORT.md"},
      {"compare", good, "{INPUT}"},
      {"compare", "{INPUT}", good},
      {"merge", "{INPUT}", "--out", out + "/merged.json"},
  };
  for (const auto& [input, needle] : inputs) {
    for (std::vector<std::string> args : commands) {
      for (std::string& a : args) {
        if (a == "{INPUT}") a = input;
      }
      const auto r =
          testing::RunCommandBounded(testing::CliPath(), args, 60, 512);
      const std::string shown = args[0] + " " + input;
      EXPECT_TRUE(r.finished) << shown << ": timed out " << r.timed_out
                              << ", too big " << r.too_big;
      EXPECT_EQ(r.exit_code, 2) << shown << ": " << r.output;
      EXPECT_NE(r.output.find(input), std::string::npos)
          << shown << ": " << r.output;
      EXPECT_NE(r.output.find(needle), std::string::npos)
          << shown << ": " << r.output;
    }
  }
  EXPECT_FALSE(fs::exists(out + "/merged.json"));
}

}  // namespace
}  // namespace herdbench
