#include <herdbench/control/unicycle_mapping.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include <herdbench/control/waypoint_controller.h>

namespace herdbench {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(ProjectionDynamicsTest, HandComputed) {
  const ProjectionDynamicsOptions opts;
  // Velocity along the heading: full speed, no turn.
  UnicycleCommand c = ProjectionDynamics({0.1, 0.0}, {0, 0, 0.0}, opts);
  EXPECT_DOUBLE_EQ(c.v, 0.1);
  EXPECT_DOUBLE_EQ(c.omega, 0.0);
  // Perpendicular (left): v = 0, omega = pi * (pi/2) / (pi/2) = pi.
  c = ProjectionDynamics({0.0, 0.1}, {0, 0, 0.0}, opts);
  EXPECT_NEAR(c.v, 0.0, 1e-18);
  EXPECT_NEAR(c.omega, kPi, 1e-15);
  // 45 degrees to the right at heading pi/2: velocity (0.1, 0.1) seen from
  // heading pi/2 is 45 degrees to the right.
  c = ProjectionDynamics({0.1, 0.1}, {0, 0, kPi / 2}, opts);
  EXPECT_NEAR(c.v, 0.1, 1e-15);
  EXPECT_NEAR(c.omega, -kPi / 2, 1e-15);
  // Behind the robot: v negative, omega = +-2 pi.
  c = ProjectionDynamics({-0.1, 1e-12}, {0, 0, 0.0}, opts);
  EXPECT_NEAR(c.v, -0.1, 1e-15);
  EXPECT_NEAR(c.omega, 2 * kPi, 1e-9);
  // Zero velocity: zero command.
  c = ProjectionDynamics({0.0, 0.0}, {0, 0, 1.0}, opts);
  EXPECT_EQ(c.v, 0.0);
  EXPECT_EQ(c.omega, 0.0);
  // Gains scale.
  c = ProjectionDynamics({0.0, 0.1}, {0, 0, 0.0}, {0.5, 1.0});
  EXPECT_NEAR(c.omega, 1.0, 1e-15);
}

TEST(NearIdentityTest, RoundTrips) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 200; ++k) {
    const double theta = kPi * u(rng);
    const double d = 0.05;
    const Eigen::Vector2d xi(0.2 * u(rng), 0.2 * u(rng));
    const UnicycleCommand c = NearIdentityToUnicycle(xi, theta, d);
    const Eigen::Vector2d back = NearIdentityToSingleIntegrator(c, theta, d);
    EXPECT_NEAR((back - xi).norm(), 0.0, 1e-15);
    const UnicycleCommand cmd{0.2 * u(rng), 3.0 * u(rng)};
    const UnicycleCommand cmd_back = NearIdentityToUnicycle(
        NearIdentityToSingleIntegrator(cmd, theta, d), theta, d);
    EXPECT_NEAR(cmd_back.v, cmd.v, 1e-15);
    EXPECT_NEAR(cmd_back.omega, cmd.omega, 1e-13);
    const UnicyclePose pose{u(rng), u(rng), theta};
    const Eigen::Vector2d p = NearIdentityPoint(pose, d);
    EXPECT_NEAR((p - Eigen::Vector2d(pose.x, pose.y)).norm(), d, 1e-15);
    const Eigen::Vector2d pos = NearIdentityPosition(p, theta, d);
    EXPECT_NEAR(pos.x(), pose.x, 1e-15);
    EXPECT_NEAR(pos.y(), pose.y, 1e-15);
  }
}

TEST(NearIdentityTest, ProjectedPointMovesWithXi) {
  // The point ahead moves, to first order in dt, with xi.
  const UnicyclePose pose{0.3, -0.2, 0.7};
  const double d = 0.05, dt = 1e-6;
  const Eigen::Vector2d xi(0.12, -0.05);
  const UnicycleCommand c = NearIdentityToUnicycle(xi, pose.theta, d);
  const UnicyclePose next = StepUnicycle(pose, c, dt);
  const Eigen::Vector2d moved =
      (NearIdentityPoint(next, d) - NearIdentityPoint(pose, d)) / dt;
  EXPECT_NEAR((moved - xi).norm(), 0.0, 1e-6);
}

TEST(SiToUnicycleMethodTest, ParseAndDispatch) {
  EXPECT_EQ(ParseSiToUnicycleMethod("projection"),
            SiToUnicycleMethod::kProjection);
  EXPECT_EQ(ParseSiToUnicycleMethod("near-identity"),
            SiToUnicycleMethod::kNearIdentity);
  EXPECT_EQ(ParseSiToUnicycleMethod("diffeo"), std::nullopt);
  EXPECT_EQ(ToString(SiToUnicycleMethod::kNearIdentity), "near-identity");
  const UnicyclePose pose{0, 0, 0.0};
  const UnicycleCommand a =
      SiToUnicycle(SiToUnicycleMethod::kNearIdentity, {0.1, 0.1}, pose);
  EXPECT_NEAR(a.v, 0.1, 1e-15);
  EXPECT_NEAR(a.omega, 0.1 / 0.05, 1e-14);
  const UnicycleCommand b =
      SiToUnicycle(SiToUnicycleMethod::kProjection, {0.1, 0.1}, pose);
  EXPECT_NEAR(b.omega, kPi / 2, 1e-15);
}

TEST(WaypointControllerTest, DrivesToPoseWithinTolerance) {
  WaypointController controller(1);
  UnicyclePose pose{-1.0, 0.5, 2.0};
  const UnicyclePose target{0.4, -0.3, -1.0};
  int steps = 0;
  GritsbotParameters params;
  while (!PoseReached(pose, target, 0.05, 0.05) && steps < 10000) {
    const UnicycleCommand c =
        SaturateWheels(controller.Command(0, pose, target), params).command;
    pose = StepUnicycle(pose, c, 0.033);
    ++steps;
  }
  EXPECT_LT(steps, 10000);
  EXPECT_TRUE(PoseReached(pose, target, 0.05, 0.05));
  // Once there it stays (zero command) .
  const UnicycleCommand rest = controller.Command(0, pose, target);
  if (std::abs(WrapAngle(target.theta - pose.theta)) <= 0.05) {
    EXPECT_EQ(rest.v, 0.0);
  }
}

TEST(WaypointControllerTest, PhasesFollowTheRobotariumRules) {
  WaypointController controller(2);
  // Far away: drive phase, speed capped at 0.15 * k_v along the heading.
  UnicycleCommand c = controller.Command(0, {0, 0, 0.0}, {1.0, 0.0, 0.0});
  EXPECT_NEAR(c.v, 0.8 * 0.15, 1e-15);
  EXPECT_NEAR(c.omega, 0.0, 1e-15);
  // Close (|e| = 0.01 <= 0.02) but heading off by 0.5: turn in place at 2 x
  // error.
  c = controller.Command(1, {0, 0, 0.0}, {0.01, 0.0, 0.5});
  EXPECT_EQ(c.v, 0.0);
  EXPECT_NEAR(c.omega, 1.0, 1e-15);
  // Robot 1 now out of the approach phase: at |e| = 0.025 (between 0.02 and
  // 0.03) it keeps turning rather than driving.
  c = controller.Command(1, {0, 0, 0.0}, {0.025, 0.0, 0.5});
  EXPECT_EQ(c.v, 0.0);
  // Drifted beyond 0.03 while turning: back to driving on the next call.
  c = controller.Command(1, {0, 0, 0.0}, {0.04, 0.0, 0.5});
  EXPECT_EQ(c.v, 0.0);
  c = controller.Command(1, {0, 0, 0.0}, {0.04, 0.0, 0.5});
  EXPECT_GT(c.v, 0.0);
  // Heading within 0.05 and close: stop.
  c = controller.Command(0, {0, 0, 0.0}, {0.005, 0.0, 0.04});
  EXPECT_EQ(c.v, 0.0);
  EXPECT_EQ(c.omega, 0.0);
  EXPECT_THROW(controller.Command(2, {}, {}), std::out_of_range);
}

}  // namespace
}  // namespace herdbench
