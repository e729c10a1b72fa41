// End-to-end tests of the `herdbench` command: outputs and their contracts
// (docs/contracts.md), and bad input (docs/contracts.md, exit codes): for
// each class a message that names the file and field, exit code 2, and no
// output file left behind or half-written.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/support/test_paths.h"

namespace herdbench {
namespace {

namespace fs = std::filesystem;

struct Result {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

Result RunCli(const std::string& args) {
  const std::string command = testing::CliPath() + " " + args + " 2>&1";
  Result r;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return r;
  char buffer[4096];
  size_t got;
  while ((got = fread(buffer, 1, sizeof buffer, pipe)) > 0) r.output.append(buffer, got);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string Scenario(const std::string& name) {
  return testing::SourcePath("scenarios/" + name + ".yaml");
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Writes `text` as a scenario file in `dir` and returns its path.
std::string WriteScenario(const std::string& dir, const std::string& name,
                          const std::string& text) {
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

/// The Table I inverse scenario with one line replaced (or appended).
std::string TableOneWith(const std::string& from, const std::string& to) {
  std::string text = ReadFile(Scenario("paper/table1-inverse"));
  if (from.empty()) return text + to + "\n";
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::MakeTempDir(
        ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  /// Runs simulate with `args`, expects exit 2, a message containing every
  /// needle, and no files in the output folder.
  void ExpectBadInput(const std::string& args,
                      const std::vector<std::string>& needles) {
    const std::string out = dir_ + "/out";
    const Result r = RunCli("simulate " + args + " --out " + out);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    for (const std::string& needle : needles) {
      EXPECT_NE(r.output.find(needle), std::string::npos)
          << "missing '" << needle << "' in: " << r.output;
    }
    EXPECT_FALSE(fs::exists(out + "/trajectory.csv"));
    EXPECT_FALSE(fs::exists(out + "/summary.json"));
  }
  std::string dir_;
};

TEST_F(Cli, SimulateWritesTheContractedFiles) {
  const std::string out = dir_ + "/run";
  const Result r = RunCli("simulate paper/table1-inverse --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("paper/table1-inverse"), std::string::npos);
  const auto summary = nlohmann::json::parse(ReadFile(out + "/summary.json"));
  for (const char* key :
       {"scenario", "controller", "solver", "integrator", "T", "steps", "m",
        "n", "final_p", "final_h", "final_error_norm", "final_error_max",
        "error_at", "settling_time_s", "success", "k_mean", "k_std",
        "k_max_seen", "eta_mean", "eta_std", "tau_mean_s", "tau_std_s",
        "failures", "deadline_misses", "root_jump_p95_m", "saturated_share",
        "branch_switches"}) {
    EXPECT_TRUE(summary.contains(key)) << key;
  }
  EXPECT_GT(summary["root_jump_p95_m"].get<double>(), 0.0);
  EXPECT_EQ(summary["steps"], 2000);
  EXPECT_EQ(summary["final_p"].size(), 10u);
  EXPECT_TRUE(summary["error_at"].contains("15"));
  EXPECT_TRUE(summary["success"].get<bool>());

  std::ifstream csv(out + "/trajectory.csv");
  std::string header, first;
  std::getline(csv, header);
  std::getline(csv, first);
  EXPECT_EQ(header.rfind("t,p1_x,p1_y,p2_x", 0), 0u) << header;
  EXPECT_NE(header.find(",h5_y,r1_x,"), std::string::npos);
  EXPECT_NE(header.find(",iterations,residual,solve_time_s,status,root_jump"),
            std::string::npos);
  EXPECT_EQ(first.rfind("0,2.1000000000000001,0.69999999999999996,", 0), 0u)
      << first;  // 17 significant digits
  int rows = 1;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_EQ(rows, 2001);  // 2000 samples + the final state
}

TEST_F(Cli, FlagsAndSetOverrideTheScenario) {
  const std::string out = dir_ + "/run";
  const Result r = RunCli(
      "simulate paper/table1-exponential --controller explicit --integrator "
      "rk4 --set duration=2 --set T=0.02 --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto summary = nlohmann::json::parse(ReadFile(out + "/summary.json"));
  EXPECT_EQ(summary["controller"], "explicit");
  EXPECT_EQ(summary["integrator"], "rk4");
  EXPECT_EQ(summary["steps"], 100);
  EXPECT_DOUBLE_EQ(summary["T"].get<double>(), 0.02);
  // No root to track in the explicit design.
  EXPECT_TRUE(summary["root_jump_p95_m"].is_null());
  EXPECT_TRUE(summary["branch_switches"].is_null());
}

TEST_F(Cli, ListShowsScenariosAndSolvers) {
  const Result r = RunCli("list");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* needle : {"paper/table1-inverse", "paper/fig4-time-varying",
                             "lm-adaptive", "ceres-tiny", "nlopt-slsqp",
                             "ipopt", "kinsol", "eigen-hybrid", "euler"}) {
    EXPECT_NE(r.output.find(needle), std::string::npos) << needle;
  }
}

TEST_F(Cli, ListMetricsPrintsTheSchemaOnly) {
  // tools/shard_equal.sh reads the gate and counter columns by header name.
  const Result r = RunCli("list --metrics");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.rfind("name\tunit\tkind\t", 0), 0u) << r.output;
  EXPECT_NE(r.output.find("\tcounter\t"), std::string::npos);
  EXPECT_NE(r.output.find("\tgate\t"), std::string::npos);
  EXPECT_NE(r.output.find("\nfinal_error_max\tm\tdeterministic\t"),
            std::string::npos);
  EXPECT_EQ(r.output.find("paper/table1-inverse"), std::string::npos);
}

TEST_F(Cli, HelpOnEveryCommand) {
  for (const char* cmd : {"--help", "simulate --help", "list --help", "run --help"}) {
    const Result r = RunCli(cmd);
    EXPECT_EQ(r.exit_code, 0) << cmd;
    EXPECT_NE(r.output.find("Usage"), std::string::npos) << cmd << r.output;
  }
}

TEST_F(Cli, UnknownFlagIsRejected) {
  const Result r = RunCli("simulate paper/table1-inverse --solvr lm");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--solvr"), std::string::npos) << r.output;
}

TEST_F(Cli, MissingField) {
  const std::string path = WriteScenario(
      dir_, "missing.yaml", TableOneWith("T: 0.01\n", ""));
  ExpectBadInput(path, {"missing.yaml", "'T'"});
}

TEST_F(Cli, UnknownField) {
  const std::string path = WriteScenario(
      dir_, "unknown.yaml", TableOneWith("  K_h: 50", "  K_h: 50\n  Kx: 1"));
  ExpectBadInput(path, {"unknown.yaml", "controller.Kx"});
}

TEST_F(Cli, NonFiniteNumber) {
  const std::string path = WriteScenario(
      dir_, "nan.yaml", TableOneWith("v_max: 0.4", "v_max: .nan"));
  ExpectBadInput(path, {"nan.yaml", "v_max"});
}

TEST_F(Cli, NoEvaders) {
  std::string text = ReadFile(Scenario("paper/table1-inverse"));
  const auto a = text.find("evaders:"), b = text.find("herders:");
  text.replace(a, b - a, "evaders: []\n\n");
  ExpectBadInput(WriteScenario(dir_, "empty.yaml", text), {"empty.yaml", "evaders"});
}

TEST_F(Cli, HerderOnTopOfAnEvader) {
  ExpectBadInput(Scenario("paper/table1-inverse") + " --set 'herders.2=[-1.3, 1.8]'",
                 {"table1-inverse.yaml", "herders.2"});
}

TEST_F(Cli, UnknownSolver) {
  ExpectBadInput(Scenario("paper/table1-inverse") + " --solver newton",
                 {"table1-inverse.yaml", "solver.name", "newton"});
}

TEST_F(Cli, UnknownSolverOption) {
  ExpectBadInput(Scenario("paper/table1-inverse") + " --set solver.options.lm.lamda=0.1",
                 {"table1-inverse.yaml", "solver.options.lm.lamda"});
}

TEST_F(Cli, OutOfRangeSolverOption) {
  ExpectBadInput(Scenario("paper/table1-inverse") + " --set solver.options.lm.lambda=-1",
                 {"table1-inverse.yaml", "solver.options.lm.lambda"});
}

TEST_F(Cli, EveryBackendRunsTableOne) {
  // --solver picks the backend; the file's per-backend options follow it.
  for (const char* solver : {"lm", "lm-adaptive", "ceres-tiny", "ceres", "nlopt-slsqp",
                             "nlopt-lsq", "ipopt", "kinsol", "eigen-hybrid"}) {
    const Result r = RunCli(std::string("simulate paper/table1-inverse --set duration=0.5 "
                                        "--solver ") + solver + " --out " + dir_ + "/" + solver);
    const bool unavailable = r.output.find("not built") != std::string::npos;
    EXPECT_TRUE(r.exit_code == 0 || (unavailable && r.exit_code == 2)) << solver << r.output;
  }
}

TEST_F(Cli, UnknownIntegrator) {
  ExpectBadInput(Scenario("paper/table1-inverse") +
                     " --controller explicit --integrator leapfrog",
                 {"table1-inverse.yaml", "controller.integrator", "leapfrog"});
}

TEST_F(Cli, FewerHerdersThanEvaders) {
  std::string text = ReadFile(Scenario("paper/table1-inverse"));
  const auto at = text.find("  - [1.5, 3.0]\n");
  text.erase(at, std::string("  - [1.5, 3.0]\n").size());
  ExpectBadInput(WriteScenario(dir_, "few.yaml", text), {"few.yaml", "herders"});
}

TEST_F(Cli, UnknownSetPath) {
  ExpectBadInput(Scenario("paper/table1-inverse") + " --set solver.kmax=3",
                 {"table1-inverse.yaml", "solver.kmax"});
}

TEST_F(Cli, MissingScenarioFile) {
  ExpectBadInput("no/such/scenario", {"no/such/scenario"});
}

TEST_F(Cli, UnwritableOutputFolderKeepsExistingFiles) {
  // A file where the output folder should be: nothing can be created there.
  const std::string blocker = dir_ + "/blocker";
  std::ofstream(blocker) << "keep me";
  const Result r =
      RunCli("simulate paper/table1-inverse --out " + blocker + "/sub");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(blocker), std::string::npos) << r.output;
  EXPECT_EQ(ReadFile(blocker), "keep me");
}

TEST_F(Cli, FailedRunLeavesPreviousOutputsIntact) {
  const std::string out = dir_ + "/out";
  ASSERT_EQ(RunCli("simulate paper/table1-inverse --set duration=1 --out " + out)
                .exit_code,
            0);
  const std::string before = ReadFile(out + "/summary.json");
  const Result r = RunCli("simulate paper/table1-inverse --set T=-1 --out " + out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(ReadFile(out + "/summary.json"), before);
  for (const auto& entry : fs::directory_iterator(out)) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos)
        << entry.path();
  }
}

}  // namespace
}  // namespace herdbench
