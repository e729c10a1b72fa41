// Second round of hardening of `herdbench simulate`, `montecarlo`, `list`
// (the hostile-input issue's scenario and simulation items), end to end:
// every command runs under a generous hang and memory guard.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/support/bounded_run.h"
#include "tests/support/test_paths.h"

namespace herdbench {
namespace {

namespace fs = std::filesystem;
using testing::BoundedResult;

BoundedResult Herdbench(const std::vector<std::string>& args,
                        const std::vector<std::string>& env = {}) {
  return testing::RunCommandBounded(testing::CliPath(), args, 120, 2048, env);
}

bool Has(const std::string& text, const std::string& needle) {
  return text.find(needle) != std::string::npos;
}

class CliHardeningRound2 : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::MakeTempDir(
        std::string("round2-") +
        ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  void ExpectExit2(const BoundedResult& r,
                   const std::vector<std::string>& needles) {
    EXPECT_TRUE(r.finished)
        << "timed out: " << r.timed_out << ", too big: " << r.too_big;
    EXPECT_EQ(r.exit_code, 2) << r.output;
    for (const std::string& needle : needles)
      EXPECT_TRUE(Has(r.output, needle)) << needle << " in: " << r.output;
  }
  std::string dir_;
};

TEST_F(CliHardeningRound2, RobotariumInitialisationCountsTowardTheSampleLimit) {
  const std::string out = dir_ + "/out";
  ExpectExit2(Herdbench({"simulate", "robotarium/fig5a", "--set", "T=1e-8",
                         "--set", "duration=1e-8", "--out", out}),
              {"robot.initialisation_timeout", "steps"});
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(CliHardeningRound2, HugeDenseBarrierIsRefusedBeforeTheRun) {
  std::ofstream file(dir_ + "/big.yaml");
  file << "T: 0.01\nduration: 1\nevaders:\n";
  for (int j = 0; j < 256; ++j)
    file << "  - {position: [" << 0.01 * j << ", 0.5]}\n";
  file << "herders:\n";
  for (int i = 0; i < 256; ++i) file << "  - [" << 0.01 * i << ", -0.5]\n";
  file << "reference: {type: static, targets: [";
  for (int j = 0; j < 256; ++j) file << (j ? ", " : "") << "[0, 0]";
  file << "]}\nbarrier: {certificate: single-integrator}\n";
  file.close();
  const std::string out = dir_ + "/out";
  ExpectExit2(Herdbench({"simulate", dir_ + "/big.yaml", "--out", out}),
              {"field 'barrier'"});
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(CliHardeningRound2, EndlessIterationBudgetIsRefusedBeforeTheRun) {
  const std::string out = dir_ + "/out";
  ExpectExit2(Herdbench({"simulate", "paper/table1-inverse", "--set",
                         "solver.k_max=2147483647", "--set",
                         "solver.residual_tolerance=1e-300", "--set",
                         "solver.step_tolerance=0", "--out", out}),
              {"field 'solver.k_max'"});
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(CliHardeningRound2, MonteCarloRefusesMoreRunsThanItCanHold) {
  const std::string out = dir_ + "/mc";
  ExpectExit2(Herdbench({"montecarlo", "paper/table1-inverse", "--runs",
                         "2000000000", "--seed", "1", "--out", out}),
              {"--runs", "at most"});
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(CliHardeningRound2, PathsThatAreNotFilesAreNamedAsWhatTheyAre) {
  const std::string fifo = dir_ + "/pipe.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string loop = dir_ + "/loop.yaml";
  fs::create_symlink(loop, loop);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {fifo, "FIFO"},
      {"/dev/zero", "character device"},
      {loop, "symbolic link"}};
  for (const auto& [path, what] : cases) {
    const BoundedResult r =
        Herdbench({"simulate", path, "--out", dir_ + "/out"});
    ExpectExit2(r, {what});
    EXPECT_FALSE(Has(r.output, "no such")) << r.output;
  }
  EXPECT_FALSE(fs::exists(dir_ + "/out"));
  // /dev/stdin fed by a pipe is a FIFO too.
  const BoundedResult piped = testing::RunCommandBounded(
      "/bin/sh",
      {"-c", "echo 'T: 1' | '" + testing::CliPath() +
                 "' simulate /dev/stdin --out '" + dir_ + "/out'"},
      120, 2048);
  ExpectExit2(piped, {"FIFO"});
}

TEST_F(CliHardeningRound2, ListGoesOnPastASymlinkLoop) {
  fs::copy_file(testing::SourcePath("scenarios/paper/table1-inverse.yaml"),
                dir_ + "/good.yaml");
  fs::create_symlink(dir_ + "/loop.yaml", dir_ + "/loop.yaml");
  const BoundedResult r = Herdbench({"list"}, {"HERDBENCH_SCENARIOS=" + dir_});
  ASSERT_TRUE(r.finished) << r.timed_out;
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(Has(r.output, "loop")) << r.output;
  EXPECT_TRUE(Has(r.output, "INVALID")) << r.output;
  EXPECT_TRUE(Has(r.output, "Table I, 5 herders")) << r.output;
  EXPECT_TRUE(Has(r.output, "Root solvers")) << r.output;
}

}  // namespace
}  // namespace herdbench
