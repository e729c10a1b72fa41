#include <herdbench/models/gritsbot.h>

#include <gtest/gtest.h>

#include <cmath>

namespace herdbench {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(GritsbotParametersTest, DerivedAngularSpeed) {
  GritsbotParameters p;
  EXPECT_NEAR(p.MaxAngularSpeed(), 2.0 * (0.016 / 0.11) * 12.5, 1e-15);
  EXPECT_NEAR(p.MaxAngularSpeed(), 3.6363636363636362, 1e-12);
}

TEST(StepUnicycleTest, ForwardEulerUsesHeadingAtStartOfStep) {
  const UnicyclePose pose{0.1, -0.2, kPi / 6};
  const UnicyclePose next = StepUnicycle(pose, {0.2, 1.5}, 0.033);
  EXPECT_DOUBLE_EQ(next.x, 0.1 + 0.033 * 0.2 * std::cos(kPi / 6));
  EXPECT_DOUBLE_EQ(next.y, -0.2 + 0.033 * 0.2 * std::sin(kPi / 6));
  EXPECT_DOUBLE_EQ(next.theta, kPi / 6 + 0.033 * 1.5);
}

TEST(StepUnicycleTest, HeadingWrapsAcrossPi) {
  const UnicyclePose next = StepUnicycle({0.0, 0.0, 3.1}, {0.0, 2.0}, 0.033);
  EXPECT_NEAR(next.theta, 3.1 + 0.066 - 2.0 * kPi, 1e-15);
  EXPECT_GT(next.theta, -kPi);
  EXPECT_LE(next.theta, kPi);
  const UnicyclePose back = StepUnicycle({0.0, 0.0, -3.1}, {0.0, -2.0}, 0.033);
  EXPECT_NEAR(back.theta, -3.1 - 0.066 + 2.0 * kPi, 1e-15);
}

TEST(WheelSpeedsTest, RoundTrip) {
  GritsbotParameters p;
  const UnicycleCommand c{0.13, -2.1};
  const WheelSpeeds w = ToWheelSpeeds(c, p);
  EXPECT_DOUBLE_EQ(w.left, (2 * 0.13 + 0.105 * 2.1) / (2 * 0.016));
  EXPECT_DOUBLE_EQ(w.right, (2 * 0.13 - 0.105 * 2.1) / (2 * 0.016));
  const UnicycleCommand back = FromWheelSpeeds(w, p);
  EXPECT_NEAR(back.v, c.v, 1e-15);
  EXPECT_NEAR(back.omega, c.omega, 1e-14);
}

TEST(SaturateWheelsTest, WithinLimitsIsUnchanged) {
  GritsbotParameters p;
  const UnicycleCommand c{0.1, 1.0};  // wheels 2.96875 and 9.53125
  const WheelSaturation s = SaturateWheels(c, p);
  EXPECT_FALSE(s.exceeded);
  EXPECT_EQ(s.command.v, c.v);
  EXPECT_EQ(s.command.omega, c.omega);
}

TEST(SaturateWheelsTest, OneWheelClippedByHand) {
  GritsbotParameters p;
  // v = 0.2, omega = 1: left = (0.4 - 0.105) / 0.032 = 9.21875,
  // right = (0.4 + 0.105) / 0.032 = 15.78125 -> 12.5.
  // v = 0.016 (9.21875 + 12.5) / 2 = 0.17375,
  // omega = 0.016 (12.5 - 9.21875) / 0.105 = 0.5.
  const WheelSaturation s = SaturateWheels({0.2, 1.0}, p);
  EXPECT_TRUE(s.exceeded);
  EXPECT_NEAR(s.command.v, 0.17375, 1e-15);
  EXPECT_NEAR(s.command.omega, 0.5, 1e-14);
}

TEST(SaturateWheelsTest, BothWheelsClippedTurnInPlace) {
  GritsbotParameters p;
  // Pure rotation at omega = 5: wheels -+ 0.105 * 5 / 0.032 = -+16.40625,
  // both clipped: v = 0, omega = 0.016 * 25 / 0.105.
  const WheelSaturation s = SaturateWheels({0.0, 5.0}, p);
  EXPECT_TRUE(s.exceeded);
  EXPECT_NEAR(s.command.v, 0.0, 1e-16);
  EXPECT_NEAR(s.command.omega, 0.016 * 25.0 / 0.105, 1e-14);
  EXPECT_NEAR(s.command.omega, p.MaxAngularSpeed() * 0.11 / 0.105, 1e-12);
}

TEST(SaturateWheelsTest, ReversingIsSymmetric) {
  GritsbotParameters p;
  const WheelSaturation fwd = SaturateWheels({0.3, 2.0}, p);
  const WheelSaturation rev = SaturateWheels({-0.3, -2.0}, p);
  EXPECT_TRUE(fwd.exceeded);
  EXPECT_NEAR(fwd.command.v, -rev.command.v, 1e-16);
  EXPECT_NEAR(fwd.command.omega, -rev.command.omega, 1e-15);
  // Exactly at the limit is not "exceeded" (strict test).
  const WheelSaturation edge = SaturateWheels({0.2, 0.0}, p);
  EXPECT_FALSE(edge.exceeded);
  const WheelSpeeds w =
      ToWheelSpeeds(SaturateWheels({0.25, -3.0}, p).command, p);
  EXPECT_LE(std::abs(w.left), 12.5 + 1e-12);
  EXPECT_LE(std::abs(w.right), 12.5 + 1e-12);
}

TEST(ArenaChecksTest, CountOutside) {
  const std::vector<UnicyclePose> poses = {{0.0, 0.0, 0.0},
                                           {1.6, 1.0, 0.0},
                                           {1.6001, 0.0, 0.0},
                                           {0.0, -1.01, 0.0},
                                           {-1.7, 1.2, 0.0}};
  EXPECT_EQ(CountOutsideArena(poses, ArenaBounds{}), 3);
}

TEST(ArenaChecksTest, CountTooClose) {
  const std::vector<UnicyclePose> poses = {
      {0.0, 0.0, 0.0}, {0.1, 0.0, 0.0}, {0.3, 0.0, 0.0}, {0.3, 0.109, kPi}};
  // (0,1) at 0.1, (2,3) at 0.109.
  EXPECT_EQ(CountTooClosePairs(poses), 2);
  EXPECT_EQ(CountTooClosePairs(poses, 0.09), 0);
  // Offset reference points: robots 0 and 1 both face +x, still 0.1 apart;
  // robot 3 faces -x, robot 2 faces +x: their offset points separate.
  EXPECT_EQ(CountTooClosePairs(poses, 0.11, 0.05), 1);
}

TEST(ArenaChecksTest, CountWheelLimit) {
  GritsbotParameters p;
  EXPECT_EQ(CountWheelLimitExceeded(
                {{0.1, 0.0}, {0.2, 1.0}, {0.0, 5.0}, {0.2, 0.0}}, p),
            2);
}

}  // namespace
}  // namespace herdbench
