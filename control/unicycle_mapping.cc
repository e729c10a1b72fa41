#include <herdbench/control/unicycle_mapping.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include <herdbench/control/named_choice.h>

namespace herdbench {

UnicycleCommand ProjectionDynamics(const Eigen::Vector2d& si_velocity,
                                   const UnicyclePose& pose,
                                   const ProjectionDynamicsOptions& options) {
  const double c = std::cos(pose.theta);
  const double s = std::sin(pose.theta);
  const double along = c * si_velocity.x() + s * si_velocity.y();
  const double across = -s * si_velocity.x() + c * si_velocity.y();
  constexpr double kHalfPi = 1.57079632679489661923;
  return {options.linear_velocity_gain * along,
          options.angular_velocity_limit * std::atan2(across, along) / kHalfPi};
}

Eigen::Vector2d NearIdentityPoint(const UnicyclePose& pose, double d) {
  return {pose.x + d * std::cos(pose.theta), pose.y + d * std::sin(pose.theta)};
}

Eigen::Vector2d NearIdentityPosition(const Eigen::Vector2d& point, double theta,
                                     double d) {
  return {point.x() - d * std::cos(theta), point.y() - d * std::sin(theta)};
}

UnicycleCommand NearIdentityToUnicycle(const Eigen::Vector2d& xi, double theta,
                                       double d) {
  const double c = std::cos(theta);
  const double s = std::sin(theta);
  return {c * xi.x() + s * xi.y(), (-s * xi.x() + c * xi.y()) / d};
}

Eigen::Vector2d NearIdentityToSingleIntegrator(const UnicycleCommand& command,
                                               double theta, double d) {
  const double c = std::cos(theta);
  const double s = std::sin(theta);
  const double w = d * command.omega;
  return {c * command.v - s * w, s * command.v + c * w};
}

std::optional<SiToUnicycleMethod> ParseSiToUnicycleMethod(
    std::string_view name) {
  return ParseByName(kSiToUnicycleMethods, name);
}

std::string_view ToString(SiToUnicycleMethod method) {
  switch (method) {
    case SiToUnicycleMethod::kProjection:
      return "projection";
    case SiToUnicycleMethod::kNearIdentity:
      return "near-identity";
  }
  return "unknown";
}

UnicycleCommand SiToUnicycle(SiToUnicycleMethod method,
                             const Eigen::Vector2d& si_velocity,
                             const UnicyclePose& pose) {
  if (method == SiToUnicycleMethod::kNearIdentity) {
    return NearIdentityToUnicycle(si_velocity, pose.theta,
                                  kNearIdentityProjectionDistance);
  }
  return ProjectionDynamics(si_velocity, pose, ProjectionDynamicsOptions{});
}

}  // namespace herdbench
