// The tracking/ family of the suite: the grid registers exactly the step
// limits each backend can take, full runs only, and the recommended
// configuration of SuiteConfig is the one scenarios/tracking/ holds.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "bench/benchmark_names.h"
#include "bench/suite/benchmark_suite.h"
#include <herdbench/sim/scenario/scenario_file.h>
#include <herdbench/solvers/solver_registry.h>
#include "tests/support/run_command.h"
#include "tests/support/test_paths.h"

namespace herdbench::bench {
namespace {

using ::herdbench::testing::CommandResult;

bool Listed(const std::string& out, const std::string& name) {
  return out.find(name + "/") != std::string::npos;
}

TEST(TrackingSuite, TheGridHasEveryStepLimitABackendCanTake) {
  const CommandResult full =
      testing::RunCommand(testing::BenchBinaryPath(), {"--benchmark_list_tests"});
  ASSERT_EQ(full.exit_code, 0) << full.err;
  const SuiteConfig config = DefaultSuiteConfig(false);
  EXPECT_EQ(config.tracking_runs, 100);
  for (const char* stem : {"table1-inverse", "table1-exponential"}) {
    for (const std::string& solver : config.tracking_solvers) {
      const auto made = MakeRootSolver(solver);
      if (!made->available()) continue;
      for (const std::string& predictor : config.tracking_predictors) {
        SCOPED_TRACE(solver + " " + predictor);
        EXPECT_TRUE(Listed(full.out, bench_names::TrackingImplicit(
                                         stem, solver, predictor, "none")));
        EXPECT_EQ(Listed(full.out, bench_names::TrackingImplicit(
                                       stem, solver, predictor, "reachable-box")),
                  made->capabilities().Has(Capability::kBounds));
        EXPECT_EQ(Listed(full.out, bench_names::TrackingImplicit(
                                       stem, solver, predictor, "penalty")),
                  made->capabilities().Has(Capability::kTallSystems));
        EXPECT_TRUE(Listed(full.out, bench_names::TrackingClosedLoop(
                                         stem, solver, predictor, "none")));
        EXPECT_EQ(Listed(full.out,
                         bench_names::TrackingReplay(stem, solver, "reachable-box")),
                  made->capabilities().Has(Capability::kBounds));
        EXPECT_EQ(Listed(full.out, bench_names::TrackingReplay(stem, solver, "penalty")),
                  made->capabilities().Has(Capability::kTallSystems));
      }
    }
    EXPECT_TRUE(Listed(full.out, bench_names::TrackingExplicit(stem, "euler")));
    EXPECT_TRUE(Listed(full.out, bench_names::TrackingRecommended(stem)));
    EXPECT_TRUE(Listed(full.out, bench_names::TrackingImplicit(
                                     stem, config.tracking_reference_solver,
                                     "nearest", "none")));
  }
  const CommandResult quick = testing::RunCommand(
      testing::BenchBinaryPath(), {"--benchmark_list_tests", "--quick"});
  ASSERT_EQ(quick.exit_code, 0) << quick.err;
  EXPECT_EQ(quick.out.find("tracking/"), std::string::npos);
}

TEST(TrackingSuite, RecommendedScenariosHoldTheRecommendedConfiguration) {
  const SuiteConfig config = DefaultSuiteConfig(false);
  for (const char* stem : {"table1-inverse", "table1-exponential"}) {
    SCOPED_TRACE(stem);
    const Scenario paper =
        LoadScenario(testing::SourcePath(std::string("scenarios/paper/") + stem + ".yaml"));
    std::vector<ScenarioOverride> overrides;
    for (const auto& [path, value] : config.tracking_recommended) {
      overrides.push_back({path, value});
    }
    const Scenario expected = LoadScenario(
        testing::SourcePath(std::string("scenarios/paper/") + stem + ".yaml"), overrides);
    const Scenario tracked = LoadScenario(
        testing::SourcePath(std::string("scenarios/tracking/") + stem + ".yaml"));
    EXPECT_EQ(tracked.solver.name, expected.solver.name);
    EXPECT_EQ(tracked.controller.predictor, expected.controller.predictor);
    EXPECT_EQ(tracked.controller.step_limit, expected.controller.step_limit);
    EXPECT_EQ(tracked.controller.penalty_weight, expected.controller.penalty_weight);
    // Otherwise the paper's experiment.
    EXPECT_EQ(tracked.T, paper.T);
    EXPECT_EQ(tracked.num_evaders(), paper.num_evaders());
    EXPECT_EQ(tracked.solver.k_max, paper.solver.k_max);
    EXPECT_EQ(tracked.solver.residual_tolerance, paper.solver.residual_tolerance);
    EXPECT_EQ(tracked.reference.targets, paper.reference.targets);
  }
}

}  // namespace
}  // namespace herdbench::bench
