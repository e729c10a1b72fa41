#include <herdbench/control/target_assignment.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <stdexcept>

namespace herdbench {
namespace {

double Cost(const Eigen::VectorXd& e, const Eigen::VectorXd& t,
            const std::vector<int>& a) {
  double c = 0.0;
  for (size_t j = 0; j < a.size(); ++j) {
    c += (e.segment<2>(2 * j) - t.segment<2>(2 * a[j])).squaredNorm();
  }
  return c;
}

class TargetAssignmentTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!TargetAssignmentAvailable()) GTEST_SKIP() << "built without dlib";
  }
};

TEST_F(TargetAssignmentTest, SwapsCrossedTargets) {
  Eigen::VectorXd e(4), t(4);
  e << 0.0, 0.0, 1.0, 0.0;
  t << 1.1, 0.0, -0.1, 0.0;
  EXPECT_EQ(AssignTargets(e, t), (std::vector<int>{1, 0}));
}

TEST_F(TargetAssignmentTest, MatchesBruteForceOnRandomInstances) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int k = 0; k < 200; ++k) {
    const int m = 1 + k % 6;
    const int targets = m + (k % 3);
    Eigen::VectorXd e(2 * m), t(2 * targets);
    for (int i = 0; i < 2 * m; ++i) e(i) = u(rng);
    for (int i = 0; i < 2 * targets; ++i) t(i) = u(rng);
    const std::vector<int> a = AssignTargets(e, t);
    ASSERT_EQ(a.size(), static_cast<size_t>(m));
    std::vector<int> sorted = a;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end());
    // Brute force over injective maps: permutations of the targets.
    std::vector<int> perm(static_cast<size_t>(targets));
    std::iota(perm.begin(), perm.end(), 0);
    double best = 1e300;
    do {
      best = std::min(
          best, Cost(e, t, std::vector<int>(perm.begin(), perm.begin() + m)));
    } while (std::next_permutation(perm.begin(), perm.end()));
    EXPECT_NEAR(Cost(e, t, a), best, 1e-9) << "instance " << k;
  }
}

TEST_F(TargetAssignmentTest, RejectsBadInput) {
  Eigen::VectorXd e(4), t(2), odd(3);
  e << 0, 0, 1, 1;
  t << 0, 0;
  EXPECT_THROW(AssignTargets(e, t), std::invalid_argument);
  EXPECT_THROW(AssignTargets(odd, e), std::invalid_argument);
  e(0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(AssignTargets(e, e), std::invalid_argument);
  EXPECT_TRUE(AssignTargets(Eigen::VectorXd(0), t).empty());
}

TEST(TargetAssignmentStubTest, ClearErrorWithoutDlib) {
  if (TargetAssignmentAvailable()) GTEST_SKIP() << "dlib built in";
  Eigen::VectorXd e(2);
  e << 0, 0;
  try {
    AssignTargets(e, e);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("HERDBENCH_WITH_DLIB"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace herdbench
