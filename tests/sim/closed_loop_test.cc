// Closed-loop tests on the paper's scenarios and ours: the Table I
// criteria for both designs, the other integrators, the time-varying
// references of Fig. 4, the heterogeneous and wide herds, model mismatch.
#include <gtest/gtest.h>

#include <herdbench/sim/experiment/experiment.h>
#include <herdbench/sim/scenario/scenario_file.h>
#include "tests/support/test_paths.h"

namespace herdbench {
namespace {

ExperimentResult RunScenario(const std::string& name,
                     const std::vector<ScenarioOverride>& overrides = {}) {
  return RunExperiment(LoadScenario(
      testing::SourcePath("scenarios/" + name + ".yaml"), overrides));
}

struct TableOneCase {
  std::string model, design, integrator;
};

class TableOne : public ::testing::TestWithParam<TableOneCase> {};

TEST_P(TableOne, EveryEvaderWithin5cmAt20sAndErrorBelow12cmAt15s) {
  const TableOneCase& c = GetParam();
  const ExperimentResult r =
      RunScenario("paper/table1-" + c.model, {{"controller.design", c.design},
                                      {"controller.integrator", c.integrator}});
  EXPECT_EQ(r.trajectory.steps, 2000);
  EXPECT_LT(r.metrics.final_error_max, 0.05);
  ASSERT_EQ(r.metrics.error_at.count(15), 1u);
  EXPECT_LT(r.metrics.error_at.at(15), 0.12);
  EXPECT_TRUE(r.metrics.success);
  EXPECT_TRUE(r.metrics.settling_time_s.has_value());
}

INSTANTIATE_TEST_SUITE_P(
    Paper, TableOne,
    ::testing::Values(TableOneCase{"inverse", "implicit", "euler"},
                      TableOneCase{"exponential", "implicit", "euler"},
                      TableOneCase{"inverse", "explicit", "euler"},
                      TableOneCase{"exponential", "explicit", "euler"},
                      TableOneCase{"inverse", "explicit", "rk4"},
                      TableOneCase{"exponential", "explicit", "rk4"},
                      TableOneCase{"inverse", "explicit", "adaptive"},
                      TableOneCase{"exponential", "explicit", "adaptive"}),
    [](const auto& info) {
      return info.param.model + "_" + info.param.design + "_" +
             info.param.integrator;
    });

TEST(ClosedLoop, ImplicitLmFollowsThePaperProtocolCounts) {
  const ExperimentResult r = RunScenario("paper/table1-inverse");
  // k_max = 20 bounds every sample; the first samples are far from the root.
  EXPECT_EQ(r.metrics.k_max_seen, 20);
  EXPECT_EQ(r.trajectory.reports.front().iterations, 20);
  for (const SolveReport& rep : r.trajectory.reports) {
    ASSERT_GE(rep.iterations, 1);
    ASSERT_LE(rep.iterations, 20);
  }
}

TEST(ClosedLoop, TimeVaryingReferencesAreTrackedByBothDesigns) {
  for (const char* design : {"implicit", "explicit"}) {
    SCOPED_TRACE(design);
    const ExperimentResult r =
        RunScenario("paper/fig4-time-varying", {{"controller.design", design}});
    const Trajectory& tr = r.trajectory;
    EXPECT_EQ(tr.steps, 50000);
    // After the first 12 s (the paper's approach phase, Fig. 4b) every
    // evader stays within 5 cm of its moving reference.
    double worst = 0.0;
    for (int k = 1200; k <= tr.steps; ++k) worst = std::max(worst, tr.ErrorMax(k));
    EXPECT_LT(worst, 0.05);
    // The references really moved: 25 m along x in 500 s.
    EXPECT_NEAR(tr.reference(0, tr.steps) - tr.reference(0, 0), 25.0, 1e-9);
  }
}

TEST(ClosedLoop, HeterogeneousAndWideHerdsReachTheirTargets) {
  for (const char* name : {"heterogeneous/static-5v5", "heterogeneous/wide-6v4"}) {
    for (const char* design : {"implicit", "explicit"}) {
      SCOPED_TRACE(std::string(name) + " " + design);
      const ExperimentResult r = RunScenario(name, {{"controller.design", design}});
      EXPECT_TRUE(r.metrics.success) << r.metrics.final_error_max;
    }
  }
}

TEST(ClosedLoop, ModelMismatchChangesTheOutcome) {
  // The controller believes gamma = 1 while the plant has gamma = 1.3: the
  // trajectory differs from the matched one, the mismatch costs accuracy,
  // and the loop still herds (the error shrinks by more than 5x).
  const ExperimentResult matched = RunScenario("paper/table1-inverse");
  const ExperimentResult mismatched =
      RunScenario("paper/table1-inverse", {{"defaults.gamma", "1.3"},
                                   {"evaders.0.estimate", "{gamma: 1.0}"},
                                   {"evaders.1.estimate", "{gamma: 1.0}"},
                                   {"evaders.2.estimate", "{gamma: 1.0}"},
                                   {"evaders.3.estimate", "{gamma: 1.0}"},
                                   {"evaders.4.estimate", "{gamma: 1.0}"}});
  EXPECT_GT((matched.trajectory.evaders - mismatched.trajectory.evaders)
                .cwiseAbs()
                .maxCoeff(),
            1e-3);
  EXPECT_GT(mismatched.metrics.final_error_norm,
            matched.metrics.final_error_norm);
  EXPECT_LT(mismatched.metrics.final_error_norm,
            0.2 * mismatched.trajectory.ErrorNorm(0));
}

TEST(ClosedLoop, SameInputsGiveBitwiseSameTrajectories) {
  const ExperimentResult a = RunScenario("paper/table1-exponential");
  const ExperimentResult b = RunScenario("paper/table1-exponential");
  EXPECT_EQ(a.trajectory.evaders, b.trajectory.evaders);
  EXPECT_EQ(a.trajectory.herders, b.trajectory.herders);
}

TEST(ClosedLoop, JacobianMethodsGiveTheSameClosedLoop) {
  const ExperimentResult analytic = RunScenario("paper/table1-inverse");
  for (const char* method : {"numeric", "autodiff"}) {
    if (!IsJacobianMethodAvailable(*ParseJacobianMethod(method))) continue;
    SCOPED_TRACE(method);
    const ExperimentResult other =
        RunScenario("paper/table1-inverse", {{"controller.jacobian", method}});
    EXPECT_LT((analytic.trajectory.evaders - other.trajectory.evaders)
                  .cwiseAbs()
                  .maxCoeff(),
              1e-6);
  }
}

}  // namespace
}  // namespace herdbench
