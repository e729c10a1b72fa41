// The returned point's quality (||h||, ||J^T h||, distance from the start):
// measured by the harness, summarised alike by the test set and the replay,
// carried in the test set's label.
#include <gtest/gtest.h>

#include <cmath>

#include "bench/testset/quality_stats.h"
#include "bench/testset/test_set.h"
#include "bench/testset/test_set_results.h"
#include "bench/testset/test_set_runner.h"
#include <herdbench/solvers/solution_quality.h>

namespace herdbench::testset {
namespace {

/// h(u) = (u_0^2 + 1, u_1 - 2): no root; the least-squares points have
/// u_0 = 0, u_1 = 2 with ||h|| = 1 and J^T h = 0 there.
class NoRoot final : public ResidualFunction {
 public:
  int num_unknowns() const override { return 2; }
  int num_equations() const override { return 2; }
  bool Evaluate(const double* u, double* h, double* J) override {
    if (u[0] > 100) return false;
    if (h) {
      h[0] = u[0] * u[0] + 1;
      h[1] = u[1] - 2;
    }
    if (J) {  // column-major 2 x 2
      J[0] = 2 * u[0];
      J[1] = 0;
      J[2] = 0;
      J[3] = 1;
    }
    return true;
  }
};

TEST(SolutionQuality, ResidualAndStationarityAtALeastSquaresPointAndAway) {
  NoRoot f;
  const SolutionQuality at = MeasureSolutionQuality(f, Eigen::Vector2d(0, 2));
  EXPECT_DOUBLE_EQ(at.residual_norm, 1.0);
  EXPECT_DOUBLE_EQ(at.stationarity, 0.0);
  const SolutionQuality away = MeasureSolutionQuality(f, Eigen::Vector2d(1, 5));
  EXPECT_DOUBLE_EQ(away.residual_norm, std::hypot(2.0, 3.0));
  // J^T h = (2 u_0 h_0, h_1) = (4, 3).
  EXPECT_DOUBLE_EQ(away.stationarity, 5.0);
}

TEST(SolutionQuality, NotMeasurableIsNaN) {
  NoRoot f;
  EXPECT_TRUE(std::isnan(
      MeasureSolutionQuality(f, Eigen::Vector2d(200, 0)).residual_norm));
  EXPECT_TRUE(std::isnan(
      MeasureSolutionQuality(f, Eigen::Vector2d(NAN, 0)).stationarity));
  EXPECT_TRUE(std::isnan(
      MeasureSolutionQuality(f, Eigen::Vector3d(0, 0, 0)).residual_norm));
}

TEST(QualityStats, SgmAndMediansOverTheirOwnGroups) {
  QualityStats q;
  EXPECT_EQ(q.sgm_residual(), 0.0);
  EXPECT_TRUE(std::isnan(q.median_residual_unsolved()));
  q.Add(true, 1e-4, 1e-5, 0.5);
  q.Add(false, 0.3, 1e-8, 2.0);
  q.Add(false, 0.1, 3e-8, 1.0);
  q.Add(false, NAN, NAN, NAN);  // not measurable: left out
  const double s = kResidualShift;
  EXPECT_NEAR(q.sgm_residual(),
              std::cbrt((1e-4 + s) * (0.3 + s) * (0.1 + s)) - s, 1e-12);
  EXPECT_DOUBLE_EQ(q.median_residual_unsolved(), 0.2);
  EXPECT_DOUBLE_EQ(q.median_stationarity_unsolved(), 2e-8);
  EXPECT_DOUBLE_EQ(q.median_step_from_start(), 1.0);
}

TEST(ResultsLabel, CarriesTheQualityAndReadsOlderLabelsAsNaN) {
  const TestSet& set = DefaultTestSet();
  ProblemResult solved{0, true, true, 12.5e-6, 4};
  solved.residual_norm = 2.5e-4;
  solved.stationarity = 1.25e-3;
  solved.step_from_start = 0.75;
  ProblemResult failed{3, true, false, 1.0, 1000};  // quality not measured
  const std::vector<ProblemResult> r = {solved, failed,
                                        {7, false, false, 0, 0}};
  LabelledResults back;
  std::string error;
  ASSERT_TRUE(
      ParseResultsLabel(FormatResultsLabel(set, "Lib 1", r), &back, &error))
      << error;
  ASSERT_EQ(back.results.size(), 3u);
  EXPECT_DOUBLE_EQ(back.results[0].residual_norm, 2.5e-4);
  EXPECT_DOUBLE_EQ(back.results[0].stationarity, 1.25e-3);
  EXPECT_DOUBLE_EQ(back.results[0].step_from_start, 0.75);
  EXPECT_TRUE(std::isnan(back.results[1].residual_norm));
  EXPECT_EQ(back.results[1].iterations, 1000);
  // A label of a file written before the quality was recorded.
  ASSERT_TRUE(ParseResultsLabel(
      "herd-v1 seed=1 generator=g | l | results 3:S:4:5 4:N", &back, &error))
      << error;
  EXPECT_TRUE(back.results[0].solved);
  EXPECT_TRUE(std::isnan(back.results[0].residual_norm));
  // Half a quality triple is refused.
  EXPECT_FALSE(ParseResultsLabel(
      "herd-v1 seed=1 generator=g | l | results 3:S:4:5:1e-3:2", &back,
      &error));
  EXPECT_FALSE(ParseResultsLabel(
      "herd-v1 seed=1 generator=g | l | results 3:S:4:5:1e-3:2:3:4", &back,
      &error));
}

TEST(TestSetRunner, RecordsTheReturnedPointsQuality) {
  const TestSet& set = DefaultTestSet();
  std::vector<int> chosen;
  for (const TestProblem& p : set.problems) {
    if (p.origin == Origin::kPlanted && !p.wide() && p.num_evaders() == 2 &&
        p.instance == 0) {
      chosen.push_back(p.index);
    }
  }
  ASSERT_FALSE(chosen.empty());
  RunSettings settings;
  settings.solver = "lm";
  TestSetRunner runner(set, chosen, settings);
  std::vector<ProblemResult> results;
  runner.RunPass(&results);
  int solved = 0;
  for (const ProblemResult& r : results) {
    ASSERT_TRUE(std::isfinite(r.residual_norm)) << r.index;
    EXPECT_TRUE(std::isfinite(r.stationarity));
    EXPECT_GT(r.step_from_start, 0);  // u0 is not a root
    EXPECT_EQ(r.solved, r.residual_norm <= settings.residual_tolerance)
        << r.index;
    solved += r.solved;
  }
  EXPECT_GT(solved, 0);
  const ClassStats s = Summarise(set, results, settings);
  EXPECT_GT(s.sgm_residual, 0);
  EXPECT_TRUE(std::isfinite(s.median_step_from_start));
}

}  // namespace
}  // namespace herdbench::testset
