// The paired tests against reference values computed independently with
// SciPy 1.10 (scipy.stats.binom.cdf for McNemar, scipy.stats.wilcoxon with
// method "exact" / "approx", correction=False, zero_method "wilcox").

#include "bench/compare/paired_tests.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace herdbench::compare {
namespace {

TEST(McNemarExact, MatchesTheBinomialTail) {
  EXPECT_DOUBLE_EQ(McNemarExact(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(McNemarExact(3, 0), 0.25);
  EXPECT_DOUBLE_EQ(McNemarExact(6, 0), 0.03125);
  EXPECT_DOUBLE_EQ(McNemarExact(1, 1), 1.0);
  EXPECT_NEAR(McNemarExact(10, 4), 0.1795654296875, 1e-12);
  EXPECT_NEAR(McNemarExact(25, 12), 0.04703102743951604, 1e-12);
  EXPECT_NEAR(McNemarExact(7, 30), 0.00019107642583549023, 1e-14);
  EXPECT_DOUBLE_EQ(McNemarExact(7, 30), McNemarExact(30, 7));  // symmetric
}

TEST(WilcoxonSignedRank, ExactWithoutTies) {
  const std::vector<double> x = {1.83, 0.50, 1.62, 2.48, 1.68,
                                 1.88, 1.55, 3.06, 1.30};
  const std::vector<double> y = {0.878, 0.647, 0.598, 2.05, 1.06,
                                 1.29,  1.06,  3.14,  1.29};
  const WilcoxonResult r = WilcoxonSignedRank(x, y);
  EXPECT_TRUE(r.exact);
  EXPECT_EQ(r.n, 9);
  EXPECT_DOUBLE_EQ(r.w_plus, 40.0);
  EXPECT_NEAR(r.p_value, 0.0390625, 1e-15);
  EXPECT_GT(r.median_difference, 0.0);
  // Swapping the samples mirrors W+ and keeps p.
  const WilcoxonResult s = WilcoxonSignedRank(y, x);
  EXPECT_DOUBLE_EQ(s.w_plus, 5.0);
  EXPECT_NEAR(s.p_value, r.p_value, 1e-15);
}

TEST(WilcoxonSignedRank, NormalApproximationAboveTwentyFive) {
  std::vector<double> x, y;
  for (int i = 0; i < 40; ++i) {
    x.push_back(0.1 * i + ((i * 7) % 5) * 0.13);
    y.push_back(0.1 * i + ((i * 3) % 7) * 0.11 + 0.05);
  }
  const WilcoxonResult r = WilcoxonSignedRank(x, y);
  EXPECT_FALSE(r.exact);
  EXPECT_EQ(r.n, 40);
  EXPECT_DOUBLE_EQ(r.w_plus, 219.5);
  EXPECT_NEAR(r.p_value, 0.01044666892040052, 1e-9);
}

TEST(WilcoxonSignedRank, TiesAndZerosUseTheCorrectedNormal) {
  const std::vector<double> x = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 2, 3};
  const std::vector<double> y = {2, 1, 1, 2, 3, 3, 3, 3, 3, 3, 2, 5};
  const WilcoxonResult r = WilcoxonSignedRank(x, y);
  EXPECT_FALSE(r.exact);
  EXPECT_EQ(r.n, 11);  // one zero difference dropped
  EXPECT_DOUBLE_EQ(r.w_plus, 60.0);
  EXPECT_NEAR(r.p_value, 0.01578942861474602, 1e-9);
}

TEST(WilcoxonSignedRank, NothingToCompare) {
  EXPECT_DOUBLE_EQ(WilcoxonSignedRank({1, 2}, {1, 2}).p_value, 1.0);
  const WilcoxonResult empty = WilcoxonSignedRank({}, {});
  EXPECT_EQ(empty.n, 0);
  EXPECT_TRUE(std::isnan(empty.median_difference));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(WilcoxonSignedRank({nan, 1, 2}, {0, 0, 0}).n, 2);
}

TEST(HolmAdjust, StepDownInTheInputsOrder) {
  // Sorted 0.01, 0.02, 0.03, 0.5 -> 0.04, 0.06, 0.06, 0.5.
  const std::vector<double> adjusted = HolmAdjust({0.03, 0.5, 0.01, 0.02});
  ASSERT_EQ(adjusted.size(), 4u);
  EXPECT_NEAR(adjusted[0], 0.06, 1e-15);
  EXPECT_NEAR(adjusted[1], 0.5, 1e-15);
  EXPECT_NEAR(adjusted[2], 0.04, 1e-15);
  EXPECT_NEAR(adjusted[3], 0.06, 1e-15);
  EXPECT_DOUBLE_EQ(HolmAdjust({0.9, 0.8})[0], 1.0);  // capped at 1
  EXPECT_TRUE(HolmAdjust({}).empty());
}

}  // namespace
}  // namespace herdbench::compare
