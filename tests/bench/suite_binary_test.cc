// End-to-end tests of `herdbench-bench`, the suite as a plain Google
// Benchmark binary: benchmark names (a contract with the report and the
// gate), the JSON it writes (context and counters), and its own flags.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "bench/results/benchmark_results.h"
#include "tests/support/run_command.h"
#include "tests/support/test_paths.h"
#include <herdbench/solvers/qp/dense_qp.h>
#include <herdbench/solvers/solver_registry.h>

namespace herdbench::bench {
namespace {

using ::herdbench::testing::CommandResult;

CommandResult RunBench(const std::vector<std::string>& args) {
  return testing::RunCommand(testing::BenchBinaryPath(), args);
}

/// Runs the quick suite restricted to `filter` with JSON on stdout.
results::BenchmarkResults RunJson(const std::string& filter) {
  const CommandResult r = RunBench(
      {"--quick", "--benchmark_filter=" + filter, "--benchmark_min_time=0.01",
       "--min-time=0.01", "--benchmark_format=json"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return results::ParseBenchmarkResults(r.out, "herdbench-bench stdout");
}

bool Contains(const std::string& text, const std::string& needle) {
  return text.find(needle) != std::string::npos;
}

TEST(SuiteBinary, JacobianRunWritesContextAndCounters) {
  const std::string name = "jacobian/inverse/analytic/m:5,n:5";
  const results::BenchmarkResults r = RunJson("^" + name);
  const auto reps = r.Repetitions(name);
  ASSERT_EQ(reps.size(), 1u);  // --quick: one repetition
  EXPECT_FALSE(reps[0]->error_occurred) << reps[0]->error_message;
  EXPECT_EQ(reps[0]->Counter("max_error", -1), 0.0);
  EXPECT_GT(reps[0]->iterations, 0);
  EXPECT_EQ(r.BaseNames(), std::vector<std::string>{name});
  for (const char* key :
       {"herdbench_commit", "compiler", "build_type", "machine", "suite_mode",
        "iteration_cap", "library:lm", "solvers"}) {
    EXPECT_FALSE(r.Context(key).empty()) << key;
  }
  EXPECT_EQ(r.Context("suite_mode"), "quick");
  EXPECT_EQ(r.Context("iteration_cap"), "1000");
  EXPECT_EQ(r.Context("library:lm"),
            MakeRootSolverOrThrow("lm")->library_version());
  std::string all;
  for (const std::string& s : RegisteredSolverNames()) {
    all += (all.empty() ? "" : ",") + s;
  }
  EXPECT_EQ(r.Context("solvers"), all);
}

TEST(SuiteBinary, ExplicitEulerClosedLoopReachesTheTargets) {
  const std::string name = "closed_loop/table1-inverse/explicit/euler/T:10";
  const results::BenchmarkResults r = RunJson("^" + name);
  const auto reps = r.Repetitions(name);
  ASSERT_EQ(reps.size(), 1u);
  const results::BenchmarkEntry& e = *reps[0];
  EXPECT_FALSE(e.error_occurred) << e.error_message;
  EXPECT_EQ(e.Counter("success", -1), 1.0);
  EXPECT_EQ(e.Counter("k_mean", -1), 1.0);
  EXPECT_EQ(e.Counter("samples", -1), 2000.0);
  EXPECT_DOUBLE_EQ(e.Counter("T", -1), 0.01);
  const double final_error = e.Counter("final_error_max", -1);
  EXPECT_GE(final_error, 0.0);
  EXPECT_LT(final_error, 0.05);
  EXPECT_EQ(e.Counter("failures", -1), 0.0);
}

TEST(SuiteBinary, QuickListNamesEveryFamilyAndBackend) {
  const CommandResult r = RunBench({"--benchmark_list_tests", "--quick"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* family :
       {"closed_loop/", "replay/", "jacobian/", "scaling/"}) {
    EXPECT_TRUE(Contains(r.out, "\n" + std::string(family)) ||
                r.out.rfind(family, 0) == 0)
        << family;
  }
  for (const std::string& solver : RegisteredSolverNames()) {
    for (const char* T : {"10", "100", "500"}) {
      for (const char* stem : {"table1-inverse", "table1-exponential"}) {
        for (const char* profile : {"warm-start", "library-defaults"}) {
          const std::string name = std::string("closed_loop/") + stem +
                                   "/implicit/" + solver + "/" + profile +
                                   "/T:" + T + "/";
          EXPECT_TRUE(Contains(r.out, name)) << name;
        }
      }
    }
    for (const char* profile : {"warm-start", "library-defaults"}) {
      EXPECT_TRUE(Contains(
          r.out, "replay/table1-inverse/" + solver + "/" + profile + "/"))
          << solver << " " << profile;
    }
    EXPECT_TRUE(Contains(r.out, "scaling/" + solver + "/m:5,n:5/")) << solver;
  }
  // The barrier-certificate QPs, for every QP backend at N = 4, 8.
  for (const std::string& qp : RegisteredQpSolverNames()) {
    for (const char* n : {"4", "8"}) {
      const std::string name = "qp/barrier/" + qp + "/N:" + n + "/";
      EXPECT_TRUE(Contains(r.out, name)) << name;
    }
  }
  EXPECT_TRUE(Contains(r.out, "qp/barrier/active-set/N:16/"));
  // --quick drops the large sizes except m = n = 100 (its goal is checked
  // in quick runs too), and has the floor of every scaling size.
  EXPECT_FALSE(Contains(r.out, "m:50,n:50")) << r.out;
  EXPECT_FALSE(Contains(r.out, "m:50,n:100")) << r.out;
  EXPECT_TRUE(Contains(r.out, "scaling/lm/m:100,n:100/")) << r.out;
  for (const char* floor :
       {"floor/evaluation/m:5,n:5/", "floor/kernel/m:5,n:5/",
        "floor/llt/m:100,n:100/", "floor/lu/m:5,n:10/"}) {
    EXPECT_TRUE(Contains(r.out, floor)) << floor;
  }
}

// The JSON names say what is measured, never how long or how often
// (compare.py matches two runs by name), and a benchmark that did not run
// is no entry of "benchmarks" but an element of "skipped" at its place.
TEST(SuiteBinary, JsonNamesCarryNoRunSettingsAndSkippedBenchmarksStandApart) {
  const std::string dir = testing::MakeTempDir("suite_names");
  const std::string out = dir + "/run.json";
  // kinsol takes square systems only: m:5,n:10 is skipped, after the two
  // square sizes in run order.
  const CommandResult r =
      RunBench({"--quick",
                "--benchmark_filter=^scaling/kinsol/m:(5,n:5|5,n:10|10,n:10)/",
                "--min-time=0.01", "--benchmark_out=" + out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string text = testing::ReadTextFile(out);
  const std::string entries = text.substr(text.find("\"benchmarks\": ["));
  for (const char* setting :
       {"min_time:", "repeats:", "iterations:", "manual_time", "real_time\""}) {
    EXPECT_FALSE(Contains(entries, "/" + std::string(setting))) << setting;
  }
  EXPECT_FALSE(Contains(text, "\"error_occurred\"")) << text;
  EXPECT_TRUE(Contains(text,
                       "\"skipped\": [\n    {\"name\": "
                       "\"scaling/kinsol/m:5,n:10\", \"error_message\": "
                       "\"solver 'kinsol' solves square systems only"))
      << text;
  EXPECT_TRUE(Contains(text, "\"position\": 2}")) << text;
  // The console shows the same names.
  EXPECT_FALSE(Contains(r.out, "/min_time:")) << r.out;

  const results::BenchmarkResults read =
      results::ParseBenchmarkResults(text, out);
  EXPECT_EQ(read.BaseNames(),
            (std::vector<std::string>{"scaling/kinsol/m:5,n:5",
                                      "scaling/kinsol/m:10,n:10",
                                      "scaling/kinsol/m:5,n:10"}));
  const auto skipped = read.Repetitions("scaling/kinsol/m:5,n:10");
  ASSERT_EQ(skipped.size(), 1u);
  EXPECT_TRUE(skipped[0]->error_occurred);
  EXPECT_TRUE(skipped[0]->skipped);
  // The settings are in the context instead.
  EXPECT_EQ(read.Context("suite_min_time_s"), "0.010000");
  EXPECT_TRUE(Contains(read.Context("run_settings"),
                       "scaling: min_time:0.010/repeats:1/manual_time ("))
      << read.Context("run_settings");
  EXPECT_TRUE(Contains(read.Context("run_settings"),
                       "closed_loop: iterations:1/repeats:1 ("))
      << read.Context("run_settings");
}

// Google Benchmark's compare.py matches two runs by name: with the run
// settings out of the names it matches every benchmark they share, even
// when the runs had different settings, and sees no skipped benchmark.
TEST(SuiteBinary, CompareScriptMatchesEveryBenchmarkAcrossSettings) {
  const std::string script = "/usr/share/benchmark/compare.py";
  if (!std::filesystem::exists(script)) {
    GTEST_SKIP() << script << " missing (Debian's libbenchmark-tools)";
  }
  const std::string dir = testing::MakeTempDir("suite_compare");
  const std::string filter =
      "--benchmark_filter=^(jacobian/inverse/analytic|scaling/kinsol/"
      "m:(5,n:5|5,n:10))/";
  const CommandResult a = RunBench({"--quick", filter, "--min-time=0.01",
                                    "--benchmark_out=" + dir + "/a.json"});
  const CommandResult b =
      RunBench({"--quick", filter, "--min-time=0.02", "--repetitions=2",
                "--benchmark_out=" + dir + "/b.json"});
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const CommandResult cmp = testing::RunCommand(
      "/usr/bin/python3",
      {script, "--no-color", "benchmarks", dir + "/a.json", dir + "/b.json"});
  ASSERT_EQ(cmp.exit_code, 0) << cmp.err;
  // One row per benchmark that ran in both (3 Jacobian sizes and one
  // kinsol size; m:5,n:10 is skipped in both), plus the geometric mean.
  for (const char* name :
       {"jacobian/inverse/analytic/m:5,n:5 ",
        "jacobian/inverse/analytic/m:10,n:10 ",
        "jacobian/inverse/analytic/m:10,n:20 ", "scaling/kinsol/m:5,n:5 "}) {
    EXPECT_TRUE(Contains(cmp.out, "\n" + std::string(name))) << name << cmp.out;
  }
  EXPECT_FALSE(Contains(cmp.out, "m:5,n:10")) << cmp.out;
  EXPECT_FALSE(Contains(cmp.out, "min_time")) << cmp.out;
}

TEST(SuiteBinary, SolversFlagRestrictsTheBackends) {
  const CommandResult r =
      RunBench({"--benchmark_list_tests", "--quick", "--solvers=lm,kinsol"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(
      r.out, "closed_loop/table1-inverse/implicit/lm/warm-start/T:10/"));
  EXPECT_TRUE(Contains(
      r.out, "closed_loop/table1-inverse/implicit/kinsol/warm-start/T:10/"));
  EXPECT_FALSE(
      Contains(r.out, "closed_loop/table1-inverse/implicit/lm-adaptive/"));
  EXPECT_FALSE(Contains(r.out, "scaling/ipopt/"));
}

TEST(SuiteBinary, UnknownSolverIsRejected) {
  const CommandResult r = RunBench({"--solvers=nonexistent"});
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_TRUE(Contains(r.err, "nonexistent")) << r.err;
  EXPECT_TRUE(Contains(r.err, "--solvers")) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;  // nothing was run
}

TEST(SuiteBinary, ZeroRepetitionsAreRejected) {
  const CommandResult r = RunBench({"--repetitions=0"});
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_TRUE(Contains(r.err, "--repetitions")) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(SuiteBinary, MalformedNumbersAreRejected) {
  for (const char* arg : {"--closed-loop-repetitions=x", "--repetitions=2.5",
                          "--min-time=0", "--min-time=-1"}) {
    const CommandResult r = RunBench({arg});
    EXPECT_EQ(r.exit_code, 2) << arg << r.out << r.err;
  }
}

TEST(SuiteBinary, UnknownFlagIsRejected) {
  const CommandResult r = RunBench({"--benchmark_filtr=x"});
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_TRUE(Contains(r.err, "--benchmark_filtr")) << r.err;
}

}  // namespace
}  // namespace herdbench::bench
