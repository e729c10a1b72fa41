#pragma once

#include <vector>

namespace herdbench {

/// Physical parameters of a GRITSBot X, the differential-drive robot of the
/// Robotarium (values as its simulators define them; docs/robotarium.md).
struct GritsbotParameters {
  double diameter = 0.11;         ///< body diameter [m]
  double wheel_radius = 0.016;    ///< r [m]
  double axle_length = 0.105;     ///< l, distance between the wheels [m]
  double max_linear_speed = 0.2;  ///< [m/s]
  double max_wheel_speed = 12.5;  ///< per wheel, [rad/s] (= 0.2 / 0.016)
  /// The simulators' derived limit 2 (r / diameter) max_wheel_speed
  /// (≈ 3.64 rad/s). Informational: saturation acts on the wheels only.
  double MaxAngularSpeed() const {
    return 2.0 * (wheel_radius / diameter) * max_wheel_speed;
  }
};

/// Planar pose of a unicycle: position [m] and heading theta [rad].
struct UnicyclePose {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;
};

/// Unicycle command: linear speed v [m/s] and angular speed omega [rad/s].
struct UnicycleCommand {
  double v = 0.0;
  double omega = 0.0;
};

/// Wheel angular speeds [rad/s] of a differential drive.
struct WheelSpeeds {
  double left = 0.0;
  double right = 0.0;
};

/// One forward-Euler step of the unicycle: x += dt v cos(theta),
/// y += dt v sin(theta), theta += dt omega, then theta wrapped to (-pi, pi]
/// by atan2(sin, cos). The heading used for the position update is the one
/// at the start of the step (as the Robotarium simulators do).
UnicyclePose StepUnicycle(const UnicyclePose& pose,
                          const UnicycleCommand& command, double dt);

/// Wraps an angle to (-pi, pi] by atan2(sin a, cos a).
double WrapAngle(double angle);

/// Wheel speeds of a command: left = (2v - l omega) / (2r),
/// right = (2v + l omega) / (2r).
WheelSpeeds ToWheelSpeeds(const UnicycleCommand& command,
                          const GritsbotParameters& params);

/// Command of wheel speeds: v = r (left + right) / 2,
/// omega = r (right - left) / l. Inverse of ToWheelSpeeds.
UnicycleCommand FromWheelSpeeds(const WheelSpeeds& wheels,
                                const GritsbotParameters& params);

/// Result of SaturateWheels.
struct WheelSaturation {
  UnicycleCommand command;  ///< the saturated command
  bool exceeded = false;    ///< some wheel was above max_wheel_speed
};

/// The Robotarium's actuator saturation: each wheel speed of the command is
/// clipped independently to [-max_wheel_speed, max_wheel_speed] and the
/// clipped wheel speeds are mapped back to (v, omega). A wheel is "exceeded"
/// when |speed| > max_wheel_speed strictly (the simulators' test). The
/// clipping is per wheel, not a common scaling, so the command's direction
/// of curvature can change when one wheel clips.
WheelSaturation SaturateWheels(const UnicycleCommand& command,
                               const GritsbotParameters& params);

/// The Robotarium arena, [x_min, x_max] x [y_min, y_max] in metres.
struct ArenaBounds {
  double x_min = -1.6;
  double x_max = 1.6;
  double y_min = -1.0;
  double y_max = 1.0;
};

/// Number of robots whose position lies strictly outside the arena (a
/// robot on the boundary is inside, as in the simulators).
int CountOutsideArena(const std::vector<UnicyclePose>& poses,
                      const ArenaBounds& arena);

/// Number of pairs i < j whose distance is at or below `min_distance`
/// (default: one robot diameter, 0.11 m). `centre_offset` moves each robot's
/// reference point that far ahead along its heading before measuring (0:
/// the wheel-axle centre; the current MATLAB simulator uses 0.025 m with
/// min_distance 0.135 m).
int CountTooClosePairs(const std::vector<UnicyclePose>& poses,
                       double min_distance = 0.11, double centre_offset = 0.0);

/// Number of commands with a wheel strictly above max_wheel_speed (checked
/// before saturation).
int CountWheelLimitExceeded(const std::vector<UnicycleCommand>& commands,
                            const GritsbotParameters& params);

}  // namespace herdbench
