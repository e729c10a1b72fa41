#pragma once

#include <vector>

#include <herdbench/control/unicycle_mapping.h>
#include <herdbench/models/gritsbot.h>

namespace herdbench {

/// Options of the waypoint (pose) controller; defaults are the Robotarium
/// MATLAB simulator's create_waypoint_controller defaults.
struct WaypointControllerOptions {
  double linear_velocity_gain = 0.8;                       ///< k_v of the drive
  double angular_velocity_limit = 3.14159265358979323846;  ///< omega_lim
  double position_error = 0.03;  ///< drive while |e| > error - epsilon
  double position_epsilon = 0.01;
  double rotation_error = 0.05;  ///< turn while |heading error| > this
  double velocity_magnitude_limit = 0.15;  ///< planar speed cap of the drive
};

/// Drives each robot to a target pose in two phases, as the Robotarium's
/// waypoint controller does:
///  1. "approach": while |e| > position_error - position_epsilon (e = target
///     position - position), the planar velocity e, capped at
///     velocity_magnitude_limit, goes through ProjectionDynamics;
///  2. once there, turn in place, omega = 2 wrap(target theta - theta),
///     while the heading error exceeds rotation_error; if the robot has
///     drifted further than position_error meanwhile it re-enters phase 1;
///  3. otherwise the command is zero.
/// Keeps each robot's phase between calls (one instance per experiment).
class WaypointController {
 public:
  WaypointController(int num_robots, WaypointControllerOptions options = {});
  /// The command for robot `robot` (0-based) at `pose` towards `target`.
  UnicycleCommand Command(int robot, const UnicyclePose& pose,
                          const UnicyclePose& target);
  /// Every robot back to phase 1.
  void Reset();
  const WaypointControllerOptions& options() const { return options_; }

 private:
  WaypointControllerOptions options_;
  std::vector<char> approaching_;
};

/// True when the position is within `position_tolerance` of the target's
/// and |wrap(theta - target theta)| <= rotation_tolerance (the
/// initialisation check; the experiments use 0.05 and 0.05).
bool PoseReached(const UnicyclePose& pose, const UnicyclePose& target,
                 double position_tolerance, double rotation_tolerance);

}  // namespace herdbench
