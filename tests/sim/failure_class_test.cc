// Settled-and-stayed and the failure classes of a run, on hand-made
// trajectories of one evader whose distance to its target is given per
// column.

#include <herdbench/sim/closed_loop/failure_class.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include <herdbench/sim/closed_loop/run_metrics.h>
#include <herdbench/sim/closed_loop/trajectory.h>

namespace herdbench {
namespace {

/// One evader at distance distances[k] (along x) from a target at the
/// origin at column k; T = 1 s; every solve converged unless `unconverged`.
Trajectory Line(const std::vector<double>& distances, int unconverged = 0) {
  Trajectory tr;
  tr.num_evaders = 1;
  tr.num_herders = 1;
  tr.sample_time = 1.0;
  tr.steps = static_cast<int>(distances.size()) - 1;
  tr.evaders = Eigen::MatrixXd::Zero(2, tr.steps + 1);
  tr.herders = Eigen::MatrixXd::Constant(2, tr.steps + 1, 5.0);
  tr.reference = Eigen::MatrixXd::Zero(2, tr.steps + 1);
  tr.command = Eigen::MatrixXd::Zero(2, tr.steps);
  for (int k = 0; k <= tr.steps; ++k) {
    tr.t.push_back(k);
    tr.evaders(0, k) = distances[static_cast<std::size_t>(k)];
  }
  tr.reports.resize(static_cast<std::size_t>(tr.steps));
  for (int k = 0; k < tr.steps; ++k) {
    tr.reports[static_cast<std::size_t>(k)].status =
        k < unconverged ? SolveStatus::kStalled : SolveStatus::kConverged;
  }
  return tr;
}

constexpr double kRadius = 0.05;

TEST(SettledAndStayed, NeedsTheLastQuarterInsideTheRadius) {
  // 8 samples (t = 0..8): inside from t = 6 on: 2 of 8 s = the last quarter.
  const RunMetrics m =
      ComputeRunMetrics(Line({1, 1, 1, 1, 1, 1, 0.01, 0.01, 0.01}), kRadius);
  EXPECT_TRUE(m.success);
  ASSERT_TRUE(m.in_radius_since_s.has_value());
  EXPECT_DOUBLE_EQ(*m.in_radius_since_s, 6.0);
  EXPECT_TRUE(m.settled_and_stayed);
}

TEST(SettledAndStayed, ASuccessThatPassesThroughAtTheEndIsNot) {
  const RunMetrics m = ComputeRunMetrics(
      Line({1, 0.01, 0.01, 0.01, 0.01, 0.2, 1, 0.2, 0.04}), kRadius);
  EXPECT_TRUE(m.success);
  EXPECT_DOUBLE_EQ(*m.in_radius_since_s, 8.0);
  EXPECT_FALSE(m.settled_and_stayed);
  EXPECT_EQ(ClassifyRun(m, kRadius), FailureClass::kSuccess);
}

TEST(SettledAndStayed, AFailureNeverIs) {
  const RunMetrics m =
      ComputeRunMetrics(Line({0.01, 0.01, 0.01, 0.01, 0.06}), kRadius);
  EXPECT_FALSE(m.success);
  EXPECT_FALSE(m.in_radius_since_s.has_value());
  EXPECT_FALSE(m.settled_and_stayed);
}

TEST(FailureClass, NearMissWithinTwoRadii) {
  const RunMetrics m = ComputeRunMetrics(Line({1, 0.5, 0.09}), kRadius);
  EXPECT_EQ(ClassifyRun(m, kRadius), FailureClass::kNearMiss);
}

TEST(FailureClass, StalledShortOfTheTargetOrMostlyUnconverged) {
  EXPECT_EQ(
      ClassifyRun(ComputeRunMetrics(Line({1, 0.5, 0.3}), kRadius), kRadius),
      FailureClass::kStalled);
  // Near in distance, but 3 of 4 samples did not converge.
  EXPECT_EQ(
      ClassifyRun(ComputeRunMetrics(Line({1, 0.5, 0.3, 0.2, 0.08}, 3), kRadius),
                  kRadius),
      FailureClass::kStalled);
  // Half the samples unconverged is not most of them.
  EXPECT_EQ(
      ClassifyRun(ComputeRunMetrics(Line({1, 0.5, 0.3, 0.2, 0.08}, 2), kRadius),
                  kRadius),
      FailureClass::kNearMiss);
}

TEST(FailureClass, LostHerdBeyondOneMetreOrNonFinite) {
  EXPECT_EQ(
      ClassifyRun(ComputeRunMetrics(Line({0.5, 1.0001}), kRadius), kRadius),
      FailureClass::kLostHerd);
  EXPECT_EQ(ClassifyRun(ComputeRunMetrics(Line({0.5, 1.0}), kRadius), kRadius),
            FailureClass::kStalled);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(ClassifyRun(ComputeRunMetrics(Line({0.5, nan}), kRadius), kRadius),
            FailureClass::kLostHerd);
}

TEST(FailureClass, NamesRoundTrip) {
  for (FailureClass c : kFailureClasses) {
    EXPECT_EQ(ParseFailureClass(ToString(c)), c);
  }
  EXPECT_FALSE(ParseFailureClass("lost").has_value());
  EXPECT_EQ(ToString(FailureClass::kNearMiss), "near_miss");
}

}  // namespace
}  // namespace herdbench
