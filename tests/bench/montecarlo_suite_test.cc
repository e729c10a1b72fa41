// The montecarlo/ family of the suite (bench/suite/montecarlo_benchmarks.cc):
// its names for every backend, profile and integrator, the fixed run-count
// table, and the counters of a real quick run.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "bench/benchmark_names.h"
#include "bench/results/benchmark_results.h"
#include "bench/suite/benchmark_suite.h"
#include <herdbench/sim/montecarlo/monte_carlo_aggregate.h>
#include <herdbench/solvers/solver_registry.h>
#include "tests/support/run_command.h"
#include "tests/support/test_paths.h"

namespace herdbench::bench {
namespace {

using ::herdbench::testing::CommandResult;

CommandResult RunBench(const std::vector<std::string>& args) {
  return testing::RunCommand(testing::BenchBinaryPath(), args);
}

TEST(MonteCarloSuite, EveryBackendProfileAndIntegratorHasABenchmark) {
  const CommandResult r = RunBench({"--benchmark_list_tests", "--quick"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  int count = 0;
  for (const char* stem : {"table1-inverse", "table1-exponential"}) {
    for (const std::string& solver : RegisteredSolverNames()) {
      for (const char* profile : bench_names::kProfiles) {
        const std::string name =
            bench_names::MonteCarloImplicit(stem, solver, profile) + "/";
        EXPECT_NE(r.out.find(name), std::string::npos) << name;
        ++count;
      }
    }
    for (const char* integrator : bench_names::kIntegrators) {
      const std::string name =
          bench_names::MonteCarloExplicit(stem, integrator) + "/";
      EXPECT_NE(r.out.find(name), std::string::npos) << name;
      ++count;
    }
  }
  const SuiteConfig quick = DefaultSuiteConfig(true);
  count += 2 * static_cast<int>(quick.montecarlo_sweep_radii.size() *
                                (1 + quick.montecarlo_sweep_solvers.size()));
  std::size_t listed = 0;
  for (std::size_t at = r.out.find("montecarlo/"); at != std::string::npos;
       at = r.out.find("montecarlo/", at + 1)) {
    ++listed;
  }
  EXPECT_EQ(listed, static_cast<std::size_t>(count));
}

TEST(MonteCarloSuite, EveryRowHasTheSameRunsOrIsNotRun) {
  const SuiteConfig full = DefaultSuiteConfig(false);
  const SuiteConfig quick = DefaultSuiteConfig(true);
  EXPECT_EQ(full.montecarlo_runs, 50);
  EXPECT_EQ(quick.montecarlo_runs, 10);
  EXPECT_EQ(full.MonteCarloNotRunReason("eigen-hybrid", "warm-start"), "");
  EXPECT_NE(full.MonteCarloNotRunReason("ipopt", "warm-start"), "");
  EXPECT_NE(full.MonteCarloNotRunReason("ipopt", "library-defaults"), "");
  EXPECT_NE(full.MonteCarloNotRunReason("nlopt-slsqp", "library-defaults"), "");
  EXPECT_NE(full.MonteCarloNotRunReason("nlopt-slsqp", "warm-start"), "");
  // The sweep: euler and the sweep's solvers at every other radius.
  const CommandResult r = RunBench({"--benchmark_list_tests", "--quick"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* stem : {"table1-inverse", "table1-exponential"}) {
    for (const char* radius : {"0.05", "0.1", "0.2"}) {
      const std::string euler = bench_names::AtPerturbation(
          bench_names::MonteCarloExplicit(stem, "euler"), radius);
      EXPECT_NE(r.out.find(euler + "/"), std::string::npos) << euler;
      for (const std::string& solver : full.montecarlo_sweep_solvers) {
        const std::string name = bench_names::AtPerturbation(
            bench_names::MonteCarloImplicit(stem, solver, "warm-start"),
            radius);
        EXPECT_NE(r.out.find(name + "/"), std::string::npos) << name;
      }
    }
  }
}

TEST(MonteCarloSuite, QuickRunReportsTheRateItsIntervalAndMedians) {
  const std::string name =
      bench_names::MonteCarloExplicit("table1-inverse", "euler");
  const CommandResult r =
      RunBench({"--quick", "--benchmark_filter=^" + name + "/",
                "--benchmark_format=json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const results::BenchmarkResults results =
      results::ParseBenchmarkResults(r.out, "herdbench-bench stdout");
  const auto reps = results.Repetitions(name);
  ASSERT_EQ(reps.size(), 1u);
  ASSERT_FALSE(reps[0]->error_occurred) << reps[0]->error_message;
  const auto get = [&](const char* key) { return reps[0]->Counter(key, -99); };
  EXPECT_EQ(get("runs"), 10);
  const int successes = static_cast<int>(get("successes"));
  EXPECT_DOUBLE_EQ(get("success_rate"), successes / 10.0);
  EXPECT_DOUBLE_EQ(get("success_ci_low"), Wilson95(successes, 10).low);
  EXPECT_DOUBLE_EQ(get("success_ci_high"), Wilson95(successes, 10).high);
  EXPECT_GT(get("median_final_error_max"), 0);
  EXPECT_GE(get("median_k_mean"), 1);
  EXPECT_GT(get("median_tau_mean"), 0);
  EXPECT_GT(get("cpu_time_per_run"), 0);
  EXPECT_DOUBLE_EQ(get("perturb"), 0.3);
  EXPECT_EQ(results.Context("montecarlo_runs"), "10");
  EXPECT_EQ(results.Context("montecarlo_seed"), "1");
}

TEST(MonteCarloSuite, ARowNotRunSaysWhy) {
  const std::string name = bench_names::MonteCarloImplicit(
      "table1-inverse", "ipopt", "library-defaults");
  const CommandResult r =
      RunBench({"--quick", "--benchmark_filter=^" + name + "/",
                "--benchmark_format=json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const results::BenchmarkResults results =
      results::ParseBenchmarkResults(r.out, "herdbench-bench stdout");
  const auto reps = results.Repetitions(name);
  ASSERT_EQ(reps.size(), 1u);
  EXPECT_TRUE(reps[0]->error_occurred);
  EXPECT_NE(reps[0]->error_message.find("montecarlo_not_run"),
            std::string::npos)
      << reps[0]->error_message;
}

}  // namespace
}  // namespace herdbench::bench
