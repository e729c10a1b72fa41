// The Mann–Whitney U test against known values. The expected p-values are
// those of SciPy 1.10's mannwhitneyu(b, a, alternative="two-sided") (the
// function Google Benchmark's compare.py calls) on the same samples.
#include "bench/compare/mann_whitney.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace herdbench::compare {
namespace {

TEST(MannWhitneyU, ThreeVsThreeFullySeparated) {
  const MannWhitneyResult r = MannWhitneyU({1, 2, 3}, {4, 5, 6});
  ASSERT_TRUE(r.possible);
  EXPECT_TRUE(r.exact);
  EXPECT_EQ(r.u_b, 9);
  EXPECT_NEAR(r.p_value, 0.1, 1e-12);  // 2 / C(6, 3)
  EXPECT_EQ(r.cliffs_delta, 1.0);
}

TEST(MannWhitneyU, FiveVsFiveFullySeparated) {
  const MannWhitneyResult r = MannWhitneyU({6, 7, 8, 9, 10}, {1, 2, 3, 4, 5});
  EXPECT_TRUE(r.exact);
  EXPECT_EQ(r.u_b, 0);
  EXPECT_NEAR(r.p_value, 0.0079365079365079361, 1e-12);  // 2 / C(10, 5)
  EXPECT_EQ(r.cliffs_delta, -1.0);
}

TEST(MannWhitneyU, TwoVsTwoCannotBeSignificant) {
  const MannWhitneyResult r = MannWhitneyU({1, 2}, {3, 4});
  EXPECT_NEAR(r.p_value, 1.0 / 3.0, 1e-12);
}

TEST(MannWhitneyU, InterleavedSamples) {
  const MannWhitneyResult r = MannWhitneyU({1, 3, 5, 7}, {2, 4, 6, 8});
  EXPECT_TRUE(r.exact);
  EXPECT_EQ(r.u_b, 10);
  EXPECT_NEAR(r.p_value, 0.68571428571428572, 1e-12);
  EXPECT_DOUBLE_EQ(r.cliffs_delta, 0.25);
}

TEST(MannWhitneyU, UnequalSizes) {
  const MannWhitneyResult r =
      MannWhitneyU({1.0, 2.5, 3.1, 4.7, 5.2, 6.0}, {2.0, 3.0, 7.5, 8.1, 9.9});
  EXPECT_TRUE(r.exact);
  EXPECT_EQ(r.u_b, 21);
  EXPECT_NEAR(r.p_value, 0.32900432900432897, 1e-12);
  // The smaller sample decides the method: 3 values, exact.
  const MannWhitneyResult s =
      MannWhitneyU({1, 2, 3, 4, 5, 6, 7, 8, 9}, {5.5, 10, 11});
  EXPECT_TRUE(s.exact);
  EXPECT_EQ(s.u_b, 23);
  EXPECT_NEAR(s.p_value, 0.099999999999999992, 1e-12);
}

TEST(MannWhitneyU, TiesUseTheCorrectedNormalApproximation) {
  const MannWhitneyResult r = MannWhitneyU({1, 2, 2, 3}, {2, 3, 4, 5});
  EXPECT_FALSE(r.exact);
  EXPECT_EQ(r.u_b, 13.5);
  EXPECT_NEAR(r.p_value, 0.1366582477381475, 1e-12);
}

TEST(MannWhitneyU, LargeSamplesUseTheNormalApproximation) {
  std::vector<double> a, b;
  for (int i = 0; i < 10; ++i) {
    a.push_back(i);
    b.push_back(i + 3.5);
  }
  const MannWhitneyResult r = MannWhitneyU(a, b);
  EXPECT_FALSE(r.exact);
  EXPECT_EQ(r.u_b, 79);
  EXPECT_NEAR(r.p_value, 0.031209012771740218, 1e-12);
  EXPECT_DOUBLE_EQ(r.cliffs_delta, 0.58);
}

TEST(MannWhitneyU, AllValuesTied) {
  const MannWhitneyResult r = MannWhitneyU({1, 1, 1}, {1, 1, 1});
  EXPECT_TRUE(r.possible);
  EXPECT_EQ(r.p_value, 1.0);
  EXPECT_EQ(r.cliffs_delta, 0.0);
}

TEST(MannWhitneyU, SymmetricInItsSamples) {
  const std::vector<double> a = {0.3, 1.9, 2.2, 5.0, 0.7};
  const std::vector<double> b = {2.1, 4.4, 3.3, 6.1};
  const MannWhitneyResult ab = MannWhitneyU(a, b), ba = MannWhitneyU(b, a);
  EXPECT_DOUBLE_EQ(ab.p_value, ba.p_value);
  EXPECT_DOUBLE_EQ(ab.cliffs_delta, -ba.cliffs_delta);
  EXPECT_DOUBLE_EQ(ab.u_b + ba.u_b, 20);
}

TEST(MannWhitneyU, NeedsTwoValuesPerSample) {
  const MannWhitneyResult r = MannWhitneyU({1}, {2, 3, 4});
  EXPECT_FALSE(r.possible);
  EXPECT_EQ(r.n_a, 1);
  EXPECT_EQ(r.n_b, 3);
  EXPECT_FALSE(MannWhitneyU({}, {}).possible);
}

TEST(MannWhitneyU, NaNValuesAreDropped) {
  const double nan = std::nan("");
  const MannWhitneyResult r = MannWhitneyU({1, nan, 2, 3}, {4, 5, nan, 6});
  EXPECT_EQ(r.n_a, 3);
  EXPECT_EQ(r.n_b, 3);
  EXPECT_NEAR(r.p_value, 0.1, 1e-12);
  EXPECT_FALSE(MannWhitneyU({nan, nan}, {1, 2}).possible);
}

TEST(MannWhitneyU, InfinityIsAnOrdinaryValue) {
  const MannWhitneyResult r =
      MannWhitneyU({1, 2, 3}, {4, 5, std::numeric_limits<double>::infinity()});
  EXPECT_NEAR(r.p_value, 0.1, 1e-12);
}

TEST(SmallestTwoSidedPValue, KnownSizes) {
  EXPECT_NEAR(SmallestTwoSidedPValue(2, 2), 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(SmallestTwoSidedPValue(3, 3), 0.1, 1e-12);
  EXPECT_NEAR(SmallestTwoSidedPValue(4, 4), 2.0 / 70, 1e-12);
  EXPECT_NEAR(SmallestTwoSidedPValue(5, 5), 2.0 / 252, 1e-12);
  EXPECT_NEAR(SmallestTwoSidedPValue(3, 5), 2.0 / 56, 1e-12);
  EXPECT_EQ(SmallestTwoSidedPValue(1, 1), 1.0);
  EXPECT_EQ(SmallestTwoSidedPValue(0, 4), 1.0);
}

TEST(RepetitionsNeededPerSide, MatchesCompareDotPyNote) {
  EXPECT_EQ(RepetitionsNeededPerSide(0.05), 4);
  EXPECT_EQ(RepetitionsNeededPerSide(0.01), 5);
  EXPECT_EQ(RepetitionsNeededPerSide(0.002), 7);
}

}  // namespace
}  // namespace herdbench::compare
