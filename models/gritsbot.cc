#include <herdbench/models/gritsbot.h>

#include <cmath>

namespace herdbench {

double WrapAngle(double angle) {
  return std::atan2(std::sin(angle), std::cos(angle));
}

UnicyclePose StepUnicycle(const UnicyclePose& pose,
                          const UnicycleCommand& command, double dt) {
  UnicyclePose next;
  const double travel = dt * command.v;
  next.x = pose.x + travel * std::cos(pose.theta);
  next.y = pose.y + travel * std::sin(pose.theta);
  next.theta = WrapAngle(pose.theta + dt * command.omega);
  return next;
}

WheelSpeeds ToWheelSpeeds(const UnicycleCommand& command,
                          const GritsbotParameters& params) {
  const double r = params.wheel_radius;
  const double l = params.axle_length;
  return {(2.0 * command.v - l * command.omega) / (2.0 * r),
          (2.0 * command.v + l * command.omega) / (2.0 * r)};
}

UnicycleCommand FromWheelSpeeds(const WheelSpeeds& wheels,
                                const GritsbotParameters& params) {
  const double r = params.wheel_radius;
  const double l = params.axle_length;
  return {r / 2.0 * (wheels.left + wheels.right),
          r / l * (wheels.right - wheels.left)};
}

namespace {

// Clips one wheel to +-limit; true when it was strictly above.
bool ClipWheel(double limit, double* speed) {
  if (std::abs(*speed) > limit) {
    *speed = std::copysign(limit, *speed);
    return true;
  }
  return false;
}

}  // namespace

WheelSaturation SaturateWheels(const UnicycleCommand& command,
                               const GritsbotParameters& params) {
  WheelSpeeds wheels = ToWheelSpeeds(command, params);
  const bool left = ClipWheel(params.max_wheel_speed, &wheels.left);
  const bool right = ClipWheel(params.max_wheel_speed, &wheels.right);
  WheelSaturation result;
  result.exceeded = left || right;
  // Unchanged commands are returned bit-exact (the round trip through the
  // wheel speeds would otherwise perturb them by rounding).
  result.command = result.exceeded ? FromWheelSpeeds(wheels, params) : command;
  return result;
}

int CountOutsideArena(const std::vector<UnicyclePose>& poses,
                      const ArenaBounds& arena) {
  int count = 0;
  for (const UnicyclePose& p : poses) {
    if (p.x < arena.x_min || p.x > arena.x_max || p.y < arena.y_min ||
        p.y > arena.y_max) {
      ++count;
    }
  }
  return count;
}

int CountTooClosePairs(const std::vector<UnicyclePose>& poses,
                       double min_distance, double centre_offset) {
  int count = 0;
  const int n = static_cast<int>(poses.size());
  for (int i = 0; i + 1 < n; ++i) {
    const double xi = poses[i].x + centre_offset * std::cos(poses[i].theta);
    const double yi = poses[i].y + centre_offset * std::sin(poses[i].theta);
    for (int j = i + 1; j < n; ++j) {
      const double xj = poses[j].x + centre_offset * std::cos(poses[j].theta);
      const double yj = poses[j].y + centre_offset * std::sin(poses[j].theta);
      if (std::hypot(xi - xj, yi - yj) <= min_distance) ++count;
    }
  }
  return count;
}

int CountWheelLimitExceeded(const std::vector<UnicycleCommand>& commands,
                            const GritsbotParameters& params) {
  int count = 0;
  for (const UnicycleCommand& c : commands) {
    const WheelSpeeds w = ToWheelSpeeds(c, params);
    if (std::abs(w.left) > params.max_wheel_speed ||
        std::abs(w.right) > params.max_wheel_speed) {
      ++count;
    }
  }
  return count;
}

}  // namespace herdbench
