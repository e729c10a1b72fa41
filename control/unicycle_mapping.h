#pragma once

#include <array>
#include <optional>
#include <string_view>

#include <Eigen/Core>

#include <herdbench/models/gritsbot.h>

namespace herdbench {

/// Two ways to turn a single-integrator velocity (the planar velocity a
/// controller asks for) into a unicycle command (docs/robotarium.md).

/// Gains of the projection dynamics (the Robotarium's
/// create_si_to_uni_dynamics): for heading theta and planar velocity u,
///   v     = k_v [cos theta, sin theta] . u
///   omega = omega_lim * atan2(-sin theta u_1 + cos theta u_2,
///                              cos theta u_1 + sin theta u_2) / (pi / 2)
/// (omega is 0 for u = 0, atan2(0, 0) = 0). v may be negative: the robot
/// backs up while turning when u points behind it.
struct ProjectionDynamicsOptions {
  double linear_velocity_gain = 1.0;                       ///< k_v
  double angular_velocity_limit = 3.14159265358979323846;  ///< omega_lim
};

UnicycleCommand ProjectionDynamics(const Eigen::Vector2d& si_velocity,
                                   const UnicyclePose& pose,
                                   const ProjectionDynamicsOptions& options);

/// Near-identity diffeomorphism with projection distance d > 0: the point
/// p = (x, y) + d [cos theta, sin theta] ahead of the robot moves as a single
/// integrator, xi = dp/dt = R(theta) diag(1, d) [v, omega].
///
/// The projected point of a pose.
Eigen::Vector2d NearIdentityPoint(const UnicyclePose& pose, double d);
/// The robot position whose projected point is `point` at heading theta:
/// point - d [cos theta, sin theta].
Eigen::Vector2d NearIdentityPosition(const Eigen::Vector2d& point, double theta,
                                     double d);
/// xi -> [v, omega] = diag(1, 1/d) R(theta)^T xi.
UnicycleCommand NearIdentityToUnicycle(const Eigen::Vector2d& xi, double theta,
                                       double d);
/// [v, omega] -> xi = R(theta) diag(1, d) [v, omega].
Eigen::Vector2d NearIdentityToSingleIntegrator(const UnicycleCommand& command,
                                               double theta, double d);

/// The mapping an experiment uses for SI -> unicycle.
enum class SiToUnicycleMethod {
  kProjection,    ///< ProjectionDynamics with default gains (1, pi)
  kNearIdentity,  ///< NearIdentityToUnicycle with d = 0.05 m
};
inline constexpr std::array<SiToUnicycleMethod, 2> kSiToUnicycleMethods = {
    SiToUnicycleMethod::kProjection, SiToUnicycleMethod::kNearIdentity};

/// "projection" | "near-identity" (the scenario field robot.mapping).
std::string_view ToString(SiToUnicycleMethod method);
/// Inverse of ToString; nullopt for any other text.
std::optional<SiToUnicycleMethod> ParseSiToUnicycleMethod(
    std::string_view name);

/// Default projection distance of the near-identity mapping [m].
inline constexpr double kNearIdentityProjectionDistance = 0.05;

/// Applies `method` with its default parameters (k_v = 1, omega_lim = pi;
/// d = kNearIdentityProjectionDistance).
UnicycleCommand SiToUnicycle(SiToUnicycleMethod method,
                             const Eigen::Vector2d& si_velocity,
                             const UnicyclePose& pose);

}  // namespace herdbench
