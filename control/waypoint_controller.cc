#include <herdbench/control/waypoint_controller.h>

#include <cmath>
#include <stdexcept>

namespace herdbench {

WaypointController::WaypointController(int num_robots,
                                       WaypointControllerOptions options)
    : options_(options) {
  if (num_robots < 0)
    throw std::invalid_argument("WaypointController: negative robot count");
  approaching_.assign(static_cast<size_t>(num_robots), 1);
}

void WaypointController::Reset() {
  approaching_.assign(approaching_.size(), 1);
}

UnicycleCommand WaypointController::Command(int robot, const UnicyclePose& pose,
                                            const UnicyclePose& target) {
  if (robot < 0 || robot >= static_cast<int>(approaching_.size())) {
    throw std::out_of_range(
        "WaypointController::Command: robot index out of range");
  }
  const double heading_error = WrapAngle(target.theta - pose.theta);
  Eigen::Vector2d e(target.x - pose.x, target.y - pose.y);
  const double distance = e.norm();
  char& approaching = approaching_[static_cast<size_t>(robot)];
  if (distance > options_.position_error - options_.position_epsilon &&
      approaching) {
    if (distance > options_.velocity_magnitude_limit) {
      e *= options_.velocity_magnitude_limit / distance;
    }
    return ProjectionDynamics(
        e, pose,
        {options_.linear_velocity_gain, options_.angular_velocity_limit});
  }
  if (std::abs(heading_error) > options_.rotation_error) {
    approaching = distance > options_.position_error ? 1 : 0;
    return {0.0, 2.0 * heading_error};
  }
  return {0.0, 0.0};
}

bool PoseReached(const UnicyclePose& pose, const UnicyclePose& target,
                 double position_tolerance, double rotation_tolerance) {
  return std::hypot(pose.x - target.x, pose.y - target.y) <=
             position_tolerance &&
         std::abs(WrapAngle(pose.theta - target.theta)) <= rotation_tolerance;
}

}  // namespace herdbench
