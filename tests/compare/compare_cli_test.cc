// `herdbench compare` through the real binary: exit codes (0 pass,
// 1 regression, 2 unusable input), the printed report, --out, option checks.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/compare/results_json.h"
#include "tests/support/test_paths.h"

namespace herdbench {
namespace {

namespace fs = std::filesystem;
using ::herdbench::testing::Concat;
using ::herdbench::testing::Repetitions;
using ::herdbench::testing::ResultsFile;

struct CliRun {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

CliRun Herdbench(const std::string& args) {
  const std::string command = testing::CliPath() + " " + args + " 2>&1";
  CliRun r;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return r;
  char buffer[4096];
  std::size_t got;
  while ((got = fread(buffer, 1, sizeof buffer, pipe)) > 0) {
    r.output.append(buffer, got);
  }
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class CompareCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::MakeTempDir(
        std::string("compare-") +
        ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  std::string Write(const std::string& name, const std::string& text) {
    const std::string path = dir_ + "/" + name;
    std::ofstream(path) << text;
    return path;
  }
  /// Expects exit 2 and every needle in the output.
  void ExpectUnusable(const std::string& args,
                      const std::vector<std::string>& needles) {
    const CliRun r = Herdbench("compare " + args);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    for (const std::string& needle : needles) {
      EXPECT_NE(r.output.find(needle), std::string::npos)
          << "missing '" << needle << "' in: " << r.output;
    }
  }
  std::string dir_;
};

const char kCounters[] = "\"k_mean\": 3, \"success\": 1, \"k_max_seen\": 7";

TEST_F(CompareCli, AFileAgainstItselfPasses) {
  const std::string fixture =
      testing::SourcePath("tests/compare/data/suite_results.json");
  const CliRun r = Herdbench("compare " + fixture + " " + fixture);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("## herdbench compare"), std::string::npos);
  EXPECT_NE(r.output.find("compare: PASS — 0 regressions, 0 improvements, 0 "
                          "new, 0 removed, 4 matched"),
            std::string::npos)
      << r.output;
}

TEST_F(CompareCli, ARegressionExitsOne) {
  const std::string base = Write(
      "base.json", ResultsFile(Repetitions("closed_loop/s", 3, kCounters)));
  const std::string cur = Write(
      "cur.json", ResultsFile(Repetitions(
                      "closed_loop/s", 3,
                      "\"k_mean\": 3, \"success\": 0, \"k_max_seen\": 7")));
  const CliRun r = Herdbench("compare " + base + " " + cur);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("| closed_loop/s | success | 1 | 0 |"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("compare: FAIL — 1 regression (deterministic 1)"),
            std::string::npos);
  // The other way round it is an improvement: exit 0.
  const CliRun back = Herdbench("compare " + cur + " " + base);
  EXPECT_EQ(back.exit_code, 0) << back.output;
  EXPECT_NE(back.output.find("1 improvement"), std::string::npos);
}

TEST_F(CompareCli, MissingDataFailsUnlessAllowed) {
  const std::string base =
      Write("base.json",
            ResultsFile(Concat({Repetitions("closed_loop/a", 3, kCounters),
                                Repetitions("closed_loop/b", 3, kCounters)})));
  const std::string nulls = Write(
      "nulls.json",
      ResultsFile(Concat(
          {Repetitions("closed_loop/a", 3,
                       "\"k_mean\": 3, \"success\": null, \"k_max_seen\": 7"),
           Repetitions("closed_loop/b", 3, kCounters)})));
  const std::string half = Write(
      "half.json", ResultsFile(Repetitions("closed_loop/a", 3, kCounters)));
  for (const std::string& cur : {nulls, half}) {
    const CliRun r = Herdbench("compare " + base + " " + cur);
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("compare: FAIL — 1 regression (missing 1)"),
              std::string::npos)
        << r.output;
    const CliRun allowed =
        Herdbench("compare " + base + " " + cur + " --allow-missing");
    EXPECT_EQ(allowed.exit_code, 0) << allowed.output;
    EXPECT_NE(allowed.output.find("accepted: --allow-missing"),
              std::string::npos)
        << allowed.output;
  }
}

TEST_F(CompareCli, ThresholdFlagMovesTheInstructionsGate) {
  const std::string base =
      Write("base.json", ResultsFile(Repetitions("instructions/lm", 1,
                                                 "\"instructions\": 100000")));
  const std::string cur =
      Write("cur.json", ResultsFile(Repetitions("instructions/lm", 1,
                                                "\"instructions\": 103000")));
  EXPECT_EQ(Herdbench("compare " + base + " " + cur).exit_code, 1);
  EXPECT_EQ(Herdbench("compare " + base + " " + cur +
                      " --threshold-instructions 0.05")
                .exit_code,
            0);
}

TEST_F(CompareCli, OutWritesTheSameMarkdown) {
  const std::string base = Write(
      "base.json", ResultsFile(Repetitions("closed_loop/s", 3, kCounters)));
  const std::string out = dir_ + "/report.md";
  const CliRun r =
      Herdbench("compare " + base + " " + base + " --all --out " + out);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(ReadFile(out), r.output);
  EXPECT_NE(r.output.find("| closed_loop/s | real_time |"), std::string::npos);
  for (const auto& entry : fs::directory_iterator(dir_)) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos);
  }
}

TEST_F(CompareCli, UnwritableOutIsUnusable) {
  const std::string base = Write(
      "base.json", ResultsFile(Repetitions("closed_loop/s", 3, kCounters)));
  ExpectUnusable(base + " " + base + " --out " + dir_ + "/no/such/dir/r.md",
                 {"no/such/dir/r.md"});
}

TEST_F(CompareCli, MissingFileIsUnusable) {
  const std::string base = Write(
      "base.json", ResultsFile(Repetitions("closed_loop/s", 3, kCounters)));
  ExpectUnusable(base + " " + dir_ + "/absent.json",
                 {"absent.json", "cannot open"});
}

TEST_F(CompareCli, NotJsonIsUnusable) {
  const std::string base = Write(
      "base.json", ResultsFile(Repetitions("closed_loop/s", 3, kCounters)));
  const std::string junk = Write("junk.json", "closed_loop/s 12 ms\n");
  ExpectUnusable(base + " " + junk, {"junk.json", "not JSON", "line 1"});
}

TEST_F(CompareCli, WrongSchemaIsUnusable) {
  const std::string base = Write(
      "base.json", ResultsFile(Repetitions("closed_loop/s", 3, kCounters)));
  const std::string no_benchmarks = Write("nb.json", "{\"context\": {}}");
  ExpectUnusable(no_benchmarks + " " + base,
                 {"nb.json", "'benchmarks'", "missing"});
  const std::string typed = Write("typed.json",
                                  "{\"benchmarks\": [{\"name\": "
                                  "\"closed_loop/s\", \"real_time\": \"x\"}]}");
  ExpectUnusable(base + " " + typed, {"typed.json", "benchmarks[0].real_time",
                                      "expected a number"});
}

TEST_F(CompareCli, NothingMatchedIsUnusable) {
  const std::string base = Write(
      "base.json", ResultsFile(Repetitions("closed_loop/a", 3, kCounters)));
  const std::string cur = Write(
      "cur.json", ResultsFile(Repetitions("closed_loop/b", 3, kCounters)));
  ExpectUnusable(base + " " + cur, {"cur.json", "no benchmark in common"});
}

TEST_F(CompareCli, BareNaNInputsWork) {
  const std::string base =
      Write("base.json", ResultsFile(Repetitions("closed_loop/s", 3,
                                                 "\"k_mean\": 3, \"x\": NaN")));
  const std::string cur =
      Write("cur.json",
            ResultsFile(Repetitions("closed_loop/s", 3, "\"k_mean\": NaN")));
  // NaN where the baseline has a number is missing data: it fails the gate
  // unless --allow-missing, and is then "n/a".
  EXPECT_EQ(Herdbench("compare " + base + " " + cur).exit_code, 1);
  const CliRun r =
      Herdbench("compare " + base + " " + cur + " --allow-missing");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("| closed_loop/s | k_mean | 3 | NaN | n/a | n/a"),
            std::string::npos)
      << r.output;
}

TEST_F(CompareCli, BadOptionValuesAreRejected) {
  const std::string base = Write(
      "base.json", ResultsFile(Repetitions("closed_loop/s", 3, kCounters)));
  for (const char* flag :
       {"--alpha 0", "--alpha 1.5", "--alpha nan",
        "--threshold-instructions -1", "--threshold-instructions inf",
        "--final-error-tolerance -1e-6", "--final-error-tolerance abc"}) {
    const CliRun r = Herdbench("compare " + base + " " + base + " " + flag);
    EXPECT_EQ(r.exit_code, 2) << flag << ": " << r.output;
  }
  EXPECT_EQ(Herdbench("compare " + base).exit_code, 2);  // CURRENT missing
}

TEST_F(CompareCli, HelpShowsUsage) {
  const CliRun r = Herdbench("compare --help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* needle :
       {"Usage", "BASELINE", "CURRENT", "--threshold-instructions",
        "--final-error-tolerance", "--alpha", "--all", "--out", "0.02", "1e-06",
        "0.05"}) {
    EXPECT_NE(r.output.find(needle), std::string::npos) << needle << r.output;
  }
}

}  // namespace
}  // namespace herdbench
