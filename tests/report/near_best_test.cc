// Within 1.1x of the best residual any entry reached (the report's quality
// tables).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "bench/report/near_best.h"

namespace herdbench::report {
namespace {

TEST(NearBestShares, BestPerProblemWithTheToleranceAsFloor) {
  // Problem 0 has a root (both converged at 1e-3): both count although
  // 5e-4 is 5x the best. Problem 1 has none: 0.20 is the best, 0.21 is
  // within 1.1x, 0.3 is not. Problem 2: entry 1 could not be measured.
  const std::vector<std::vector<double>> h = {{1e-4, 0.30, 0.5},
                                              {5e-4, 0.20, NAN},
                                              {2e-3, 0.21, 0.9}};
  const auto s = NearBestShares(h, 1e-3);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[0].near, 2);  // problems 0 and 2
  EXPECT_EQ(s[1].near, 2);  // 0 and 1; NaN is never near
  EXPECT_EQ(s[2].near, 1);  // 1 (2e-3 > 1.1 x 1e-3; 0.9 > 0.55)
  EXPECT_EQ(s[0].problems, 3);
  EXPECT_DOUBLE_EQ(s[1].share, 2.0 / 3.0);
}

TEST(NearBestShares, EmptyAndRaggedInput) {
  EXPECT_TRUE(NearBestShares({}, 1e-3).empty());
  const auto none = NearBestShares({{}, {}}, 1e-3);
  EXPECT_EQ(none[0].problems, 0);
  EXPECT_EQ(none[0].share, 0.0);
  EXPECT_THROW(NearBestShares({{1.0}, {1.0, 2.0}}, 1e-3),
               std::invalid_argument);
}

}  // namespace
}  // namespace herdbench::report
