// Root tracking of the implicit design: root jump, saturation and branch
// switches per sample, their run summary, and where they appear (summary
// metrics, trajectory rows; none for the explicit design).
#include <herdbench/sim/closed_loop/root_tracking.h>

#include <gtest/gtest.h>

#include <cmath>

#include <herdbench/sim/experiment/experiment.h>
#include <herdbench/sim/output/run_outputs.h>
#include <herdbench/sim/scenario/scenario_file.h>
#include "tests/support/test_paths.h"

namespace herdbench {
namespace {

TEST(RootTracker, JumpSaturationAndBranchSwitchFromTheCommands) {
  const double T = 0.01, v_max = 0.4;  // one sample's reach: 4 mm
  RootTracker tracker(T, v_max);
  // Two herders at (0, 0) and (1, 0); roots 3 mm and 4 cm away.
  Eigen::VectorXd u(4), v(4);
  u << 0, 0, 1, 0;
  v << 0.3, 0, 0, 4.0;  // (u_root - u) / T
  RootTrackingSample s = tracker.Observe(u, v);
  EXPECT_NEAR(s.root_jump_m, 0.04, 1e-15);
  EXPECT_TRUE(s.saturated);         // herder 2: 4 m/s > v_max
  EXPECT_FALSE(s.branch_switch);    // no previous root
  // Next sample: the herders moved one saturated step; the root of herder 2
  // stays, herder 1's moves by 3 cm (< 10 v_max T = 4 cm): no switch.
  u << 0.003, 0, 1, 0.004;
  v << (0.033 - 0.003) / T, 0, 0, (0.04 - 0.004) / T;
  s = tracker.Observe(u, v);
  EXPECT_NEAR(s.root_jump_m, 0.036, 1e-12);
  EXPECT_FALSE(s.branch_switch);
  // Then herder 1's root jumps 5 cm: a branch switch; commands within v_max.
  v << (0.083 - 0.003) / T, 0, 0, (0.04 - 0.004) / T;
  u << 0.003, 0, 1, 0.004;
  s = tracker.Observe(u, v);
  EXPECT_TRUE(s.branch_switch);
  v.setZero();
  s = tracker.Observe(u, v);
  EXPECT_EQ(s.root_jump_m, 0.0);
  EXPECT_FALSE(s.saturated);
  EXPECT_THROW(RootTracker(0, 1), std::invalid_argument);
}

TEST(RootTrackingSummary, NinetyFifthPercentileToATenthOfAPercent) {
  RootTrackingSummary summary;
  EXPECT_FALSE(summary.root_jump_p95_m().has_value());
  EXPECT_FALSE(summary.saturated_share().has_value());
  for (int i = 1; i <= 100; ++i) {  // 1 mm ... 100 mm, in a shuffled order
    RootTrackingSample s;
    s.root_jump_m = 1e-3 * ((i * 37) % 100 + 1);
    s.saturated = i % 4 == 0;
    s.branch_switch = i % 10 == 0;
    summary.Add(s);
  }
  // Nearest rank: the 95th smallest of 100 is 95 mm.
  const double p95 = *summary.root_jump_p95_m();
  EXPECT_GE(p95, 0.095);
  EXPECT_LE(p95, 0.095 * 1.001);
  EXPECT_DOUBLE_EQ(*summary.saturated_share(), 0.25);
  EXPECT_EQ(summary.branch_switches(), 10);
  // Zero and non-finite jumps: the first and the last bin.
  RootTrackingSummary edge;
  edge.Add({0.0, false, false});
  EXPECT_LE(*edge.root_jump_p95_m(), 1e-9);
  edge.Add({std::nan(""), false, false});
  EXPECT_TRUE(std::isinf(*edge.root_jump_p95_m()));
}

ExperimentResult RunDesign(const std::string& design) {
  return RunExperiment(
      LoadScenario(testing::SourcePath("scenarios/paper/table1-inverse.yaml"),
                   {{"controller.design", design}, {"duration", "2"}}));
}

TEST(RootTracking, ImplicitRunsCarryItAndExplicitRunsDoNot) {
  const ExperimentResult implicit = RunDesign("implicit");
  ASSERT_TRUE(implicit.metrics.root_jump_p95_m.has_value());
  EXPECT_GT(*implicit.metrics.root_jump_p95_m, 0.0);
  ASSERT_TRUE(implicit.metrics.saturated_share.has_value());
  EXPECT_GE(*implicit.metrics.saturated_share, 0.0);
  EXPECT_LE(*implicit.metrics.saturated_share, 1.0);
  ASSERT_TRUE(implicit.metrics.branch_switches.has_value());
  ASSERT_EQ(implicit.trajectory.tracking.size(),
            implicit.trajectory.reports.size());
  // Recomputed from the recorded commands: u_root = u + T v.
  const Trajectory& tr = implicit.trajectory;
  for (int k = 0; k < tr.steps; k += 50) {
    double jump = 0;
    for (int i = 0; i < tr.num_herders; ++i) {
      jump = std::max(jump, (tr.sample_time * tr.command.col(k)).segment<2>(2 * i).norm());
    }
    EXPECT_NEAR(tr.tracking[k].root_jump_m, jump, 1e-12) << k;
  }
  const std::string csv = FormatTrajectoryCsv(tr);
  EXPECT_NE(csv.find(",status,root_jump\n"), std::string::npos);
  EXPECT_NE(csv.find(",end,nan\n"), std::string::npos);  // the final row

  const ExperimentResult explicit_run = RunDesign("explicit");
  EXPECT_FALSE(explicit_run.metrics.root_jump_p95_m.has_value());
  EXPECT_FALSE(explicit_run.metrics.saturated_share.has_value());
  EXPECT_FALSE(explicit_run.metrics.branch_switches.has_value());
  EXPECT_TRUE(explicit_run.trajectory.tracking.empty());
}

}  // namespace
}  // namespace herdbench
